#include "improve/tet_stars.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <stdexcept>

namespace vdbmesh::detail {

TetStars::TetStars(const VolumeMesh& mesh, std::uint64_t nodes)
    : mMesh(mesh), mRow(nodes, kNotFound)
{
    if (mesh.elementCount() > kOtherElements)
        throw std::length_error("more than 2^32 - 2 elements to find stars in");
    const auto mark = [&](const std::vector<std::uint32_t>& connectivity) {
        for (const std::uint32_t v : connectivity) {
            if (v < nodes) mRow[v] = kOtherElements;
        }
    };
    mark(mesh.hexes);
    mark(mesh.pyramids);
}

void
TetStars::find(const std::vector<std::uint32_t>& nodes)
{
    const std::uint32_t firstRow = std::uint32_t(mFirst.size() - 1);
    std::uint32_t rows = firstRow;
    for (const std::uint32_t v : nodes) {
        if (mRow[v] == kNotFound) mRow[v] = rows++;
    }
    if (rows == firstRow) return;
    if (rows >= kOtherElements) throw std::length_error("more than 2^32 - 2 stars");
    // Count each new row's tets, then place them; a row's order is restored by sorting it.
    const std::uint64_t tets = mMesh.tetCount(), hexes = mMesh.hexCount();
    const auto newRow = [&](std::uint32_t v) {
        return v < mRow.size() && mRow[v] >= firstRow && mRow[v] < kOtherElements;
    };
    std::vector<std::atomic<std::uint64_t>> next(rows - firstRow);  // counts, then cursors
    tbb::parallel_for(tbb::blocked_range<std::uint64_t>(0, tets),
        [&](const tbb::blocked_range<std::uint64_t>& r) {
            for (std::uint64_t t = r.begin(); t != r.end(); ++t) {
                for (int i = 0; i < 4; ++i) {
                    const std::uint32_t v = mMesh.tets[4 * t + std::size_t(i)];
                    if (newRow(v)) next[mRow[v] - firstRow].fetch_add(1, std::memory_order_relaxed);
                }
            }
        });
    mFirst.resize(std::size_t(rows) + 1);
    for (std::uint32_t r = firstRow; r < rows; ++r) {
        const std::uint64_t count = next[r - firstRow].load(std::memory_order_relaxed);
        next[r - firstRow].store(mFirst[r], std::memory_order_relaxed);
        mFirst[r + 1] = mFirst[r] + count;
    }
    mTets.resize(mFirst[rows]);
    tbb::parallel_for(tbb::blocked_range<std::uint64_t>(0, tets),
        [&](const tbb::blocked_range<std::uint64_t>& r) {
            for (std::uint64_t t = r.begin(); t != r.end(); ++t) {
                for (int i = 0; i < 4; ++i) {
                    const std::uint32_t v = mMesh.tets[4 * t + std::size_t(i)];
                    if (newRow(v)) {
                        mTets[next[mRow[v] - firstRow].fetch_add(1, std::memory_order_relaxed)] =
                            std::uint32_t(hexes + t);
                    }
                }
            }
        });
    tbb::parallel_for(tbb::blocked_range<std::uint32_t>(firstRow, rows),
        [&](const tbb::blocked_range<std::uint32_t>& r) {
            for (std::uint32_t row = r.begin(); row != r.end(); ++row)
                std::sort(&mTets[mFirst[row]], &mTets[mFirst[row + 1]]);
        });
}

}  // namespace vdbmesh::detail
