// `unbolt bench --slurm`. Most of it against a stand-in sbatch/squeue that records what it was asked (the shards
// it submits, resubmission of only the incomplete ones, the checks), and one end-to-end test on a real
// single-node Slurm that the test starts itself: munged, slurmctld and slurmd on localhost with 2 CPUs, every
// file in a temporary folder. That one skips, saying why, where Slurm cannot be started (packages missing,
// daemons not up in 30 s); with UNBOLT_REQUIRE_SLURM=1 (set by .ci/run) it fails instead.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <pwd.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <initializer_list>
#include <map>
#include <memory>
#include <set>
#include <thread>

#include "tests/tools/CliTestUtil.h"

namespace fs = std::filesystem;
using namespace unbolt::test;

namespace {

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

void writeText(const fs::path& f, const std::string& text, mode_t mode = 0644) {
    std::ofstream(f) << text;
    ::chmod(f.c_str(), mode);
}

/// (scenario, planner, run, seed, solved) of every run in a runs.csv: what a bench's result is made of.
std::multiset<std::string> runSet(const fs::path& csv) {
    std::multiset<std::string> out;
    for (const auto& line : dataLines(csv)) {
        std::istringstream in(line);
        std::string field, key;
        for (int i = 0; i < 5 && std::getline(in, field, ','); ++i) key += (i ? "," : "") + field;
        out.insert(key);
    }
    return out;
}

struct Submission {
    std::string arrayJob, shards, mergeJob;
};

/// The characters of `chars` that follow the first `marker` in `text` ("" when there is no marker).
std::string after(const std::string& text, const std::string& marker, const std::string& chars) {
    const auto at = text.find(marker);
    if (at == std::string::npos) return {};
    const std::string rest = text.substr(at + marker.size());
    return rest.substr(0, rest.find_first_not_of(chars));
}

/// Parses what `unbolt bench --slurm` prints about the jobs it submitted.
Submission parseSubmission(const std::string& output) {
    Submission s;
    s.arrayJob = after(output, "array job ", "0123456789");
    if (!s.arrayJob.empty()) s.shards = after(output, "array job " + s.arrayJob + ": shards ", "0123456789,-");
    s.mergeJob = after(output, "merge job ", "0123456789");
    return s;
}

// ---- against a stand-in sbatch and squeue --------------------------------------------------------------------

// A tiny grid: one scenario, one physics planner that solves the socket in a fraction of a second.
const std::string kQuickGrid = "--scenarios socket --planners bfs --runs 4 --time-limit 30";

/// A folder with `sbatch` (appends its arguments to calls.txt, prints job ids 100, 101, ...) and `squeue`
/// (prints queued.txt).
fs::path fakeSlurm(const fs::path& dir) {
    fs::create_directories(dir);
    writeText(dir / "sbatch",
              "#!/bin/bash\n"
              "d=$(dirname \"$0\")\n"
              "n=$(cat \"$d/next\" 2>/dev/null || echo 100)\n"
              "echo $((n + 1)) > \"$d/next\"\n"
              "echo \"$*\" >> \"$d/calls.txt\"\n"
              "echo \"$n;testcluster\"\n",
              0755);
    writeText(dir / "squeue", "#!/bin/bash\ncat \"$(dirname \"$0\")/queued.txt\" 2>/dev/null\nexit 0\n", 0755);
    return dir;
}

std::vector<std::string> calls(const fs::path& fake) {
    std::vector<std::string> out;
    std::istringstream in(readText(fake / "calls.txt"));
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
}

CliRun withPath(const fs::path& bin, const std::string& args) {
    return runShell("PATH=" + q(bin) + ":/usr/bin:/bin " + unboltBinary() + " " + args);
}

TEST(SlurmBench, SubmitsAnArrayOfTheIncompleteShardsAndAMergeAfterIt) {
    const fs::path dir = tempDir("slurm-fake"), out = dir / "sweep", fake = fakeSlurm(dir / "bin");
    const std::string submit = "bench " + kQuickGrid + " --out " + q(out) + " --slurm --shards 4 --cpus-per-task 1";
    const std::string merge = "bench " + kQuickGrid + " --out " + q(out) + " --slurm --shards 4 --merge";
    // Runs shards here, into their folders, as their array tasks would.
    const auto runShards = [&](std::initializer_list<const char*> shards) {
        for (const char* i : shards) {
            const CliRun run = runUnbolt("bench " + kQuickGrid + " --shard " + i + "/4 --out " + q(out / "shards" / i));
            ASSERT_EQ(run.code, 0) << run.output;
        }
    };

    // A dry run writes the scripts and submits nothing.
    const CliRun dry = withPath(fake, submit + " --dry-run");
    ASSERT_EQ(dry.code, 0) << dry.output;
    EXPECT_NE(dry.output.find("--array=1-4"), std::string::npos) << dry.output;
    EXPECT_FALSE(fs::exists(fake / "calls.txt"));
    const std::string script = readText(out / "slurm" / "shard.sbatch");
    EXPECT_NE(script.find("#SBATCH --cpus-per-task=1"), std::string::npos) << script;
    EXPECT_NE(script.find("--shard \"$shard/4\""), std::string::npos) << script;
    EXPECT_NE(script.find("--jobs 1"), std::string::npos) << script;
    // 1 run per shard, 1 at a time: one watchdog bound (1.5 x 30 + 60 s) + 5 min, rounded up to 7 minutes.
    EXPECT_NE(script.find("#SBATCH --time=00:07:00"), std::string::npos) << script;

    // First submission: every shard, then the merge after the array (afterany: it reports failed shards).
    CliRun r = withPath(fake, submit);
    ASSERT_EQ(r.code, 0) << r.output;
    auto c = calls(fake);
    ASSERT_EQ(c.size(), 2u) << r.output;
    EXPECT_NE(c[0].find("--array=1-4"), std::string::npos) << c[0];
    EXPECT_NE(c[0].find("shard.sbatch"), std::string::npos) << c[0];
    EXPECT_NE(c[1].find("--dependency=afterany:100"), std::string::npos) << c[1];
    EXPECT_NE(c[1].find("merge.sbatch"), std::string::npos) << c[1];
    EXPECT_EQ(parseSubmission(r.output).mergeJob, "101") << r.output;

    // While a task of the sweep is queued, a resubmission would run its shard twice: refused.
    writeText(fake / "queued.txt", "100_3\n");
    r = withPath(fake, submit);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("still queued"), std::string::npos) << r.output;
    EXPECT_EQ(calls(fake).size(), 2u);
    fs::remove(fake / "queued.txt");

