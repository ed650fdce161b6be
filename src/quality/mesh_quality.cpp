#include "vdbmesh/quality/mesh_quality.h"

#include "mesh/face_key.h"
#include "quality/hex_quality_cache.h"
#include "vdbmesh/util/exact_sum.h"

#include <nlohmann/json.hpp>

#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <numeric>

namespace vdbmesh {

namespace {

struct Histogram
{
    double lo, hi;
    int bins;
};

// The ranges the histograms cover (values outside land in the end bins).
constexpr Histogram kJacobian{-1, 1, 20}, kAngle{0, 180, 18}, kEdgeRatio{1, 11, 10},
    kRadiusRatio{1, 6, 10}, kShape{0, 1, 10};

MeasureRange
startRange(const Histogram& h)
{
    MeasureRange r;
    r.min = INFINITY;
    r.max = -INFINITY;
    r.lo = h.lo;
    r.hi = h.hi;
    r.histogram.assign(std::size_t(h.bins), 0);
    return r;
}

void
add(MeasureRange& r, ExactSum& sum, double v)
{
    r.min = std::min(r.min, v);
    r.max = std::max(r.max, v);
    sum.add(v);
    const int bins = int(r.histogram.size());
    const double t = (v - r.lo) / (r.hi - r.lo) * bins;
    // Clamped as a double: a huge finite t does not fit an int (fuzz finding).
    const int b = std::isfinite(t) ? int(std::clamp(std::floor(t), 0.0, double(bins - 1)))
                                   : (t > 0 ? bins - 1 : 0);
    ++r.histogram[std::size_t(b)];
}

nlohmann::json
rangeJson(const MeasureRange& r)
{
    auto finite = [](double v) {
        return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
    };
    return {{"min", finite(r.min)}, {"max", finite(r.max)}, {"mean", finite(r.mean)},
        {"histogram", r.histogram}, {"histogram_range", {r.lo, r.hi}}};
}

// Faces of each shape as corner positions (ABAQUS order).
const std::vector<std::vector<int>>&
facesOf(ElementShape s)
{
    static const std::vector<std::vector<int>> tet = {{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {2, 3, 0}};
    static const std::vector<std::vector<int>> pyramid = {
        {0, 1, 2, 3}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
    static const std::vector<std::vector<int>> hex = {
        {0, 1, 2, 3}, {4, 7, 6, 5}, {0, 4, 5, 1}, {1, 5, 6, 2}, {2, 6, 7, 3}, {3, 7, 4, 0}};
    return s == ElementShape::TET ? tet : s == ElementShape::PYRAMID ? pyramid : hex;
}

using Corners = std::array<std::uint32_t, 4>;

std::size_t
cornerCount(ElementShape s)
{
    return s == ElementShape::TET ? 4 : s == ElementShape::PYRAMID ? 5 : 8;
}

// The two kinds of mesh the summary reads, element by element: a CornerMesh as it is, and a
// VolumeMesh's elements in [begin, end) of each kind read in place as cornerMeshOf would copy
// them: hexes, tets, pyramids, types 0, 1, 2 named as the mesh is written (a type without
// elements is left out of the summary, as cornerMeshOf gives it none).
struct CornerMeshView
{
    const CornerMesh& mesh;

    std::size_t size() const { return mesh.shapes.size(); }
    ElementShape shape(std::size_t e) const { return mesh.shapes[e]; }
    std::uint32_t corner(std::size_t e, std::size_t i) const { return mesh.corners[e][i]; }
    std::uint8_t type(std::size_t e) const { return mesh.typeOf[e]; }
    const std::vector<std::string>& typeNames() const { return mesh.typeNames; }
    const std::vector<double>& nodes() const { return mesh.nodes; }
};

class VolumeMeshView
{
public:
    VolumeMeshView(const VolumeMesh& mesh, const ElementCounts& begin, const ElementCounts& end,
        bool quadratic)
        : mMesh(mesh), mBegin(begin), mHexes(end.hexes - begin.hexes), mTets(end.tets - begin.tets),
          mSize(mHexes + mTets + end.pyramids - begin.pyramids), mNames(kindNames(quadratic))
    {}

    /// The types of hexes, tets and pyramids as a mesh of that order is written.
    static std::vector<std::string> kindNames(bool quadratic)
    {
        return {quadratic ? "C3D20R" : "C3D8", quadratic ? "C3D10" : "C3D4",
            quadratic ? "C3D20R (pyramid)" : "C3D5"};
    }

    std::size_t size() const { return mSize; }
    ElementShape shape(std::size_t e) const
    {
        return e < mHexes        ? ElementShape::HEX
            : e < mHexes + mTets ? ElementShape::TET
                                 : ElementShape::PYRAMID;
    }
    std::uint32_t corner(std::size_t e, std::size_t i) const
    {
        if (e < mHexes) return mMesh.hexes[8 * (mBegin.hexes + e) + i];
        if (e < mHexes + mTets) return mMesh.tets[4 * (mBegin.tets + e - mHexes) + i];
        return mMesh.pyramids[5 * (mBegin.pyramids + e - mHexes - mTets) + i];
    }
    std::uint8_t type(std::size_t e) const { return e < mHexes ? 0 : e < mHexes + mTets ? 1 : 2; }
    const std::vector<std::string>& typeNames() const { return mNames; }
    const std::vector<double>& nodes() const { return mMesh.nodes; }

private:
    const VolumeMesh& mMesh;
    ElementCounts mBegin;
    std::size_t mHexes, mTets, mSize;
    std::vector<std::string> mNames;
};

ElementCounts
allElements(const VolumeMesh& mesh)
{
    return {mesh.hexCount(), mesh.tetCount(), mesh.pyramidCount()};
}

// Face `f` (of facesOf) of element `e`, its corners in the face's cyclic order; a triangle's
// fourth is ~0u.
template<typename Mesh>
Corners
faceCorners(const Mesh& mesh, std::size_t e, const std::vector<int>& f)
{
    Corners c{0xffffffffu, 0xffffffffu, 0xffffffffu, 0xffffffffu};
    for (std::size_t i = 0; i < f.size(); ++i) c[i] = mesh.corner(e, std::size_t(f[i]));
    return c;
}

// The faces of all elements counted by how many elements share each: every face is bucketed
// by its smallest corner (a key's leading 32 bits) as a reference (element, face) of 4 or 8
// bytes, not a 16-byte key (20 M faces for a 4 M-element mesh); then each bucket's keys are made,
// sorted and counted on their own, buckets in fixed ranges on the threads, the ranges joined
// in order. A bucket's keys are sorted values, so where the threads put its references does
// not matter, and the single faces come out sorted as one sort of all keys would give them.
// The buckets go in up to eight bands of consecutive corners, so that only one band's
// references are held at a time. A face is counted when `owns` its smallest corner (a part's
// faces, QualityTally); the single faces are listed whoever owns them.
struct FaceCensus
{
    std::uint64_t boundary = 0, interior = 0, overshared = 0;
    std::vector<detail::FaceKey> single;  ///< faces of one element, sorted
};

constexpr std::uint64_t kMostFaces = 6;  // a hex's
constexpr std::uint64_t kFaceBands = 8;

template<typename Ref, typename Mesh, typename Owns>
FaceCensus
faceCensusWith(const Mesh& mesh, std::uint32_t largestCorner, const Owns& owns)
{
    using Key = detail::FaceKey;
    const std::size_t n = mesh.size();
    auto smallestCorner = [&](std::size_t e, const std::vector<int>& f) {
        std::uint32_t m = mesh.corner(e, std::size_t(f[0]));
        for (std::size_t i = 1; i < f.size(); ++i)
            m = std::min(m, mesh.corner(e, std::size_t(f[i])));
        return m;
    };
    // Bands of a power-of-two width, at most kFaceBands; which bands each block of elements
    // has faces in, so that a band's passes read only its blocks (node ids follow the slabs:
    // a block's faces fall in one or two bands).
    const std::size_t buckets = std::size_t(largestCorner) + 1;
    int shift = 0;
    while ((std::size_t(1) << shift) * kFaceBands < buckets) ++shift;
    const std::size_t bands = ((buckets - 1) >> shift) + 1;
    constexpr std::size_t kBlock = 1 << 12;
    std::vector<std::uint8_t> bandsOfBlock((n + kBlock - 1) / kBlock);
    tbb::parallel_for(std::size_t(0), bandsOfBlock.size(), [&](std::size_t block) {
        std::uint8_t mask = 0;
        for (std::size_t e = block * kBlock; e < std::min(n, (block + 1) * kBlock); ++e) {
            for (const auto& f : facesOf(mesh.shape(e)))
                mask = std::uint8_t(mask | (1u << (smallestCorner(e, f) >> shift)));
        }
        bandsOfBlock[block] = mask;
    });
    constexpr std::size_t kBucketsPerPart = 1 << 14;
    FaceCensus census;
    std::vector<Ref> refs;
    for (std::size_t band = 0; band < bands; ++band) {
        const std::size_t first = band << shift, end = std::min(buckets, (band + 1) << shift);
        // next[b]: bucket first + b's size, then where its next reference goes.
        std::vector<std::atomic<std::uint64_t>> next(end - first);
        const auto forEachFace = [&](auto&& fn) {
            tbb::parallel_for(std::size_t(0), bandsOfBlock.size(), [&](std::size_t block) {
                if (!(bandsOfBlock[block] & (1u << band))) return;
                for (std::size_t e = block * kBlock; e < std::min(n, (block + 1) * kBlock); ++e) {
                    const auto& shapeFaces = facesOf(mesh.shape(e));
                    for (std::size_t f = 0; f < shapeFaces.size(); ++f) {
                        const std::size_t b = smallestCorner(e, shapeFaces[f]);
                        if (b >= first && b < end) fn(e, f, b - first);
                    }
                }
            });
        };
        forEachFace([&](std::size_t, std::size_t, std::size_t b) {
            next[b].fetch_add(1, std::memory_order_relaxed);
        });
        std::vector<std::uint64_t> start(end - first + 1, 0);
        for (std::size_t b = 0; b < next.size(); ++b) {
            start[b + 1] = start[b] + next[b].load(std::memory_order_relaxed);
            next[b].store(start[b], std::memory_order_relaxed);
        }
        refs.clear();  // a larger band's references need not be copied
        refs.resize(start.back());
        forEachFace([&](std::size_t e, std::size_t f, std::size_t b) {
            refs[next[b].fetch_add(1, std::memory_order_relaxed)] = Ref(kMostFaces * e + f);
        });
        std::vector<FaceCensus> parts((end - first + kBucketsPerPart - 1) / kBucketsPerPart);
        tbb::parallel_for(std::size_t(0), parts.size(), [&](std::size_t c) {
            FaceCensus& part = parts[c];
            std::vector<Key> keys;
            for (std::size_t b = c * kBucketsPerPart;
                 b < std::min(end - first, (c + 1) * kBucketsPerPart); ++b) {
                keys.clear();
                for (std::uint64_t k = start[b]; k < start[b + 1]; ++k) {
                    const std::size_t e = std::size_t(refs[k] / kMostFaces);
                    const auto& f = facesOf(mesh.shape(e))[std::size_t(refs[k] % kMostFaces)];
                    keys.push_back(Key::of(faceCorners(mesh, e, f), int(f.size())));
                }
                std::sort(keys.begin(), keys.end());
                const bool owned = owns(std::uint32_t(first + b));
                for (std::size_t i = 0; i < keys.size();) {
                    std::size_t j = i + 1;
                    while (j < keys.size() && keys[j] == keys[i]) ++j;
                    if (j - i == 1) {
                        part.boundary += owned;
                        part.single.push_back(keys[i]);
                    } else if (j - i == 2) {
                        part.interior += owned;
                    } else {
                        part.overshared += owned;
                    }
                    i = j;
                }
            }
        });
        for (const FaceCensus& part : parts) {
            census.boundary += part.boundary;
            census.interior += part.interior;
            census.overshared += part.overshared;
            census.single.insert(census.single.end(), part.single.begin(), part.single.end());
        }
    }
    return census;
}

template<typename Mesh, typename Owns>
FaceCensus
faceCensus(const Mesh& mesh, const Owns& owns)
{
    const std::uint32_t largestCorner = tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, mesh.size()), std::uint32_t(0),
        [&](const tbb::blocked_range<std::size_t>& r, std::uint32_t largest) {
            for (std::size_t e = r.begin(); e < r.end(); ++e) {
                for (std::size_t i = 0; i < cornerCount(mesh.shape(e)); ++i)
                    largest = std::max(largest, mesh.corner(e, i));
            }
            return largest;
        },
        [](std::uint32_t a, std::uint32_t b) { return std::max(a, b); });
    if (kMostFaces * mesh.size() <= std::numeric_limits<std::uint32_t>::max())
        return faceCensusWith<std::uint32_t>(mesh, largestCorner, owns);
    return faceCensusWith<std::uint64_t>(mesh, largestCorner, owns);
}

// The faces counted by how many elements share each, and the transition faces among the single
// ones (a quad met by two triangles), where `owns` a face's smallest corner. `boundary` still
// counts each transition's quad and triangles.
struct FaceCounts
{
    std::uint64_t boundary = 0, interior = 0, overshared = 0, transitions = 0;
};

template<typename Mesh, typename Owns>
FaceCounts
countFaces(const Mesh& mesh, const Owns& owns)
{
    using Key = detail::FaceKey;
    FaceCensus census = faceCensus(mesh, owns);
    FaceCounts counts{census.boundary, census.interior, census.overshared, 0};
    const std::vector<Key> single = std::move(census.single);
    // A quad met by the two triangles of a diagonal split is a transition face, not boundary.
    auto tri = [](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        return Key::of({a, b, c, 0}, 3);
    };
    auto unmatched = [&](const Key& k) {
        return std::binary_search(single.begin(), single.end(), k);
    };
    // The nodes of unmatched faces: a quad with another node cannot be unmatched, which spares
    // the search for nearly every hex face.
    std::vector<std::uint8_t> onUnmatched(mesh.nodes().size() / 3, 0);
    for (const Key& k : single) {
        for (const std::uint64_t half : {k.high, k.low}) {
            for (const std::uint64_t v : {half >> 32, half & 0xffffffffu}) {
                if (v < onUnmatched.size()) onUnmatched[v] = 1;
            }
        }
    }
    const std::uint64_t transitions = tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, mesh.size()), std::uint64_t(0),
        [&](const tbb::blocked_range<std::size_t>& r, std::uint64_t n) {
            for (std::size_t e = r.begin(); e < r.end(); ++e) {
                for (const auto& f : facesOf(mesh.shape(e))) {
                    if (f.size() != 4) continue;
                    const Corners c = faceCorners(mesh, e, f);
                    if (!owns(*std::min_element(c.begin(), c.end())) ||
                        !std::all_of(c.begin(), c.end(),
                            [&](std::uint32_t v) { return onUnmatched[v] != 0; }) ||
                        !unmatched(Key::of(c, 4)))
                        continue;
                    const bool split02 =
                        unmatched(tri(c[0], c[1], c[2])) && unmatched(tri(c[0], c[2], c[3]));
                    const bool split13 =
                        unmatched(tri(c[1], c[2], c[3])) && unmatched(tri(c[1], c[3], c[0]));
                    n += split02 || split13;
                }
            }
            return n;
        },
        std::plus<>());
    counts.transitions = transitions;
    return counts;
}

