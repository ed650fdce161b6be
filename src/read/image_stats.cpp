#include "vdbmesh/read/image_stats.h"

#include <algorithm>
#include <cmath>

namespace vdbmesh {

std::string
axisCodes(const ScanGeometry& g)
{
    static const char* positive = "LPS";  // LPS world: +x left, +y posterior, +z superior
    static const char* negative = "RAI";
    std::string codes;
    for (int c = 0; c < 3; ++c) {
        int best = 0;
        for (int r = 1; r < 3; ++r) {
            if (std::abs(g.direction[3 * r + c]) > std::abs(g.direction[3 * best + c])) best = r;
        }
        if (c) codes += "-";
        codes += g.direction[3 * best + c] >= 0 ? positive[best] : negative[best];
    }
    return codes;
}

ImageStats
computeImageStats(const DenseImage& image, int bins)
{
    ImageStats s;
    if (image.values.empty()) return s;
    const auto [lo, hi] = std::minmax_element(image.values.begin(), image.values.end());
    s.minimum = *lo;
    s.maximum = *hi;
    double sum = 0;
    for (float v : image.values) sum += v;
    s.mean = sum / double(image.values.size());
    s.histogram.assign(std::size_t(bins), 0);
    const double width = (double(s.maximum) - s.minimum) / bins;
    for (float v : image.values) {
        const int b = width > 0 ? std::min(bins - 1, int((v - s.minimum) / width)) : 0;
        ++s.histogram[std::size_t(b)];
    }
    // Otsu on a fine histogram of the values above -200.
    const double from = std::max(-200.0, double(s.minimum));
    const int fine = 512;
    const double step = (double(s.maximum) - from) / fine;
    if (!(step > 0)) {
        s.suggestedBoneIso = s.maximum;
        return s;
    }
    std::vector<double> h(fine, 0.0);
    double total = 0, weighted = 0;
    for (float v : image.values) {
        if (v < from) continue;
        const int b = std::min(fine - 1, int((v - from) / step));
        h[std::size_t(b)] += 1;
        total += 1;
        weighted += b;
    }
    double best = -1, w0 = 0, sum0 = 0;
    int threshold = 0;
    for (int t = 0; t < fine - 1; ++t) {
        w0 += h[std::size_t(t)];
        sum0 += t * h[std::size_t(t)];
        const double w1 = total - w0;
        if (w0 == 0 || w1 == 0) continue;
        const double m0 = sum0 / w0, m1 = (weighted - sum0) / w1;
        const double between = w0 * w1 * (m0 - m1) * (m0 - m1);
        if (between > best) {
            best = between;
            threshold = t + 1;
        }
    }
    s.suggestedBoneIso = from + threshold * step;
    return s;
}

}  // namespace vdbmesh
