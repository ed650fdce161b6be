/// @file stored_value.h
/// @brief Values as an image file stores them: one value of a type T at a byte offset, in the
/// file's byte order (`swapped` when it is not the machine's), and whole slices of them
/// turned into floats as ITK's reader turns them (a static_cast). Shared by the NIfTI, NRRD
/// and MetaImage readers.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace vdbmesh::detail {

template<typename T>
T
storedValue(const unsigned char* bytes, std::size_t offset, bool swapped = false)
{
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, bytes + offset, sizeof raw);
    if (swapped) std::reverse(raw, raw + sizeof raw);
    T v;
    std::memcpy(&v, raw, sizeof v);
    return v;
}

/// @brief A stored scalar type: integers of 1, 2 or 4 bytes, floats of 4 or 8.
struct StoredType
{
    bool isFloat = false;
    bool isSigned = false;
    unsigned bytes = 0;

    /// @brief Whether storedToFloat() converts it.
    bool converts() const
    {
        return isFloat ? bytes == 4 || bytes == 8 : bytes == 1 || bytes == 2 || bytes == 4;
    }
};

/// @brief Shared by storedToFloat(); as ITK's ConvertPixelBuffer converts.
template<typename T>
void
storedValuesToFloat(const unsigned char* raw, std::size_t n, bool swapped, float* out)
{
    for (std::size_t i = 0; i < n; ++i)
        out[i] = static_cast<float>(storedValue<T>(raw, i * sizeof(T), swapped));
}

/// @brief `n` values of `type` from `raw` into `out`; `type.converts()` must hold.
inline void
storedToFloat(StoredType type, const unsigned char* raw, std::size_t n, bool swapped, float* out)
{
    if (type.isFloat) {
        if (type.bytes == 4)
            storedValuesToFloat<float>(raw, n, swapped, out);
        else
            storedValuesToFloat<double>(raw, n, swapped, out);
        return;
    }
    switch (int(type.bytes) * (type.isSigned ? -1 : 1)) {
        case -1:
            return storedValuesToFloat<std::int8_t>(raw, n, swapped, out);
        case -2:
            return storedValuesToFloat<std::int16_t>(raw, n, swapped, out);
        case -4:
            return storedValuesToFloat<std::int32_t>(raw, n, swapped, out);
        case 1:
            return storedValuesToFloat<std::uint8_t>(raw, n, swapped, out);
        case 2:
            return storedValuesToFloat<std::uint16_t>(raw, n, swapped, out);
        default:
            return storedValuesToFloat<std::uint32_t>(raw, n, swapped, out);
    }
}

/// @brief Whether this machine stores its integers most significant byte first.
inline bool
hostIsBigEndian()
{
    const std::uint16_t one = 1;
    unsigned char first;
    std::memcpy(&first, &one, 1);
    return first == 0;
}

}  // namespace vdbmesh::detail
