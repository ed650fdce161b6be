// SlabParts (slab_parts.h): the parts read back one at a time, or all into the whole mesh.
#include "slabs/slab_parts.h"

namespace vdbmesh {

using detail::SpilledPart;

ElementCounts
SlabParts::elementCounts() const
{
    ElementCounts total;
    for (const SpilledPart& p : parts) {
        total.hexes += p.elementCount(0);
        total.tets += p.elementCount(1);
        total.pyramids += p.elementCount(2);
    }
    return total;
}

void
SlabParts::forEachNodes(const MeshBlocks::Nodes& fn) const
{
    std::vector<double> xyz;
    std::uint64_t first = 0;
    for (int group = 0; group < 3; ++group) {
        for (const SpilledPart& p : parts) {
            xyz.resize(3 * p.nodeCount(group));
            spill.read(p.nodes[group], xyz.data());
            if (ras) convertToRas(xyz);
            fn(first, xyz);
            first += p.nodeCount(group);
        }
    }
}

void
SlabParts::forEachElements(int kind, const MeshBlocks::Elements& fn) const
{
    std::vector<std::uint32_t> ids;
    std::uint64_t first = 0;
    for (const SpilledPart& p : parts) {
        ids.resize(std::size_t(kCornersOfKind[kind]) * p.elementCount(kind));
        spill.read(p.elements[kind], ids.data());
        fn(first, ids);
        first += p.elementCount(kind);
    }
}

void
SlabParts::forEachCases(
    int kind, const std::function<void(const std::vector<std::uint8_t>&)>& fn) const
{
    std::vector<std::uint8_t> cases;
    for (const SpilledPart& p : parts) {
        cases.resize(p.elementCount(kind));
        spill.read(p.cases[kind], cases.data());
        fn(cases);
    }
}

MeshBlocks
SlabParts::blocks() const
{
    MeshBlocks b;
    b.nodes = nodeCount();
    b.elements = elementCounts();
    b.forEachNodes = [this](const MeshBlocks::Nodes& fn) { forEachNodes(fn); };
    b.forEachElements = [this](int kind, const MeshBlocks::Elements& fn) {
        forEachElements(kind, fn);
    };
    return b;
}

VolumeMesh
SlabParts::assemble() const
{
    VolumeMesh whole;
    whole.cornerNodes = cornerNodes;
    whole.edgeNodes = edgeNodes;
    whole.centreNodes = centreNodes;
    whole.transitionFaces = transitionFaces;
    const ElementCounts total = elementCounts();
    whole.nodes.resize(3 * nodeCount());
    std::vector<std::uint32_t>* elements[3] = {&whole.hexes, &whole.tets, &whole.pyramids};
    std::vector<std::uint8_t>* cases[3] = {&whole.hexCase, &whole.tetCase, &whole.pyramidCase};
    const std::uint64_t counts[3] = {total.hexes, total.tets, total.pyramids};
    for (int k = 0; k < 3; ++k) {
        elements[k]->resize(std::size_t(kCornersOfKind[k]) * counts[k]);
        cases[k]->resize(counts[k]);
    }
    std::uint64_t node[3] = {0, cornerNodes, cornerNodes + edgeNodes};
    ElementCounts at;
    for (const SpilledPart& p : parts) {
        for (int group = 0; group < 3; ++group) {
            spill.read(p.nodes[group], whole.nodes.data() + 3 * node[group]);
            node[group] += p.nodeCount(group);
        }
        std::uint64_t* first[3] = {&at.hexes, &at.tets, &at.pyramids};
        for (const ElementCounts& e : p.layerEnds) {
            whole.layerEnds.push_back(
                {at.hexes + e.hexes, at.tets + e.tets, at.pyramids + e.pyramids});
        }
        for (int k = 0; k < 3; ++k) {
            spill.read(p.elements[k], elements[k]->data() + kCornersOfKind[k] * *first[k]);
            spill.read(p.cases[k], cases[k]->data() + *first[k]);
            *first[k] += p.elementCount(k);
        }
    }
    if (ras) convertToRas(whole);
    return whole;
}

}  // namespace vdbmesh
