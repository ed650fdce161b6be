// Cancellous bone as the walls of an open foam. Seeds, one jittered inside each cube of the
// cell size, make a Voronoi diagram; voxels near its edges (where three cells meet) are rods and
// voxels near a share of its faces (where two meet) are plates. How near is measured by Worley's
// cellular distances F1 <= F2 <= F3 to the three nearest seeds: F3 - F1 vanishes on the edges
// and F2 - F1 on the faces, and both grow about linearly away from them, so one threshold gives
// rods and plates of similar thickness. The threshold is the quantile of that distance over the
// voxels that makes the asked fraction of them bone: the fraction is exact for any cell and voxel
// size, and only the thickness follows from it. Every value depends only on the seed and the
// voxel's index, so the threads cannot change a byte.
#include "read/trabecular_phantom.h"

#include "vdbmesh/prepare/voxel_components.h"
#include "vdbmesh/util/vec3.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

namespace vdbmesh::detail {

namespace {

/// Faces that carry a plate; the others are the openings between pores.
constexpr double kPlateShare = 0.3;
/// Seeds lie in the middle 70% of their cube along each axis, so that the 27 cubes around a
/// voxel nearly always hold its three nearest seeds (a miss only bends a wall a little).
constexpr double kJitter = 0.7;
constexpr double kSmallestFraction = 0.02, kLargestFraction = 0.6;

struct GreyLevels
{
    double marrow, bone, lowest, highest;
};

GreyLevels
greyLevels(VoxelType type)
{
    if (type == VoxelType::UINT8) return {30, 220, 0, 255};
    if (type == VoxelType::INT16) return {0, 1000, -32768, 32767};
    return {0, 1000, -1e30, 1e30};
}

std::uint64_t
splitMix(std::uint64_t x)
{
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}

/// A uniform value in [0, 1) from a hash of the seed and up to two keys.
double
unitHash(std::uint64_t seed, std::uint64_t a, std::uint64_t b = 0)
{
    const std::uint64_t h = splitMix(splitMix(splitMix(seed) ^ a) ^ b);
    return double(h >> 11) * 0x1.0p-53;
}

/// One seed per cube of the cell size, over the volume and one cube beyond every side.
struct SeedLattice
{
    std::array<int, 3> cells{};
    double cellSize = 1;
    std::vector<Vec3> seeds;  // cube (i, j, k) at i + cells[0] * (j + cells[1] * k)

    SeedLattice(const Vec3& extent, double size, std::uint64_t seed) : cellSize(size)
    {
        for (int a = 0; a < 3; ++a) cells[a] = int(std::ceil(extent[a] / size)) + 2;
        seeds.resize(std::size_t(cells[0]) * cells[1] * cells[2]);
        for (std::size_t c = 0; c < seeds.size(); ++c) {
            const std::size_t index[3] = {
                c % cells[0], (c / cells[0]) % cells[1], c / (std::size_t(cells[0]) * cells[1])};
            for (int a = 0; a < 3; ++a) {
                const double u = unitHash(seed, c, std::uint64_t(a));
                seeds[c][a] = (double(index[a]) - 1 + 0.5 * (1 - kJitter) + kJitter * u) * size;
            }
        }
    }

