// Phantom shapes as signed distance functions in world millimetres, evaluated at voxel
// centres. Composite shapes (vertebra) take the minimum of their parts' distances: not an exact
// distance inside the unions, but exact enough for a ramp two voxels wide.
#include "vdbmesh/read/phantom.h"

#include "read/trabecular_phantom.h"
#include "vdbmesh/util/vec3.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace vdbmesh {

namespace {

double
length2(double x, double y)
{
    return std::sqrt(x * x + y * y);
}

double
sdSphere(const Vec3& p, double r)
{
    return std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) - r;
}

// Capped cylinder along z, centred at the origin.
double
sdCylinder(const Vec3& p, double r, double halfLength)
{
    const double dr = length2(p[0], p[1]) - r;
    const double dz = std::abs(p[2]) - halfLength;
    const double outside = length2(std::max(dr, 0.0), std::max(dz, 0.0));
    return outside + std::min(std::max(dr, dz), 0.0);
}

// Torus in the xy plane: ring radius R, tube radius r.
double
sdTorus(const Vec3& p, double ringRadius, double tubeRadius)
{
    return length2(length2(p[0], p[1]) - ringRadius, p[2]) - tubeRadius;
}

// Axis-aligned box with half sizes h, centred at c.
double
sdBox(const Vec3& p, const Vec3& c, const Vec3& h)
{
    double outside = 0, inside = -1e300;
    for (int a = 0; a < 3; ++a) {
        const double d = std::abs(p[a] - c[a]) - h[a];
        outside += std::max(d, 0.0) * std::max(d, 0.0);
        inside = std::max(inside, d);
    }
    return std::sqrt(outside) + std::min(inside, 0.0);
}

// Elliptic cylinder along z (radii rx, ry, half height hz) centred at c; approximate distance
// scaled by the smaller radius, fine for ramps.
double
sdEllipticCylinder(const Vec3& p, const Vec3& c, double rx, double ry, double hz)
{
    const double x = (p[0] - c[0]) / rx, y = (p[1] - c[1]) / ry;
    const double dr = (length2(x, y) - 1.0) * std::min(rx, ry);
    const double dz = std::abs(p[2] - c[2]) - hz;
    return length2(std::max(dr, 0.0), std::max(dz, 0.0)) + std::min(std::max(dr, dz), 0.0);
}

// One lumbar-like vertebra centred at the body's centre, body towards -y (anterior in
// index space), processes towards +y (posterior). Sizes in mm, after a real L3 roughly.
double
sdVertebra(const Vec3& p)
{
    double d = sdEllipticCylinder(p, {0, -8, 0}, 22, 17, 13);  // body
    // The neural arch: a ring around the canal, as a box minus the canal cylinder.
    const double arch =
        std::max(sdBox(p, {0, 19, 0}, {14, 9, 7}), -sdEllipticCylinder(p, {0, 17, 0}, 10, 8, 20));
    d = std::min(d, arch);
    d = std::min(d, sdBox(p, {0, 36, -2}, {3.5, 10, 6}));   // spinous process
    d = std::min(d, sdBox(p, {-25, 16, 0}, {12, 3.5, 4}));  // transverse processes
    d = std::min(d, sdBox(p, {25, 16, 0}, {12, 3.5, 4}));
    return d;
}

constexpr double kVertebraPitch = 40.0;  // mm between vertebra centres in the spine
constexpr int kSpineVertebrae = 5;

struct Extent
{
    Vec3 size;  // field of view in mm
};

Extent
defaultExtent(const PhantomParams& p)
{
    switch (p.shape) {
        case PhantomShape::VERTEBRA:
            return {{80, 80, 40}};
        case PhantomShape::SPINE:
            return {{80, 80, kVertebraPitch * kSpineVertebrae}};
        case PhantomShape::TRABECULAR:
            return {{6, 6, 6}};  // a micro-CT core: 300 voxels of 20 micron
        default:
            return {{50, 50, 50}};
    }
}

double
linearRamp(double signedDistance, double width)
{
    return std::clamp(0.5 - signedDistance / width, 0.0, 1.0);
}

}  // namespace

PhantomShape
parsePhantomShape(const std::string& name)
{
    if (name == "sphere") return PhantomShape::SPHERE;
    if (name == "cylinder") return PhantomShape::CYLINDER;
    if (name == "torus") return PhantomShape::TORUS;
    if (name == "vertebra") return PhantomShape::VERTEBRA;
    if (name == "spine") return PhantomShape::SPINE;
    if (name == "trabecular") return PhantomShape::TRABECULAR;
    throw std::invalid_argument("unknown phantom '" + name +
        "' (expected sphere, cylinder, torus, vertebra, spine or trabecular)");
}

