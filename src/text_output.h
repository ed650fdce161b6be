/// @file text_output.h
/// @brief The buffered output stream every writer uses: large buffers, one stream, an
/// OutputError naming the file on the first failed write (a full disk), and numbers formatted
/// so that they read back exactly.
#pragma once

#include "vdbmesh/errors.h"

#include <charconv>
#include <cstdint>
#include <fstream>
#include <string>

namespace vdbmesh::detail {

// A buffered writer over an ofstream that throws on the first failed write.
class TextOutput
{
public:
    TextOutput(const std::string& tmpPath, const std::string& shownPath)
        : mStream(tmpPath, std::ios::binary), mShown(shownPath)
    {
        if (!mStream) throw OutputError(mShown + ": cannot create file");
        mBuffer.reserve(kChunk + 4096);
    }
    void put(const char* s, std::size_t n)
    {
        mBuffer.append(s, n);
        if (mBuffer.size() >= kChunk) flush();
    }
    void put(const std::string& s) { put(s.data(), s.size()); }
    void put(char c) { mBuffer.push_back(c); }
    void putUnsigned(std::uint64_t v)
    {
        char b[24];
        const auto r = std::to_chars(b, b + sizeof b, v);
        put(b, std::size_t(r.ptr - b));
    }
    // The shortest decimal that reads back to the same double, except where that needs more
    // than 20 characters: CalculiX reads at most 20 per field. Only numbers below 1 in
    // magnitude can (fixed notation of larger ones never exceeds 19 characters); they get the
    // most significant digits that fit, 14 or 15 (a relative error below 1e-14).
    void putDouble(double v)
    {
        char b[32];
        auto r = std::to_chars(b, b + sizeof b, v);
        for (int precision = 16; r.ptr - b > 20 && precision > 0; --precision) {
            r = std::to_chars(b, b + sizeof b, v, std::chars_format::scientific, precision);
        }
        put(b, std::size_t(r.ptr - b));
    }
    void flush()
    {
        mStream.write(mBuffer.data(), std::streamsize(mBuffer.size()));
        mBuffer.clear();
        if (!mStream) throw OutputError(mShown + ": write failed (disk full?)");
    }
    void close()
    {
        flush();
        mStream.close();
        if (!mStream) throw OutputError(mShown + ": write failed when closing");
    }

private:
    static constexpr std::size_t kChunk = 1 << 22;
    std::ofstream mStream;
    std::string mShown;
    std::string mBuffer;
};

}  // namespace vdbmesh::detail