    // Shards 2 and 4 ran: only 1 and 3 are submitted again.
    runShards({"2", "4"});
    r = withPath(fake, submit);
    ASSERT_EQ(r.code, 0) << r.output;
    c = calls(fake);
    ASSERT_EQ(c.size(), 4u) << r.output;
    EXPECT_NE(c[2].find("--array=1,3 "), std::string::npos) << c[2];
    EXPECT_NE(c[3].find("--dependency=afterany:102"), std::string::npos) << c[3];

    // The merge of an incomplete sweep names the missing shards and writes nothing.
    r = withPath(fake, merge);
    EXPECT_EQ(r.code, 1) << r.output;
    EXPECT_NE(r.output.find("1 (0/1 runs), 3 (0/1 runs)"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out / "runs.csv"));

    // Another grid against the same folder would mix two sweeps.
    r = withPath(fake, "bench --scenarios socket --planners bfs --runs 4 --time-limit 20 --out " + q(out) +
                           " --slurm --shards 4");
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("--time-limit"), std::string::npos) << r.output;
    r = withPath(fake, "bench " + kQuickGrid + " --out " + q(out) + " --slurm --shards 2");
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("--shards"), std::string::npos) << r.output;

    // Every shard complete: only the merge is submitted, with no dependency; merging gives the full grid.
    runShards({"1", "3"});
    r = withPath(fake, submit);
    ASSERT_EQ(r.code, 0) << r.output;
    c = calls(fake);
    ASSERT_EQ(c.size(), 5u) << r.output;
    EXPECT_EQ(c[4].find("--array"), std::string::npos) << c[4];
    EXPECT_EQ(c[4].find("--dependency"), std::string::npos) << c[4];
    r = withPath(fake, merge);
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_EQ(runSet(out / "runs.csv").size(), 4u);
    EXPECT_NE(r.output.find("complete"), std::string::npos) << r.output;
    fs::remove_all(dir);
}

