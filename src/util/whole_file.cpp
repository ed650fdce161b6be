#include "vdbmesh/util/whole_file.h"

#include "vdbmesh/util/errors.h"

#include <fstream>
#include <sstream>

namespace vdbmesh {

std::string
readWholeFile(const std::string& path, const std::string& what)
{
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in) throw InputError(path + ": cannot open " + what);
    const std::streamoff size = in.tellg();
    std::string bytes;
    if (size >= 0 && in.seekg(0)) {
        bytes.resize(std::size_t(size));
        in.read(bytes.data(), size);
        if (in.gcount() != size) throw InputError(path + ": read error");
    } else {
        // Not seekable (a pipe): copy it through.
        in.clear();
        std::ostringstream s;
        s << in.rdbuf();
        bytes = s.str();
    }
    return bytes;
}

}  // namespace vdbmesh
