#include "write/vtu_compression.h"

#include "vdbmesh/util/errors.h"

#include <tbb/parallel_for.h>
#include <zlib.h>

#include <cstring>
#include <vector>

namespace vdbmesh::detail {

namespace {

constexpr std::uint64_t kBlockBytes = kZlibBlockBytes;
// zlib's fastest level: the output is I/O, and level 1 keeps most of the gain on meshes.
constexpr int kLevel = 1;

std::uint64_t
headerValue(const char* p, int headerBytes)
{
    if (headerBytes == 8) {
        std::uint64_t v;
        std::memcpy(&v, p, 8);
        return v;
    }
    std::uint32_t v;
    std::memcpy(&v, p, 4);
    return v;
}

}  // namespace

void
ZlibBlockWriter::compress(const char* data, std::uint64_t bytes)
{
    const std::uint64_t blocks = (bytes + kBlockBytes - 1) / kBlockBytes;
    std::vector<std::string> packed(blocks);
    tbb::parallel_for(std::uint64_t(0), blocks, [&](std::uint64_t b) {
        const std::uint64_t begin = b * kBlockBytes, size = std::min(kBlockBytes, bytes - begin);
        uLongf out = compressBound(uLong(size));
        packed[b].resize(out);
        if (compress2(reinterpret_cast<Bytef*>(packed[b].data()), &out,
                reinterpret_cast<const Bytef*>(data + begin), uLong(size), kLevel) != Z_OK) {
            throw std::runtime_error("zlib compression failed");
        }
        packed[b].resize(out);
    });
    for (const auto& p : packed) {
        mPackedSizes.push_back(p.size());
        mSink(p);
    }
}

void
ZlibBlockWriter::append(const char* data, std::uint64_t bytes)
{
    mBytes += bytes;
    while (bytes > 0) {
        if (mPending.empty() && bytes >= mGroupBytes) {
            compress(data, mGroupBytes);  // straight from the piece: no copy
            data += mGroupBytes;
            bytes -= mGroupBytes;
            continue;
        }
        const std::uint64_t taken = std::min(bytes, mGroupBytes - mPending.size());
        mPending.append(data, taken);
        data += taken;
        bytes -= taken;
        if (mPending.size() == mGroupBytes) {
            compress(mPending.data(), mGroupBytes);
            mPending.clear();
        }
    }
}

std::string
ZlibBlockWriter::finish()
{
    compress(mPending.data(), mPending.size());
    mPending.clear();
    const std::uint64_t blocks = mPackedSizes.size();
    std::vector<std::uint64_t> header = {
        blocks, kBlockBytes, blocks ? mBytes - (blocks - 1) * kBlockBytes : 0};
    header.insert(header.end(), mPackedSizes.begin(), mPackedSizes.end());
    return std::string(reinterpret_cast<const char*>(header.data()), header.size() * 8);
}

std::string
zlibBlocks(const char* data, std::uint64_t bytes)
{
    std::string body;
    ZlibBlockWriter writer([&](const std::string& block) { body += block; });
    writer.append(data, bytes);
    return writer.finish() + body;
}

std::string
inflateZlibBlocks(const char* data, std::uint64_t available, int headerBytes,
    std::uint64_t maxBytes, const std::string& path)
{
    const auto bad = [&](const std::string& why) {
        return InputError(path + ": compressed appended data " + why);
    };
    if (available < 3 * std::uint64_t(headerBytes)) throw bad("is truncated");
    const std::uint64_t blocks = headerValue(data, headerBytes),
                        blockSize = headerValue(data + headerBytes, headerBytes);
    const std::uint64_t last = headerValue(data + 2 * headerBytes, headerBytes);
    if (blocks > (available - 3 * std::uint64_t(headerBytes)) / std::uint64_t(headerBytes))
        throw bad("has more blocks than the file holds");
    if (blocks == 0) return std::string();
    const std::uint64_t lastSize = last ? last : blockSize;
    if (blockSize == 0 || lastSize > blockSize || blocks - 1 > (maxBytes - lastSize) / blockSize ||
        lastSize > maxBytes) {
        throw bad("states a size beyond what the file can hold");
    }
    const std::uint64_t total = (blocks - 1) * blockSize + lastSize;
    const char* sizes = data + 3 * headerBytes;
    const std::uint64_t first =
        3 * std::uint64_t(headerBytes) + blocks * std::uint64_t(headerBytes);
    // Deflate expands at most 1032:1, so the blocks present bound the size before any allocation.
    std::uint64_t packedTotal = 0;
    for (std::uint64_t b = 0; b < blocks; ++b) {
        packedTotal += headerValue(sizes + b * std::uint64_t(headerBytes), headerBytes);
        if (packedTotal > available - first) throw bad("is truncated");
    }
    if (total / 1032 > packedTotal + blocks)
        throw bad("states more bytes than its blocks can inflate to");
    std::uint64_t at = first;
    std::string out(total, '\0');
    for (std::uint64_t b = 0; b < blocks; ++b) {
        const std::uint64_t packed =
            headerValue(sizes + b * std::uint64_t(headerBytes), headerBytes);
        uLongf size = uLongf(b + 1 == blocks ? lastSize : blockSize);
        const uLongf expected = size;
        if (uncompress(reinterpret_cast<Bytef*>(&out[b * blockSize]), &size,
                reinterpret_cast<const Bytef*>(data + at), uLong(packed)) != Z_OK ||
            size != expected) {
            throw bad("block " + std::to_string(b) + " does not inflate to its stated size");
        }
        at += packed;
    }
    return out;
}

}  // namespace vdbmesh::detail
