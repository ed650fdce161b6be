#include "read/metaimage_slices.h"

#include "vdbmesh/util/errors.h"

namespace vdbmesh::detail {

MetaImageSliceReader::MetaImageSliceReader(const std::string& path, MetaImageHeader header)
    : path_(path), header_(std::move(header)),
      bytes_(header_.files.size(), header_.bytesPerFile(), [this](std::size_t index) {
          const std::string& file = header_.files[index];
          return std::make_unique<ByteSource>(file, header_.dataStart(file), header_.compressed);
      })
{}

bool
MetaImageSliceReader::convertible() const
{
    const auto& h = header_;
    const std::string msb = h.field("BinaryDataByteOrderMSB"),
                      element = h.field("ElementByteOrderMSB");
    const bool orderClear =
        msb.empty() || element.empty() || metaIoTrue(msb) == metaIoTrue(element);
    const bool plainCompression = !h.compressed || (h.files.size() == 1 && h.headerSize == 0);
    return h.stored.converts() && h.channels == 1 && h.dims.size() >= 3 && orderClear &&
        plainCompression && h.field("ElementToIntensityFunctionSlope").empty() &&
        h.field("ElementToIntensityFunctionOffset").empty();
}

void
MetaImageSliceReader::readSlice(float* out)
{
    const std::size_t n = std::size_t(header_.dims[0] * header_.dims[1]);
    raw_.resize(n * header_.stored.bytes);
    if (!bytes_.read(raw_.data(), raw_.size())) {
        throw InputError(metaImageTruncation(
            path_, header_, header_.files[bytes_.shortFile()], bytes_.foundInShortFile()));
    }
    const bool swapped = header_.stored.bytes > 1 && header_.bigEndian != hostIsBigEndian();
    storedToFloat(header_.stored, raw_.data(), n, swapped, out);
}

}  // namespace vdbmesh::detail
