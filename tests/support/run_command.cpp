#include "support/run_command.h"

#include "support/mesh_files.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sys/wait.h>
#include <unistd.h>

namespace vdbmesh::test {

CommandResult
runCommand(const std::string& command, const std::string& workDir)
{
    const std::string out = workDir + "/.stdout", err = workDir + "/.stderr", rss = workDir + "/.peak_rss";
    const std::string full = "cd '" + workDir + "' && (" + command + ") </dev/null >'" + out + "' 2>'" + err + "'";
    // Through the probe, so that this one command's peak memory is known (peak_rss_probe.cpp
    // says why not wait4 here).
    CommandResult r;
    std::remove(rss.c_str());   // no figure from an earlier command in the same folder
    const pid_t pid = fork();
    if (pid == 0) {
        execl(VDBMESH_RSS_PROBE, "peak_rss_probe", rss.c_str(), "/bin/sh", "-c", full.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    int status = 0;
    if (pid < 0 || waitpid(pid, &status, 0) != pid) return r;
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream(rss) >> r.maxRssKb;
    r.out = readBytes(out);
    r.err = readBytes(err);
    return r;
}

}  // namespace vdbmesh::test
