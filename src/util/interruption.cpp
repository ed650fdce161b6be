#include "vdbmesh/util/interruption.h"

#include <atomic>
#include <csignal>
#include <cstring>
#include <initializer_list>

#include <unistd.h>

namespace vdbmesh {

namespace {

// Fixed storage: the handler may only read memory that is never freed or reallocated.
// A slot is 0 (free), 1 (being written) or 2 (holds a path the handler removes).
constexpr int kSlots = 64;
constexpr std::size_t kPathMax = 4096;
char gPaths[kSlots][kPathMax];
std::atomic<int> gState[kSlots];

void
writeAll(const char* s)
{
    std::size_t n = std::strlen(s);
    while (n > 0) {
        const ssize_t w = ::write(2, s, n);
        if (w <= 0) return;
        s += w;
        n -= std::size_t(w);
    }
}

extern "C" void
onInterrupt(int sig)
{
    for (int i = 0; i < kSlots; ++i) {
        if (gState[i].load() == 2) ::unlink(gPaths[i]);
    }
    writeAll(sig == SIGINT   ? "vdbmesh: interrupted (SIGINT); unfinished output removed\n"
            : sig == SIGTERM ? "vdbmesh: terminated (SIGTERM); unfinished output removed\n"
                             : "vdbmesh: hung up (SIGHUP); unfinished output removed\n");
    ::_exit(128 + sig);
}

}  // namespace

void
installInterruptionHandlers()
{
    struct sigaction action;
    std::memset(&action, 0, sizeof action);
    action.sa_handler = onInterrupt;
    sigemptyset(&action.sa_mask);
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&action.sa_mask, sig);
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaction(sig, &action, nullptr);
    std::signal(SIGXFSZ, SIG_IGN);
}

namespace detail {

int
registerTemporary(const char* path)
{
    if (std::strlen(path) >= kPathMax) return -1;
    for (int i = 0; i < kSlots; ++i) {
        int expected = 0;
        if (gState[i].compare_exchange_strong(expected, 1)) {
            std::strcpy(gPaths[i], path);
            gState[i].store(2);
            return i;
        }
    }
    return -1;
}

void
unregisterTemporary(int slot)
{
    if (slot >= 0 && slot < kSlots) gState[slot].store(0);
}

}  // namespace detail

}  // namespace vdbmesh
