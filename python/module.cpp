// unbolt._core: the C++ side of the `unbolt` Python package (python/unbolt/__init__.py gives the API).
// plan, replay, render run the CLI's own commands in-process (tools/unbolt, argv in, files out), so the
// Python API and the CLI cannot drift apart; this file only adds what has no file output: the scenario and
// planner lists, a loaded scene's facts, and path.csv text from an array.
#include <ompl/util/Console.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <spdlog/spdlog.h>

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "assets/Scenarios.h"
#include "registry/PlannerRegistry.h"
#include "core/Errors.h"
#include "core/Problem.h"
#include "sim/PathFile.h"
#include "tools/unbolt/Args.h"
#include "tools/unbolt/Commands.h"
#include "tools/unbolt/SceneSource.h"
#include "unbolt/Version.h"

namespace py = pybind11;

namespace {

using Command = int (*)(const std::vector<std::string>&);

// One CLI command at a time: they set OMPL's process-wide seed and write through the process's stdio.
std::mutex& cliMutex() {
    static std::mutex m;
    return m;
}

/// OMPL's console output as the CLI prints it, less one message: plan() seeds OMPL on every call, and OMPL
/// warns from the second call on that "changing seed now will not lead to deterministic sampling". Every RNG
/// of a run is created after its setSeed, so a seed does reproduce the run (python/tests/test_plan.py checks).
class OmplOutput : public ompl::msg::OutputHandlerSTD {
public:
    void log(const std::string& text, ompl::msg::LogLevel level, const char* filename, int line) override {
        if (text.rfind("Random number generation already started", 0) == 0) return;
        ompl::msg::OutputHandlerSTD::log(text, level, filename, line);
    }
};

/// Points file descriptor `fd` at `file` (or /dev/null) while it lives, and back at what it was after.
class FdRedirect {
public:
    FdRedirect(int fd, const std::string& file) : fd_(fd), saved_(::dup(fd)) {
        std::fflush(fd == 1 ? stdout : stderr);
        const int to = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
        if (saved_ < 0 || to < 0) throw std::runtime_error("cannot redirect the output of an unbolt command");
        ::dup2(to, fd);
        ::close(to);
    }
    ~FdRedirect() {
        std::fflush(fd_ == 1 ? stdout : stderr);
        ::dup2(saved_, fd_);
        ::close(saved_);
    }
    FdRedirect(const FdRedirect&) = delete;
    FdRedirect& operator=(const FdRedirect&) = delete;

private:
    int fd_, saved_;
};

/// Runs `unbolt COMMAND ARGS...` in-process without the GIL; returns its exit code and what it printed on stdout
/// (InputError propagates). The summary is returned, not printed, so that Python prints it through sys.stdout;
/// `quiet` also sends stderr (progress, warnings) to /dev/null.
std::pair<int, std::string> runCommand(const std::string& command, const std::vector<std::string>& args,
                                       bool quiet, const std::string& stdoutFile) {
    static const std::map<std::string, Command> commands = {
        {"plan", unbolt::cli::runPlan},     {"replay", unbolt::cli::runReplay},     {"render", unbolt::cli::runRender},
        {"info", unbolt::cli::runInfo},     {"export", unbolt::cli::runExport},     {"bench", unbolt::cli::runBench},
        {"bench-merge", unbolt::cli::runBenchMerge}, {"scenarios", unbolt::cli::runScenarios},
        {"disassemble", unbolt::cli::runDisassemble}};
    const auto it = commands.find(command);
    if (it == commands.end()) throw py::value_error("unknown unbolt command \"" + command + "\"");
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(cliMutex());
    int code = 0;
    {
        const FdRedirect out(1, stdoutFile);
        std::optional<FdRedirect> err;
        if (quiet) err.emplace(2, "/dev/null");
        code = it->second(args);
    }
    std::ifstream in(stdoutFile);
    return {code, std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>())};
}

/// A loaded scene and its extraction problem, as `unbolt info` builds them.
class LoadedScene {
public:
    explicit LoadedScene(const std::vector<std::string>& argv) {
        py::gil_scoped_release release;
        // Under the lock too: building a problem can draw seeds from OMPL's generator, which a plan in
        // another thread must have to itself between its setSeed and its last RNG.
        std::lock_guard<std::mutex> lock(cliMutex());
        const unbolt::cli::Args args(argv, unbolt::cli::kSceneOptions, unbolt::cli::kSceneFlags);
        loaded_ = unbolt::cli::loadScene(args);
        problem_ = unbolt::makeProblem(loaded_.scene, unbolt::cli::problemOptions(args, *loaded_.scene));
    }