double
phantomSignedDistance(const PhantomParams& params, const std::array<double, 3>& p)
{
    // Phantom shapes are centred on the volume centre, in index-aligned axes.
    const Vec3 size = defaultExtent(params).size;
    const double smallest = std::min({size[0], size[1], size[2]});
    switch (params.shape) {
        case PhantomShape::SPHERE:
            return sdSphere(p, params.radius.value_or(0.35 * smallest));
        case PhantomShape::CYLINDER:
            return sdCylinder(p, params.radius.value_or(0.35 * smallest),
                0.5 * params.length.value_or(0.7 * size[2]));
        case PhantomShape::TORUS:
            return sdTorus(p, 0.3 * smallest, params.radius.value_or(0.12 * smallest));
        default:
            throw std::invalid_argument("no analytic distance for this phantom");
    }
}

DenseImage
makePhantom(const PhantomParams& params)
{
    DenseImage image;
    image.dims = params.dims;
    for (int d : params.dims) {
        if (d <= 0 || d > 4096) throw std::invalid_argument("phantom dims must be 1..4096");
    }
    const Vec3 size = defaultExtent(params).size;
    Vec3 spacing;
    for (int a = 0; a < 3; ++a) {
        spacing[a] = params.spacing ? (*params.spacing)[a] : size[a] / params.dims[a];
        if (!(spacing[a] > 0)) throw std::invalid_argument("phantom spacing must be positive");
    }
    image.geometry.spacing = spacing;
    image.geometry.direction = params.direction;
    // Default origin: the volume centre at world (0,0,0).
    for (int a = 0; a < 3; ++a) image.geometry.origin[a] = 0;
    Vec3 centreOffset = image.geometry.indexToWorld(
        0.5 * (params.dims[0] - 1), 0.5 * (params.dims[1] - 1), 0.5 * (params.dims[2] - 1));
    for (int a = 0; a < 3; ++a) {
        image.geometry.origin[a] = params.origin ? (*params.origin)[a] : -centreOffset[a];
    }

    if (params.shape == PhantomShape::TRABECULAR) {
        detail::fillTrabecularPhantom(params, image);
        return image;
    }
    if (params.boneFraction || params.cellSize)
        throw std::invalid_argument(
            "only the trabecular phantom takes a bone fraction or cell size");
    if (params.voxelType == VoxelType::UINT8) {
        throw std::invalid_argument("this phantom is in HU up to 1000, which uint8 voxels cannot "
                                    "hold (use int16 or float)");
    }
    const double rampWidth = 2.0 * std::max({spacing[0], spacing[1], spacing[2]});
    std::mt19937_64 rng(params.seed);
    std::normal_distribution<double> noise(0.0, std::max(params.noise, 0.0));
    const bool noisy = params.noise > 0;

    image.values.resize(image.voxelCount());
    for (int k = 0; k < params.dims[2]; ++k) {
        for (int j = 0; j < params.dims[1]; ++j) {
            for (int i = 0; i < params.dims[0]; ++i) {
                // Shapes live in index-aligned, centred millimetres, so that a rotated
                // direction matrix rotates the object with the scan.
                const Vec3 p{(i - 0.5 * (params.dims[0] - 1)) * spacing[0],
                    (j - 0.5 * (params.dims[1] - 1)) * spacing[1],
                    (k - 0.5 * (params.dims[2] - 1)) * spacing[2]};
                double value = 0;
                if (params.shape == PhantomShape::VERTEBRA || params.shape == PhantomShape::SPINE) {
                    double d = 1e300, disc = 1e300;
                    const int count = params.shape == PhantomShape::SPINE ? kSpineVertebrae : 1;
                    for (int v = 0; v < count; ++v) {
                        const double zc = (v - 0.5 * (count - 1)) * kVertebraPitch;
                        d = std::min(d, sdVertebra({p[0], p[1], p[2] - zc}));
                        if (v + 1 < count) {
                            disc = std::min(disc,
                                sdEllipticCylinder(
                                    p, {0, -8, zc + 0.5 * kVertebraPitch}, 21, 16, 7.5));
                        }
                    }
                    constexpr double shell = 1.5;  // cortical thickness, mm
                    double bone = -d < shell ? 1000.0 : 250.0;
                    if (noisy && bone < 1000.0) bone = std::max(bone + noise(rng), 160.0);
                    value = std::max(
                        bone * linearRamp(d, rampWidth), 80.0 * linearRamp(disc, rampWidth));
                } else {
                    value = 1000.0 * linearRamp(phantomSignedDistance(params, p), rampWidth);
                }
                if (params.voxelType != VoxelType::FLOAT32) value = std::nearbyint(value);
                image.values[image.index(i, j, k)] = float(value);
            }
        }
    }
    return image;
}

}  // namespace vdbmesh