constexpr auto kOwnsAll = [](std::uint32_t) { return true; };

}  // namespace

void
CornerMesh::add(ElementShape shape, const std::array<std::uint32_t, 8>& elementCorners,
    const std::string& typeName)
{
    // Elements come in runs of one type: the last type is the usual answer.
    std::size_t t = typeOf.empty() ? 0 : typeOf.back();
    if (t >= typeNames.size() || typeNames[t] != typeName) {
        t = std::size_t(
            std::find(typeNames.begin(), typeNames.end(), typeName) - typeNames.begin());
        if (t == typeNames.size()) {
            if (t == 256) throw std::invalid_argument("more than 256 element types");
            typeNames.push_back(typeName);
        }
    }
    shapes.push_back(shape);
    corners.push_back(elementCorners);
    typeOf.push_back(std::uint8_t(t));
}

CornerMesh
cornerMeshOf(const VolumeMesh& mesh)
{
    // What add() would give element by element, filled on the threads block by block: each
    // block is one element type, named in the order the blocks come.
    CornerMesh c;
    c.nodes = mesh.nodes;
    const bool q = mesh.quadratic();
    struct Block
    {
        const std::vector<std::uint32_t>& connectivity;
        std::size_t count;
        ElementShape shape;
        const char* type;
    };
    const Block blocks[] = {{mesh.hexes, 8, ElementShape::HEX, q ? "C3D20R" : "C3D8"},
        {mesh.tets, 4, ElementShape::TET, q ? "C3D10" : "C3D4"},
        {mesh.pyramids, 5, ElementShape::PYRAMID, q ? "C3D20R (pyramid)" : "C3D5"}};
    std::size_t n = 0;
    for (const Block& b : blocks) n += b.connectivity.size() / b.count;
    c.shapes.resize(n);
    c.corners.resize(n);
    c.typeOf.resize(n);
    std::size_t first = 0;
    for (const Block& b : blocks) {
        const std::size_t elements = b.connectivity.size() / b.count;
        if (elements == 0) continue;
        const auto type = std::uint8_t(c.typeNames.size());
        c.typeNames.push_back(b.type);
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, elements),
            [&](const tbb::blocked_range<std::size_t>& r) {
                for (std::size_t e = r.begin(); e < r.end(); ++e) {
                    c.shapes[first + e] = b.shape;
                    std::copy_n(
                        &b.connectivity[e * b.count], b.count, c.corners[first + e].begin());
                    c.typeOf[first + e] = type;
                }
            });
        first += elements;
    }
    return c;
}

