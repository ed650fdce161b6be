#include "read/nrrd_header.h"

#include "read/byte_source.h"
#include "read/data_file_list.h"
#include "util/path_suffix.h"
#include "util/text_case.h"
#include "vdbmesh/util/errors.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace vdbmesh::detail {

namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxHeaderBytes = 1 << 20;

struct TypeInfo
{
    unsigned bytes;
    bool isFloat, isSigned;
};

// teem's names of the types vdbmesh converts (64-bit integers are left to ITK).
std::optional<TypeInfo>
typeInfo(const std::string& name)
{
    static const std::map<std::string, TypeInfo> types{{"signed char", {1, false, true}},
        {"int8", {1, false, true}}, {"int8_t", {1, false, true}}, {"uchar", {1, false, false}},
        {"unsigned char", {1, false, false}}, {"uint8", {1, false, false}},
        {"uint8_t", {1, false, false}}, {"short", {2, false, true}},
        {"short int", {2, false, true}}, {"signed short", {2, false, true}},
        {"signed short int", {2, false, true}}, {"int16", {2, false, true}},
        {"int16_t", {2, false, true}}, {"ushort", {2, false, false}},
        {"unsigned short", {2, false, false}}, {"unsigned short int", {2, false, false}},
        {"uint16", {2, false, false}}, {"uint16_t", {2, false, false}}, {"int", {4, false, true}},
        {"signed int", {4, false, true}}, {"int32", {4, false, true}},
        {"int32_t", {4, false, true}}, {"uint", {4, false, false}},
        {"unsigned int", {4, false, false}}, {"uint32", {4, false, false}},
        {"uint32_t", {4, false, false}}, {"float", {4, true, true}}, {"double", {8, true, true}}};
    const auto it = types.find(name);
    if (it == types.end()) return std::nullopt;
    return it->second;
}

// "(x,y,z)" into three numbers; nullopt for "none" or anything else.
std::optional<std::array<double, 3>>
parseVector(const std::string& text)
{
    std::array<double, 3> v{};
    char end = 0;
    if (std::sscanf(text.c_str(), " (%lf ,%lf ,%lf %c", &v[0], &v[1], &v[2], &end) != 4 ||
        end != ')')
        return std::nullopt;
    return v;
}

// The vectors of "space directions": "(a,b,c) none (d,e,f)".
bool
parseDirections(const std::string& text, NrrdHeader& h)
{
    std::istringstream in(text);
    std::string token;
    while (in >> token) {
        if (token == "none") {
            h.spaceDirections.push_back(std::nullopt);
            continue;
        }
        while (token.back() != ')' && in) {
            std::string more;
            if (!(in >> more)) return false;
            token += more;
        }
        const auto v = parseVector(token);
        if (!v) return false;
        h.spaceDirections.push_back(v);
    }
    return true;
}

// "data file: NAME", "data file: PATTERN MIN MAX STEP [SUBDIM]" or "data file: LIST [SUBDIM]"
// (the names then follow, one a line, to the end of the header file).
bool
parseDataFile(const std::string& value, const fs::path& folder, std::istream& rest, NrrdHeader& h)
{
    std::istringstream in(value);
    std::string first;
    in >> first;
    if (first == "LIST") {
        auto names = listedFiles(rest, folder, kMaxHeaderBytes);
        if (names) h.dataFiles = std::move(*names);
        return bool(names);
    }
    long long lo = 0, hi = 0, step = 0;
    if (!(in >> lo >> hi >> step)) {
        h.dataFiles.push_back(inFolder(folder, trimmed(value)));  // one name, spaces and all
        return true;
    }
    auto names = numberedFiles(first, lo, hi, step, folder);
    if (names) h.dataFiles = std::move(*names);
    return bool(names);
}

