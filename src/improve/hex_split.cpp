#include "improve/hex_split.h"

#include "improve/slab_scope.h"
#include "mesh/mesh_elements.h"
#include "vdbmesh/util/vec3.h"

#include "vdbmesh/mesh/element_faces.h"
#include "vdbmesh/mesher/cube.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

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

// A new tet's slot in a per-tet vector carried through splitWith.
constexpr std::uint8_t kNewTet = 2;

constexpr std::uint32_t kNoHex = std::numeric_limits<std::uint32_t>::max();

// How many more transition faces the split leaves. A face of a split hex toward a cut cell
// stops being one, one toward a hex that stays becomes one. The cell across a face of a hex
// is the hex whose lowest (+x, +y, +z) or highest (-x, -y, -z) lattice corner is a corner of
// this one: two arrays over the lattice nodes rather than the elements at every node.
// With `scope`, also the change at its owned hexes alone, into scope->transitionChange.
std::int64_t
transitionChange(const VolumeMesh& mesh, const std::vector<std::uint8_t>& split,
    const ScanGeometry& geometry, SlabScope* scope)
{
    const std::uint64_t hexes = mesh.hexCount();
    if (hexes >= kNoHex) throw std::length_error("more than 2^32 - 2 hexes to split");
    std::vector<std::uint32_t> lowestOf(mesh.cornerNodes, kNoHex),
        highestOf(mesh.cornerNodes, kNoHex);
    tbb::parallel_for(tbb::blocked_range<std::uint64_t>(0, hexes),
        [&](const tbb::blocked_range<std::uint64_t>& r) {
            for (std::uint64_t h = r.begin(); h != r.end(); ++h) {
                const auto cell = cellCorners(mesh, &mesh.hexes[8 * h], geometry);
                if (*std::max_element(cell.begin(), cell.end()) >= mesh.cornerNodes)
                    throw std::logic_error("a hex with a node that is not a lattice corner");
                lowestOf[cell[0]] = std::uint32_t(h);  // one hex per lattice point and corner
                highestOf[cell[7]] = std::uint32_t(h);
            }
        });
    // The change at the split hexes of [begin, end).
    const auto changeAt = [&](std::uint64_t begin, std::uint64_t end) {
        std::int64_t sum = 0;
        for (std::uint64_t h = begin; h != end; ++h) {
            if (!split[h]) continue;
            const auto cell = cellCorners(mesh, &mesh.hexes[8 * h], geometry);
            // Across +x, +y, +z: the hexes at corners 1, 2, 4; across -x, -y, -z: the
            // hexes whose highest corner is this one's 6, 5, 3.
            const std::array<std::uint32_t, 6> across{lowestOf[cell[1]], lowestOf[cell[2]],
                lowestOf[cell[4]], highestOf[cell[6]], highestOf[cell[5]], highestOf[cell[3]]};
            for (const std::uint32_t other : across) {
                if (other == kNoHex)
                    --sum;  // toward a cut cell: no longer a transition
                else if (!split[other])
                    ++sum;  // toward a hex that stays
            }
        }
        return sum;
    };
    // One pass: the hexes before, in and after the owned range (all of them without a scope).
    const std::uint64_t ownedBegin = scope ? scope->hexBegin : 0,
                        ownedEnd = scope ? scope->hexEnd : hexes;
    const auto changeOver = [&](std::uint64_t begin, std::uint64_t end) {
        return tbb::parallel_reduce(
            tbb::blocked_range<std::uint64_t>(begin, end), std::int64_t(0),
            [&](const tbb::blocked_range<std::uint64_t>& r, std::int64_t sum) {
                return sum + changeAt(r.begin(), r.end());
            },
            std::plus<>());
    };
    const std::int64_t owned = changeOver(ownedBegin, ownedEnd);
    if (scope) scope->transitionChange = owned;
    return changeOver(0, ownedBegin) + owned + changeOver(ownedEnd, hexes);
}

