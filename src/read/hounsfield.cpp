// The "is it HU?" classifier (hounsfield.h): two passes over the values, a 10 HU histogram and
// then the exact counts of the values a constant background or padding would hold.
#include "vdbmesh/read/hounsfield.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <unordered_map>

namespace vdbmesh {

namespace {

constexpr double kLowest = -1100, kHighest = 4000, kBin = 10;
constexpr std::size_t kBins = std::size_t((kHighest - kLowest) / kBin);

std::size_t
binOf(double v)
{
    return std::min(kBins - 1, std::size_t((v - kLowest) / kBin));
}

std::uint64_t
countInBins(const std::vector<std::uint64_t>& histogram, double from, double to)
{
    std::uint64_t n = 0;
    for (std::size_t b = binOf(from); b < binOf(to); ++b) n += histogram[b];
    return n;
}

std::string
percent(double share)
{
    std::ostringstream s;
    s.precision(share < 0.01 ? 2 : 3);
    s << 100 * share << "%";
    return s.str();
}

}  // namespace

HounsfieldVerdict
classifyHounsfield(const std::vector<float>& values)
{
    if (values.empty()) return {false, "no voxels"};
    std::vector<std::uint64_t> histogram(kBins, 0);
    std::uint64_t below = 0, above = 0;
    float lo = values.front(), hi = values.front();
    bool integers = true;
    std::array<float, 3> distinct{values.front(), values.front(), values.front()};
    std::size_t distinctSeen = 1;
    for (float v : values) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
        integers = integers && v == std::round(v);
        if (distinctSeen < 3 &&
            std::find(distinct.begin(), distinct.begin() + distinctSeen, v) ==
                distinct.begin() + distinctSeen)
            distinct[distinctSeen++] = v;
        if (v < kLowest) {
            ++below;
        } else if (v >= kHighest) {
            ++above;
        } else {
            ++histogram[binOf(v)];
        }
    }
    if (distinctSeen <= 2) return {false, "a mask of two values"};
    if (integers && lo >= 0 && hi <= 255) return {false, "8-bit grey values (integers in 0..255)"};

    // The fullest 10 HU bin of the soft-tissue window, and how many voxels hold its most
    // frequent single value (a constant background), and how many the minimum (a padding).
    std::size_t fullest = binOf(-150);
    for (std::size_t b = binOf(-150); b < binOf(150); ++b) {
        if (histogram[b] > histogram[fullest]) fullest = b;
    }
    std::unordered_map<float, std::uint64_t> inFullest;
    std::uint64_t atMinimum = 0;
    for (float v : values) {
        atMinimum += v == lo;
        if (v >= kLowest && v < kHighest && binOf(v) == fullest && inFullest.size() < 4096)
            ++inFullest[v];
    }
    std::uint64_t spike = 0;
    for (const auto& [v, n] : inFullest) spike = std::max(spike, n);

    const double total = double(values.size());
    const std::uint64_t padding = lo < kLowest ? atMinimum : 0;
    if (double(below - padding) > 0.001 * total || double(above) > 0.001 * total) {
        std::ostringstream s;
        s << "values outside -1100..4000 (" << lo << ".." << hi << ")";
        return {false, s.str()};
    }
    const double air = double(countInBins(histogram, -1100, -900)) / total;
    if (air >= 0.001) return {true, "an air mode near -1000 (" + percent(air) + " of the voxels)"};
    const std::uint64_t window = countInBins(histogram, -150, 150);
    const bool constantBackground = double(spike) > 0.5 * double(window);
    const double tissue = double(window - (constantBackground ? spike : 0)) / total;
    if (tissue >= 0.10)
        return {true, "a soft-tissue mode near 0 (" + percent(tissue) + " of the voxels)"};
    std::ostringstream s;
    s << "no air near -1000 and no soft tissue near 0"
      << (constantBackground ? " beside a constant background" : "") << " (values " << lo << ".."
      << hi << ")";
    return {false, s.str()};
}

}  // namespace vdbmesh