CornerMesh
cornerMeshOf(const InpDeck& deck)
{
    CornerMesh c;
    c.nodes = deck.nodes;
    for (const auto& block : deck.elements) {
        const int n = block.type->nodes;
        for (std::size_t e = 0; e < block.ids.size(); ++e) {
            const std::uint32_t* k = &block.connectivity[e * std::size_t(n)];
            std::array<std::uint32_t, 8> corners{};
            ElementShape shape;
            std::string name = block.type->name;
            if (n == 4 || n == 10) {
                shape = ElementShape::TET;
                std::copy(k, k + 4, corners.begin());
            } else if (n == 5) {
                shape = ElementShape::PYRAMID;
                std::copy(k, k + 5, corners.begin());
            } else if (k[4] == k[5] && k[4] == k[6] && k[4] == k[7]) {
                shape = ElementShape::PYRAMID;  // collapsed brick: judged by the pyramid's own map
                std::copy(k, k + 5, corners.begin());
                name += " (pyramid)";
            } else {
                shape = ElementShape::HEX;
                std::copy(k, k + 8, corners.begin());
            }
            c.add(shape, corners, name);
        }
    }
    return c;
}

namespace {

std::vector<TypeQuality>
startTypes(const std::vector<std::string>& names)
{
    std::vector<TypeQuality> types(names.size());
    for (std::size_t i = 0; i < types.size(); ++i) {
        TypeQuality& t = types[i];
        t.type = names[i];
        t.scaledJacobian = startRange(kJacobian);
        t.minDihedral = t.maxDihedral = t.minFaceAngle = t.maxFaceAngle = startRange(kAngle);
        t.edgeRatio = startRange(kEdgeRatio);
        t.radiusRatio = startRange(kRadiusRatio);
        t.shapeFactor = startRange(kShape);
    }
    return types;
}

void
merge(MeasureRange& into, const MeasureRange& part)
{
    into.min = std::min(into.min, part.min);
    into.max = std::max(into.max, part.max);
    for (std::size_t b = 0; b < into.histogram.size(); ++b) into.histogram[b] += part.histogram[b];
}

template<typename Type>  // TypeQuality, const or not
auto
rangesOf(Type& t)
{
    return std::array{&t.scaledJacobian, &t.minDihedral, &t.maxDihedral, &t.minFaceAngle,
        &t.maxFaceAngle, &t.edgeRatio, &t.radiusRatio, &t.shapeFactor};
}

void
merge(TypeQuality& into, const TypeQuality& part)
{
    into.elements += part.elements;
    into.errors += part.errors;
    into.warnings += part.warnings;
    into.strictWarnings += part.strictWarnings;
    const auto a = rangesOf(into);
    const auto b = rangesOf(part);
    for (std::size_t i = 0; i < a.size(); ++i) merge(*a[i], *b[i]);
}

using TypeSums = QualityTally::TypeSums;

// Adds the measures of `mesh`'s elements to `byType` and `sums` (one of each per type name):
// fixed chunks merged in chunk order, no per-element record kept. The sums are exact
// (exact_sum.h), so the result depends neither on the threads nor on the element order.
template<typename Mesh>
void
tallyElements(const Mesh& mesh, const QualityCriteria& criteria, std::vector<TypeQuality>& byType,
    std::vector<TypeSums>& sums)
{
    constexpr std::size_t kChunk = 1 << 15;
    const std::size_t n = mesh.size(), chunks = (n + kChunk - 1) / kChunk;
    std::vector<std::vector<TypeQuality>> partial(chunks);
    std::vector<std::vector<TypeSums>> partialSums(chunks);
    tbb::parallel_for(std::size_t(0), chunks, [&](std::size_t c) {
        std::vector<TypeQuality> types = startTypes(mesh.typeNames());
        std::vector<TypeSums> typeSums(types.size());
        detail::HexQualityCache hexes;
        for (std::size_t e = c * kChunk; e < std::min(n, (c + 1) * kChunk); ++e) {
            auto at = [&](int i) {
                const std::size_t v = mesh.corner(e, std::size_t(i));
                return Vec3{mesh.nodes()[3 * v], mesh.nodes()[3 * v + 1], mesh.nodes()[3 * v + 2]};
            };
            ElementQuality m;
            switch (mesh.shape(e)) {
                case ElementShape::TET:
                    m = tetQuality({at(0), at(1), at(2), at(3)});
                    break;
                case ElementShape::PYRAMID:
                    m = pyramidQuality({at(0), at(1), at(2), at(3), at(4)});
                    break;
                case ElementShape::HEX:
                    m = hexes.quality({at(0), at(1), at(2), at(3), at(4), at(5), at(6), at(7)});
                    break;
            }
            TypeQuality& t = types[mesh.type(e)];
            TypeSums& sum = typeSums[mesh.type(e)];
            ++t.elements;
            sum[0].add(m.volume);
            const bool error = isErrorElement(m);
            t.errors += error;
            t.warnings += !error && isWarningElement(mesh.shape(e), m, criteria);
            t.strictWarnings += !error && isStrictWarningElement(mesh.shape(e), m, criteria);
            add(t.scaledJacobian, sum[1], m.scaledJacobian);
            add(t.minDihedral, sum[2], m.minDihedral);
            add(t.maxDihedral, sum[3], m.maxDihedral);
            add(t.minFaceAngle, sum[4], m.minFaceAngle);
            add(t.maxFaceAngle, sum[5], m.maxFaceAngle);
            add(t.edgeRatio, sum[6], m.edgeRatio);
            if (mesh.shape(e) == ElementShape::TET) {
                add(t.radiusRatio, sum[7], m.radiusRatio);
                add(t.shapeFactor, sum[8], m.shapeFactor);
            }
        }
        partial[c] = std::move(types);
        partialSums[c] = std::move(typeSums);
    });
    for (std::size_t c = 0; c < chunks; ++c) {
        for (std::size_t i = 0; i < byType.size(); ++i) {
            merge(byType[i], partial[c][i]);
            for (std::size_t k = 0; k < sums[i].size(); ++k) sums[i][k].add(partialSums[c][i][k]);
        }
    }
}

// The summary of what was tallied: the means from the exact sums, the types that have
// elements by name, the transition faces' quads and triangles out of the boundary.
MeshQuality
summarise(std::vector<TypeQuality> byType, const std::vector<TypeSums>& sums,
    const FaceCounts& faces, const QualityCriteria& criteria)
{
    MeshQuality q;
    q.criteria = criteria;
    ExactSum volume;
    for (std::size_t i = 0; i < byType.size(); ++i) {
        TypeQuality& t = byType[i];
        t.volume = sums[i][0].value();
        volume.add(sums[i][0]);
        const auto ranges = rangesOf(t);
        const std::uint64_t tets = std::accumulate(
            t.radiusRatio.histogram.begin(), t.radiusRatio.histogram.end(), std::uint64_t(0));
        for (std::size_t k = 0; k < ranges.size(); ++k) {
            const double sum = sums[i][k + 1].value();
            if (k < 6)
                ranges[k]->mean = sum / double(t.elements);
            else  // the radius ratio and shape factor: tets only
                ranges[k]->mean = tets ? sum / double(tets) : 0.0;
        }
    }
    std::sort(byType.begin(), byType.end(),
        [](const TypeQuality& a, const TypeQuality& b) { return a.type < b.type; });
    for (auto& t : byType) {
        if (t.elements == 0) continue;
        q.elements += t.elements;
        q.errors += t.errors;
        q.warnings += t.warnings;
        q.strictWarnings += t.strictWarnings;
        q.types.push_back(t);
    }
    q.volume = volume.value();
    // each transition's quad and its two triangles were counted as boundary
    q.boundaryFaces = faces.boundary - 3 * faces.transitions;
    q.interiorFaces = faces.interior;
    q.oversharedFaces = faces.overshared;
    q.transitionFaces = faces.transitions;
    return q;
}

template<typename Mesh>
MeshQuality
measure(const Mesh& mesh, const QualityCriteria& criteria)
{
    std::vector<TypeQuality> byType = startTypes(mesh.typeNames());
    std::vector<TypeSums> sums(byType.size());
    tallyElements(mesh, criteria, byType, sums);
    return summarise(std::move(byType), sums, countFaces(mesh, kOwnsAll), criteria);
}

}  // namespace

