#include "read/metaimage_header.h"

#include "read/byte_source.h"
#include "read/data_file_list.h"
#include "util/text_case.h"

#include "util/path_suffix.h"
#include "vdbmesh/util/errors.h"

#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

namespace vdbmesh::detail {

namespace {

// A MetaIO element type as stored; bytes 0 for a name MetaIO does not have. MET_LONG is 4
// bytes in MetaIO whatever the machine's long.
StoredType
storedType(const std::string& type)
{
    static const std::map<std::string, StoredType> types{{"MET_CHAR", {false, true, 1}},
        {"MET_UCHAR", {false, false, 1}}, {"MET_SHORT", {false, true, 2}},
        {"MET_USHORT", {false, false, 2}}, {"MET_INT", {false, true, 4}},
        {"MET_UINT", {false, false, 4}}, {"MET_LONG", {false, true, 4}},
        {"MET_ULONG", {false, false, 4}}, {"MET_LONG_LONG", {false, true, 8}},
        {"MET_ULONG_LONG", {false, false, 8}}, {"MET_FLOAT", {true, true, 4}},
        {"MET_DOUBLE", {true, true, 8}}};
    const auto it = types.find(type);
    return it == types.end() ? StoredType{} : it->second;
}

// The bytes a zlib stream from `offset` of `path` inflates to, stopping past `enough`.
std::uint64_t
inflatedBytes(const std::string& path, std::uint64_t offset, std::uint64_t enough)
{
    ByteSource data(path, offset, true);
    return data.skip(enough + 1);
}

}  // namespace

std::string
MetaImageHeader::field(const char* key) const
{
    const auto it = fields.find(key);
    return it == fields.end() ? std::string() : it->second;
}

std::uint64_t
MetaImageHeader::dataStart(const std::string& file) const
{
    std::uint64_t start = local && file == files.front() ? localOffset : 0;
    if (headerSize > 0) start += std::uint64_t(headerSize);
    if (headerSize == -1) {  // the data end the file
        std::error_code ec;
        const std::uint64_t size = std::filesystem::file_size(file, ec);
        if (!ec && size >= bytesPerFile()) start = size - bytesPerFile();
    }
    return start;
}

bool
metaIoTrue(const std::string& value)
{
    return !value.empty() && (value[0] == 'T' || value[0] == 't' || value[0] == '1');
}

bool
isMetaImagePath(const std::string& path)
{
    return endsWith(path, ".mha") || endsWith(path, ".mhd");
}

MetaImageHeader
readMetaImageHeader(const std::string& path)
{
    MetaImageHeader h;
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open for reading");
    // The header is text up to ElementDataFile, which comes last; lines are read at most 1 KiB
    // long (MetaIO keeps a value in about 2 KB), so a file that is not a header costs no more.
    std::string line;
    bool ended = false;
    while (!ended && readBoundedLine(in, line, 1024)) {
        // (a line longer than that ends the loop; ElementDataFile is then missing)
        // A control character makes MetaIO read the line otherwise than this does: a line
        // "\0MET_SHORT" was skipped here as blank, and MetaIO then took its data from another
        // offset (a fuzz finding, by streamed and whole reads that differed).
        // (A carriage return only ends a line: "= \r\r LOCAL" was LOCAL here and a file name
        // to MetaIO, which leaked on it: a fuzz finding.)
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (std::any_of(
                line.begin(), line.end(), [](unsigned char c) { return c < 0x20 && c != '\t'; })) {
            throw InputError(
                path + ": is not a MetaImage header: a line holds a control character");
        }
        if (trimmed(line).empty()) continue;
        // MetaIO copies a key into a fixed buffer: a long one aborted the process ("buffer
        // overflow detected", a fuzz finding). Keys are MetaIO's names: letters and digits.
        const auto eq = line.find('=');
        const std::string key = trimmed(line.substr(0, eq));
        const bool plainKey = !key.empty() && key.size() <= 64 &&
            std::all_of(key.begin(), key.end(),
                [](unsigned char c) { return std::isalnum(c) || c == '_'; });
        if (eq == std::string::npos || !plainKey)
            throw InputError(path + ": is not a MetaImage header: a line is not 'Key = Value'");
        // MetaIO reads a key given twice one way and sizes its data another (a fuzz finding).
        if (!h.fields.emplace(key, trimmed(line.substr(eq + 1))).second)
            throw InputError(path + ": is not a MetaImage header: " + key + " is given twice");
        if (key == "ElementDataFile") {
            h.localOffset = std::uint64_t(in.tellg());
            ended = true;
        }
        if (h.fields.size() > 200)
            throw InputError(path + ": is not a MetaImage header: more than 200 keys");
    }
    // MetaIO reads a header without these, then fails on the data and leaks (a fuzz finding).
    for (const char* key : {"NDims", "DimSize", "ElementType", "ElementDataFile"}) {
        if (h.field(key).empty())
            throw InputError(path + ": is not a MetaImage header: it has no " + key);
    }
    const std::string dataFile = h.field("ElementDataFile");
    // What MetaIO refuses, refused first: it leaks on its error paths (fuzz findings).
    h.elementType = h.field("ElementType");
    h.stored = storedType(h.elementType);
    if (h.stored.bytes == 0) {
        throw InputError(path + ": is not a MetaImage header: ElementType " +
            shownInMessage(h.elementType) + " is not a MetaIO type");
    }
    // BinaryData false means voxels as text, which MetaIO reads with `>>` and, on any word it
    // cannot, leaves the rest of the image undefined without an error (a fuzz finding:
    // `BinaryData = age` meshed zeros). CT is not stored so; refused rather than counted.
    if (const std::string binary = h.field("BinaryData"); !binary.empty() && !metaIoTrue(binary)) {
        throw InputError(path + ": its voxels are text (BinaryData = " + shownInMessage(binary) +
            "), which vdbmesh does not read; save the image with binary data");
    }
    // Byte order unsaid: the machine's.
    h.bigEndian = hostIsBigEndian();
    for (const char* key : {"BinaryDataByteOrderMSB", "ElementByteOrderMSB"}) {
        const std::string v = h.field(key);
        if (!v.empty()) h.bigEndian = metaIoTrue(v);
    }
    const long rank = std::atol(h.field("NDims").c_str());
    std::istringstream dims(h.field("DimSize"));
    std::uint64_t need = h.stored.bytes;
    for (std::string word; dims >> word;) {
        // Whole positive numbers, at most 2^31 each (so the product below cannot wrap).
        long d = 0;
        const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), d);
        if (error != std::errc() || end != word.data() + word.size() || d <= 0 || d > (1L << 31))
            throw InputError(path + ": is not a MetaImage header: DimSize " +
                shownInMessage(h.field("DimSize")));
        need = need > (std::uint64_t(1) << 50) ? need : need * std::uint64_t(d);
        h.dims.push_back(std::uint64_t(d));
        h.dimText += (h.dimText.empty() ? "" : " ") + std::to_string(d);
    }
    if (rank < 1 || rank > 10 || long(h.dims.size()) < rank) {
        throw InputError(path + ": is not a MetaImage header: NDims " +
            shownInMessage(h.field("NDims")) + " with DimSize " +
            shownInMessage(h.field("DimSize")));
    }
    if (need > (std::uint64_t(1) << 50))
        throw InputError(path + ": DimSize " + h.dimText + " asks for more than 2^50 bytes");
    h.channels = std::max(1L, std::atol(h.field("ElementNumberOfChannels").c_str()));
    h.dataBytes = need * std::uint64_t(h.channels);

    // The data files: the header's own (LOCAL), one file, a LIST of files (one a line to the
    // end of the header) or a pattern "slice%03d.raw MIN MAX STEP"; the data split evenly.
    h.local = dataFile == "LOCAL";
    const std::filesystem::path folder = std::filesystem::path(path).parent_path();
    std::istringstream words(dataFile);
    std::string first;
    long long lo = 0, hi = 0, step = 0;
    words >> first;
    if (h.local) {
        h.files = {path};
    } else if (first == "LIST") {
        auto listed = listedFiles(in, folder, 4096);
        if (!listed)
            throw InputError(path + ": its ElementDataFile LIST names no readable list of files");
        h.files = std::move(*listed);
    } else if (words >> lo >> hi >> step) {
        auto numbered = numberedFiles(first, lo, hi, step, folder);
        if (!numbered) {
            throw InputError(path + ": its ElementDataFile pattern '" + shownInMessage(dataFile) +
                "' is not one integer conversion (at most 2 digits of width) with MIN MAX STEP "
                "within 10^9");
        }
        h.files = std::move(*numbered);
    } else {
        h.files = {inFolder(folder, dataFile)};
    }
    if (h.dataBytes % h.files.size() != 0) {
        std::ostringstream m;
        m << path << ": its " << h.files.size() << " data files cannot hold " << h.dataBytes
          << " bytes of data in equal parts";
        throw InputError(m.str());
    }
    h.headerSize = std::atol(h.field("HeaderSize").c_str());
    h.compressed = metaIoTrue(h.field("CompressedData"));
    return h;
}

