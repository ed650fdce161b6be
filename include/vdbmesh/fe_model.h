/// @file fe_model.h
/// @brief What turns a mesh into an FE model (DESIGN.md §7): node sets at the ends along an
/// axis, element faces of the boundary, materials per element, and an optional load case.
/// Written after the mesh in the .inp by writeMesh().
#pragma once

#include "vdbmesh/volume_mesh.h"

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
    double youngsModulus = 0;   ///< MPa
    double poissonRatio = 0.3;
};

enum class LoadCase : std::uint8_t { NONE, COMPRESSION };

struct FeModel
{
    std::array<double, 3> axis{0, 0, 1};   ///< unit vector, inferior -> superior (world)
    std::vector<std::uint32_t> inferiorNodes, superiorNodes;   ///< 0-based node ids, ascending
    std::vector<ElementFace> boundaryFaces, inferiorFaces, superiorFaces;
    std::vector<ElasticMaterial> materials;
    std::vector<std::uint16_t> elementMaterial;   ///< per element in written order
    LoadCase loadCase = LoadCase::NONE;
    double displacement = 0;   ///< mm along -axis at the superior end (compression)
    /// The extra single-dof constraints that remove rigid-body motion: (0-based node, dof 1-3).
    std::vector<std::pair<std::uint32_t, int>> rigidBodyPins;
    /// Rigid plates: each end node set tied to a reference node at its centroid (*RIGID BODY);
    /// the inferior plate is fixed, the superior one only moves along the axis. No pins then.
    bool plates = false;
    std::array<double, 3> inferiorCentroid{}, superiorCentroid{};
};

struct FeSetsParams
{
    std::array<double, 3> axis{0, 0, 1};
    /// Nodes within this distance (mm) of the lowest / highest extent along the axis.
    double bandMm = 1.0;
};

/// @brief Fills axis, inferior/superior node sets and the boundary faces (faces of no other
/// element, made of edge nodes only: transition faces are not boundary) of `model`.
void computeFeSets(const VolumeMesh& mesh, const FeSetsParams& params, FeModel& model);

/// @brief The compression test of the paper: inferior nodes fixed along the axis (the axis
/// must be a coordinate axis), superior nodes displaced by `displacement` mm towards inferior,
/// and three pins against rigid-body motion: the inferior node nearest the inferior nodes'
/// centroid fixed in both lateral dofs, and the inferior node farthest from it fixed in the
/// lateral dof that stops rotation about the axis.
/// @throw UsageError if the axis is not a coordinate axis or a set is empty.
void setCompressionLoad(const VolumeMesh& mesh, double displacement, FeModel& model);

/// @brief Like setCompressionLoad, but through rigid end plates (--plates): the lowest node
/// layer of a curved endplate is nearly a point, a plate spreads the load over the whole end.
void setCompressionLoadWithPlates(const VolumeMesh& mesh, double displacement, FeModel& model);

}  // namespace vdbmesh