TEST(SlurmBench, DefaultsFitThePapersProtocol) {
    const fs::path out = tempDir("slurm-paper");
    // The paper's eight scenarios (`all` also holds the four bent passages).
    const CliRun r = runUnbolt("bench --scenarios socket,eye-bolt,u-bolt,motor-flange,gear-reducer,t-bolt,ring-bolt,"
                               "cross-pin --planners mabrrt,rrt-bridge,rrt-gaussian,rrt-obstacle,"
                               "matevec-trrt,bk-rrt,bfs --runs 10 --time-limit 100 --out " + q(out) +
                               " --slurm --dry-run");
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("560 runs"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("--array=1-70 "), std::string::npos) << r.output;
    const std::string script = readText(out / "slurm" / "shard.sbatch");
    // 8 runs per shard, 2 at a time: 4 x (1.5 x 100 + 60 s) + 5 min = 19 min.
    EXPECT_NE(script.find("#SBATCH --time=00:19:00"), std::string::npos) << script;
    EXPECT_NE(script.find("#SBATCH --cpus-per-task=2"), std::string::npos) << script;
    EXPECT_NE(script.find("--jobs 2"), std::string::npos) << script;
    EXPECT_EQ(script.find("--partition"), std::string::npos) << script;

    // Given options go into both scripts (and the sbatch command lines).
    const CliRun given = runUnbolt("bench " + kQuickGrid + " --out " + q(out) + " --slurm --dry-run --slurm-time "
                                   "1-12:00:00 --partition long --sbatch-args='--account=lab --qos=short'");
    ASSERT_EQ(given.code, 0) << given.output;
    EXPECT_NE(given.output.find("--account=lab --qos=short"), std::string::npos) << given.output;
    for (const char* file : {"shard.sbatch", "merge.sbatch"}) {
        const std::string text = readText(out / "slurm" / file);
        EXPECT_NE(text.find("#SBATCH --partition=long"), std::string::npos) << text;
    }
    EXPECT_NE(readText(out / "slurm" / "shard.sbatch").find("#SBATCH --time=1-12:00:00"), std::string::npos);
    fs::remove_all(out);
}

TEST(SlurmBench, WithoutSbatchOnPathExitsTwoSayingWhatToInstall) {
    const fs::path out = tempDir("slurm-nosbatch");
    const CliRun r = runShell("PATH=/nonexistent " + unboltBinary() + " bench " + kQuickGrid + " --out " + q(out) +
                              " --slurm");
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("sbatch not found on PATH"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("slurm-client"), std::string::npos) << r.output;
    fs::remove_all(out);
}

TEST(SlurmBench, BadArgumentsExitTwoNamingTheArgument) {
    const fs::path out = tempDir("slurm-bad");
    const std::string base = "bench " + kQuickGrid + " --out " + q(out);
    const std::vector<std::pair<std::string, std::string>> cases = {
        {base + " --partition debug", "--partition"},  // a Slurm option without --slurm
        {base + " --merge", "--merge"},
        {base + " --slurm --jobs 2", "--jobs"},
        {base + " --slurm --shard 1/2", "--shard"},
        {base + " --slurm --shards 0", "--shards"},
        {base + " --slurm --shards 5", "--shards"},  // more shards than runs
        {base + " --slurm --cpus-per-task 0", "--cpus-per-task"},
        {base + " --slurm --slurm-time soon", "--slurm-time"},
        {base + " --slurm --slurm-time 1:2:3:4", "--slurm-time"},
        {base + " --slurm --slurm-time 1-", "--slurm-time"},
        {base + " --slurm --sbatch-args account=lab", "account=lab"},
        {base + " --slurm --partition 'a b'", "--partition"},
        {"bench " + kQuickGrid + " --out '" + out.string() + " x' --slurm --dry-run", "--out"},
    };
    for (const auto& [args, mention] : cases) {
        const CliRun r = runUnbolt(args);
        EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
        EXPECT_NE(r.output.find(mention), std::string::npos) << args << "\n" << r.output;
    }
    const CliRun help = runUnbolt("bench --help");
    EXPECT_EQ(help.code, 0);
    for (const char* option : {"--slurm", "--shards", "--cpus-per-task", "--slurm-time", "--partition", "--merge"})
        EXPECT_NE(help.output.find(option), std::string::npos) << option;
    fs::remove_all(out);
}

// ---- on a real single-node Slurm --------------------------------------------------------------------------

std::string userName() {
    const passwd* pw = ::getpwuid(::getuid());
    return pw ? pw->pw_name : "root";
}

bool slurmRequired() {
    const char* v = std::getenv("UNBOLT_REQUIRE_SLURM");
    return v && std::string(v) == "1";
}

std::string findProgram(const std::string& name) {
    const char* path = std::getenv("PATH");
    std::istringstream in(std::string(path ? path : "") + ":/usr/sbin:/sbin:/usr/bin");
    for (std::string dir; std::getline(in, dir, ':');)
        if (!dir.empty() && ::access((fs::path(dir) / name).c_str(), X_OK) == 0) return (fs::path(dir) / name).string();
    return {};
}

