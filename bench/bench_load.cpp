// Load-time scaling on CAD-sized meshes: a small executable, not Google Benchmark, because each
// case runs in its own child process so that getrusage's peak memory is that case's alone.
//
// For each shape and size it writes an assembly folder (0.obj a probe, 1.obj the big part) and, in a fresh
// child process, loads it cold (no cache), then again (warm: served from <folder>/.unbolt-cache), builds the
// problem (collision structures) and the triangle verdict's structures, and times collision queries:
//   pipe   a 48-gon rod (circumradius 4) in a pipe (bore apothem 4.1, outside 8, 200 long), closed and
//          non-convex, its walls cut into rings of slivers the way CAD exporters do;
//   gear   a 24-tooth spur gear (root 20, tip 24, 10 thick), closed and non-convex, a box in a tooth gap;
//   shell  an open tube (radius 4.1, 200 long, no caps) around the same rod;
//   soup   a large moving part: an open tube (apothem 4.0, 60 long, no caps: one surface piece per triangle, as an
//          exported STL soup gives) of the given size inside the pipe of 10,000 triangles.
// Columns: triangles of the big part, cold and warm load (s, loadAssembly), problem build (s: makeProblem),
// triangle-verdict build (s), peak resident memory of the child (MB, getrusage ru_maxrss), pieces of the big
// part (moving: of the moving part), mean CollisionChecker::isValid time (us, thread CPU time) over seeded poses within the clearance and beyond (all, the
// valid ones, the invalid ones, the valid fraction) and mean TriangleChecker::penetrationDepth time (us).
//
// Run: build/bench/bench_load [--sizes 1000,10000,100000,300000] [--shapes pipe,gear,shell,soup] [--queries 2000]
//      [--dir /tmp/unbolt-bench-load]
//      build/bench/bench_load --assembly FOLDER [--queries 2000]   (query times on a user's assembly folder; the
//      triangles and pieces columns are of the first fixed part)
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/AssemblyFolder.h"
#include "core/CollisionChecker.h"
#include "core/MeshIO.h"
#include "core/MeshShapes.h"
#include "core/Problem.h"
#include "core/TriangleChecker.h"

using namespace unbolt;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// This thread's CPU time (s): the query times, so that other processes on a shared machine do not count.
double cpuNow() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// Segments of a cylinder of about `triangles` triangles: finer circles for bigger meshes, as CAD does.
int segmentsFor(long triangles) { return triangles < 5000 ? 48 : triangles < 50000 ? 96 : triangles < 200000 ? 192 : 384; }

struct Case {
    Mesh probe, part;
    double queryRadius;  ///< poses are drawn this far (sideways) from the start
    double queryAlong;   ///< and this far along z
};

