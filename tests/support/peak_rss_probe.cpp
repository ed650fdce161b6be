// peak_rss_probe OUT COMMAND [ARG...]: runs COMMAND, writes the peak resident memory of what it
// ran (KiB) to the file OUT, and exits as COMMAND did.
//
// Why a process of its own: Linux records a process's resident memory at exec into its peak, so
// a child forked from the test binary and exec'd starts with the test binary's peak. This probe
// is small when it forks, so the peak wait4 gives it is the command's own.
#include <csignal>
#include <cstdio>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

int
main(int argc, char** argv)
{
    if (argc < 3) {
        std::fprintf(stderr, "usage: peak_rss_probe OUT COMMAND [ARG...]\n");
        return 2;
    }
    const pid_t pid = fork();
    if (pid == 0) {
        execvp(argv[2], argv + 2);
        _exit(127);
    }
    int status = 0;
    struct rusage usage
    {};
    if (pid < 0 || wait4(pid, &status, 0, &usage) != pid) return 126;
    if (std::FILE* out = std::fopen(argv[1], "w")) {
        std::fprintf(out, "%ld\n", usage.ru_maxrss);
        std::fclose(out);
    }
    if (WIFSIGNALED(status)) {
        std::signal(WTERMSIG(status), SIG_DFL);
        raise(WTERMSIG(status));
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : 126;
}