int freePort() {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof a;
    int port = 0;
    if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
        ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) == 0)
        port = ntohs(a.sin_port);
    ::close(fd);
    return port;
}

/// munged, slurmctld and slurmd as children of the test (killed with it: PR_SET_PDEATHSIG), files in `dir`.
class LocalSlurm {
public:
    explicit LocalSlurm(fs::path dir) : dir_(std::move(dir)) {}
    ~LocalSlurm() { stop(); }

    /// Empty when the node is up and idle, else why not.
    std::string start() {
        for (const char* p : {"munged", "slurmctld", "slurmd", "sbatch", "squeue", "sinfo", "scontrol", "scancel"})
            if (findProgram(p).empty())
                return std::string(p) + " not found (Debian: apt-get install slurmctld slurmd slurm-client munge)";
        fs::create_directories(dir_ / "state");
        fs::create_directories(dir_ / "spool");
        ::chmod(dir_.c_str(), 0755);
        // munge: its own key, socket, pid, log and seed files (--force: as root, and in /tmp).
        std::string key;
        std::ifstream random("/dev/urandom", std::ios::binary);
        key.resize(1024);
        random.read(key.data(), static_cast<std::streamsize>(key.size()));
        writeText(dir_ / "munge.key", key, 0400);
        const std::string sock = (dir_ / "munge.sock").string();
        spawn("munged", {findProgram("munged"), "-F", "--force", "--key-file=" + (dir_ / "munge.key").string(),
                         "--socket=" + sock, "--pid-file=" + (dir_ / "munged.pid").string(),
                         "--log-file=" + (dir_ / "munged.log").string(),
                         "--seed-file=" + (dir_ / "munged.seed").string()});
        if (!waitFor([&] { return fs::exists(sock); }, 10)) return "munged did not create its socket in 10 s";

        const std::string user = userName(), d = dir_.string();
        writeText(dir_ / "slurm.conf",
                  "ClusterName=unbolttest\n"
                  "SlurmctldHost=localhost(127.0.0.1)\n"
                  "SlurmctldPort=" + std::to_string(freePort()) + "\n"
                  "SlurmdPort=" + std::to_string(freePort()) + "\n"
                  "SlurmUser=" + user + "\nSlurmdUser=" + user + "\n"
                  "AuthType=auth/munge\nCredType=cred/munge\nAuthInfo=socket=" + sock + "\n"
                  "StateSaveLocation=" + d + "/state\nSlurmdSpoolDir=" + d + "/spool\n"
                  "SlurmctldPidFile=" + d + "/slurmctld.pid\nSlurmdPidFile=" + d + "/slurmd.pid\n"
                  "SlurmctldLogFile=" + d + "/slurmctld.log\nSlurmdLogFile=" + d + "/slurmd.log\n"
                  // No systemd and no cgroups in a container: plain process tracking, no task binding.
                  "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\n"
                  "JobAcctGatherType=jobacct_gather/none\nAccountingStorageType=accounting_storage/none\n"
                  "JobCompType=jobcomp/none\nMpiDefault=none\nMailProg=/bin/true\n"
                  "SchedulerType=sched/backfill\nSelectType=select/cons_tres\nSelectTypeParameters=CR_CPU\n"
                  "ReturnToService=2\nMinJobAge=600\nSlurmdTimeout=60\n"
                  "NodeName=unbolt-node NodeHostname=localhost NodeAddr=127.0.0.1 CPUs=2 RealMemory=2000 "
                  "State=UNKNOWN\n"
                  "PartitionName=debug Nodes=unbolt-node Default=YES MaxTime=INFINITE State=UP\n");
        ::setenv("SLURM_CONF", (dir_ / "slurm.conf").c_str(), 1);
        spawn("slurmctld", {findProgram("slurmctld"), "-D", "-f", (dir_ / "slurm.conf").string()});
        spawn("slurmd", {findProgram("slurmd"), "-D", "-N", "unbolt-node", "-f", (dir_ / "slurm.conf").string()});
        std::string died;
        const bool idle = waitFor(
            [&] {
                for (auto& d : daemons_)
                    if (!d.reaped && ::waitpid(d.pid, nullptr, WNOHANG) == d.pid) {
                        d.reaped = true;
                        died = d.name;
                    }
                return !died.empty() || runShell("timeout 5 sinfo -h -N -o %T").output == "idle\n";
            },
            30);
        if (!died.empty() || !idle)
            return (died.empty() ? "the Slurm node did not come up idle in 30 s" : died + " exited") +
                   "; sinfo: " + runShell("timeout 5 sinfo -N").output + "\nslurmctld: " + tail("slurmctld.out") +
                   "\nslurmd: " + tail("slurmd.out");
        up_ = true;
        return {};
    }

