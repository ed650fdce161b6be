/// @file phantom.h
/// @brief Synthetic CT volumes in HU with known geometry: the bundled default input, and the
/// inputs of tests and benchmarks.
#pragma once

#include "vdbmesh/read/dense_image.h"

#include <cstdint>
#include <optional>
#include <string>

namespace vdbmesh {

enum class PhantomShape { SPHERE, CYLINDER, TORUS, VERTEBRA, SPINE };

/// @brief Phantom parameters; lengths in millimetres. Unset values take the documented
/// defaults, which scale with the field of view.
struct PhantomParams
{
    PhantomShape shape = PhantomShape::VERTEBRA;
    std::array<int, 3> dims{96, 96, 64};
    /// Voxel size; default: the shape's field of view divided by the dims (vertebra 80 mm
    /// across, spine 5 vertebrae and discs high, simple shapes 2.5 radii across).
    std::optional<std::array<double, 3>> spacing;
    /// Sphere/cylinder/torus radius (torus: the tube's), default 0.35 of the smallest extent
    /// (torus 0.12, its ring radius 0.3).
    std::optional<double> radius;
    /// Cylinder length along z, default 0.7 of the z extent.
    std::optional<double> length;
    /// Standard deviation of Gaussian noise in HU (vertebra/spine trabecular bone only, where
    /// it is clamped to stay above 150 HU), default 0.
    double noise = 0.0;
    std::uint64_t seed = 1;
    /// World placement; default origin puts the volume's centre at (0,0,0).
    std::optional<std::array<double, 3>> origin;
    std::array<double, 9> direction{1, 0, 0, 0, 1, 0, 0, 0, 1};
};

/// @brief Parses "sphere", "cylinder", "torus", "vertebra", "spine".
/// @throw std::invalid_argument for another name.
PhantomShape parsePhantomShape(const std::string& name);

/// @brief The phantom in HU. Simple shapes: 1000 HU inside, 0 outside, with a linear
/// partial-volume ramp two voxels wide (2 x the largest spacing) centred on the analytic
/// surface, so the SDF-1 isosurface at 500 HU converges to it. Vertebra: a cortical shell of
/// ~1000 HU around trabecular bone of ~250 HU (body, pedicles, lamina, spinous and transverse
/// processes), soft tissue 0 HU; one solid at iso 150. Spine: five such vertebrae with discs
/// of ~80 HU between them.
/// @throw std::invalid_argument for non-positive dims or spacing.
DenseImage makePhantom(const PhantomParams& params);

/// @brief Signed distance (mm, negative inside) of a world point to the analytic surface of a
/// simple shape, for tests: `centredMm` is (index - (dims-1)/2) .* spacing, which is the world
/// point for the default origin and direction. Only for SPHERE, CYLINDER and TORUS.
double phantomSignedDistance(const PhantomParams& params, const std::array<double, 3>& centredMm);

}  // namespace vdbmesh
