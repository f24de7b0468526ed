// `unbolt report`: writes report.html for a bench folder.
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/AtomicFile.h"
#include "core/Errors.h"
#include "tools/unbolt/Args.h"
#include "tools/unbolt/BenchData.h"
#include "tools/unbolt/Commands.h"
#include "tools/view/ReportPage.h"

namespace unbolt::cli {

namespace fs = std::filesystem;

namespace {
const char* kReportHelp =
    "usage: unbolt report BENCH_DIR [--ours PLANNER] [--views] [--out FILE]\n\n"
    "Writes BENCH_DIR/report.html: one self-contained page (no network) drawn in the browser from the embedded\n"
    "runs.csv: per scenario the success rate against time (log axis) and the time distributions (box plots, log\n"
    "scale) of every planner, the table of median times with `x best other` (the best other planner's median /\n"
    "ours), the tail (ours' slowest solved run / its median) and the median simplified lengths, the clearance\n"
    "sweeps where the bench ran --clearances, and a link to each run's view.html where one was written\n"
    "(`unbolt view BENCH_DIR/runs/<scenario>/<planner>/<run>`, or --views).\n\n"
    "  --ours PLANNER   the planner the table compares with the others (default mabrrt)\n"
    "  --views          first write the missing view.html of every solved run that kept its result.json\n"
    "                   (`unbolt view` of its folder; about 1 MB each: three.js is inlined into every page)\n"
    "  --out FILE       the page (default BENCH_DIR/report.html)\n";

/// `unbolt view` of every solved run's folder that has a result.json and no view.html yet.
void writeMissingViews(const fs::path& dir, const std::vector<bench::RunRow>& rows) {
    std::vector<fs::path> todo;
    for (const auto& r : rows) {
        const fs::path run = dir / "runs" / r.key.cell() / r.key.planner / std::to_string(r.key.run);
        if (r.solved && fs::exists(run / "result.json") && !fs::exists(run / "view.html")) todo.push_back(run);
    }
    for (std::size_t i = 0; i < todo.size(); ++i) {
        std::fprintf(stderr, "view.html %zu/%zu: %s\n", i + 1, todo.size(), todo[i].string().c_str());
        runView({todo[i].string()});
    }
}
}  // namespace

int runReport(const std::vector<std::string>& argvIn) {
    std::vector<std::string> argv = argvIn;
    const std::optional<fs::path> dir = takeFolderArgument(argv);
    Args args(argv, {"ours", "out"}, {"views"});
    if (args.help()) {
        std::printf("%s", kReportHelp);
        return 0;
    }
    if (!dir) throw InputError("BENCH_DIR", "missing", "give the --out folder of `unbolt bench`");
    if (!fs::is_directory(*dir)) throw InputError(dir->string(), "is not a folder", "give the --out folder of `unbolt bench`");
    const fs::path csv = *dir / "runs.csv";
    if (!fs::exists(csv))
        throw InputError(csv.string(), "not found", "give the --out folder of `unbolt bench` (it writes runs.csv run by run)");
    std::size_t dropped = 0;
    const std::vector<bench::RunRow> rows = bench::readRunsCsv(csv, &dropped);
    if (rows.empty()) throw InputError(csv.string(), "holds no finished run", "let `unbolt bench` finish a run first");

    if (args.flag("views")) writeMissingViews(*dir, rows);

    view::ReportInput in;
    in.title = "bench " + fs::absolute(*dir).lexically_normal().filename().string();
    in.ours = args.get("ours", "mabrrt");
    in.runsCsv = std::string(bench::kRunsCsvHeader) + "\n";
    std::size_t views = 0;
    for (const auto& r : rows) {
        in.runsCsv += bench::toCsvLine(r);
        in.cells.push_back(r.key.cell());
        if (in.runsCsv.back() != '\n') in.runsCsv += "\n";
        const fs::path rel = fs::path("runs") / r.key.cell() / r.key.planner / std::to_string(r.key.run) / "view.html";
        if (fs::exists(*dir / rel)) {
            in.views[r.key.str()] = rel.generic_string();
            ++views;
        }
    }
    const fs::path benchJson = *dir / "bench.json";
    if (fs::exists(benchJson)) {
        std::ifstream f(benchJson);
        in.bench = nlohmann::json::parse(f, nullptr, false);
        if (in.bench.is_discarded()) in.bench = nullptr;
    }
    const fs::path out = args.has("out") ? fs::path(*args.get("out")) : *dir / "report.html";
    if (args.has("out") && fs::absolute(out).parent_path() != fs::absolute(*dir).lexically_normal())
        for (auto& [key, href] : in.views) href = fs::relative(*dir / href, fs::absolute(out).parent_path()).generic_string();
    writeFileAtomic(out, view::reportHtml(in));
    if (dropped) std::printf("note         %zu malformed or repeated lines of runs.csv left out\n", dropped);
    std::printf("report       %zu runs, %zu with view.html\n", rows.size(), views);
    std::printf("wrote        %s\n", out.string().c_str());
    return 0;
}

}  // namespace unbolt::cli
