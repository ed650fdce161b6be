#include "vdbmesh/pipeline/pipeline_stage.h"

#include "vdbmesh/util/errors.h"

namespace vdbmesh {

const char*
stageName(Stage stage)
{
    switch (stage) {
        case Stage::READ:
            return "read";
        case Stage::ROI:
            return "roi";
        case Stage::RESAMPLE:
            return "resample";
        case Stage::SMOOTH:
            return "smooth";
        case Stage::LABELS:
            return "labels";
        case Stage::PREPARE:
            return "prepare";
        case Stage::MORPHOLOGY:
            return "morphology";
        case Stage::GRID:
            return "grid";
        case Stage::GRIDS:
            return "grids";
        case Stage::INSIDE_MASK:
            return "inside mask";
        case Stage::CELL_MASK:
            return "cell mask";
        case Stage::NODE_MASK:
            return "node mask";
        case Stage::CLASSIFY:
            return "classify";
        case Stage::NUMBER:
            return "number";
        case Stage::EMIT:
            return "emit";
        case Stage::SPLIT:
            return "split";
        case Stage::WARP:
            return "warp";
        case Stage::RELAX:
            return "relax";
        case Stage::ORDER_2:
            return "order 2";
        case Stage::FE_MODEL:
            return "fe model";
        case Stage::COMPONENTS:
            return "components";
        case Stage::QUALITY:
            return "quality";
        case Stage::INPUT_HASH:
            return "input hash";
        case Stage::WRITE:
            return "write";
    }
    return "?";
}

void
Progress::checkCancel() const
{
    if (cancelled()) throw CancelledError("cancelled");
}

void
Progress::start(Stage stage) const
{
    // After the observer: a cancel it raises as the last stage starts still ends the call.
    if (onStage) onStage(stage);
    checkCancel();
}

}  // namespace vdbmesh
