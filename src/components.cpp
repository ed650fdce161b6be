// Breadth-first flood fill over a dense mask. Serial and simple: one pass, a queue of voxel
// indices, 4 bytes of id per voxel.
#include "vdbmesh/components.h"

#include <vector>

namespace vdbmesh {

ComponentLabels
labelComponents(const std::vector<std::uint8_t>& mask, const std::array<int, 3>& dims, std::uint8_t value,
    Connectivity connectivity)
{
    const long nx = dims[0], ny = dims[1], nz = dims[2];
    ComponentLabels out;
    out.id.assign(mask.size(), -1);
    // Neighbour offsets: 6 faces, plus 12 edges for 18-connectivity.
    std::vector<std::array<int, 3>> steps;
    for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const int n = (dx != 0) + (dy != 0) + (dz != 0);
                if (n == 1 || (n == 2 && connectivity == Connectivity::FACE_EDGE_18)) steps.push_back({dx, dy, dz});
            }
    std::vector<std::int64_t> queue;
    for (std::int64_t start = 0; start < std::int64_t(mask.size()); ++start) {
        if (mask[std::size_t(start)] != value || out.id[std::size_t(start)] >= 0) continue;
        const std::int32_t id = std::int32_t(out.sizes.size());
        out.sizes.push_back(0);
        out.touchesBorder.push_back(false);
        queue.assign(1, start);
        out.id[std::size_t(start)] = id;
        for (std::size_t head = 0; head < queue.size(); ++head) {
            const std::int64_t v = queue[head];
            const long x = long(v % nx), y = long((v / nx) % ny), z = long(v / (nx * ny));
            ++out.sizes[std::size_t(id)];
            if (x == 0 || y == 0 || z == 0 || x == nx - 1 || y == ny - 1 || z == nz - 1) out.touchesBorder[std::size_t(id)] = true;
            for (const auto& s : steps) {
                const long a = x + s[0], b = y + s[1], c = z + s[2];
                if (a < 0 || b < 0 || c < 0 || a >= nx || b >= ny || c >= nz) continue;
                const std::int64_t w = a + nx * (b + ny * c);
                if (mask[std::size_t(w)] != value || out.id[std::size_t(w)] >= 0) continue;
                out.id[std::size_t(w)] = id;
                queue.push_back(w);
            }
        }
    }
    return out;
}

}  // namespace vdbmesh
