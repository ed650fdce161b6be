/// @file stage_timer.h
/// @brief Wall time per pipeline stage, with a live "stage..." line on a terminal.
#pragma once

#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace vdbmesh::cli {

class StageTimer
{
public:
    /// @param showProgress print each stage as it starts (on stderr, a terminal only).
    explicit StageTimer(bool showProgress);
    /// Ends the running stage (if any) and starts `name`.
    void start(const std::string& name);
    /// Ends the running stage.
    void stop();
    const std::vector<std::pair<std::string, double>>& seconds() const { return mSeconds; }
    double total() const;

private:
    bool mShow;
    std::string mCurrent;
    std::chrono::steady_clock::time_point mBegin;
    std::vector<std::pair<std::string, double>> mSeconds;
};

/// @brief True when stderr is a terminal and progress was not silenced.
bool progressWanted(bool quiet);

}  // namespace vdbmesh::cli
