#include "improve/hex_split.h"

#include "mesh/mesh_elements.h"
#include "vdbmesh/util/vec3.h"

#include "vdbmesh/mesh/element_faces.h"
#include "vdbmesh/mesher/cube.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

namespace vdbmesh::detail {

namespace {

std::array<double, 3>
nodeAt(const VolumeMesh& mesh, std::uint32_t v)
{
    return {mesh.nodes[3 * std::size_t(v)], mesh.nodes[3 * std::size_t(v) + 1],
        mesh.nodes[3 * std::size_t(v) + 2]};
}

// The hex's nodes in cell corner order (cube.h), from their lattice positions: the mesher's
// C3D8 order depends on whether the scan's axes are mirrored, the lattice does not.
std::array<std::uint32_t, 8>
cellCorners(const VolumeMesh& mesh, const std::uint32_t* hex, const ScanGeometry& geometry)
{
    std::array<std::array<long long, 3>, 8> index;
    std::array<long long, 3> lowest{};
    for (int i = 0; i < 8; ++i) {
        const auto q = geometry.worldToIndex(nodeAt(mesh, hex[i]));
        for (int a = 0; a < 3; ++a) {
            index[std::size_t(i)][std::size_t(a)] = std::llround(q[std::size_t(a)]);
            lowest[std::size_t(a)] = i == 0
                ? index[0][std::size_t(a)]
                : std::min(lowest[std::size_t(a)], index[std::size_t(i)][std::size_t(a)]);
        }
    }
    std::array<std::uint32_t, 8> cell{};
    for (int i = 0; i < 8; ++i) {
        const auto& p = index[std::size_t(i)];
        const long long c = (p[0] - lowest[0]) + 2 * (p[1] - lowest[1]) + 4 * (p[2] - lowest[2]);
        cell[std::size_t(c)] = hex[i];
    }
    return cell;
}

}  // namespace

namespace {

// splitHexesIntoKuhnTets with the elements at every node of the mesh before the split.
void
splitWith(VolumeMesh& mesh, const std::vector<std::uint8_t>& split, const ScanGeometry& geometry,
    const NodeElements& stars)
{
    const std::uint64_t hexes = mesh.hexCount(), tets = mesh.tetCount();
    // A face toward a hex becomes a transition unless that hex is split too; one toward a cut
    // cell was a transition. The hex across a face holds its four nodes.
    const std::int64_t change = tbb::parallel_reduce(
        tbb::blocked_range<std::uint64_t>(0, hexes), std::int64_t(0),
        [&](const tbb::blocked_range<std::uint64_t>& r, std::int64_t sum) {
            for (std::uint64_t h = r.begin(); h != r.end(); ++h) {
                if (!split[h]) continue;
                const std::uint32_t* n = &mesh.hexes[8 * h];
                for (const auto& f : kHexFaceNodes) {
                    const std::uint32_t a = n[f[0]], b = n[f[1]], c = n[f[2]], d = n[f[3]];
                    std::uint64_t other = hexes;
                    for (std::uint64_t j = stars.first[a]; j < stars.first[a + 1]; ++j) {
                        const std::uint64_t e = stars.elements[j];
                        if (e >= hexes || e == h) continue;
                        const std::uint32_t* m = &mesh.hexes[8 * e];
                        const auto holds = [m](std::uint32_t v) {
                            return std::find(m, m + 8, v) != m + 8;
                        };
                        if (holds(b) && holds(c) && holds(d)) other = e;
                    }
                    if (other == hexes)
                        --sum;  // toward a cut cell: no longer a transition
                    else if (!split[other])
                        ++sum;  // toward a hex that stays
                }
            }
            return sum;
        },
        std::plus<>());
    const std::int64_t transitions = std::int64_t(mesh.transitionFaces) + change;

    // Kept hexes and new tets go where a serial pass in hex order would put them: chunks of a
    // fixed size count their kept hexes, a prefix over the chunks gives each its first slots.
    const bool labelled = !mesh.elementLabel.empty();
    constexpr std::uint64_t kChunk = 1 << 14;
    const std::uint64_t chunks = (hexes + kChunk - 1) / kChunk;
    std::vector<std::uint64_t> keptBefore(chunks + 1, 0);
    tbb::parallel_for(std::uint64_t(0), chunks, [&](std::uint64_t c) {
        const std::uint64_t end = std::min(hexes, (c + 1) * kChunk);
        for (std::uint64_t h = c * kChunk; h < end; ++h) keptBefore[c + 1] += !split[h];
    });
    for (std::uint64_t c = 0; c < chunks; ++c) keptBefore[c + 1] += keptBefore[c];
    const std::uint64_t kept = keptBefore[chunks], splitCount = hexes - kept;
    std::vector<std::uint32_t> keptHexes(8 * kept);
    std::vector<std::uint8_t> keptHexCase(kept);
    std::vector<std::int32_t> keptHexLabels(labelled ? kept : 0);
    std::vector<std::int32_t> newTetLabels(labelled ? 6 * splitCount : 0);
    mesh.tets.resize(4 * (tets + 6 * splitCount));
    mesh.tetCase.resize(tets + 6 * splitCount, 255);
    tbb::parallel_for(std::uint64_t(0), chunks, [&](std::uint64_t c) {
        std::uint64_t keep = keptBefore[c], cut = c * kChunk - keptBefore[c];
        const std::uint64_t end = std::min(hexes, (c + 1) * kChunk);
        for (std::uint64_t h = c * kChunk; h < end; ++h) {
            const std::uint32_t* n = &mesh.hexes[8 * h];
            if (!split[h]) {
                std::copy(n, n + 8, keptHexes.begin() + std::ptrdiff_t(8 * keep));
                keptHexCase[keep] = mesh.hexCase[h];
                if (labelled) keptHexLabels[keep] = mesh.elementLabel[h];
                ++keep;
                continue;
            }
            const auto cell = cellCorners(mesh, n, geometry);
            for (std::size_t k = 0; k < kKuhnTets.size(); ++k) {
                std::array<std::uint32_t, 4> t{cell[std::size_t(kKuhnTets[k][0])],
                    cell[std::size_t(kKuhnTets[k][1])], cell[std::size_t(kKuhnTets[k][2])],
                    cell[std::size_t(kKuhnTets[k][3])]};
                if (detail::sixTetVolume(nodeAt(mesh, t[0]), nodeAt(mesh, t[1]), nodeAt(mesh, t[2]),
                        nodeAt(mesh, t[3])) < 0)
                    std::swap(t[2], t[3]);  // mirrored axes
                const std::uint64_t slot = 6 * cut + k;
                std::copy(
                    t.begin(), t.end(), mesh.tets.begin() + std::ptrdiff_t(4 * (tets + slot)));
                if (labelled) newTetLabels[slot] = mesh.elementLabel[h];
            }
            ++cut;
        }
    });
    if (labelled) {
        std::vector<std::int32_t> labels = std::move(keptHexLabels);
        labels.insert(labels.end(), mesh.elementLabel.begin() + std::ptrdiff_t(hexes),
            mesh.elementLabel.begin() + std::ptrdiff_t(hexes + tets));
        labels.insert(labels.end(), newTetLabels.begin(), newTetLabels.end());
        labels.insert(labels.end(), mesh.elementLabel.begin() + std::ptrdiff_t(hexes + tets),
            mesh.elementLabel.end());
        mesh.elementLabel = std::move(labels);
    }
    mesh.hexes = std::move(keptHexes);
    mesh.hexCase = std::move(keptHexCase);
    mesh.transitionFaces = std::uint64_t(transitions);
}

}  // namespace

void
splitHexesIntoKuhnTets(
    VolumeMesh& mesh, const std::vector<std::uint8_t>& split, const ScanGeometry& geometry)
{
    const MeshElements elements(mesh);
    splitWith(mesh, split, geometry, NodeElements(elements));
}

std::uint64_t
splitHexesAtWarningCorners(
    VolumeMesh& mesh, const ScanGeometry& geometry, std::vector<std::uint8_t>* warningTets)
{
    const std::uint64_t hexes = mesh.hexCount();
    if (hexes == 0) {
        if (warningTets) warningTets->clear();  // not scored: the caller scores them
        return 0;
    }
    const MeshElements elements(mesh);
    const NodeElements stars(elements);
    std::vector<std::uint8_t> warningTet(mesh.tetCount());
    tbb::parallel_for(tbb::blocked_range<std::uint64_t>(0, mesh.tetCount()),
        [&](const tbb::blocked_range<std::uint64_t>& r) {
            for (std::uint64_t t = r.begin(); t != r.end(); ++t) {
                warningTet[t] = isWarningElement(
                    ElementShape::TET, elements.tetQualityOf(elements.nodes(hexes + t)));
            }
        });
    // The corners to free: a warning tet and a hex among their elements, and no pyramid.
    std::vector<std::uint8_t> freed(mesh.cornerNodes);
    tbb::parallel_for(tbb::blocked_range<std::uint64_t>(0, mesh.cornerNodes),
        [&](const tbb::blocked_range<std::uint64_t>& r) {
            for (std::uint64_t v = r.begin(); v != r.end(); ++v) {
                bool warning = false, hex = false, pyramid = false;
                for (std::uint64_t j = stars.first[v]; j < stars.first[v + 1]; ++j) {
                    const std::uint64_t e = stars.elements[j];
                    if (elements.isTet(e))
                        warning = warning || warningTet[e - hexes];
                    else if (e < hexes)
                        hex = true;
                    else
                        pyramid = true;
                }
                freed[v] = warning && hex && !pyramid;
            }
        });
    // A hex goes when one of its corners is freed (hex nodes are all lattice corners).
    std::vector<std::uint8_t> split(hexes);
    const std::uint64_t count = tbb::parallel_reduce(
        tbb::blocked_range<std::uint64_t>(0, hexes), std::uint64_t(0),
        [&](const tbb::blocked_range<std::uint64_t>& r, std::uint64_t sum) {
            for (std::uint64_t h = r.begin(); h != r.end(); ++h) {
                const std::uint32_t* n = &mesh.hexes[8 * h];
                split[h] = std::any_of(n, n + 8, [&](std::uint32_t v) { return freed[v] != 0; });
                sum += split[h];
            }
            return sum;
        },
        std::plus<>());
    const std::uint64_t tetsBefore = mesh.tetCount();
    if (count > 0) splitWith(mesh, split, geometry, stars);
    if (warningTets) {
        // The old tets keep their places; the Kuhn tets follow them.
        warningTet.resize(mesh.tetCount());
        const MeshElements after(mesh);
        const std::uint64_t hexesAfter = mesh.hexCount();
        tbb::parallel_for(tbb::blocked_range<std::uint64_t>(tetsBefore, mesh.tetCount()),
            [&](const tbb::blocked_range<std::uint64_t>& r) {
                for (std::uint64_t t = r.begin(); t != r.end(); ++t) {
                    warningTet[t] = isWarningElement(
                        ElementShape::TET, after.tetQualityOf(after.nodes(hexesAfter + t)));
                }
            });
        *warningTets = std::move(warningTet);
    }
    return count;
}

}  // namespace vdbmesh::detail
