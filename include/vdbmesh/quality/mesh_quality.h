/// @file mesh_quality.h
/// @brief The quality summary of a whole mesh (`vdbmesh quality`, and after every `mesh`):
/// counts per element type, volume, the range and a histogram of each measure, error and
/// warning elements, and face conformity.
#pragma once

#include "vdbmesh/mesh/volume_mesh.h"
#include "vdbmesh/quality/element_quality.h"
#include "vdbmesh/readback/inp_deck.h"
#include "vdbmesh/util/exact_sum.h"

#include <nlohmann/json_fwd.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace vdbmesh {

/// @brief Any mesh as corner lists: quadratic elements by their corners (their mid-edge nodes
/// do not change these measures when they sit at the midpoints, as vdbmesh writes them).
struct CornerMesh
{
    std::vector<double> nodes;  ///< x, y, z
    std::vector<ElementShape> shapes;
    std::vector<std::array<std::uint32_t, 8>> corners;  ///< 4, 5 or 8 used
    std::vector<std::uint8_t> typeOf;                   ///< per element: its index in typeNames
    std::vector<std::string> typeNames;                 ///< the element types: C3D4, C3D10, ...

    /// @brief Appends an element of type `typeName` (at most 256 types in all).
    void add(ElementShape shape, const std::array<std::uint32_t, 8>& elementCorners,
        const std::string& typeName);
};

CornerMesh cornerMeshOf(const VolumeMesh& mesh);
/// @brief A C3D8 or C3D20 whose top face is one node is read as a pyramid (CalculiX's form).
CornerMesh cornerMeshOf(const InpDeck& deck);

struct MeasureRange
{
    double min = 0, max = 0, mean = 0;
    std::vector<std::uint64_t> histogram;  ///< equal bins over [lo, hi]; the ends take the rest
    double lo = 0, hi = 1;
};

struct TypeQuality
{
    std::string type;
    std::uint64_t elements = 0, errors = 0, warnings = 0, strictWarnings = 0;
    double volume = 0;
    MeasureRange scaledJacobian, minDihedral, maxDihedral, minFaceAngle, maxFaceAngle, edgeRatio,
        radiusRatio, shapeFactor;
};

struct MeshQuality
{
    std::vector<TypeQuality> types;  ///< by type name, ascending
    std::uint64_t elements = 0, errors = 0, warnings = 0, strictWarnings = 0;
    double volume = 0;
    /// Conformity: faces of one element (boundary), of two (interior), of more (never valid),
    /// and hex faces that meet two triangles instead of a face (hex-tet transition faces).
    std::uint64_t boundaryFaces = 0, interiorFaces = 0, oversharedFaces = 0, transitionFaces = 0;
    QualityCriteria criteria;
};

MeshQuality measureMeshQuality(const CornerMesh& mesh, const QualityCriteria& criteria = {});
/// @brief The same summary as of cornerMeshOf(mesh), read in place (no copy of the mesh).
MeshQuality measureMeshQuality(const VolumeMesh& mesh, const QualityCriteria& criteria = {});

/// @brief measureMeshQuality of a mesh that is never whole, gathered from parts of it (the
/// slabs of mesh_in_slabs.h), each in a mesh of its own with the ids of the whole mesh's
/// order: a part's elements are measured, and of its mesh's faces those whose smallest node is
/// the part's are counted. Counts, ranges and exact sums: the parts' order does not show.
class QualityTally
{
public:
    /// Node id ranges [first, second) of a part's mesh that the part owns.
    using NodeRanges = std::vector<std::pair<std::uint64_t, std::uint64_t>>;

    /// @param quadratic name the types as the mesh will be written (C3D20R, C3D10, ...).
    explicit QualityTally(bool quadratic, const QualityCriteria& criteria = {});

    /// @brief The elements of `mesh` in [begin, end) of each kind measured; of every element's
    /// faces, those whose smallest node is in `owned` counted. The faces of the owned nodes'
    /// elements must all be in `mesh`, as the whole mesh has them.
    void add(const VolumeMesh& mesh, const ElementCounts& begin, const ElementCounts& end,
        const NodeRanges& owned);

    /// @brief The summary of the parts so far, as measureMeshQuality gives it.
    MeshQuality result() const;

    /// The sums behind a type's volume and means, exact so that no order of the elements
    /// shows: volume, then the measures in the order of TypeQuality's ranges.
    using TypeSums = std::array<ExactSum, 9>;

private:
    bool mQuadratic;
    QualityCriteria mCriteria;
    std::vector<TypeQuality> mTypes;  ///< hex, tet, pyramid; the empty left out of result()
    std::vector<TypeSums> mSums;
    std::uint64_t mBoundary = 0, mInterior = 0, mOvershared = 0, mTransitions = 0;
};

nlohmann::json qualityJson(const MeshQuality& q);

/// @brief A fixed-width table for a terminal, one row per element type and a total.
std::string qualityTable(const MeshQuality& q);

}  // namespace vdbmesh
