#include "tools/unbolt/BenchRuns.h"

#include <signal.h>
#include <sys/ioctl.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "core/AtomicFile.h"

namespace unbolt::cli::bench {

namespace {

volatile sig_atomic_t gInterrupted = 0;
void onSignal(int) { gInterrupted = 1; }

std::string duration(double s) {
    char buf[64];
    if (!std::isfinite(s) || s < 0) return "?";
    const long t = static_cast<long>(std::lround(s));
    if (t >= 3600)
        std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t / 60) % 60);
    else if (t >= 60)
        std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
    else
        std::snprintf(buf, sizeof buf, "%lds", t);
    return buf;
}


Child launch(const std::string& exe, const RunKey& key, const BenchScenario& source, const BenchGrid& grid,
             const fs::path& outDir) {
    Child c;
    c.key = key;
    c.seed = runSeed(key);
    c.dir = outDir / "runs" / key.cell() / key.planner / std::to_string(key.run);
    fs::create_directories(c.dir);
    fs::remove(c.dir / "result.json");
    char limit[64];
    std::snprintf(limit, sizeof limit, "%.17g", grid.problems.timeLimit(key.cell(), grid.timeLimit));
    std::vector<std::string> argv = {exe, "plan"};
    if (!source.assembly.empty()) {
        argv.insert(argv.end(), {isProblemFile(source.assembly) ? "--problem" : "--assembly", source.assembly.string()});
    } else {
        argv.insert(argv.end(), {"--scenario", key.scenario});
        if (key.clearance > 0.0) {
            char c17[64];
            std::snprintf(c17, sizeof c17, "%.17g", key.clearance);
            argv.insert(argv.end(), {"--clearance", c17});
        }
    }
    argv.insert(argv.end(), {"--planner", key.planner, "--time-limit", limit, "--seed", std::to_string(c.seed), "--out",
                             c.dir.string()});
    if (grid.maxChecks > 0) argv.insert(argv.end(), {"--max-checks", std::to_string(grid.maxChecks)});
    for (const auto& [name, value] : grid.params) argv.insert(argv.end(), {"--param", name + "=" + value});
    const std::string log = (c.dir / "plan.log").string();
    std::vector<char*> cargv;
    for (auto& a : argv) cargv.push_back(a.data());
    cargv.push_back(nullptr);
    const pid_t parent = ::getpid();
    c.started = std::chrono::steady_clock::now();
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
    if (pid == 0) {
        // Child: its own process group (a terminal's Ctrl-C reaches only the bench, which stops the runs
        // itself), killed if the bench dies, output to the run's plan.log.
        ::setpgid(0, 0);
        ::prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (::getppid() != parent) ::_exit(127);
        signal(SIGINT, SIG_DFL);
        signal(SIGTERM, SIG_DFL);
        const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd >= 0) {
            ::dup2(fd, 1);
            ::dup2(fd, 2);
            ::close(fd);
        }
        ::execv(cargv[0], cargv.data());
        ::_exit(127);
    }
    c.pid = pid;
    return c;
}

std::string lastLine(const fs::path& file) {
    std::ifstream in(file);
    std::string line, last;
    while (std::getline(in, line))
        if (!line.empty()) last = line;
    return last;
}

RunRow collect(const Child& c, int status, const rusage& usage) {
    RunRow r;
    r.key = c.key;
    r.seed = c.seed;
    r.wallS = std::chrono::duration<double>(std::chrono::steady_clock::now() - c.started).count();
    r.maxRssKb = usage.ru_maxrss;
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    r.timeS = r.wallS;
    if (WIFSIGNALED(status)) {
        r.status = c.killedByWatchdog ? "crash: killed after exceeding the time limit"
                                      : std::string("crash: ") + strsignal(WTERMSIG(status));
        return r;
    }
    if (r.exitCode == 0 || r.exitCode == 1) {
        try {
            std::ifstream in(c.dir / "result.json");
            const auto j = nlohmann::json::parse(in);
            r.solved = j.at("solved").get<bool>();
            r.status = j.at("status").get<std::string>();
            r.timeS = j.at("time_s").get<double>();
            r.iterations = j.value("iterations", 0LL);
            r.collisionChecks = j.value("collision_checks", 0LL);
            r.pathLength = j.value("raw_path_length", j.value("path_length", 0.0));
            if (j.contains("simplification") && j["simplification"].contains("time_s")) {
                r.simplificationTimeS = j["simplification"]["time_s"].get<double>();
                r.simplifiedLength = j.value("path_length", 0.0);  // the final path: simplified, or raw if kept
            }
            r.pathValid = j.contains("path_check") && j["path_check"].value("valid", false) &&
                          j["path_check"].value("ends_in_goal", false);
            return r;
        } catch (const std::exception& e) {
            r.status = std::string("crash: unreadable result.json: ") + e.what();
            r.solved = false;
            r.timeS = r.wallS;
            return r;
        }
    }
    r.status = "crash: exit " + std::to_string(r.exitCode) + ": " + lastLine(c.dir / "plan.log");
    return r;
}

}  // namespace

