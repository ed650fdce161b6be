/// @file text_output.h
/// @brief The buffered output stream every writer uses: large buffers, one stream, an
/// OutputError naming the file on the first failed write (a full disk), and numbers formatted
/// so that they read back exactly. Long runs of lines (nodes, elements) are formatted in
/// parallel, chunk by chunk, and written in order, so the bytes never depend on the threads.
#pragma once

#include "vdbmesh/util/errors.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace vdbmesh::detail {

// Text built in memory with the formatting TextOutput uses (one chunk of parallel output).
class TextChunk
{
public:
    void put(const char* s, std::size_t n) { mText.append(s, n); }
    void put(const std::string& s) { mText.append(s); }
    void put(char c) { mText.push_back(c); }
    void putUnsigned(std::uint64_t v)
    {
        char b[24];
        const auto r = std::to_chars(b, b + sizeof b, v);
        mText.append(b, std::size_t(r.ptr - b));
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
        mText.append(b, std::size_t(r.ptr - b));
    }
    std::string& text() { return mText; }

private:
    std::string mText;
};

// A buffered writer over an ofstream that throws on the first failed write.
class TextOutput
{
public:
    TextOutput(const std::string& tmpPath, const std::string& shownPath)
        : mStream(tmpPath, std::ios::binary), mShown(shownPath)
    {
        if (!mStream) throw OutputError(mShown + ": cannot create file");
        mBuffer.text().reserve(kChunk + 4096);
    }
    void put(const char* s, std::size_t n)
    {
        if (n >= kChunk) {
            // A big binary array goes straight to the stream, not through the buffer.
            flush();
            mStream.write(s, std::streamsize(n));
            if (!mStream) throw OutputError(mShown + ": write failed (disk full?)");
            return;
        }
        mBuffer.put(s, n);
        flushIfFull();
    }
    void put(const std::string& s) { put(s.data(), s.size()); }
    void put(char c) { mBuffer.put(c); }
    void putUnsigned(std::uint64_t v)
    {
        mBuffer.putUnsigned(v);
        flushIfFull();
    }
    void putDouble(double v)
    {
        mBuffer.putDouble(v);
        flushIfFull();
    }
    /// @brief Items [0, count) formatted by `format(TextChunk&, begin, end)` on the TBB
    /// threads, a chunk of kItems each, and written in item order. Memory: one group of chunks
    /// (16 of 16 384 lines, about 12 MB of text: a group of 64 was 90 MB at the peak of an .inp
    /// write, more than the mesh's other structures then, for no measurable speed).
    template<typename Format>
    void putInParallel(std::uint64_t count, const Format& format)
    {
        constexpr std::uint64_t kItems = 1 << 14, kGroup = 16;
        const std::uint64_t chunks = (count + kItems - 1) / kItems;
        std::vector<TextChunk> parts;
        for (std::uint64_t g = 0; g < chunks; g += kGroup) {
            const std::uint64_t end = std::min(chunks, g + kGroup);
            parts.assign(std::size_t(end - g), TextChunk());
            tbb::parallel_for(g, end, [&](std::uint64_t c) {
                format(parts[std::size_t(c - g)], c * kItems, std::min(count, (c + 1) * kItems));
            });
            for (auto& p : parts) put(p.text().data(), p.text().size());
        }
    }
    void flush()
    {
        std::string& b = mBuffer.text();
        mStream.write(b.data(), std::streamsize(b.size()));
        b.clear();
        if (!mStream) throw OutputError(mShown + ": write failed (disk full?)");
    }
    void close()
    {
        flush();
        mStream.close();
        if (!mStream) throw OutputError(mShown + ": write failed when closing");
    }

private:
    void flushIfFull()
    {
        if (mBuffer.text().size() >= kChunk) flush();
    }

    static constexpr std::size_t kChunk = 1 << 22;
    std::ofstream mStream;
    std::string mShown;
    TextChunk mBuffer;
};

}  // namespace vdbmesh::detail