// splitHexesIntoKuhnTets; with `perTet`, a byte per tet moved along with its tet, kNewTet at
// the new tets.
void
splitWith(VolumeMesh& mesh, const std::vector<std::uint8_t>& split, const ScanGeometry& geometry,
    std::vector<std::uint8_t>* perTet = nullptr, SlabScope* scope = nullptr)
{
    const std::uint64_t hexes = mesh.hexCount(), tets = mesh.tetCount();
    const std::int64_t change = transitionChange(mesh, split, geometry, scope);
    const std::int64_t transitions = std::int64_t(mesh.transitionFaces) + change;

    // The layers of the slab-major order (VolumeMesh::layerEnds): a split hex's tets go after
    // the tets of its layer, so that a slab of whole layers still owns one range of each kind.
    std::vector<ElementCounts> layers = mesh.layerEnds;
    if (layers.empty()) layers.push_back({hexes, tets, mesh.pyramidCount()});
    if (layers.back().hexes != hexes || layers.back().tets != tets)
        throw std::logic_error("the mesh's layer ends do not match its element counts");
    std::vector<std::uint64_t> splitsBefore(layers.size() + 1, 0);  // by layer
    for (std::size_t l = 0; l < layers.size(); ++l) {
        const std::uint64_t begin = l ? layers[l - 1].hexes : 0;
        splitsBefore[l + 1] = splitsBefore[l] +
            std::uint64_t(std::count_if(split.begin() + std::ptrdiff_t(begin),
                split.begin() + std::ptrdiff_t(layers[l].hexes), [](std::uint8_t b) { return b; }));
    }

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
    const std::uint64_t pyramids = mesh.pyramidCount();
    std::vector<std::int32_t> labels(labelled ? kept + tets + 6 * splitCount + pyramids : 0);
    // The old tets of each layer move up by six per hex split in the layers below it; from the
    // top layer down, so that none is overwritten before it has moved.
    mesh.tets.resize(4 * (tets + 6 * splitCount));
    mesh.tetCase.resize(tets + 6 * splitCount);
    if (perTet) perTet->resize(tets + 6 * splitCount, kNewTet);
    for (std::size_t l = layers.size(); l-- > 0;) {
        const std::uint64_t begin = l ? layers[l - 1].tets : 0, end = layers[l].tets;
        const std::uint64_t shift = 6 * splitsBefore[l];
        const auto moveUp = [&](auto& values, std::uint64_t perTetValues) {
            std::copy_backward(values.begin() + std::ptrdiff_t(perTetValues * begin),
                values.begin() + std::ptrdiff_t(perTetValues * end),
                values.begin() + std::ptrdiff_t(perTetValues * (end + shift)));
        };
        moveUp(mesh.tets, 4);
        moveUp(mesh.tetCase, 1);
        if (perTet) moveUp(*perTet, 1);
        if (labelled) {
            std::copy(mesh.elementLabel.begin() + std::ptrdiff_t(hexes + begin),
                mesh.elementLabel.begin() + std::ptrdiff_t(hexes + end),
                labels.begin() + std::ptrdiff_t(kept + begin + shift));
        }
    }
    if (labelled) {
        std::copy(mesh.elementLabel.begin() + std::ptrdiff_t(hexes + tets), mesh.elementLabel.end(),
            labels.begin() + std::ptrdiff_t(kept + tets + 6 * splitCount));
    }
    tbb::parallel_for(std::uint64_t(0), chunks, [&](std::uint64_t c) {
        std::uint64_t keep = keptBefore[c], cut = c * kChunk - keptBefore[c];
        const std::uint64_t end = std::min(hexes, (c + 1) * kChunk);
        std::size_t layer =
            std::size_t(std::upper_bound(layers.begin(), layers.end(), c * kChunk,
                            [](std::uint64_t h, const ElementCounts& e) { return h < e.hexes; }) -
                layers.begin());
        for (std::uint64_t h = c * kChunk; h < end; ++h) {
            while (h >= layers[layer].hexes) ++layer;
            const std::uint32_t* n = &mesh.hexes[8 * h];
            if (!split[h]) {
                if (labelled) labels[keep] = mesh.elementLabel[h];
                ++keep;
                continue;
            }
            // The cut-th split hex: its layer's old tets end, shifted, at that layer's
            // tets + 6 x the splits below it; the splits of its layer before it come first.
            const std::uint64_t first = layers[layer].tets + 6 * cut;
            const auto cell = cellCorners(mesh, n, geometry);
            for (std::size_t k = 0; k < kKuhnTets.size(); ++k) {
                std::array<std::uint32_t, 4> t{cell[std::size_t(kKuhnTets[k][0])],
                    cell[std::size_t(kKuhnTets[k][1])], cell[std::size_t(kKuhnTets[k][2])],
                    cell[std::size_t(kKuhnTets[k][3])]};
                if (detail::sixTetVolume(nodeAt(mesh, t[0]), nodeAt(mesh, t[1]), nodeAt(mesh, t[2]),
                        nodeAt(mesh, t[3])) < 0)
                    std::swap(t[2], t[3]);  // mirrored axes
                std::copy(t.begin(), t.end(), mesh.tets.begin() + std::ptrdiff_t(4 * (first + k)));
                mesh.tetCase[first + k] = 255;
                if (perTet) (*perTet)[first + k] = kNewTet;
                if (labelled) labels[kept + first + k] = mesh.elementLabel[h];
            }
            ++cut;
        }
    });
    // The kept hexes moved down in place (a copy would hold both arrays at the peak of the
    // split): every one goes to a slot at or below its own, so one pass in order is safe.
    std::uint64_t keep = 0;
    for (std::uint64_t h = 0; h < hexes; ++h) {
        if (split[h]) continue;
        std::copy_n(&mesh.hexes[8 * h], 8, &mesh.hexes[8 * keep]);
        mesh.hexCase[keep++] = mesh.hexCase[h];
    }
    mesh.hexes.resize(8 * kept);
    mesh.hexCase.resize(kept);
    if (labelled) mesh.elementLabel = std::move(labels);
    if (!mesh.layerEnds.empty()) {
        for (std::size_t l = 0; l < layers.size(); ++l) {
            mesh.layerEnds[l].hexes = layers[l].hexes - splitsBefore[l + 1];
            mesh.layerEnds[l].tets = layers[l].tets + 6 * splitsBefore[l + 1];
        }
    }
    mesh.transitionFaces = std::uint64_t(transitions);
}

}  // namespace