std::string
metaImageTruncation(
    const std::string& path, const MetaImageHeader& h, const std::string& file, std::uint64_t found)
{
    const std::size_t files = h.files.size();
    std::ostringstream s;
    s << path
      << (h.local ? "" : ": its data file " + std::filesystem::path(file).filename().string())
      << ": truncated: DimSize " << h.dimText << " of " << h.elementType
      << (h.channels > 1 ? " x " + std::to_string(h.channels) + " channels" : "")
      << (files > 1 ? " in " + std::to_string(files) + " files" : "") << " needs "
      << h.bytesPerFile() << " bytes of data" << (files > 1 ? " a file" : "") << ", "
      << (h.compressed ? "the compressed data inflate to " : "it holds ") << found;
    return s.str();
}

void
checkMetaImageData(const std::string& path, const MetaImageHeader& h, bool inflate)
{
    const std::uint64_t perFile = h.bytesPerFile();
    for (const auto& data : h.files) {
        std::error_code ec;
        const std::uint64_t size = std::filesystem::file_size(data, ec);
        const std::string name = std::filesystem::path(data).filename().string();
        if (ec)
            throw InputError(
                path + ": its data file " + name + " cannot be read (" + ec.message() + ")");
        if (h.compressed && !inflate) continue;
        const std::uint64_t start = h.dataStart(data);
        const std::uint64_t found = start > size ? 0
            : h.compressed                       ? inflatedBytes(data, start, perFile)
                                                 : size - start;
        if (found < perFile) throw InputError(metaImageTruncation(path, h, data, found));
    }
}

}  // namespace vdbmesh::detail
