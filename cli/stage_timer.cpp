#include "stage_timer.h"

#include <cstdio>
#include <unistd.h>

namespace vdbmesh::cli {

StageTimer::StageTimer(bool showProgress) : mShow(showProgress) {}

void
StageTimer::start(const std::string& name)
{
    stop();
    mCurrent = name;
    mBegin = std::chrono::steady_clock::now();
    if (mShow) std::fprintf(stderr, "\r\033[K%s...", name.c_str());
}

void
StageTimer::stop()
{
    if (mCurrent.empty()) return;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - mBegin).count();
    mSeconds.emplace_back(mCurrent, s);
    mCurrent.clear();
    if (mShow) std::fprintf(stderr, "\r\033[K");
}

double
StageTimer::total() const
{
    double t = 0;
    for (const auto& [name, s] : mSeconds) t += s;
    return t;
}

bool
progressWanted(bool quiet)
{
    return !quiet && ::isatty(STDERR_FILENO);
}

}  // namespace vdbmesh::cli
