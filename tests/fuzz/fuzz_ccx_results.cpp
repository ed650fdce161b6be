/// @file fuzz_ccx_results.cpp
/// @brief libFuzzer target: the CalculiX result readers (`vdbmesh fe-run`): the .dat printout
/// and the .frd nodal results. A reader may refuse input only with InputError. The first
/// byte chooses the reader.

#include "fuzz_file.h"

#include "vdbmesh/readback/ccx_results.h"
#include "vdbmesh/util/errors.h"

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    if (size == 0) return 0;
    const bool frd = data[0] & 1;
    const std::string path =
        vdbmesh::fuzz::writeFuzzFile(data + 1, size - 1, frd ? ".frd" : ".dat");
    try {
        if (frd)
            (void)vdbmesh::readFrdNodalResults(path);
        else
            (void)vdbmesh::readCcxDat(path);
    } catch (const vdbmesh::InputError&) {}
    return 0;
}
