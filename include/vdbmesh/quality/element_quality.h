/// @file element_quality.h
/// @brief Shape measures of one element, as ABAQUS/CAE's Verify Mesh and Verdict define them,
/// and the criteria that call an element an error or a warning (`vdbmesh quality`).
///
/// Definitions (angles in degrees; a regular tet, a cube and the ideal pyramid score 1 on the
/// normalised measures):
/// - volume: signed; a tet's by the triple product, a hex's and pyramid's as the sum over a
///   fixed split into tets.
/// - face angles: the corner angles of every face polygon.
/// - dihedral angles: between the two faces at each edge (tets, pyramids), and at hex corners
///   between the faces meeting there (corner-local face normals).
/// - edge ratio: longest edge over shortest.
/// - radius ratio (tets): circumradius over three times the inradius (1 regular, grows with
///   distortion).
/// - shape factor (tets, ABAQUS): volume over the volume of the regular tet with the same
///   circumradius (1 regular, 0 flat).
/// - scaled Jacobian: the minimum over the corners of det(e1, e2, e3) / (|e1| |e2| |e3|) of
///   the corner's three edges (tets times sqrt 2, so a regular tet is 1); for pyramids, the 4
///   base corners (times sqrt 2) and the apex by the pyramid's own map, whose derivative there
///   is [(b1 + b2 - b0 - b3) / 2, (b2 + b3 - b0 - b1) / 2, apex - base centre]: never the
///   degenerate corners of a collapsed C3D8.
#pragma once

#include "vdbmesh/util/vec3.h"

#include <array>
#include <cstdint>

namespace vdbmesh {

enum class ElementShape : std::uint8_t { TET, PYRAMID, HEX };

struct ElementQuality
{
    double volume = 0;
    double minFaceAngle = 180, maxFaceAngle = 0;
    double minDihedral = 180, maxDihedral = 0;
    double edgeRatio = 1;
    double radiusRatio = 1;  ///< tets; 1 for the others
    double shapeFactor = 1;  ///< tets; 1 for the others
    double scaledJacobian = 1;
};

/// @brief Which of a tet's measures tetQuality computes: all, or only those isErrorElement,
/// isWarningElement and warningMargin read (volume, scaled Jacobian, face angles, edge ratio,
/// shape factor; the dihedrals and the radius ratio keep their defaults). The second is for
/// searches that score many candidate positions; the measures it gives are the same bits.
enum class TetMeasures : std::uint8_t { ALL, WARNING_CRITERIA };

/// @brief Corners in ABAQUS order: tet 4, pyramid 5 (base counter-clockwise seen from the
/// apex, apex last), hex 8.
ElementQuality tetQuality(const std::array<Vec3, 4>& p, TetMeasures measures = TetMeasures::ALL);
ElementQuality pyramidQuality(const std::array<Vec3, 5>& p);
ElementQuality hexQuality(const std::array<Vec3, 8>& p);

/// @brief The criteria (defaults modelled on ABAQUS/CAE's Verify Mesh defaults; the strict tier
/// is Verdict's usual acceptable ranges).
struct QualityCriteria
{
    double tetShapeFactorMin = 1e-4;
    double tetFaceAngleMin = 5, tetFaceAngleMax = 170;
    double hexFaceAngleMin = 10, hexFaceAngleMax = 160;
    double edgeRatioMax = 10;
    double strictDihedralMin = 10, strictDihedralMax = 160;
    double strictRadiusRatioMax = 3;
    double strictScaledJacobianMin = 0.2;
};

/// @brief Non-positive volume or scaled Jacobian.
bool isErrorElement(const ElementQuality& q);
/// @brief Fails the default criteria (pyramids: the tet face-angle limits on their triangles'
/// angles are applied to all their faces, and the edge ratio).
bool isWarningElement(ElementShape shape, const ElementQuality& q, const QualityCriteria& c = {});
/// @brief How far the element is from the default criteria's nearest limit, as a ratio: the
/// smallest of shape factor / its minimum (tets), face angle / its minimum, (180 - face angle) /
/// (180 - its maximum) and edge-ratio maximum / edge ratio. Below 1 exactly when
/// isWarningElement (up to rounding at a limit); larger is better (node_relax.h climbs it).
double warningMargin(ElementShape shape, const ElementQuality& q, const QualityCriteria& c = {});
/// @brief Fails the strict tier.
bool isStrictWarningElement(
    ElementShape shape, const ElementQuality& q, const QualityCriteria& c = {});

}  // namespace vdbmesh