    /// Cancels what is left of the jobs, then stops the daemons; always runs (destructor).
    void stop() {
        if (up_) {
            runShell("timeout 10 scancel --user=" + userName());
            waitFor(
                [] {
                    const CliRun r = runShell("timeout 5 squeue -h");
                    return r.code != 0 || r.output.empty();
                },
                20);
        }
        for (auto it = daemons_.rbegin(); it != daemons_.rend(); ++it) {
            if (it->reaped) continue;
            ::kill(it->pid, SIGTERM);
            if (!waitFor([&] { return ::waitpid(it->pid, nullptr, WNOHANG) == it->pid; }, 10)) {
                ::kill(it->pid, SIGKILL);
                ::waitpid(it->pid, nullptr, 0);
            }
        }
        daemons_.clear();
        up_ = false;
        ::unsetenv("SLURM_CONF");
    }

    /// Waits until the job leaves the queue; false after `seconds`.
    bool waitForJob(const std::string& id, int seconds) {
        return waitFor(
            [&] {
                const CliRun r = runShell("squeue -h -j " + id + " -o %T");
                return r.code != 0 || r.output.empty();
            },
            seconds);
    }

    /// COMPLETED, FAILED, ... (slurmctld keeps finished jobs for MinJobAge = 10 min).
    std::string jobState(const std::string& id) {
        const std::string s = runShell("scontrol -o show job " + id).output;
        const std::string state = after(s, "JobState=", "ABCDEFGHIJKLMNOPQRSTUVWXYZ_");
        return state.empty() ? s : state;
    }

    std::string tail(const std::string& file) {
        const std::string t = readText(dir_ / file);
        return t.size() > 3000 ? t.substr(t.size() - 3000) : t;
    }

private:
    template <class F>
    static bool waitFor(F done, int seconds) {
        const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
        while (std::chrono::steady_clock::now() < end) {
            if (done()) return true;
            std::this_thread::sleep_for(std::chrono::milliseconds(250));
        }
        return done();
    }

    void spawn(const std::string& name, std::vector<std::string> argv) {
        const std::string log = (dir_ / (name + ".out")).string();
        std::vector<char*> cargv;
        for (auto& a : argv) cargv.push_back(a.data());
        cargv.push_back(nullptr);
        const pid_t parent = ::getpid();
        const pid_t pid = ::fork();
        if (pid == 0) {
            ::prctl(PR_SET_PDEATHSIG, SIGTERM);
            if (::getppid() != parent) ::_exit(127);
            const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
            ::dup2(fd, 1);
            ::dup2(fd, 2);
            ::execv(cargv[0], cargv.data());
            ::_exit(127);
        }
        if (pid > 0) daemons_.push_back({pid, name, false});
    }

    fs::path dir_;
    struct Daemon {
        pid_t pid;
        std::string name;
        bool reaped;
    };
    std::vector<Daemon> daemons_;
    bool up_ = false;
};

class SlurmCluster : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = tempDir("slurm-cluster");
        slurm_ = std::make_unique<LocalSlurm>(dir_ / "slurm");
        const std::string why = slurm_->start();
        if (why.empty()) return;
        if (slurmRequired()) FAIL() << "UNBOLT_REQUIRE_SLURM=1 but Slurm could not be started: " << why;
        GTEST_SKIP() << "Slurm could not be started on this machine, test skipped: " << why;
    }
    void TearDown() override {
        slurm_.reset();  // stops the jobs and the daemons
        if (!HasFailure()) fs::remove_all(dir_);
    }

    /// Submits, waits for the merge job, checks how it ended; returns what was submitted.
    Submission sweep(const std::string& command, const std::string& mergeState = "COMPLETED") {
        const CliRun r = runUnbolt(command);
        EXPECT_EQ(r.code, 0) << r.output;
        const Submission s = parseSubmission(r.output);
        EXPECT_FALSE(s.mergeJob.empty()) << r.output;
        if (s.mergeJob.empty()) return s;
        EXPECT_TRUE(slurm_->waitForJob(s.mergeJob, 240)) << "the merge job is still queued after 240 s";
        EXPECT_EQ(slurm_->jobState(s.mergeJob), mergeState)
            << readText(dir_ / "sweep" / "slurm" / "logs" / ("merge-" + s.mergeJob + ".out"));
        return s;
    }

    fs::path dir_;
    std::unique_ptr<LocalSlurm> slurm_;
};

