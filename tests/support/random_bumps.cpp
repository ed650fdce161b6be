#include "support/random_bumps.h"

#include <array>
#include <cmath>
#include <vector>

namespace vdbmesh::test {

DenseImage
randomBumpVolume(std::mt19937_64& rng, bool integerValued)
{
    DenseImage image;
    image.dims = {10 + int(rng() % 12), 10 + int(rng() % 12), 10 + int(rng() % 12)};
    image.values.resize(image.voxelCount());
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const int bumps = 2 + int(rng() % 5);
    std::vector<std::array<double, 4>> centres;
    for (int b = 0; b < bumps; ++b)
        centres.push_back({u(rng) * image.dims[0], u(rng) * image.dims[1], u(rng) * image.dims[2],
            2.0 + 4.0 * u(rng)});
    for (int z = 0; z < image.dims[2]; ++z)
        for (int y = 0; y < image.dims[1]; ++y)
            for (int x = 0; x < image.dims[0]; ++x) {
                double v = -1.0 + 0.6 * (u(rng) - 0.5);
                for (const auto& c : centres) {
                    const double d2 =
                        (x - c[0]) * (x - c[0]) + (y - c[1]) * (y - c[1]) + (z - c[2]) * (z - c[2]);
                    v += 2.0 * std::exp(-d2 / (c[3] * c[3]));
                }
                image.values[image.index(x, y, z)] = float(integerValued ? std::round(4.0 * v) : v);
            }
    return image;
}

}  // namespace vdbmesh::test
