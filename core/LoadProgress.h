#pragma once
// A progress line on stderr for long loads: the current stage and its triangle count, shown only once a
// load has taken longer than a delay (2 s), so quick loads stay quiet.
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

namespace unbolt {

class LoadProgress {
public:
    /// `enabled` false: does nothing. Otherwise a thread prints the current stage after `delaySeconds`
    /// (on a terminal one line rewritten twice a second; otherwise one line per stage).
    explicit LoadProgress(bool enabled, double delaySeconds = 2.0);
    ~LoadProgress();
    LoadProgress(const LoadProgress&) = delete;
    LoadProgress& operator=(const LoadProgress&) = delete;

    /// The stage now running, e.g. ("pieces 1.obj", 100608).
    void stage(const std::string& name, std::size_t triangles);

private:
    void run();

    bool enabled_;
    std::chrono::steady_clock::time_point start_;
    std::chrono::duration<double> delay_;
    std::mutex mutex_;
    std::condition_variable wake_;
    bool stop_ = false;
    std::string stage_;
    std::size_t triangles_ = 0;
    int version_ = 0;
    bool printed_ = false;
    std::thread thread_;
};

}  // namespace unbolt