bool
setField(const std::string& key, const std::string& value, const fs::path& folder,
    std::istream& rest, NrrdHeader& h)
{
    std::istringstream in(value);
    // Numbers as teem reads them: every word of the value a whole number (a fuzz finding:
    // "dimension: 3!space" read as 3 here and refused by teem, which leaked inside ITK).
    auto integers = [&](auto& out) {
        for (std::string word; in >> word;) {
            std::uint64_t v = 0;
            const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), v);
            if (error != std::errc() || end != word.data() + word.size()) return false;
            out.push_back(v);
        }
        return !out.empty();
    };
    if (key == "dimension") {
        std::vector<std::uint64_t> d;
        if (!integers(d) || d.size() != 1 || d[0] < 1 || d[0] > 16) return false;
        h.dimension = int(d[0]);
        return true;
    }
    if (key == "sizes") return integers(h.sizes);
    if (key == "type") {
        h.type = value;
        if (const auto t = typeInfo(value)) {
            h.typeBytes = t->bytes;
            h.isFloat = t->isFloat;
            h.isSigned = t->isSigned;
            return true;
        }
        // teem's other names: 64-bit integers and blocks, left to ITK to convert.
        static const std::set<std::string> others{"long long", "longlong", "long long int",
            "signed long long", "signed long long int", "int64", "int64_t", "unsigned long long",
            "ulonglong", "unsigned long long int", "uint64", "uint64_t", "block"};
        return others.count(value) > 0;
    }
    if (key == "endian") {
        h.bigEndian = value == "big";
        h.endianGiven = true;
        return value == "big" || value == "little";
    }
    if (key == "encoding") {
        static const std::set<std::string> teemNames{
            "raw", "txt", "text", "ascii", "hex", "gz", "gzip", "bz2", "bzip2"};
        h.encoding = value == "gz" ? "gzip" : value;
        return teemNames.count(value) > 0;
    }
    if (key == "space") {
        h.space = value;
        return true;
    }
    if (key == "space dimension") {
        if (h.space.empty()) h.space = "(" + value + "D, unnamed)";
        return true;
    }
    if (key == "spacings") {
        for (std::string word; in >> word;) {
            char* end = nullptr;
            const double v = word == "nan" ? NAN : std::strtod(word.c_str(), &end);
            if (word != "nan" && end != word.c_str() + word.size()) return false;
            h.spacings.push_back(v);
        }
        return !h.spacings.empty();
    }
    if (key == "space directions") return parseDirections(value, h);
    if (key == "space origin") {
        h.spaceOrigin = parseVector(value);
        return bool(h.spaceOrigin);
    }
    if (key == "data file" || key == "datafile") return parseDataFile(value, folder, rest, h);
    std::string extra;
    if (key == "byte skip" || key == "byteskip")
        return bool(in >> h.byteSkip) && !(in >> extra) && h.byteSkip >= -1;
    if (key == "line skip" || key == "lineskip")
        return bool(in >> h.lineSkip) && !(in >> extra) && h.lineSkip >= 0;
    return true;  // kinds, centers, labels, units, comments' kin: no bearing on the bytes
}

// The hex digits, or the numbers, of text data from `start`, counted up to `enough`;
// nullopt when something else is there (teem refuses it, and leaked inside ITK: fuzz finding).
std::optional<std::uint64_t>
countTextData(const std::string& file, std::uint64_t start, bool hex, std::uint64_t enough)
{
    ByteSource data(file, start, false);
    std::vector<unsigned char> chunk(1 << 16);
    std::uint64_t count = 0;
    std::string word;
    auto endWord = [&] {
        if (word.empty()) return true;
        char* end = nullptr;
        std::strtod(word.c_str(), &end);
        const bool number = word.size() < 64 && end == word.c_str() + word.size();
        word.clear();
        ++count;
        return number;
    };
    for (std::size_t n; count <= enough && (n = data.read(chunk.data(), chunk.size())) > 0;) {
        for (std::size_t i = 0; i < n; ++i) {
            const unsigned char c = chunk[i];
            const bool space = std::isspace(c) || (!hex && c == ',');
            if (hex) {
                if (std::isxdigit(c))
                    ++count;
                else if (!space)
                    return std::nullopt;
            } else if (space) {
                if (!endWord()) return std::nullopt;
            } else {
                word += char(c);
                if (word.size() > 64) return std::nullopt;
            }
        }
    }
    if (!hex && !endWord()) return std::nullopt;
    return count;
}

}  // namespace

std::uint64_t
NrrdHeader::voxels() const
{
    std::uint64_t n = 1;
    for (const auto s : sizes) n = s == 0 || n > (std::uint64_t(1) << 50) / s ? 0 : n * s;
    return n;
}

bool
isNrrdPath(const std::string& path)
{
    return endsWith(path, ".nrrd") || endsWith(path, ".nhdr");
}

