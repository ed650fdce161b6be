/// @file stored_value.h
/// @brief One value of a type T as an image file stores it: at a byte offset, in the file's
/// byte order (`swapped` when it is not the machine's). Shared by the NIfTI and NRRD readers.
#pragma once

#include <algorithm>
#include <cstddef>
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

}  // namespace vdbmesh::detail