    py::dict info() const {
        const unbolt::Scene& scene = *loaded_.scene;
        py::list parts;
        std::size_t triangles = 0;
        for (std::size_t i = 0; i < scene.parts.size(); ++i) {
            const unbolt::Part& p = scene.parts[i];
            const Eigen::Vector3d size = p.bounds().size();
            py::dict d;
            d["name"] = p.name;
            d["source"] = p.source;
            d["moving"] = i == 0;
            d["triangles"] = p.mesh.triangles.size();
            d["pieces"] = p.pieces.size();
            d["decomposed"] = p.decomposed;
            d["size"] = std::vector<double>{size.x(), size.y(), size.z()};
            parts.append(d);
            triangles += p.mesh.triangles.size();
        }
        py::dict d;
        d["name"] = scene.name;
        d["source"] = loaded_.label;
        d["units"] = scene.units;
        d["parts"] = parts;
        d["triangles"] = triangles;
        d["pieces"] = scene.pieceCount();
        d["L"] = problem_.scale;
        d["state_space"] = problem_.rotation ? "SE3" : "R3";
        d["tolerance"] = problem_.tolerance;
        d["motion_step"] = problem_.motionStep;
        d["start_status"] = unbolt::toString(problem_.startStatus);
        d["start_depth"] = problem_.startDepth;
        return d;
    }

    std::string describe() const { return unbolt::describe(problem_); }

private:
    unbolt::cli::LoadedScene loaded_;
    unbolt::ExtractionProblem problem_;
};

/// path.csv text (the CLI's format) of an (N, 3) or (N, 7) array: x, y, z[, qx, qy, qz, qw].
std::string pathCsv(const py::array_t<double, py::array::c_style | py::array::forcecast>& a) {
    if (a.ndim() != 2 || (a.shape(1) != 3 && a.shape(1) != 7))
        throw unbolt::InputError("path", "an array of shape (N, 3) or (N, 7) was expected",
                                 "pass rows of x, y, z or x, y, z, qx, qy, qz, qw");
    const auto r = a.unchecked<2>();
    std::vector<unbolt::Pose> path(static_cast<std::size_t>(a.shape(0)));
    for (py::ssize_t i = 0; i < a.shape(0); ++i) {
        unbolt::Pose& p = path[static_cast<std::size_t>(i)];
        p.translation = Eigen::Vector3d(r(i, 0), r(i, 1), r(i, 2));
        if (a.shape(1) == 7) p.rotation = Eigen::Quaterniond(r(i, 6), r(i, 3), r(i, 4), r(i, 5));
    }
    return unbolt::sim::formatPathCsv(path, a.shape(1) == 7);
}

}  // namespace

PYBIND11_MODULE(_core, m) {
    m.doc() = "unbolt's C++ core; use the `unbolt` package";
    // The CLI's defaults (tools/unbolt/main.cpp): warnings and errors only.
    spdlog::set_level(spdlog::level::warn);
    spdlog::set_pattern("[%l] %v");
    static OmplOutput omplOutput;
    ompl::msg::useOutputHandler(&omplOutput);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

    // unbolt.InputError(ValueError): the CLI's one-line error text (what it prints after "error: "), and
    // .where, the file, folder or option at fault.
    static PyObject* inputError = py::exception<unbolt::InputError>(m, "InputError", PyExc_ValueError).release().ptr();
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const unbolt::InputError& e) {
            py::object instance = py::reinterpret_borrow<py::object>(inputError)(e.what());
            instance.attr("where") = e.where();
            PyErr_SetObject(inputError, instance.ptr());
        }
    });

    m.def("run", &runCommand, py::arg("command"), py::arg("args"), py::arg("quiet"), py::arg("stdout_file"),
          "Runs `unbolt COMMAND ARGS...` in this process (GIL released), its stdout into stdout_file (and stderr to\n"
          "/dev/null when quiet); returns (exit code, what it printed on stdout).");
    m.attr("__version__") = UNBOLT_VERSION;
    m.def(
        "scenarios",
        [] {
            py::list out;
            for (const auto& s : unbolt::assets::builtinScenarios()) {
                py::dict d;
                d["name"] = s.name;  // the keys of `unbolt scenarios --json`
                d["clearance"] = s.defaultClearance;
                d["max_clearance"] = s.maxClearance;
                d["description"] = s.summary;
                d["rotation_required"] = s.rotationRequired;
                out.append(d);
            }
            return out;
        },
        "The built-in scenarios as `unbolt scenarios --json`: name, clearance (the default) and max_clearance (mm),\n"
        "description, rotation_required.");
    m.def(
        "planners",
        [] {
            py::list out;
            for (const auto& e : unbolt::plannerRegistry().entries()) {
                py::dict d;
                d["name"] = e.name;
                d["description"] = e.description;
                out.append(d);
            }
            return out;
        },
        "The registered planners: name, description.");
    m.def("path_csv", &pathCsv, py::arg("path"), "path.csv text of an (N, 3) or (N, 7) array.");
    py::class_<LoadedScene>(m, "LoadedScene")
        .def(py::init<const std::vector<std::string>&>(), py::arg("args"))
        .def("info", &LoadedScene::info)
        .def("describe", &LoadedScene::describe);
}