std::optional<NrrdHeader>
readNrrdHeader(const std::string& path, std::string* problem)
{
    auto fail = [&](const std::string& why) -> std::optional<NrrdHeader> {
        if (problem) *problem = why;
        return std::nullopt;
    };
    std::ifstream file(path, std::ios::binary);
    std::string magic;
    if (!file || !readBoundedLine(file, magic, kMaxHeaderBytes) || magic.rfind("NRRD000", 0) != 0)
        return fail("its first line is not NRRD000N");
    NrrdHeader h;
    const fs::path folder = fs::path(path).parent_path();
    std::size_t read = magic.size() + 1;
    std::set<std::string> seen;
    for (std::string line; readBoundedLine(file, line, kMaxHeaderBytes);) {
        read += line.size() + 1;
        if (read > kMaxHeaderBytes) return fail("its header is longer than 1 MiB");
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty()) {
            h.attachedOffset = std::uint64_t(file.tellg());
            break;
        }
        if (line[0] == '#' || line.find(":=") != std::string::npos) continue;
        const auto colon = line.find(": ");
        if (colon == std::string::npos)
            return fail("'" + shownInMessage(line) + "' is not 'field: value'");
        // teem refuses a field given twice, under either of its spellings.
        std::string key = line.substr(0, colon);
        if (key == "datafile" || key == "byteskip" || key == "lineskip")
            key = key.substr(0, 4) + " " + key.substr(4);
        if (!seen.insert(key).second)
            return fail("its '" + shownInMessage(key) + "' field is given twice");
        if (!setField(line.substr(0, colon), trimmed(line.substr(colon + 2)), folder, file, h))
            return fail("its '" + shownInMessage(line.substr(0, colon)) + "' field cannot be read");
    }
    if (h.dimension == 0 || h.sizes.size() != std::size_t(h.dimension) || h.encoding.empty() ||
        h.type.empty())
        return fail("it needs a type, a dimension, as many sizes, and an encoding");
    for (const auto size : h.sizes) {
        if (size == 0) return fail("a size is 0");
    }
    // teem's rule: the byte order of multi-byte data that is not text.
    const bool text = h.encoding == "txt" || h.encoding == "text" || h.encoding == "ascii";
    if (h.typeBytes != 1 && !text && !h.endianGiven && h.type != "block")
        return fail("it needs an endian for " + h.type + " data");
    if (h.dataFiles.empty()) {
        if (h.attachedOffset == 0) return fail("it names no data file and has no data attached");
        h.dataFiles.push_back(path);
    }
    return h;
}

std::uint64_t
nrrdDataStart(const std::string& path, const NrrdHeader& h, const std::string& dataFile)
{
    std::uint64_t start = dataFile == path ? h.attachedOffset : 0;
    {
        std::ifstream in(dataFile, std::ios::binary);
        in.seekg(std::streamoff(start));
        for (long l = 0; l < h.lineSkip && in; ++l) {
            for (int c; (c = in.get()) != EOF;) {
                ++start;
                if (c == '\n') break;
            }
        }
    }
    if (h.encoding == "gzip") return start;
    if (h.byteSkip != -1) return start + std::uint64_t(h.byteSkip);
    std::error_code ec;
    const std::uint64_t size = fs::file_size(dataFile, ec);
    const std::uint64_t perFile = h.dataBytes() / h.dataFiles.size();
    return size >= perFile ? size - perFile : size;
}

std::string
nrrdTruncation(
    const std::string& path, const NrrdHeader& h, const std::string& dataFile, std::uint64_t found)
{
    const bool gzip = h.encoding == "gzip";
    const bool text = h.encoding == "txt" || h.encoding == "text" || h.encoding == "ascii";
    const bool hex = h.encoding == "hex";
    const std::uint64_t need = text ? h.voxels() : hex ? 2 * h.dataBytes() : h.dataBytes();
    const std::uint64_t files = h.dataFiles.size();
    const bool attached = files == 1 && h.dataFiles[0] == path;
    std::ostringstream s;
    s << path << (attached ? "" : ": its data file " + fs::path(dataFile).filename().string())
      << ": truncated: sizes";
    for (const auto n : h.sizes) s << " " << n;
    const char* unit = text ? " numbers" : hex ? " hex digits" : " bytes of data";
    s << " of " << h.type << " need " << need / files << unit << (files > 1 ? " a file" : "")
      << ", " << (gzip ? "the gzip data inflate to " : "it holds ") << found;
    return s.str();
}

