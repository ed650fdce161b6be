/// @file stage_timer.h
/// @brief Per pipeline stage: wall time, CPU time (all threads), peak resident memory, and the
/// items it handled; on a terminal, a live "stage... 12 s" line once a stage runs longer than a
/// second (nothing for the quick ones, so short runs do not flicker).
#pragma once

#include <nlohmann/json.hpp>

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace vdbmesh::cli {

struct StageRecord
{
    std::string name;
    double wallSeconds = 0;
    double cpuSeconds = 0;  ///< user + system, all threads of the process
    double peakRssMb = 0;   ///< the process's peak resident memory when the stage ended
    /// Its resident memory then: what the stage left held (with what the allocator keeps of
    /// freed memory for a while), beside the peak it reached.
    double rssMb = 0;
    std::uint64_t items = 0;  ///< what the stage handled (see setItems); 0: not counted
    std::string itemName;
};

class StageTimer
{
public:
    /// @param showProgress show long stages on stderr (a terminal only; see progressWanted).
    explicit StageTimer(bool showProgress);
    ~StageTimer();
    StageTimer(const StageTimer&) = delete;
    StageTimer& operator=(const StageTimer&) = delete;

    /// Ends the running stage (if any) and starts `name`.
    void start(const std::string& name);
    /// Ends the running stage.
    void stop();
    /// Records a stage that was timed elsewhere (e.g. the process's startup).
    void addFinished(const StageRecord& stage) { mStages.push_back(stage); }
    /// Sets the items of every recorded stage called `name` (e.g. "voxels", "elements").
    void setItems(const std::string& name, std::uint64_t items, const std::string& itemName);

    const std::vector<StageRecord>& stages() const { return mStages; }
    /// The sum of the stages' wall times.
    double total() const;

private:
    void showLoop();

    bool mShow;
    std::string mCurrent;
    std::chrono::steady_clock::time_point mBegin;
    double mCpuAtBegin = 0;
    std::vector<StageRecord> mStages;
    std::mutex mMutex;  // guards mCurrent, mBegin and mQuit against the progress thread
    std::condition_variable mWake;
    bool mQuit = false;
    bool mShown = false;
    std::thread mProgress;
};

/// @brief The stages as a table: wall s, CPU s, CPU / wall, items, items per second, peak RSS;
/// last a total row.
std::string profileTable(const StageTimer& timer);

/// @brief The same as JSON: {"stages": [...], "total_wall_s", "total_cpu_s", "peak_rss_mb"}.
nlohmann::json profileJson(const StageTimer& timer);

/// @brief True when stderr is a terminal and progress was not silenced.
bool progressWanted(bool quiet);

/// @brief Seconds since this process started (the kernel's start time, 10 ms resolution):
/// includes loading the shared libraries, which no stage sees.
double secondsSinceProcessStart();

/// @brief User + system CPU seconds of the process so far.
double processCpuSeconds();

/// @brief Peak resident memory of the process so far, MiB.
double peakRssMb();
/// @brief The process's resident memory now (MB); 0 where /proc is not there.
double rssMb();

}  // namespace vdbmesh::cli
