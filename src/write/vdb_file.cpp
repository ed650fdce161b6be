#include "write/vdb_file.h"

#include "vdbmesh/util/atomic_file.h"
#include "vdbmesh/util/errors.h"
#include "vdbmesh/util/file_hash.h"

#include <openvdb/io/File.h>

#include <fstream>
#include <stdexcept>
#include <string_view>

namespace vdbmesh::detail {

namespace {

// The archive header: magic (8 bytes), file version, library major and minor (4 each), the
// grid-offsets flag (1), then the UUID as 36 ASCII characters (openvdb/io/Archive.h).
constexpr std::streamoff kUuidAt = 8 + 4 + 4 + 4 + 1;
constexpr std::size_t kUuidLength = 36;

void
putUuid(const std::string& path, const std::string& uuid)
{
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(kUuidAt);
    f.write(uuid.data(), std::streamsize(uuid.size()));
    f.close();
    if (!f) throw std::runtime_error("cannot rewrite the file's UUID");
}

// A version-8 (custom) UUID from the SHA-256 of the file with its UUID field zeroed.
void
setContentUuid(const std::string& path)
{
    {
        std::ifstream in(path, std::ios::binary);
        std::string uuid(kUuidLength, '\0');
        in.seekg(kUuidAt);
        in.read(uuid.data(), std::streamsize(uuid.size()));
        if (!in || uuid[8] != '-' || uuid[13] != '-' || uuid[18] != '-' || uuid[23] != '-') {
            throw std::runtime_error("no UUID where OpenVDB's header keeps it");
        }
    }
    putUuid(path, "00000000-0000-0000-0000-000000000000");
    const std::string h = sha256File(path);
    std::string uuid = h.substr(0, 8) + "-" + h.substr(8, 4) + "-" + h.substr(12, 4) + "-" +
        h.substr(16, 4) + "-" + h.substr(20, 12);
    static const char* hex = "0123456789abcdef";
    uuid[14] = '8';                                                  // version 8
    uuid[19] = hex[(std::string_view(hex).find(uuid[19]) & 3) | 8];  // variant 10xx
    putUuid(path, uuid);
}

}  // namespace

void
writeVdbFile(const std::string& path, const openvdb::GridPtrVec& grids)
{
    AtomicFile out(path);
    try {
        openvdb::io::File file(out.temporaryPath());
        file.write(grids);
        file.close();
        setContentUuid(out.temporaryPath());
    } catch (const std::exception& e) {
        throw OutputError(path + ": cannot write (" + e.what() + ")");
    }
    out.commit();
}

}  // namespace vdbmesh::detail