TEST_F(SlurmCluster, FourShardSweepEqualsALocalBenchAndResubmissionsRunOnlyTheFailedOrCutShards) {
    // Two scenarios x two planners x two runs; each of these runs is solved in at most about 1 s here (an
    // optimised build), far below the 30 s limit, so the solved flags do not depend on the machine's load or
    // on a sanitizer build.
    const std::string grid = "--scenarios socket,cross-pin --planners bfs,mabrrt --runs 2 --time-limit 30";
    const fs::path local = dir_ / "local", out = dir_ / "sweep";
    const CliRun ref = runUnbolt("bench " + grid + " --jobs 2 --out " + q(local));
    ASSERT_EQ(ref.code, 0) << ref.output;
    ASSERT_EQ(runSet(local / "runs.csv").size(), 8u);
    for (const auto& run : runSet(local / "runs.csv")) EXPECT_EQ(run.back(), '1') << "not solved: " << run;

    const std::string submit = "bench " + grid + " --out " + q(out) + " --slurm --shards 4 --cpus-per-task 1";
    const auto shardCsv = [&](int i) { return out / "shards" / std::to_string(i) / "runs.csv"; };
    const auto mergeLog = [&](const Submission& s) {
        return readText(out / "slurm" / "logs" / ("merge-" + s.mergeJob + ".out"));
    };

    // Shard 2's task fails (its --out is a file). The merge job runs anyway (afterany), fails, names shard 2
    // and writes no partial result.
    fs::create_directories(out / "shards");
    writeText(out / "shards" / "2", "not a folder\n");
    const Submission first = sweep(submit, "FAILED");
    EXPECT_EQ(first.shards, "1-4");
    EXPECT_NE(mergeLog(first).find("2 (0/2 runs)"), std::string::npos) << mergeLog(first);
    EXPECT_FALSE(fs::exists(out / "runs.csv"));
    for (int i : {1, 3, 4}) EXPECT_EQ(dataLines(shardCsv(i)).size(), 2u) << i;

    // The same command again submits shard 2 alone; the others are not run again; the merge equals the local
    // bench: the same runs, seeds and solved flags.
    fs::remove(out / "shards" / "2");
    std::map<int, std::string> kept;
    for (int i : {1, 3, 4}) kept[i] = readText(shardCsv(i));
    const Submission second = sweep(submit);
    EXPECT_EQ(second.shards, "2");
    EXPECT_NE(second.arrayJob, first.arrayJob);
    EXPECT_EQ(runSet(out / "runs.csv"), runSet(local / "runs.csv"));
    EXPECT_TRUE(fs::exists(out / "socket.log") && fs::exists(out / "cross-pin.log"));
    EXPECT_TRUE(fs::exists(out / "success.png")) << mergeLog(second);
    for (const auto& [i, text] : kept) EXPECT_EQ(readText(shardCsv(i)), text) << i;

    // Shard 3 lost its last run (runs.csv cut short): only shard 3 is resubmitted, and its bench runs only the
    // missing run (the first line stays as it was).
    const std::string shard3 = readText(shardCsv(3));
    const std::string firstRow = dataLines(shardCsv(3)).at(0);
    writeText(shardCsv(3), shard3.substr(0, shard3.find(firstRow) + firstRow.size() + 1) + "cross-pin,bfs,1,7");
    fs::remove(out / "runs.csv");
    const Submission third = sweep(submit);
    EXPECT_EQ(third.shards, "3");
    EXPECT_EQ(dataLines(shardCsv(3)).size(), 2u);
    EXPECT_EQ(dataLines(shardCsv(3)).at(0), firstRow);
    EXPECT_EQ(runSet(out / "runs.csv"), runSet(local / "runs.csv"));

    // Nothing missing: only the merge runs.
    const Submission fourth = sweep(submit);
    EXPECT_TRUE(fourth.arrayJob.empty());
    EXPECT_EQ(runSet(out / "runs.csv"), runSet(local / "runs.csv"));
    std::printf("Slurm: the 4-shard sweep ran on a real single-node Slurm (array jobs %s, %s, %s)\n",
                first.arrayJob.c_str(), second.arrayJob.c_str(), third.arrayJob.c_str());
}

}  // namespace
