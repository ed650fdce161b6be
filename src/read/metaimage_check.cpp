#include "read/metaimage_check.h"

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

std::string
trimmed(const std::string& s)
{
    const auto b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos) return "";
    return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

// Bytes of a MetaIO element type; 0 for a name MetaIO does not have.
unsigned
elementBytes(const std::string& type)
{
    static const std::map<std::string, unsigned> bytes{{"MET_CHAR", 1}, {"MET_UCHAR", 1},
        {"MET_SHORT", 2}, {"MET_USHORT", 2}, {"MET_INT", 4}, {"MET_UINT", 4}, {"MET_LONG", 4},
        {"MET_ULONG", 4}, {"MET_LONG_LONG", 8}, {"MET_ULONG_LONG", 8}, {"MET_FLOAT", 4},
        {"MET_DOUBLE", 8}};
    const auto it = bytes.find(type);
    return it == bytes.end() ? 0 : it->second;
}

// The bytes a zlib stream from `offset` of `path` inflates to, stopping past `enough`.
std::uint64_t
inflatedBytes(const std::string& path, std::uint64_t offset, std::uint64_t enough)
{
    ByteSource data(path, offset, true);
    return data.skip(enough + 1);
}

}  // namespace

bool
isMetaImagePath(const std::string& path)
{
    return endsWith(path, ".mha") || endsWith(path, ".mhd");
}

void
checkMetaImageData(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) return;  // the reader says why
    std::map<std::string, std::string> fields;
    std::uint64_t dataOffset = 0;
    // The header is text up to ElementDataFile, which comes last; lines are read at most 1 KiB
    // long (MetaIO keeps a value in about 2 KB), so a file that is not a header costs no more.
    std::vector<char> buffer(1024);
    while (dataOffset == 0 && in.getline(buffer.data(), std::streamsize(buffer.size()))) {
        // (a line longer than the buffer ends the loop; ElementDataFile is then missing)
        const std::string line(buffer.data());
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
        if (!fields.emplace(key, trimmed(line.substr(eq + 1))).second)
            throw InputError(path + ": is not a MetaImage header: " + key + " is given twice");
        if (key == "ElementDataFile") dataOffset = std::uint64_t(in.tellg());
        if (fields.size() > 200)
            throw InputError(path + ": is not a MetaImage header: more than 200 keys");
    }
    const auto field = [&](const char* key) {
        const auto it = fields.find(key);
        return it == fields.end() ? std::string() : it->second;
    };
    // MetaIO reads a header without these, then fails on the data and leaks (a fuzz finding).
    for (const char* key : {"NDims", "DimSize", "ElementType", "ElementDataFile"}) {
        if (field(key).empty())
            throw InputError(path + ": is not a MetaImage header: it has no " + key);
    }
    const std::string dataFile = field("ElementDataFile");
    // What MetaIO refuses, refused first: it leaks on its error paths (fuzz findings).
    const unsigned bytes = elementBytes(field("ElementType"));
    if (bytes == 0) {
        throw InputError(path + ": is not a MetaImage header: ElementType " +
            shownInMessage(field("ElementType")) + " is not a MetaIO type");
    }
    const long rank = std::atol(field("NDims").c_str());
    std::istringstream dims(field("DimSize"));
    std::uint64_t need = bytes;
    std::string dimText;
    int ndims = 0;
    for (std::string word; dims >> word; ++ndims) {
        // Whole positive numbers, at most 2^31 each (so the product below cannot wrap).
        long d = 0;
        const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), d);
        if (error != std::errc() || end != word.data() + word.size() || d <= 0 || d > (1L << 31))
            throw InputError(
                path + ": is not a MetaImage header: DimSize " + shownInMessage(field("DimSize")));
        need = need > (std::uint64_t(1) << 50) ? need : need * std::uint64_t(d);
        dimText += (dimText.empty() ? "" : " ") + std::to_string(d);
    }
    if (rank < 1 || rank > 10 || ndims < rank) {
        throw InputError(path + ": is not a MetaImage header: NDims " +
            shownInMessage(field("NDims")) + " with DimSize " + shownInMessage(field("DimSize")));
    }
    if (need > (std::uint64_t(1) << 50))
        throw InputError(path + ": DimSize " + dimText + " asks for more than 2^50 bytes");
    const long channels = std::atol(field("ElementNumberOfChannels").c_str());
    if (channels > 1) need *= std::uint64_t(channels);

    // The data files: the header's own (LOCAL), one file, a LIST of files (one a line to the
    // end of the header) or a pattern "slice%03d.raw MIN MAX STEP"; the data split evenly.
    const bool local = dataFile == "LOCAL";
    const std::filesystem::path folder = std::filesystem::path(path).parent_path();
    std::vector<std::string> files;
    std::istringstream words(dataFile);
    std::string first;
    long long lo = 0, hi = 0, step = 0;
    words >> first;
    if (local) {
        files = {path};
    } else if (first == "LIST") {
        auto listed = listedFiles(in, folder, 4096);
        if (!listed)
            throw InputError(path + ": its ElementDataFile LIST names no readable list of files");
        files = std::move(*listed);
    } else if (words >> lo >> hi >> step) {
        auto numbered = numberedFiles(first, lo, hi, step, folder);
        if (!numbered) {
            throw InputError(path + ": its ElementDataFile pattern '" + shownInMessage(dataFile) +
                "' is not one integer conversion (at most 2 digits of width) with MIN MAX STEP "
                "within 10^9");
        }
        files = std::move(*numbered);
    } else {
        files = {inFolder(folder, dataFile)};
    }
    if (need % files.size() != 0) {
        std::ostringstream m;
        m << path << ": its " << files.size() << " data files cannot hold " << need
          << " bytes of data in equal parts";
        throw InputError(m.str());
    }
    const std::uint64_t perFile = need / files.size();
    const long headerSize = std::atol(field("HeaderSize").c_str());
    const bool compressed = field("CompressedData") == "True";
    for (const auto& data : files) {
        std::error_code ec;
        const std::uint64_t size = std::filesystem::file_size(data, ec);
        const std::string name = std::filesystem::path(data).filename().string();
        if (ec)
            throw InputError(
                path + ": its data file " + name + " cannot be read (" + ec.message() + ")");
        std::uint64_t start = local ? dataOffset : 0;
        if (headerSize > 0) start += std::uint64_t(headerSize);
        if (headerSize == -1 && size >= perFile) start = size - perFile;  // the data end the file
        const std::uint64_t found = start > size ? 0
            : compressed                         ? inflatedBytes(data, start, perFile)
                                                 : size - start;
        if (found >= perFile) continue;
        std::ostringstream s;
        s << path << (local ? "" : ": its data file " + name) << ": truncated: DimSize " << dimText
          << " of " << field("ElementType")
          << (channels > 1 ? " x " + std::to_string(channels) + " channels" : "")
          << (files.size() > 1 ? " in " + std::to_string(files.size()) + " files" : "") << " needs "
          << perFile << " bytes of data" << (files.size() > 1 ? " a file" : "") << ", "
          << (compressed ? "the compressed data inflate to " : "it holds ") << found;
        throw InputError(s.str());
    }
}

}  // namespace vdbmesh::detail
