#include "core/LoadProgress.h"

#include <unistd.h>

#include <cstdio>

namespace unbolt {

LoadProgress::LoadProgress(bool enabled, double delaySeconds)
    : enabled_(enabled), start_(std::chrono::steady_clock::now()), delay_(delaySeconds) {
    if (enabled_) thread_ = std::thread([this] { run(); });
}

LoadProgress::~LoadProgress() {
    if (!enabled_) return;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
    if (printed_) {
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        std::fprintf(stderr, "%sloaded in %.1f s\n", ::isatty(2) ? "\r\033[K" : "", s);
    }
}

void LoadProgress::stage(const std::string& name, std::size_t triangles) {
    if (!enabled_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    stage_ = name;
    triangles_ = triangles;
    ++version_;
}

void LoadProgress::run() {
    const bool tty = ::isatty(2) == 1;
    std::unique_lock<std::mutex> lock(mutex_);
    if (wake_.wait_for(lock, delay_, [this] { return stop_; })) return;
    int shown = -1;
    while (!stop_) {
        if (tty || version_ != shown) {
            const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
            std::fprintf(stderr, "%sloading: %s (%zu triangles), %.1f s%s", tty ? "\r\033[K" : "", stage_.c_str(),
                         triangles_, s, tty ? "" : "\n");
            std::fflush(stderr);
            shown = version_;
            printed_ = true;
        }
        wake_.wait_for(lock, std::chrono::milliseconds(500), [this] { return stop_; });
    }
}

}  // namespace unbolt