MeshQuality
measureMeshQuality(const CornerMesh& mesh, const QualityCriteria& criteria)
{
    return measure(CornerMeshView{mesh}, criteria);
}

MeshQuality
measureMeshQuality(const VolumeMesh& mesh, const QualityCriteria& criteria)
{
    return measure(VolumeMeshView(mesh, {}, allElements(mesh), mesh.quadratic()), criteria);
}

QualityTally::QualityTally(bool quadratic, const QualityCriteria& criteria)
    : mQuadratic(quadratic), mCriteria(criteria)
{
    mTypes = startTypes(VolumeMeshView::kindNames(quadratic));
    mSums.resize(mTypes.size());
}

void
QualityTally::add(const VolumeMesh& mesh, const ElementCounts& begin, const ElementCounts& end,
    const NodeRanges& owned)
{
    tallyElements(VolumeMeshView(mesh, begin, end, mQuadratic), mCriteria, mTypes, mSums);
    const auto owns = [&](std::uint32_t v) {
        return std::any_of(owned.begin(), owned.end(),
            [&](const auto& range) { return v >= range.first && v < range.second; });
    };
    const FaceCounts faces =
        countFaces(VolumeMeshView(mesh, {}, allElements(mesh), mQuadratic), owns);
    mBoundary += faces.boundary;
    mInterior += faces.interior;
    mOvershared += faces.overshared;
    mTransitions += faces.transitions;
}