void
checkNrrdData(const std::string& path, const NrrdHeader& h, bool inflateGzip)
{
    for (const auto& data : h.dataFiles) {
        std::error_code ec;
        if (!fs::is_regular_file(data, ec)) {
            throw InputError(path + ": its data file " + fs::path(data).filename().string() +
                " is not a readable file");
        }
    }
    if (h.encoding == "bz2" || h.encoding == "bzip2") {
        throw InputError(path +
            ": its data are bzip2-compressed, which ITK 5.2's NRRD reader "
            "cannot read; recompress them with gzip");
    }
    const bool gzip = h.encoding == "gzip";
    const bool text = h.encoding == "txt" || h.encoding == "text" || h.encoding == "ascii";
    const bool hex = h.encoding == "hex";
    if (h.typeBytes == 0 || h.voxels() == 0) return;
    // What each file must hold: bytes (raw, gzip), hex digits (2 a byte) or numbers (text).
    const std::uint64_t need = text ? h.voxels() : hex ? 2 * h.dataBytes() : h.dataBytes();
    const std::uint64_t files = h.dataFiles.size();
    if (need % files != 0) {
        std::ostringstream s;
        s << path << ": its " << files << " data files cannot hold " << need
          << " bytes of data in equal parts";
        throw InputError(s.str());
    }
    const std::uint64_t perFile = need / files;
    if (gzip && !inflateGzip) return;
    for (const auto& data : h.dataFiles) {
        std::error_code ec;
        const std::uint64_t size = fs::file_size(data, ec);
        if (ec)
            throw InputError(
                path + ": its data file " + data + " cannot be read (" + ec.message() + ")");
        const std::uint64_t start = nrrdDataStart(path, h, data);
        std::uint64_t found = 0;
        if (text || hex) {
            const auto counted = countTextData(data, start, hex, perFile);
            if (!counted) {
                throw InputError(path + ": its " + h.encoding +
                    " data hold something that is not " + (hex ? "a hex digit" : "a number"));
            }
            found = *counted;
        } else if (!gzip) {
            found = start > size ? 0 : size - start;
        } else {
            ByteSource inflated(data, start, true);
            const std::uint64_t skip = std::uint64_t(std::max<long long>(h.byteSkip, 0));
            found = inflated.skip(skip) < skip ? 0 : inflated.skip(perFile + 1);
        }
        if (found < perFile) throw InputError(nrrdTruncation(path, h, data, found));
    }
}

bool
itkRefusesSpacing(const NrrdHeader& h)
{
    return !h.space.empty() && !h.spacings.empty() && h.spaceDirections.empty();
}

ScanGeometry
nrrdGeometry(const std::string& path, const NrrdHeader& h, std::string& note)
{
    ScanGeometry g;
    for (std::size_t a = 0; a < 3; ++a) {
        const double s = a < h.spacings.size() ? h.spacings[a] : 1.0;
        if (!(s > 0) || !std::isfinite(s)) {
            std::ostringstream m;
            m << path << ": spacing along axis " << a << " is " << s << "; it must be positive";
            throw InputError(m.str());
        }
        g.spacing[a] = s;
    }
    // The anatomical spaces turned to ITK's LPS as ITK turns their space directions; the
    // generic ones (3D-right-handed, 3D-left-handed, scanner-xyz) are taken as they are.
    static const std::map<std::string, std::array<double, 3>> toLps{
        {"right-anterior-superior", {-1, -1, 1}}, {"RAS", {-1, -1, 1}},
        {"right-anterior-superior-time", {-1, -1, 1}}, {"RAST", {-1, -1, 1}},
        {"left-anterior-superior", {1, -1, 1}}, {"LAS", {1, -1, 1}},
        {"left-anterior-superior-time", {1, -1, 1}}, {"LAST", {1, -1, 1}}};
    const auto flip = toLps.count(h.space) ? toLps.at(h.space) : std::array<double, 3>{1, 1, 1};
    for (int r = 0; r < 3; ++r) {
        g.direction[4 * r] = flip[r];
        g.origin[r] = h.spaceOrigin ? flip[r] * (*h.spaceOrigin)[r] : 0.0;
    }
    std::ostringstream s;
    s << "NRRD `spacings` with `space: " << h.space
      << "` (teem wants `space directions` with a space): read as VTK reads it, the index axes "
         "along the space's axes at "
      << g.spacing[0] << " x " << g.spacing[1] << " x " << g.spacing[2] << " mm";
    note = s.str();
    return g;
}

}  // namespace vdbmesh::detail
