// The tables assemble into valid meshes: every pair of face-adjacent cells, and many random
// blocks of 2x2x2 cells, meshed by the dense reference mesher and checked for positive
// elements, matched inner faces (hex-tet: except transition faces) and a closed 2-manifold
// boundary made of edge nodes only.
#include "support/block_mesher.h"
#include "support/mesh_invariants.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <random>
#include <sstream>

namespace vdbmesh::test {
namespace {

constexpr BlockMode kModes[3] = {BlockMode::HEX_TET, BlockMode::HEX_PYRAMID_TET, BlockMode::TET};
constexpr double kSdfs[4] = {0.0, 0.2, 0.5, 1.0};
constexpr double kIso = 2.0;

const char*
modeName(BlockMode m)
{
    return m == BlockMode::HEX_TET        ? "hex-tet"
        : m == BlockMode::HEX_PYRAMID_TET ? "hex-pyramid-tet"
                                          : "tet";
}

// Inside corners get values in {2, 3, 4} (2 ties with the isovalue), outside ones {0, 1}.
double
randomValue(bool inside, std::mt19937_64& rng)
{
    return inside ? double(2 + rng() % 3) : double(rng() % 2);
}

std::string
describe(const LatticeBlock& b)
{
    std::ostringstream s;
    s << b.nx << "x" << b.ny << "x" << b.nz << " values:";
    for (double v : b.values) s << " " << v;
    return s.str();
}

void
expectValid(const LatticeBlock& block, double sdf, BlockMode mode, std::size_t& transitions)
{
    const CheckMesh mesh = meshBlock(block, kIso, sdf, mode);
    const InvariantReport r = checkMeshInvariants(mesh, mode == BlockMode::HEX_TET);
    ASSERT_TRUE(r.ok()) << modeName(mode) << " sdf " << sdf << ": " << r.firstProblem << "\n"
                        << describe(block);
    ASSERT_NEAR(r.volume, r.boundaryVolume, 1e-9 * (1 + r.volume)) << describe(block);
    transitions += r.transitionFaces;
}

TEST(CellAssembly, EveryPairOfFaceAdjacentCells)
{
    // Two cells along `axis` share four corners: 12 corners, 4096 inside/outside states.
    std::mt19937_64 rng(7);
    std::size_t transitions = 0;
    for (int axis = 0; axis < 3; ++axis) {
        LatticeBlock block;
        int dims[3] = {2, 2, 2};
        dims[axis] = 3;
        block.nx = dims[0], block.ny = dims[1], block.nz = dims[2];
        block.values.resize(12);
        for (unsigned state = 0; state < 4096; ++state) {
            for (int p = 0; p < 12; ++p) block.values[p] = randomValue((state >> p) & 1u, rng);
            for (BlockMode mode : kModes) {
                expectValid(block, kSdfs[state % 4], mode, transitions);
                if (HasFatalFailure()) return;
            }
        }
    }
    // The paper's mixed mesh has transition faces; the test must have met some.
    EXPECT_GT(transitions, 0u);
}

TEST(CellAssembly, RandomBlocksOfEightCells)
{
    // VDBMESH_RANDOM_BLOCKS lowers the count for slow (sanitizer) builds; default 10^5.
    const char* env = std::getenv("VDBMESH_RANDOM_BLOCKS");
    const long count = env ? std::atol(env) : 100000;
    std::mt19937_64 rng(42);
    LatticeBlock block;
    block.nx = block.ny = block.nz = 3;
    block.values.resize(27);
    std::size_t transitions = 0;
    for (long n = 0; n < count; ++n) {
        // Vary the inside fraction so that sparse and dense blocks both occur.
        const unsigned threshold = unsigned(rng() % 9) + 1;
        for (double& v : block.values) v = randomValue(rng() % 10 < threshold, rng);
        expectValid(block, kSdfs[n % 4], kModes[n % 3], transitions);
        if (HasFatalFailure()) return;
    }
    EXPECT_GT(transitions, 0u);
}

}  // namespace
}  // namespace vdbmesh::test
