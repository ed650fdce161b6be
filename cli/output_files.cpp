#include "output_files.h"

#include "vdbmesh/util/atomic_file.h"
#include "vdbmesh/util/errors.h"

#include <fstream>

namespace vdbmesh::cli {

void
writeTextFile(const std::string& path, const std::string& text)
{
    AtomicFile file(path);
    std::ofstream out(file.temporaryPath(), std::ios::binary);
    out << text;
    out.close();
    if (!out) throw OutputError(path + ": write failed");
    file.commit();
}

void
writeJsonFile(const std::string& path, const nlohmann::json& value)
{
    writeTextFile(path, value.dump(2) + "\n");
}

}  // namespace vdbmesh::cli