MeshQuality
QualityTally::result() const
{
    return summarise(mTypes, mSums, {mBoundary, mInterior, mOvershared, mTransitions}, mCriteria);
}

nlohmann::json
qualityJson(const MeshQuality& q)
{
    auto percent = [](std::uint64_t part, std::uint64_t whole) {
        return whole ? 100.0 * double(part) / double(whole) : 0.0;
    };
    nlohmann::json types = nlohmann::json::array();
    for (const auto& t : q.types) {
        nlohmann::json row = {{"type", t.type}, {"elements", t.elements}, {"volume_mm3", t.volume},
            {"errors", t.errors}, {"warnings", t.warnings},
            {"warnings_percent", percent(t.warnings, t.elements)},
            {"strict_warnings", t.strictWarnings}, {"scaled_jacobian", rangeJson(t.scaledJacobian)},
            {"min_dihedral_deg", rangeJson(t.minDihedral)},
            {"max_dihedral_deg", rangeJson(t.maxDihedral)},
            {"min_face_angle_deg", rangeJson(t.minFaceAngle)},
            {"max_face_angle_deg", rangeJson(t.maxFaceAngle)},
            {"edge_ratio", rangeJson(t.edgeRatio)}};
        if (t.type.rfind("C3D4", 0) == 0 || t.type.rfind("C3D10", 0) == 0) {
            row["radius_ratio"] = rangeJson(t.radiusRatio);
            row["shape_factor"] = rangeJson(t.shapeFactor);
        }
        types.push_back(row);
    }
    const QualityCriteria& c = q.criteria;
    return {{"elements", q.elements}, {"volume_mm3", q.volume}, {"errors", q.errors},
        {"warnings", q.warnings}, {"warnings_percent", percent(q.warnings, q.elements)},
        {"strict_warnings", q.strictWarnings},
        {"strict_warnings_percent", percent(q.strictWarnings, q.elements)}, {"types", types},
        {"faces",
            {{"boundary", q.boundaryFaces}, {"interior", q.interiorFaces},
                {"overshared", q.oversharedFaces}, {"transition", q.transitionFaces}}},
        {"criteria",
            {{"error", "volume <= 0 or scaled Jacobian <= 0"},
                {"warning_tet",
                    {{"shape_factor_below", c.tetShapeFactorMin},
                        {"face_angle_outside_deg", {c.tetFaceAngleMin, c.tetFaceAngleMax}},
                        {"edge_ratio_above", c.edgeRatioMax}}},
                {"warning_hex",
                    {{"face_angle_outside_deg", {c.hexFaceAngleMin, c.hexFaceAngleMax}},
                        {"edge_ratio_above", c.edgeRatioMax}}},
                {"warning_pyramid",
                    {{"face_angle_outside_deg", {c.tetFaceAngleMin, c.tetFaceAngleMax}},
                        {"edge_ratio_above", c.edgeRatioMax}}},
                {"strict",
                    {{"dihedral_outside_deg", {c.strictDihedralMin, c.strictDihedralMax}},
                        {"radius_ratio_above", c.strictRadiusRatioMax},
                        {"scaled_jacobian_below", c.strictScaledJacobianMin}}}}}};
}