    /// How far `p` is from the structure: F3 - F1 near the rods, F2 - F1 near a plate face.
    float structureDistance(const Vec3& p, std::uint64_t seed) const
    {
        int home[3];
        for (int a = 0; a < 3; ++a)
            home[a] = std::clamp(int(std::floor(p[a] / cellSize)) + 1, 1, cells[a] - 2);
        double d2[3] = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
            std::numeric_limits<double>::max()};
        std::size_t id[3] = {0, 0, 0};
        for (int dz = -1; dz <= 1; ++dz) {
            for (int dy = -1; dy <= 1; ++dy) {
                for (int dx = -1; dx <= 1; ++dx) {
                    const std::size_t c = std::size_t(home[0] + dx) +
                        std::size_t(cells[0]) *
                            (std::size_t(home[1] + dy) + std::size_t(cells[1]) * (home[2] + dz));
                    const Vec3& s = seeds[c];
                    const double d = (p[0] - s[0]) * (p[0] - s[0]) + (p[1] - s[1]) * (p[1] - s[1]) +
                        (p[2] - s[2]) * (p[2] - s[2]);
                    // Insertion into the three nearest; ties keep the cube met first.
                    int slot = 3;
                    while (slot > 0 && d < d2[slot - 1]) --slot;
                    for (int k = 2; k > slot; --k) {
                        d2[k] = d2[k - 1];
                        id[k] = id[k - 1];
                    }
                    if (slot < 3) {
                        d2[slot] = d;
                        id[slot] = c;
                    }
                }
            }
        }
        const double f1 = std::sqrt(d2[0]), f2 = std::sqrt(d2[1]), f3 = std::sqrt(d2[2]);
        double distance = f3 - f1;
        const std::size_t low = std::min(id[0], id[1]), high = std::max(id[0], id[1]);
        if (unitHash(seed ^ 0x706c617465ULL, low, high) < kPlateShare)
            distance = std::min(distance, f2 - f1);
        return float(distance);
    }
};

/// A standard normal value from the voxel's index (Box-Muller on two hashed uniforms).
double
normalHash(std::uint64_t seed, std::uint64_t voxel)
{
    const double u1 = 1.0 - unitHash(seed ^ 0x6e6f697365ULL, voxel, 1);  // (0, 1]
    const double u2 = unitHash(seed ^ 0x6e6f697365ULL, voxel, 2);
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

/// The distance below which a voxel is bone: halfway between the largest distance of the
/// `boneVoxels` nearest voxels and the next one.
float
boneThreshold(const std::vector<float>& distance, std::size_t boneVoxels)
{
    std::vector<float> sorted(distance);
    const auto split = sorted.begin() + std::ptrdiff_t(boneVoxels);
    std::nth_element(sorted.begin(), split, sorted.end());
    const float below = *std::max_element(sorted.begin(), split);
    return below + 0.5f * (*split - below);
}

std::string
describe(double fraction, double cellSize, const Vec3& spacing)
{
    std::ostringstream s;
    s << "bone fraction " << fraction << " with cells of " << cellSize << " mm and voxels of "
      << spacing[0] << " x " << spacing[1] << " x " << spacing[2] << " mm";
    return s.str();
}

/// The bone: the voxels nearest the structure, as one face-connected piece. The volume's sides
/// cut some walls off from the rest (as a core drilled from bone has loose fragments); those
/// pieces become marrow (their distance is set beyond any threshold) and as many voxels are
/// taken nearer the structure instead, until the piece holds `boneVoxels` (or, where one more
/// voxel joins a fragment to it, just over).
struct BoneMask
{
    std::vector<std::uint8_t> bone;
    float threshold = 0;  ///< the distance below which the piece's voxels are
};

BoneMask
onePieceOfBone(std::vector<float>& distance, const std::array<int, 3>& dims, std::size_t boneVoxels,
    const std::string& what)
{
    const std::size_t voxels = distance.size();
    std::vector<std::uint8_t> bone(voxels);
    std::size_t rank = boneVoxels;
    constexpr int kRounds = 32;
    for (int round = 0;; ++round) {
        const float threshold = boneThreshold(distance, rank);
        for (std::size_t v = 0; v < voxels; ++v) bone[v] = distance[v] < threshold;
        const MaskRuns runs = maskRuns(bone, dims, 1);
        const RunComponents pieces = labelRuns(runs, Connectivity::FACE_6);
        const auto largest = std::size_t(
            std::max_element(pieces.sizes.begin(), pieces.sizes.end()) - pieces.sizes.begin());
        const std::uint64_t kept = pieces.sizes[largest];
        std::uint64_t all = 0;
        for (std::uint64_t size : pieces.sizes) all += size;
        // Fragments that hold a twentieth of the bone are not cut-off walls: the rods are
        // thinner than the voxels and the structure itself is in pieces.
        if (all - kept > all / 20) {
            std::ostringstream s;
            s.precision(3);
            s << "trabecular phantom: the bone falls into " << pieces.sizes.size()
              << " face-connected pieces (the largest " << 100.0 * double(kept) / double(all)
              << "% of it) at " << what
              << "; raise --bone-fraction or --cell-size, or make the voxels smaller";
            throw std::invalid_argument(s.str());
        }
        if (kept < boneVoxels && rank + 1 < voxels && round < kRounds) {
            rank = std::min(voxels - 1, rank + (boneVoxels - kept));
            continue;
        }
        for (std::uint64_t row = 0; row < runs.rowCount(); ++row) {
            for (std::uint64_t r = runs.rowStart[row]; r < runs.rowStart[row + 1]; ++r) {
                if (std::size_t(pieces.runId[r]) == largest) continue;
                for (std::int32_t x = runs.runs[r].begin; x < runs.runs[r].end; ++x) {
                    const std::size_t v = std::size_t(x) + std::size_t(dims[0]) * row;
                    bone[v] = 0;
                    distance[v] = std::numeric_limits<float>::max();
                }
            }
        }
        return {std::move(bone), threshold};
    }
}

/// Throws unless the bone reaches all six sides of the volume.
void
checkSpanning(
    const std::vector<std::uint8_t>& bone, const std::array<int, 3>& dims, const std::string& what)
{
    const auto at = [&](int i, int j, int k) {
        return bone[std::size_t(i) +
            std::size_t(dims[0]) * (std::size_t(j) + std::size_t(dims[1]) * k)];
    };
    bool side[6] = {};
    for (int k = 0; k < dims[2]; ++k) {
        for (int j = 0; j < dims[1]; ++j) {
            for (int i = 0; i < dims[0]; ++i) {
                if (!at(i, j, k)) continue;
                const int index[3] = {i, j, k};
                for (int a = 0; a < 3; ++a) {
                    side[2 * a] = side[2 * a] || index[a] == 0;
                    side[2 * a + 1] = side[2 * a + 1] || index[a] == dims[a] - 1;
                }
            }
        }
    }
    if (!std::all_of(std::begin(side), std::end(side), [](bool b) { return b; })) {
        throw std::invalid_argument("trabecular phantom: the bone does not reach all six sides of "
                                    "the volume at " +
            what + "; make the volume larger than a cell");
    }
}

}  // namespace

void
fillTrabecularPhantom(const PhantomParams& params, DenseImage& image)
{
    if (params.radius || params.length)
        throw std::invalid_argument("the trabecular phantom takes no radius or length");
    const double fraction = params.boneFraction.value_or(0.2);
    const double cellSize = params.cellSize.value_or(0.8);
    const Vec3 spacing = image.geometry.spacing;
    const double largestSpacing = std::max({spacing[0], spacing[1], spacing[2]});
    if (!(fraction >= kSmallestFraction && fraction <= kLargestFraction)) {
        throw std::invalid_argument(
            "trabecular phantom: the bone fraction must be 0.02..0.6, not " +
            std::to_string(fraction));
    }
    // A cell of two voxels cannot hold a pore and its wall; the bound also keeps the seeds
    // fewer than the voxels.
    if (!(cellSize >= 2 * largestSpacing)) {
        throw std::invalid_argument("trabecular phantom: the cell size (" +
            std::to_string(cellSize) + " mm) must be at least two voxels (" +
            std::to_string(2 * largestSpacing) + " mm)");
    }
    const std::array<int, 3> dims = image.dims;
    const std::size_t voxels = image.voxelCount();
    Vec3 extent;
    for (int a = 0; a < 3; ++a) extent[a] = dims[a] * spacing[a];
    const SeedLattice lattice(extent, cellSize, params.seed);

    std::vector<float> distance(voxels);
    tbb::parallel_for(tbb::blocked_range<int>(0, dims[2]), [&](const tbb::blocked_range<int>& r) {
        for (int k = r.begin(); k < r.end(); ++k) {
            for (int j = 0; j < dims[1]; ++j) {
                for (int i = 0; i < dims[0]; ++i) {
                    const Vec3 p{
                        (i + 0.5) * spacing[0], (j + 0.5) * spacing[1], (k + 0.5) * spacing[2]};
                    distance[image.index(i, j, k)] = lattice.structureDistance(p, params.seed);
                }
            }
        }
    });

    const std::size_t boneVoxels = std::clamp<std::size_t>(
        std::size_t(std::llround(fraction * double(voxels))), 1, voxels - 1);
    const std::string what = describe(fraction, cellSize, spacing);
    const BoneMask mask = onePieceOfBone(distance, dims, boneVoxels, what);
    const std::vector<std::uint8_t>& bone = mask.bone;
    const double threshold = mask.threshold;
    checkSpanning(bone, dims, what);

    // Partial volume: a ramp of the structure distance about as wide as a voxel (the distances
    // grow by 1-2 mm per mm). Noise and ramp never carry a voxel across the middle grey value,
    // so the bone at that iso value is exactly the piece checked above.
    const GreyLevels grey = greyLevels(params.voxelType);
    const double middle = trabecularMiddleGrey(params.voxelType);
    const double rampWidth = 2.0 * largestSpacing;
    image.values.resize(voxels);
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, voxels), [&](const tbb::blocked_range<std::size_t>& r) {
            for (std::size_t v = r.begin(); v < r.end(); ++v) {
                const double ramp =
                    std::clamp(0.5 - (double(distance[v]) - threshold) / rampWidth, 0.0, 1.0);
                double value = grey.marrow + (grey.bone - grey.marrow) * ramp;
                if (params.noise > 0) value += params.noise * normalHash(params.seed, v);
                value = bone[v] ? std::max(value, middle + 1) : std::min(value, middle - 1);
                value = std::clamp(value, grey.lowest, grey.highest);
                // Integer voxels as the file will hold them, so that the image meshed in
                // memory and the one read back are the same.
                image.values[v] =
                    float(params.voxelType == VoxelType::FLOAT32 ? value : std::nearbyint(value));
            }
        });
}

}  // namespace vdbmesh::detail

namespace vdbmesh {

double
trabecularMiddleGrey(VoxelType type)
{
    const auto grey = detail::greyLevels(type);
    return 0.5 * (grey.marrow + grey.bone);
}

}  // namespace vdbmesh
