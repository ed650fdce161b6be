/// @file inp_model_writer.h
/// @brief The FE model part of an .inp (after the mesh): end node sets, element-face
/// surfaces, materials and sections, and the load step (write_fe_model.cpp).
#pragma once

#include "util/text_output.h"

#include "vdbmesh/fe/fe_model.h"
#include "vdbmesh/write/write_mesh.h"

namespace vdbmesh::detail {

/// @brief 1-based ids, 16 a line (ABAQUS's limit for data lines).
template<typename Ids, typename Id>
void
putIdList(TextOutput& out, const Ids& ids, Id toZeroBased)
{
    int onLine = 0;
    for (const auto& item : ids) {
        if (onLine) out.put(", ", 2);
        out.putUnsigned(std::uint64_t(toZeroBased(item)) + 1);
        if (++onLine == 16) {
            out.put('\n');
            onLine = 0;
        }
    }
    if (onLine) out.put('\n');
}

/// @brief The model's sets, surfaces, materials and sections: all of it but the load step,
/// which alone needs the mesh's nodes.
void writeFeSets(TextOutput& out, const FeModel& model);

/// @brief writeFeSets and the load step.
void writeFeModel(
    TextOutput& out, const VolumeMesh& mesh, const FeModel& model, InpDialect dialect);

}  // namespace vdbmesh::detail
