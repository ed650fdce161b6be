#include "read/dicom_pixel_check.h"

#include "vdbmesh/util/errors.h"

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

namespace vdbmesh::detail {

namespace {

constexpr std::uint32_t kUndefinedLength = 0xFFFFFFFFu;
constexpr std::uint32_t kItem = 0xFFFEE000u, kItemEnd = 0xFFFEE00Du, kSequenceEnd = 0xFFFEE0DDu;
constexpr std::uint32_t kPixelData = 0x7FE00010u;
constexpr int kMaxNesting = 16;

struct Element
{
    std::uint32_t tag = 0;
    char vr[2] = {0, 0};
    std::uint32_t length = 0;
    std::uint64_t valueAt = 0;  ///< offset of the value in the file
};

// A little-endian DICOM file walked element by element, explicit or implicit VR.
class Walker
{
public:
    Walker(const std::string& path, std::uint64_t size) : in_(path, std::ios::binary), size_(size)
    {}

    bool good() const { return bool(in_); }
    std::uint64_t size() const { return size_; }
    void seek(std::uint64_t at) { in_.seekg(std::streamoff(at)); }
    std::uint64_t tell() { return std::uint64_t(in_.tellg()); }

    bool readBytes(void* out, std::size_t n)
    {
        in_.read(static_cast<char*>(out), std::streamsize(n));
        return std::size_t(in_.gcount()) == n;
    }

    template<typename T>
    std::optional<T> read()
    {
        unsigned char b[sizeof(T)];
        if (!readBytes(b, sizeof b)) return std::nullopt;
        std::uint64_t v = 0;
        for (std::size_t i = sizeof(T); i-- > 0;) v = (v << 8) | b[i];
        return T(v);
    }

    // The next element's header; item and delimiter tags have no VR in any syntax.
    std::optional<Element> next(bool explicitVr)
    {
        Element e;
        const auto group = read<std::uint16_t>(), number = read<std::uint16_t>();
        if (!group || !number) return std::nullopt;
        e.tag = (std::uint32_t(*group) << 16) | *number;
        if (*group == 0xFFFE || !explicitVr) {
            const auto length = read<std::uint32_t>();
            if (!length) return std::nullopt;
            e.length = *length;
        } else {
            if (!readBytes(e.vr, 2)) return std::nullopt;
            static const char* const longForms[] = {
                "OB", "OD", "OF", "OL", "OV", "OW", "SQ", "SV", "UC", "UN", "UR", "UT", "UV"};
            bool longForm = false;
            for (const char* vr : longForms) longForm = longForm || std::memcmp(vr, e.vr, 2) == 0;
            if (longForm) {
                const auto reserved = read<std::uint16_t>();
                const auto length = read<std::uint32_t>();
                if (!reserved || !length) return std::nullopt;
                e.length = *length;
            } else {
                const auto length = read<std::uint16_t>();
                if (!length) return std::nullopt;
                e.length = *length;
            }
        }
        e.valueAt = tell();
        return e;
    }

    // Skips a value of undefined length (a sequence, or UN/implicit data of undefined length):
    // its items, each a dataset of defined length or ending at an item delimiter, to the
    // sequence delimiter.
    bool skipUndefined(bool explicitVr, int depth)
    {
        if (depth > kMaxNesting) return false;
        for (;;) {
            const auto item = next(false);
            if (!item) return false;
            if (item->tag == kSequenceEnd) return true;
            if (item->tag != kItem) return false;
            if (item->length != kUndefinedLength) {
                if (!skip(item->length)) return false;
                continue;
            }
            for (;;) {
                const auto e = next(explicitVr);
                if (!e) return false;
                if (e->tag == kItemEnd) break;
                if (e->length == kUndefinedLength) {
                    if (!skipUndefined(explicitVr, depth + 1)) return false;
                } else if (!skip(e->length)) {
                    return false;
                }
            }
        }
    }

