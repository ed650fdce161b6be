/// @file phantom.h
/// @brief Synthetic CT volumes in HU with known geometry: the bundled default input, and the
/// inputs of tests and benchmarks.
#pragma once

#include "vdbmesh/read/dense_image.h"

#include <cstdint>
#include <optional>
#include <string>

namespace vdbmesh {

enum class PhantomShape { SPHERE, CYLINDER, TORUS, VERTEBRA, SPINE, TRABECULAR };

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
    /// it is clamped to stay above 150 HU; trabecular: every voxel, in grey values, clamped to
    /// stay on its side of trabecularMiddleGrey()), default 0.
    double noise = 0.0;
    /// Trabecular: the share of voxels that are bone (above the middle grey value), 0.02..0.6,
    /// default 0.2 (vertebral trabecular bone is 10-35%).
    std::optional<double> boneFraction;
    /// Trabecular: the mean spacing of the pores that the plates and rods surround (the cells
    /// of a Voronoi diagram of seeds, one per cube of this size), mm, default 0.8.
    std::optional<double> cellSize;
    /// The voxel type the values are made for. Trabecular grey values: marrow 0 and bone 1000
    /// for FLOAT32 and INT16, 30 and 220 for UINT8. The other shapes are in HU and refuse UINT8.
    VoxelType voxelType = VoxelType::FLOAT32;
    std::uint64_t seed = 1;
    /// World placement; default origin puts the volume's centre at (0,0,0).
    std::optional<std::array<double, 3>> origin;
    std::array<double, 9> direction{1, 0, 0, 0, 1, 0, 0, 0, 1};
};

/// @brief Parses "sphere", "cylinder", "torus", "vertebra", "spine", "trabecular".
/// @throw std::invalid_argument for another name.
PhantomShape parsePhantomShape(const std::string& name);

/// @brief The grey value halfway between the trabecular phantom's marrow and bone for `type`
/// (500, or 125 for UINT8): the iso value at which its bone is boneFraction of the voxels.
double trabecularMiddleGrey(VoxelType type);

/// @brief The phantom in HU. Simple shapes: 1000 HU inside, 0 outside, with a linear
/// partial-volume ramp two voxels wide (2 x the largest spacing) centred on the analytic
/// surface, so the SDF-1 isosurface at 500 HU converges to it. Vertebra: a cortical shell of
/// ~1000 HU around trabecular bone of ~250 HU (body, pedicles, lamina, spinous and transverse
/// processes), soft tissue 0 HU; one solid at iso 150. Spine: five such vertebrae with discs
/// of ~80 HU between them. Trabecular: a porous block like micro-CT of cancellous bone, rods
/// along the edges of a Voronoi diagram and plates on some of its faces, a few voxels thick,
/// with partial-volume edges; exactly boneFraction of the voxels (to one voxel) are above the
/// middle grey value, and they are one face-connected piece that reaches all six sides.
/// @throw std::invalid_argument for non-positive dims or spacing, an option the shape does not
/// take, or a trabecular structure that would fall into pieces (too little bone for the voxel
/// and cell size), naming the numbers.
DenseImage makePhantom(const PhantomParams& params);

/// @brief Signed distance (mm, negative inside) of a world point to the analytic surface of a
/// simple shape, for tests: `centredMm` is (index - (dims-1)/2) .* spacing, which is the world
/// point for the default origin and direction. Only for SPHERE, CYLINDER and TORUS.
double phantomSignedDistance(const PhantomParams& params, const std::array<double, 3>& centredMm);

}  // namespace vdbmesh