Case makeCase(const std::string& shape, long n) {
    Case c;
    if (shape == "pipe") {
        const int seg = segmentsFor(n);
        const int rings = std::max(1, static_cast<int>(std::lround((static_cast<double>(n) / seg - 4) / 4)));
        c.part = pipeMesh(4.1, 8.0, 200.0, seg, rings);
        c.probe = prismMesh(4.0, 70.0, 130.0, 48);
        c.queryRadius = 0.15;
        c.queryAlong = 60.0;
    } else if (shape == "gear") {
        const int teeth = 24;
        const int arc = std::max(1, static_cast<int>(std::lround(std::sqrt(static_cast<double>(n)) / 12)));
        const int rings = std::max(1, static_cast<int>(std::lround(static_cast<double>(n) / (96.0 * arc) / 2 - 1)));
        c.part = gearMesh(20.0, 24.0, 10.0, teeth, arc, rings);
        // A box in the gap centred at 0.2 of the first pitch: radial 20.2..23, tangential +-0.7, z -5..15.
        Mesh box = boxMesh(Eigen::Vector3d(20.2, -0.7, -5.0), Eigen::Vector3d(23.0, 0.7, 15.0));
        const Eigen::Matrix3d rot = Eigen::AngleAxisd(0.2 * 2 * M_PI / teeth, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        for (auto& v : box.vertices) v = rot * v;
        c.probe = box;
        c.queryRadius = 0.3;
        c.queryAlong = 4.0;
    } else if (shape == "shell") {
        const int seg = segmentsFor(n);
        const int rings = std::max(1, static_cast<int>(std::lround(static_cast<double>(n) / (2.0 * seg))));
        c.part = openTubeMesh(4.1, 200.0, seg, rings);
        c.probe = prismMesh(4.0, 70.0, 130.0, 48);
        c.queryRadius = 0.15;
        c.queryAlong = 60.0;
    } else if (shape == "soup") {
        c.part = pipeMesh(4.1, 8.0, 200.0, segmentsFor(10000), 25);
        const int seg = segmentsFor(n);
        const int rings = std::max(1, static_cast<int>(std::lround(static_cast<double>(n) / (2.0 * seg))));
        c.probe = openTubeMesh(4.0, 60.0, seg, rings);
        for (auto& v : c.probe.vertices) v.z() += 70.0;
        c.queryRadius = 0.15;
        c.queryAlong = 60.0;
    } else {
        throw std::runtime_error("unknown shape " + shape + " (pipe, gear, shell, soup)");
    }
    return c;
}

struct Row {
    long triangles = 0;
    double cold = 0, warm = 0, problem = 0, verdict = 0, queryUs = 0, triangleUs = 0;
    double validUs = 0, invalidUs = 0, validFraction = 0;
    std::size_t pieces = 0, movingPieces = 0;
};

/// Runs in the child: everything but the memory figure.
Row measure(const fs::path& dir) {
    Row row;
    LoadOptions options;
    fs::remove_all(dir / ".unbolt-cache");
    auto t0 = Clock::now();
    auto scene = loadAssembly(dir, options);
    row.cold = since(t0);
    t0 = Clock::now();
    auto again = loadAssembly(dir, options);
    row.warm = since(t0);
    row.triangles = static_cast<long>(scene->parts[1].mesh.triangles.size());
    row.pieces = scene->parts[1].pieces.size();
    row.movingPieces = scene->parts[0].pieces.size();
    if (again->parts[1].pieces.size() != row.pieces) throw std::runtime_error("the cache changed the pieces");
    t0 = Clock::now();
    const ExtractionProblem problem = makeProblem(scene);
    row.problem = since(t0);
    t0 = Clock::now();
    const TriangleChecker triangles(scene, problem.tolerance);
    row.verdict = since(t0);
    return row;
}

void queryTimes(const fs::path& dir, const Case& c, int queries, Row& row) {
    LoadOptions options;
    auto scene = loadAssembly(dir, options);  // warm
    const ExtractionProblem problem = makeProblem(scene);
    const TriangleChecker triangles(scene, problem.tolerance);
    std::mt19937_64 rng(18);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<Pose> poses(static_cast<std::size_t>(queries));
    for (auto& p : poses) p.translation = {c.queryRadius * u(rng), c.queryRadius * u(rng), c.queryAlong * u(rng)};
    double validTime = 0, invalidTime = 0;
    std::size_t valid = 0;
    for (const auto& p : poses) {
        const double t0 = cpuNow();
        const bool ok = problem.checker->isValid(p);
        (ok ? validTime : invalidTime) += cpuNow() - t0;
        valid += ok;
    }
    row.queryUs = 1e6 * (validTime + invalidTime) / queries;
    row.validUs = valid > 0 ? 1e6 * validTime / static_cast<double>(valid) : 0.0;
    row.invalidUs = valid < poses.size() ? 1e6 * invalidTime / static_cast<double>(poses.size() - valid) : 0.0;
    row.validFraction = static_cast<double>(valid) / static_cast<double>(poses.size());
    const int tq = std::max(1, queries / 10);
    const double t0 = cpuNow();
    double sink = 0;
    for (int i = 0; i < tq; ++i) sink += triangles.penetrationDepth(poses[static_cast<std::size_t>(i)]);
    row.triangleUs = 1e6 * (cpuNow() - t0) / tq;
    if (sink < 0 || valid > poses.size()) std::printf("?");
}

std::vector<std::string> split(const std::string& s) {
    std::vector<std::string> out;
    std::stringstream in(s);
    for (std::string item; std::getline(in, item, ',');)
        if (!item.empty()) out.push_back(item);
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    std::string sizes = "1000,10000,100000,300000", shapes = "pipe,gear,shell";  // soup on request
    int queries = 2000;
    fs::path root = fs::temp_directory_path() / "unbolt-bench-load", assembly;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "bench_load: %s needs a value\n", a.c_str());
                std::exit(2);
            }
            return argv[++i];
        };
        if (a == "--sizes") sizes = value();
        else if (a == "--shapes") shapes = value();
        else if (a == "--queries") queries = std::stoi(value());
        else if (a == "--dir") root = value();
        else if (a == "--assembly") assembly = value();
        else {
            std::printf("usage: bench_load [--sizes 1000,10000,100000,300000] [--shapes pipe,gear,shell,soup] "
                        "[--queries 2000] [--dir DIR] [--assembly FOLDER]\n");
            return a == "--help" ? 0 : 2;
        }
    }
    std::printf("%-6s %9s %8s %8s %9s %9s %8s %8s %8s %9s %9s %10s %6s %9s\n", "shape", "triangles", "cold_s", "warm_s",
                "problem_s", "verdict_s", "peak_MB", "pieces", "moving", "query_us", "valid_us", "invalid_us", "valid", "tri_us");
    std::fflush(stdout);  // (not again from each forked child)
    if (!assembly.empty()) {
        // A user's assembly folder (loaded, cached as usual): the query times only, poses within 2e-3 L of the start.
        auto scene = loadAssembly(assembly);
        Case c;
        c.queryRadius = c.queryAlong = 2e-3 * scene->scale();
        Row row;
        row.triangles = static_cast<long>(scene->parts[1].mesh.triangles.size());
        row.pieces = scene->parts[1].pieces.size();
        row.movingPieces = scene->parts[0].pieces.size();
        queryTimes(assembly, c, queries, row);
        std::printf("%-6s %9ld %8s %8s %9s %9s %8s %8zu %8zu %9.2f %9.2f %10.2f %6.2f %9.2f\n", "folder", row.triangles, "-",
                    "-", "-", "-", "-", row.pieces, row.movingPieces, row.queryUs, row.validUs, row.invalidUs,
                    row.validFraction, row.triangleUs);
        return 0;
    }
    for (const auto& shape : split(shapes))
        for (const auto& size : split(sizes)) {
            const Case c = makeCase(shape, std::stol(size));
            const fs::path dir = root / (shape + "-" + size);
            fs::remove_all(dir);
            fs::create_directories(dir);
            writeObj({c.probe}, dir / "0.obj");
            writeObj({c.part}, dir / "1.obj");
            int fds[2];
            if (::pipe(fds) != 0) return 1;
            const pid_t child = ::fork();
            if (child == 0) {
                ::close(fds[0]);
                Row row;
                try {
                    row = measure(dir);
                    queryTimes(dir, c, queries, row);
                } catch (const std::exception& e) {
                    std::fprintf(stderr, "bench_load: %s %s: %s\n", shape.c_str(), size.c_str(), e.what());
                    ::_exit(1);
                }
                if (::write(fds[1], &row, sizeof row) != static_cast<ssize_t>(sizeof row)) ::_exit(1);
                ::_exit(0);
            }
            ::close(fds[1]);
            Row row;
            const bool got = ::read(fds[0], &row, sizeof row) == static_cast<ssize_t>(sizeof row);
            ::close(fds[0]);
            int status = 0;
            struct rusage usage {};
            ::wait4(child, &status, 0, &usage);
            if (!got || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
                std::printf("%-6s %9s failed\n", shape.c_str(), size.c_str());
                continue;
            }
            std::printf("%-6s %9ld %8.3f %8.3f %9.3f %9.3f %8.0f %8zu %8zu %9.2f %9.2f %10.2f %6.2f %9.2f\n",
                        shape.c_str(), row.triangles, row.cold, row.warm, row.problem, row.verdict,
                        usage.ru_maxrss / 1024.0, row.pieces, row.movingPieces, row.queryUs, row.validUs, row.invalidUs, row.validFraction, row.triangleUs);
            std::fflush(stdout);
        }
    return 0;
}