    bool skip(std::uint64_t n)
    {
        const std::uint64_t at = tell() + n;
        if (at > size_) return false;
        seek(at);
        return true;
    }

private:
    std::ifstream in_;
    std::uint64_t size_;
};

std::string
trimmed(std::string s)
{
    while (!s.empty() && (s.back() == ' ' || s.back() == '\0')) s.pop_back();
    while (!s.empty() && s.front() == ' ') s.erase(s.begin());
    return s;
}

[[noreturn]] void
refuse(const std::string& path, const std::string& what, std::uint64_t need, std::uint64_t found)
{
    std::ostringstream m;
    m << path << ": truncated: " << what << " need " << need << " bytes, the file holds " << found;
    throw InputError(m.str());
}

}  // namespace

void
checkDicomPixelData(const std::string& path)
{
    std::error_code ec;
    const std::uint64_t size = std::filesystem::file_size(path, ec);
    if (ec || size < 132) return;
    Walker w(path, size);
    char magic[4];
    w.seek(128);
    if (!w.readBytes(magic, 4) || std::memcmp(magic, "DICM", 4) != 0) return;
    // The file meta group: explicit VR little endian always; it names the data's syntax.
    std::string syntax;
    std::uint64_t datasetAt = 0;
    for (;;) {
        const std::uint64_t at = w.tell();
        const auto e = w.next(true);
        if (!e) return;
        if ((e->tag >> 16) != 0x0002) {
            datasetAt = at;
            break;
        }
        if (e->length == kUndefinedLength) return;
        if (e->tag == 0x00020010u && e->length < 256) {
            std::string uid(e->length, '\0');
            if (!w.readBytes(uid.data(), uid.size())) return;
            syntax = trimmed(uid);
        } else if (!w.skip(e->length)) {
            return;
        }
    }
    const bool implicitVr = syntax == "1.2.840.10008.1.2";
    if (syntax.empty() || syntax == "1.2.840.10008.1.2.2" || syntax == "1.2.840.10008.1.2.1.99")
        return;  // big endian or deflated: GDCM's to judge
    w.seek(datasetAt);
    std::uint64_t rows = 0, columns = 0, bits = 0, samples = 1, frames = 1;
    for (;;) {
        const auto e = w.next(!implicitVr);
        if (!e) return;  // no pixel data found
        const std::uint16_t group = std::uint16_t(e->tag >> 16), number = std::uint16_t(e->tag);
        if (e->tag == kPixelData) {
            const std::uint64_t left = size - e->valueAt;
            if (e->length != kUndefinedLength) {
                // Native data; bits allocated 1 packs 8 pixels a byte.
                const std::uint64_t pixels = rows * columns * samples * frames;
                const std::uint64_t need = bits == 1 ? (pixels + 7) / 8 : pixels * (bits / 8);
                std::ostringstream what;
                what << "its pixel data (" << rows << " rows x " << columns << " columns x " << bits
                     << " bits" << (samples > 1 ? " x " + std::to_string(samples) + " samples" : "")
                     << (frames > 1 ? " x " + std::to_string(frames) + " frames" : "") << ")";
                if (bits % 8 != 0 && bits != 1) return;
                if (left < need || e->length < need)
                    refuse(path, what.str(), need, std::min<std::uint64_t>(left, e->length));
                return;
            }
            // Encapsulated: the basic offset table, then fragments, each an item with its
            // length, then the sequence delimiter.
            for (int fragment = 0;; ++fragment) {
                const std::uint64_t at = w.tell();
                if (at + 8 > size) {
                    refuse(path,
                        "its compressed pixel data (" + syntax + ") end after " +
                            std::to_string(fragment) +
                            " item(s) without the sequence delimiter, which",
                        8, size - at);
                }
                const auto item = w.next(false);
                if (!item || item->tag == kSequenceEnd) return;
                if (item->tag != kItem || item->length == kUndefinedLength) return;
                if (item->valueAt + item->length > size) {
                    refuse(path,
                        "its compressed pixel data (" + syntax + ") " +
                            (fragment == 0 ? std::string("offset table")
                                           : "fragment " + std::to_string(fragment)),
                        item->length, size - item->valueAt);
                }
                w.skip(item->length);
            }
        }
        if (e->length == kUndefinedLength) {
            if (!w.skipUndefined(!implicitVr, 0)) return;
            continue;
        }
        if (group == 0x0028 &&
            (number == 0x0010 || number == 0x0011 || number == 0x0100 || number == 0x0002)) {
            if (e->length != 2) return;
            const auto v = w.read<std::uint16_t>();
            if (!v) return;
            (number == 0x0010          ? rows
                    : number == 0x0011 ? columns
                    : number == 0x0100 ? bits
                                       : samples) = *v;
            continue;
        }
        if (e->tag == 0x00280008u && e->length < 32) {  // Number of Frames, an IS string
            std::string text(e->length, '\0');
            if (!w.readBytes(text.data(), text.size())) return;
            frames = std::uint64_t(std::max(1L, std::atol(trimmed(text).c_str())));
            continue;
        }
        if (!w.skip(e->length)) return;
    }
}

}  // namespace vdbmesh::detail
