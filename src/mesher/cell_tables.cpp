#include "vdbmesh/mesher/cell_tables.h"

namespace vdbmesh {

namespace detail {
#include "mesher/cell_tables.inc"
}  // namespace detail

CellCaseElements
cellCaseElements(CellTableMode mode, unsigned caseIndex)
{
    const int m = mode == CellTableMode::HEX_TET ? 0 : 1;
    const unsigned c = caseIndex & 255u;
    auto rows = [&](const auto* pool, const std::uint16_t(&start)[2][257]) {
        using Row = std::remove_cv_t<std::remove_reference_t<decltype(pool[0])>>;
        return TableRows<Row>{pool + start[m][c], std::size_t(start[m][c + 1] - start[m][c])};
    };
    return {rows(detail::kCellTets, detail::kCellTetsStart),
        rows(detail::kCellPyramids, detail::kCellPyramidsStart),
        rows(detail::kCellSurface, detail::kCellSurfaceStart)};
}

}  // namespace vdbmesh
