/// @file fe_model.h
/// @brief What turns a mesh into an FE model (docs/design.md §7): node sets at the ends along an
/// axis, element faces of the boundary, materials per element, and an optional load case.
/// Written after the mesh in the .inp by writeMesh().
#pragma once

#include "vdbmesh/mesh/volume_mesh.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace vdbmesh {

/// @brief An element face on the boundary: element index in written order (0-based: hexes,
/// tets, pyramids) and ABAQUS face number (1-based S1..S6).
struct ElementFace
{
    std::uint32_t element = 0;
    std::uint8_t face = 0;
};

struct ElasticMaterial
{
    std::string name;
    double youngsModulus = 0;  ///< MPa
    double poissonRatio = 0.3;
};

enum class LoadCase : std::uint8_t { NONE, COMPRESSION, TORSION };

/// @brief "none", "compression", "torsion": the names reports and parameter records use.
const char* loadCaseName(LoadCase loadCase);
/// @throw UsageError for any other name.
LoadCase parseLoadCase(const std::string& name);

/// @brief The solver a CalculiX deck's *STATIC asks for. ccx's direct default (SPOOLES) is
/// exact but slow on big models; the iterative ones stop at ccx's own residual tolerance.
/// ITERATIVE CHOLESKY (incomplete-Cholesky preconditioner) takes fewer iterations, ITERATIVE
/// SCALING (diagonal) costs less each and needs no factorisation: on the 1 mm validation
/// cylinders here it solved the linear decks 5x faster than SPOOLES and most quadratic ones
/// faster than CHOLESKY (README, `--solver`).
enum class CcxSolver : std::uint8_t { DIRECT, ITERATIVE_CHOLESKY, ITERATIVE_SCALING };

/// @brief "direct", "iterative", "iterative-scaling" (the command line's --solver names).
const char* ccxSolverName(CcxSolver solver);
/// @throw UsageError for any other name.
CcxSolver parseCcxSolver(const std::string& name);

/// @brief The degrees of freedom a load case is written in. Along a coordinate axis the global
/// dofs serve (no transform); along any other axis the end node sets get a rectangular
/// *TRANSFORM whose local x, y are e1, e2 and whose local z is the axis.
struct LoadFrame
{
    bool transformed = false;
    int axialDof = 3;      ///< 1-3, in the (local or global) system
    double axialSign = 1;  ///< +1 if that dof points along the axis
    std::array<int, 2> lateralDofs{1, 2};
    std::array<double, 3> e1{1, 0, 0}, e2{0, 1, 0};  ///< local x, y (transformed only)
};

struct FeModel
{
    std::array<double, 3> axis{0, 0, 1};  ///< unit vector, inferior -> superior (world)
    std::vector<std::uint32_t> inferiorNodes, superiorNodes;  ///< 0-based node ids, ascending
    std::vector<ElementFace> boundaryFaces, inferiorFaces, superiorFaces;
    std::vector<ElasticMaterial> materials;
    std::vector<std::uint16_t> elementMaterial;  ///< per element in written order
    LoadCase loadCase = LoadCase::NONE;
    LoadFrame frame;
    double displacement = 0;  ///< compression: mm along -axis at the superior end
    double angle = 0;         ///< torsion: radians about +axis (right hand) at the superior end
    /// Torsion: a point of the rotation axis (the superior set's centroid).
    std::array<double, 3> rotationCentre{};
    /// The extra single-dof constraints that remove rigid-body motion: (0-based node, dof 1-3
    /// in `frame`). Only compression without plates needs them.
    std::vector<std::pair<std::uint32_t, int>> rigidBodyPins;
    /// Rigid plates: each end node set tied to a reference node at its centroid (*RIGID BODY);
    /// the inferior plate is fixed, the superior one moves only in the load's own dof.
    bool plates = false;
    std::array<double, 3> inferiorCentroid{}, superiorCentroid{};
    /// CalculiX only: an iterative *STATIC solver instead of ccx's direct default; for large
    /// (quadratic) models, about 7x faster here; answers differ from the direct solver's by up
    /// to 0.2%.
    CcxSolver solver = CcxSolver::DIRECT;
};

}  // namespace vdbmesh
