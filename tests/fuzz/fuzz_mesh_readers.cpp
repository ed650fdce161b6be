/// @file fuzz_mesh_readers.cpp
/// @brief libFuzzer target: the .inp deck and .vtu readers (`vdbmesh quality`, `fe-run`) on
/// arbitrary bytes, then the quality pass on whatever they accept. A reader may refuse input
/// only with InputError; any other exception, crash, leak or sanitizer report is a finding.
/// The first byte chooses the reader, so one corpus holds both formats.

#include "fuzz_file.h"

#include "vdbmesh/quality/mesh_quality.h"
#include "vdbmesh/readback/inp_deck.h"
#include "vdbmesh/readback/vtu_mesh.h"
#include "vdbmesh/util/errors.h"

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    if (size == 0) return 0;
    const bool vtu = data[0] & 1;
    const std::string path =
        vdbmesh::fuzz::writeFuzzFile(data + 1, size - 1, vtu ? ".vtu" : ".inp");
    try {
        const vdbmesh::CornerMesh mesh =
            vtu ? vdbmesh::readVtuCorners(path) : vdbmesh::cornerMeshOf(vdbmesh::readInpDeck(path));
        const vdbmesh::MeshQuality q = vdbmesh::measureMeshQuality(mesh);
        if (q.elements != mesh.shapes.size()) __builtin_trap();
        (void)vdbmesh::qualityTable(q);
    } catch (const vdbmesh::InputError&) {}
    return 0;
}
