#include "support/run_command.h"

#include "support/mesh_files.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sys/wait.h>
#include <unistd.h>

namespace vdbmesh::test {

namespace {

bool
hasLabel(const std::string& labels, const std::string& label)
{
    return ("," + labels + ",").find("," + label + ",") != std::string::npos;
}

/// ctest gives each case its labels (tests/test_labels.cmake); `scripts/test.sh --quick` runs
/// the `unit` ones, trusting that they launch neither the CLI nor CalculiX. A case whose labels
/// say otherwise fails here, so the quick loop cannot silently grow.
void
expectLabelsAllow(const std::string& command)
{
    const char* env = std::getenv("VDBMESH_TEST_LABELS");
    if (!env) return;  // run outside ctest
    const std::string labels = env;
    const bool solver =
        command.rfind("ccx ", 0) == 0 || command.find(" fe-run ") != std::string::npos;
    const bool cli = command.find(cliPath()) != std::string::npos;
    if (solver && !hasLabel(labels, "fe"))
        ADD_FAILURE() << "this case runs CalculiX but its labels are '" << labels
                      << "': add it to fe in tests/test_labels.cmake";
    else if (cli && !hasLabel(labels, "cli") && !hasLabel(labels, "fe"))
        ADD_FAILURE() << "this case runs the CLI but its labels are '" << labels
                      << "': add it to cli in tests/test_labels.cmake";
}

}  // namespace

CommandResult
runCommand(const std::string& command, const std::string& workDir)
{
    expectLabelsAllow(command);
    const std::string out = workDir + "/.stdout", err = workDir + "/.stderr",
                      rss = workDir + "/.peak_rss";
    const std::string full =
        "cd '" + workDir + "' && (" + command + ") </dev/null >'" + out + "' 2>'" + err + "'";
    // Through the probe, so that this one command's peak memory is known (peak_rss_probe.cpp
    // says why not wait4 here).
    CommandResult r;
    std::remove(rss.c_str());  // no figure from an earlier command in the same folder
    const pid_t pid = fork();
    if (pid == 0) {
        execl(VDBMESH_RSS_PROBE, "peak_rss_probe", rss.c_str(), "/bin/sh", "-c", full.c_str(),
            static_cast<char*>(nullptr));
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
