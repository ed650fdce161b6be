#include "support/run_command.h"

#include "support/mesh_files.h"

#include <cstdlib>
#include <sys/wait.h>

namespace vdbmesh::test {

CommandResult
runCommand(const std::string& command, const std::string& workDir)
{
    const std::string out = workDir + "/.stdout", err = workDir + "/.stderr";
    const std::string full = "cd '" + workDir + "' && (" + command + ") </dev/null >'" + out + "' 2>'" + err + "'";
    const int status = std::system(full.c_str());
    CommandResult r;
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = readBytes(out);
    r.err = readBytes(err);
    return r;
}

}  // namespace vdbmesh::test
