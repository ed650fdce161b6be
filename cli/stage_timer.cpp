#include "stage_timer.h"

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>

#include <sys/resource.h>
#include <unistd.h>

namespace vdbmesh::cli {

StageTimer::StageTimer(bool showProgress) : mShow(showProgress)
{
    if (mShow) mProgress = std::thread([this] { showLoop(); });
}

StageTimer::~StageTimer()
{
    stop();
    {
        std::lock_guard<std::mutex> lock(mMutex);
        mQuit = true;
    }
    mWake.notify_all();
    if (mProgress.joinable()) mProgress.join();
}

void
StageTimer::start(const std::string& name)
{
    stop();
    std::lock_guard<std::mutex> lock(mMutex);
    mCurrent = name;
    mBegin = std::chrono::steady_clock::now();
    mCpuAtBegin = processCpuSeconds();
}

void
StageTimer::stop()
{
    std::lock_guard<std::mutex> lock(mMutex);
    if (mCurrent.empty()) return;
    StageRecord r;
    r.name = mCurrent;
    r.wallSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - mBegin).count();
    r.cpuSeconds = processCpuSeconds() - mCpuAtBegin;
    r.peakRssMb = peakRssMb();
    r.rssMb = rssMb();
    // A stage met again (each slab's meshing and improvement) adds to its one row.
    const auto same = std::find_if(
        mStages.begin(), mStages.end(), [&](const StageRecord& s) { return s.name == r.name; });
    if (same != mStages.end()) {
        same->wallSeconds += r.wallSeconds;
        same->cpuSeconds += r.cpuSeconds;
        same->peakRssMb = r.peakRssMb;
        same->rssMb = r.rssMb;
    } else {
        mStages.push_back(r);
    }
    mCurrent.clear();
    if (mShown) std::fprintf(stderr, "\r\033[K");
    mShown = false;
}

void
StageTimer::setItems(const std::string& name, std::uint64_t items, const std::string& itemName)
{
    for (auto& s : mStages) {
        if (s.name == name) {
            s.items = items;
            s.itemName = itemName;
        }
    }
}

double
StageTimer::total() const
{
    double t = 0;
    for (const auto& s : mStages) t += s.wallSeconds;
    return t;
}

void
StageTimer::showLoop()
{
    std::unique_lock<std::mutex> lock(mMutex);
    while (!mQuit) {
        mWake.wait_for(lock, std::chrono::milliseconds(250));
        if (mQuit || mCurrent.empty()) continue;
        const double s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - mBegin).count();
        if (s < 1.0) continue;
        std::fprintf(stderr, "\r\033[K%s... %.0f s", mCurrent.c_str(), s);
        mShown = true;
    }
}

std::string
profileTable(const StageTimer& timer)
{
    std::string text = "profile   stage          wall s     CPU s  CPU/wall         items     "
                       "items/s  peak RSS MB  RSS MB\n";
    char line[200];
    double cpu = 0, rss = 0;
    for (const auto& s : timer.stages()) {
        cpu += s.cpuSeconds;
        rss = std::max(rss, s.peakRssMb);
        char items[64] = "", rate[64] = "";
        if (s.items) {
            std::snprintf(
                items, sizeof items, "%llu %s", (unsigned long long)s.items, s.itemName.c_str());
            if (s.wallSeconds > 0)
                std::snprintf(rate, sizeof rate, "%.3g", double(s.items) / s.wallSeconds);
        }
        std::snprintf(line, sizeof line,
            "          %-12s %8.3f  %8.3f  %8.2f  %18s  %10s  %11.0f  %6.0f\n", s.name.c_str(),
            s.wallSeconds, s.cpuSeconds, s.wallSeconds > 0 ? s.cpuSeconds / s.wallSeconds : 0.0,
            items, rate, s.peakRssMb, s.rssMb);
        text += line;
    }
    std::snprintf(line, sizeof line, "          %-12s %8.3f  %8.3f  %8.2f  %18s  %10s  %11.0f\n",
        "total", timer.total(), cpu, timer.total() > 0 ? cpu / timer.total() : 0.0, "", "", rss);
    return text + line;
}

nlohmann::json
profileJson(const StageTimer& timer)
{
    nlohmann::json stages = nlohmann::json::array();
    double cpu = 0, rss = 0;
    for (const auto& s : timer.stages()) {
        cpu += s.cpuSeconds;
        rss = std::max(rss, s.peakRssMb);
        stages.push_back({{"stage", s.name}, {"wall_s", s.wallSeconds}, {"cpu_s", s.cpuSeconds},
            {"items", s.items ? nlohmann::json(s.items) : nlohmann::json()},
            {"item", s.items ? nlohmann::json(s.itemName) : nlohmann::json()},
            {"items_per_s",
                s.items && s.wallSeconds > 0 ? nlohmann::json(double(s.items) / s.wallSeconds)
                                             : nlohmann::json()},
            {"peak_rss_mb", s.peakRssMb}, {"rss_mb", s.rssMb}});
    }
    return {{"stages", stages}, {"total_wall_s", timer.total()}, {"total_cpu_s", cpu},
        {"peak_rss_mb", rss}};
}

bool
progressWanted(bool quiet)
{
    return !quiet && ::isatty(STDERR_FILENO);
}

double
secondsSinceProcessStart()
{
    // /proc/self/stat field 22: start time in clock ticks after boot; the command name (field
    // 2) is in parentheses and may hold spaces, so count from its closing one.
    std::ifstream in("/proc/self/stat");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto close = text.rfind(')');
    if (close == std::string::npos) return 0;
    std::istringstream fields(text.substr(close + 2));
    std::string field;
    for (int i = 3; i <= 22 && fields >> field; ++i) {}
    timespec now{};
    ::clock_gettime(CLOCK_BOOTTIME, &now);
    try {
        const double started = std::stod(field) / double(::sysconf(_SC_CLK_TCK));
        return std::max(0.0, double(now.tv_sec) + 1e-9 * double(now.tv_nsec) - started);
    } catch (const std::logic_error&) {
        return 0;  // no /proc: the startup goes unmeasured
    }
}

double
processCpuSeconds()
{
    rusage u{};
    ::getrusage(RUSAGE_SELF, &u);
    return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
        1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double
rssMb()
{
    // /proc/self/statm: size, then resident pages.
    std::ifstream statm("/proc/self/statm");
    std::uint64_t size = 0, resident = 0;
    if (!(statm >> size >> resident)) return 0;
    return double(resident) * double(::sysconf(_SC_PAGESIZE)) / double(1 << 20);
}

double
peakRssMb()
{
    rusage u{};
    ::getrusage(RUSAGE_SELF, &u);
    return double(u.ru_maxrss) / 1024.0;  // KiB on Linux
}

}  // namespace vdbmesh::cli
