#include "support/run_command.h"

#include "support/mesh_files.h"

#include <cstdlib>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace vdbmesh::test {

CommandResult
runCommand(const std::string& command, const std::string& workDir)
{
    const std::string out = workDir + "/.stdout", err = workDir + "/.stderr";
    const std::string full = "cd '" + workDir + "' && (" + command + ") </dev/null >'" + out + "' 2>'" + err + "'";
    // fork + exec + wait4, so that this one command's peak memory is known.
    CommandResult r;
    const pid_t pid = fork();
    if (pid == 0) {
        execl("/bin/sh", "sh", "-c", full.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    int status = 0;
    struct rusage usage {};
    if (pid < 0 || wait4(pid, &status, 0, &usage) != pid) return r;
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.maxRssKb = usage.ru_maxrss;
    r.out = readBytes(out);
    r.err = readBytes(err);
    return r;
}

}  // namespace vdbmesh::test