std::string RunPool::progressLine() const {
    const double seconds = elapsed();
    const std::size_t left = todo_.size() - finished_;
    double eta = finished_ ? seconds / static_cast<double>(finished_) * static_cast<double>(left)
                           : static_cast<double>(left) * (grid_.timeLimit + 1.0) / jobs_;
    std::string rates;
    for (const auto& p : grid_.planners) {
        const auto it = success_.find(p);
        if (it == success_.end() || it->second.second == 0) continue;
        char b[96];
        std::snprintf(b, sizeof b, " %s %d/%d", p.c_str(), it->second.first, it->second.second);
        rates += b;
    }
    char head[160];
    std::snprintf(head, sizeof head, "[%zu/%zu] %3.0f%% elapsed %s ETA %s | solved:", already_ + finished_, total_,
                  100.0 * static_cast<double>(already_ + finished_) / std::max<std::size_t>(1, total_),
                  duration(seconds).c_str(), duration(eta).c_str());
    std::string line = std::string(head) + rates;
    // On a terminal the line is redrawn in place: it must not wrap.
    winsize ws{};
    if (tty_ && ::ioctl(2, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 10 && line.size() >= ws.ws_col)
        line = line.substr(0, ws.ws_col - 4) + "...";
    return line;
}

void RunPool::finish(const Child& c, int status, const rusage& usage) {
    const RunRow row = collect(c, status, usage);
    appendLineDurable(out_ / "runs.csv", toCsvLine(row));
    ++finished_;
    wallSum_ += row.wallS;
    count(row);
    char line[512];
    std::snprintf(line, sizeof line, "%-14s %-14s run %-3d %-10s %8.3f s  %s", row.key.cell().c_str(),
                  row.key.planner.c_str(), row.key.run, row.solved ? "solved" : "not solved", row.timeS,
                  row.status.c_str());
    if (tty_)
        std::fprintf(stderr, "\r\033[K%s\n%s", line, progressLine().c_str());
    else
        std::fprintf(stderr, "%s  %s\n", progressLine().c_str(), line);
    lastDraw_ = std::chrono::steady_clock::now();
}

/// A run that overstays its limit by far is a crash, not a hang of the bench.
void RunPool::watchdog() {
    const auto now = std::chrono::steady_clock::now();
    for (auto& c : running_)
        if (!c.killedByWatchdog && std::chrono::duration<double>(now - c.started).count() > runWallBound(grid_.timeLimit)) {
            c.killedByWatchdog = true;
            ::kill(c.pid, SIGKILL);
        }
    if (tty_ && now - lastDraw_ > std::chrono::milliseconds(1000)) {
        std::fprintf(stderr, "\r\033[K%s", progressLine().c_str());
        lastDraw_ = now;
    }
}

/// Stops the runs still going: at once after an error, given a second to end after an interrupt.
void RunPool::stopAll(bool interrupted) {
    for (const auto& c : running_) ::kill(c.pid, interrupted ? SIGTERM : SIGKILL);
    for (const auto& c : running_) {
        for (int i = 0; interrupted && i < 50 && ::waitpid(c.pid, nullptr, WNOHANG) == 0; ++i)
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        ::kill(c.pid, SIGKILL);
        ::waitpid(c.pid, nullptr, 0);
    }
    running_.clear();
}

int RunPool::run() {
    struct sigaction sa {};
    sa.sa_handler = onSignal;
    sigemptyset(&sa.sa_mask);
    struct sigaction oldInt {}, oldTerm {}, oldHup {};
    sigaction(SIGINT, &sa, &oldInt);
    sigaction(SIGTERM, &sa, &oldTerm);
    sigaction(SIGHUP, &sa, &oldHup);
    gInterrupted = 0;
    const std::string exe = selfExe();
    try {
        while ((next_ < todo_.size() || !running_.empty()) && !gInterrupted) {
            while (next_ < todo_.size() && static_cast<int>(running_.size()) < jobs_ && !gInterrupted) {
                const RunKey& key = todo_[next_++];
                running_.push_back(launch(exe, key, sources_.at(key.cell()), grid_, out_));
            }
            int status = 0;
            rusage usage{};
            const pid_t pid = ::wait4(-1, &status, WNOHANG, &usage);
            const auto it = std::find_if(running_.begin(), running_.end(), [&](const Child& c) { return c.pid == pid; });
            if (pid > 0 && it != running_.end()) {
                const Child c = *it;
                running_.erase(it);
                // A run stopped by the interruption is not a result: it runs again on resume.
                if (gInterrupted && !WIFEXITED(status)) break;
                finish(c, status, usage);
                continue;
            }
            if (pid > 0) continue;
            watchdog();
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
    } catch (...) {
        stopAll(false);
        throw;
    }
    const int code = gInterrupted ? 130 : 0;
    if (gInterrupted) stopAll(true);
    sigaction(SIGINT, &oldInt, nullptr);
    sigaction(SIGTERM, &oldTerm, nullptr);
    sigaction(SIGHUP, &oldHup, nullptr);
    if (tty_) std::fprintf(stderr, "\r\033[K%s\n", progressLine().c_str());
    return code;
}

}  // namespace unbolt::cli::bench
