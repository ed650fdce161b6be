#include "read/nrrd_slices.h"

#include "vdbmesh/util/errors.h"

#include <algorithm>

namespace vdbmesh::detail {

NrrdSliceReader::NrrdSliceReader(const std::string& path, NrrdHeader header)
    : path_(path),
      header_(std::move(header)), type_{header_.isFloat, header_.isSigned, header_.typeBytes},
      bytes_(header_.dataFiles.size(),
          header_.dataFiles.empty() ? 0 : header_.dataBytes() / header_.dataFiles.size(),
          [this](std::size_t index) {
              const std::string& data = header_.dataFiles[index];
              const bool gzip = header_.encoding == "gzip";
              auto source =
                  std::make_unique<ByteSource>(data, nrrdDataStart(path_, header_, data), gzip);
              if (gzip) source->skip(std::uint64_t(std::max<long long>(header_.byteSkip, 0)));
              return source;
          })
{
    for (std::size_t a = 0; a < header_.sizes.size(); ++a) {
        const bool offSpace =
            a < header_.spaceDirections.size() && !header_.spaceDirections[a].has_value();
        if (!(offSpace && header_.sizes[a] == 1)) dims_.push_back(header_.sizes[a]);
    }
}

bool
NrrdSliceReader::convertible() const
{
    return type_.converts() && dims_.size() >= 3 &&
        (header_.encoding == "raw" || header_.encoding == "gzip") && header_.voxels() > 0 &&
        header_.dataBytes() % header_.dataFiles.size() == 0;
}

void
NrrdSliceReader::readSlice(float* out)
{
    const std::size_t n = std::size_t(dims_[0] * dims_[1]);
    raw_.resize(n * header_.typeBytes);
    if (!bytes_.read(raw_.data(), raw_.size())) {
        throw InputError(nrrdTruncation(
            path_, header_, header_.dataFiles[bytes_.shortFile()], bytes_.foundInShortFile()));
    }
    const bool swapped = header_.typeBytes > 1 && header_.bigEndian != hostIsBigEndian();
    storedToFloat(type_, raw_.data(), n, swapped, out);
}

}  // namespace vdbmesh::detail