void
splitHexesIntoKuhnTets(
    VolumeMesh& mesh, const std::vector<std::uint8_t>& split, const ScanGeometry& geometry)
{
    splitWith(mesh, split, geometry);
}

std::uint64_t
splitHexesAtWarningCorners(VolumeMesh& mesh, const ScanGeometry& geometry,
    std::vector<std::uint8_t>* warningTets, SlabScope* scope)
{
    const std::uint64_t hexes = mesh.hexCount();
    if (hexes == 0) {
        if (warningTets) warningTets->clear();  // not scored: the caller scores them
        return 0;
    }
    const MeshElements elements(mesh);
    std::vector<std::uint8_t> warningTet(mesh.tetCount());
    tbb::parallel_for(tbb::blocked_range<std::uint64_t>(0, mesh.tetCount()),
        [&](const tbb::blocked_range<std::uint64_t>& r) {
            for (std::uint64_t t = r.begin(); t != r.end(); ++t) {
                warningTet[t] = isWarningElement(
                    ElementShape::TET, elements.tetQualityOf(elements.nodes(hexes + t)));
            }
        });
    // The corners to free: a warning tet and a hex among their elements, and no pyramid. Each
    // kind of element marks its corners (a byte per lattice node, not the elements at every
    // node).
    constexpr std::uint8_t kWarningAt = 1, kHexAt = 2, kPyramidAt = 4;
    std::vector<std::atomic<std::uint8_t>> at(mesh.cornerNodes);
    const auto mark = [&](const std::uint32_t* n, int size, std::uint8_t what) {
        for (int i = 0; i < size; ++i) {
            if (n[i] < mesh.cornerNodes) at[n[i]].fetch_or(what, std::memory_order_relaxed);
        }
    };
    tbb::parallel_for(tbb::blocked_range<std::uint64_t>(0, elements.count()),
        [&](const tbb::blocked_range<std::uint64_t>& r) {
            for (std::uint64_t e = r.begin(); e != r.end(); ++e) {
                if (e < hexes) {
                    mark(elements.nodes(e), 8, kHexAt);
                } else if (!elements.isTet(e)) {
                    mark(elements.nodes(e), 5, kPyramidAt);
                } else if (warningTet[e - hexes]) {
                    mark(elements.nodes(e), 4, kWarningAt);
                }
            }
        });
    const auto freed = [&](std::uint32_t v) {
        return at[v].load(std::memory_order_relaxed) == (kWarningAt | kHexAt);
    };
    // A hex goes when one of its corners is freed (hex nodes are all lattice corners).
    std::vector<std::uint8_t> split(hexes);
    const std::uint64_t count = tbb::parallel_reduce(
        tbb::blocked_range<std::uint64_t>(0, hexes), std::uint64_t(0),
        [&](const tbb::blocked_range<std::uint64_t>& r, std::uint64_t sum) {
            for (std::uint64_t h = r.begin(); h != r.end(); ++h) {
                const std::uint32_t* n = &mesh.hexes[8 * h];
                split[h] = std::any_of(n, n + 8, freed);
                sum += split[h];
            }
            return sum;
        },
        std::plus<>());
    if (scope) {
        scope->splitHexes =
            std::uint64_t(std::count(split.begin() + std::ptrdiff_t(scope->hexBegin),
                split.begin() + std::ptrdiff_t(scope->hexEnd), std::uint8_t(1)));
    }
    if (count > 0) splitWith(mesh, split, geometry, warningTets ? &warningTet : nullptr, scope);
    if (warningTets) {
        // The old tets' flags moved with them; the Kuhn tets are scored here.
        const MeshElements after(mesh);
        const std::uint64_t hexesAfter = mesh.hexCount();
        tbb::parallel_for(tbb::blocked_range<std::uint64_t>(0, mesh.tetCount()),
            [&](const tbb::blocked_range<std::uint64_t>& r) {
                for (std::uint64_t t = r.begin(); t != r.end(); ++t) {
                    if (warningTet[t] != kNewTet) continue;
                    warningTet[t] = isWarningElement(
                        ElementShape::TET, after.tetQualityOf(after.nodes(hexesAfter + t)));
                }
            });
        *warningTets = std::move(warningTet);
    }
    return count;
}

}  // namespace vdbmesh::detail