std::string
qualityTable(const MeshQuality& q)
{
    std::string out;
    char line[256];
    std::snprintf(line, sizeof line, "%-18s %10s %12s %8s %8s %8s %8s %9s %9s\n", "type",
        "elements", "volume mm3", "min SJ", "min dih", "max dih", "errors", "warn %", "strict %");
    out += line;
    auto row = [&](const std::string& name, std::uint64_t n, double volume, double sj, double lo,
                   double hi, std::uint64_t errors, std::uint64_t warnings, std::uint64_t strict) {
        const double w = n ? 100.0 * double(warnings) / double(n) : 0,
                     s = n ? 100.0 * double(strict) / double(n) : 0;
        std::snprintf(line, sizeof line,
            "%-18s %10llu %12.6g %8.3f %8.2f %8.2f %8llu %9.3f %9.3f\n", name.c_str(),
            static_cast<unsigned long long>(n), volume, sj, lo, hi,
            static_cast<unsigned long long>(errors), w, s);
        out += line;
    };
    double sj = INFINITY, lo = INFINITY, hi = -INFINITY;
    for (const auto& t : q.types) {
        row(t.type, t.elements, t.volume, t.scaledJacobian.min, t.minDihedral.min,
            t.maxDihedral.max, t.errors, t.warnings, t.strictWarnings);
        sj = std::min(sj, t.scaledJacobian.min);
        lo = std::min(lo, t.minDihedral.min);
        hi = std::max(hi, t.maxDihedral.max);
    }
    row("all", q.elements, q.volume, sj, lo, hi, q.errors, q.warnings, q.strictWarnings);
    std::snprintf(line, sizeof line,
        "faces: %llu boundary, %llu interior, %llu transition, %llu shared by more than two\n",
        static_cast<unsigned long long>(q.boundaryFaces),
        static_cast<unsigned long long>(q.interiorFaces),
        static_cast<unsigned long long>(q.transitionFaces),
        static_cast<unsigned long long>(q.oversharedFaces));
    out += line;
    return out;
}

}  // namespace vdbmesh
