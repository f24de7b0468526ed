// unbolt-figure-data: the data behind the paper's 2-D figures, for the scripts in tools/plots/.
//
//   scale_search.csv   grow-shrink scale search (Alg. 1) from r0 = 1e-6 and r0 = 25 on every 2-D
//                      environment (the paper's tunnels and the robustness environments): one row per step
//   tunnel_<w>.json    MAB-RRT on the paper's tunnel of width w: obstacles, start, goal, the tree (edges
//                      tagged by the arm that added them), burn-in radius r*, principal axis, path
//   trace_tunnel_<w>.csv  the planner's per-iteration trace (bandit dynamics on the tunnel)
#include <nlohmann/json.hpp>
#include <ompl/base/PlannerData.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cctype>
#include <cstdio>
#include <fstream>

#include "assets/Environments2D.h"
#include "core/AtomicFile.h"
#include "core/Errors.h"
#include "planners/MabRrt.h"
#include "planners/ScaleSearch.h"
#include "tools/unbolt/Args.h"

namespace fs = std::filesystem;
using namespace unbolt;

namespace {

const char* kHelp =
    "usage: unbolt-figure-data --out DIR [--seed N] [--time-limit S]\n\n"
    "Writes the data of the paper's 2-D figures into DIR: scale_search.csv (Alg. 1 from r0 = 1e-6 and\n"
    "r0 = 25 on each 2-D environment), tunnel_<w>.json and trace_tunnel_<w>.csv (MAB-RRT on the tunnels of\n"
    "width 5, 10, 15). Draw them with tools/plots/scale_search.py, tunnels.py and bandit_dynamics.py.\n\n"
    "  --out DIR          output folder (created)\n"
    "  --seed N           random seed (default 1)\n"
    "  --time-limit S     seconds per tunnel run (default 5)\n";

std::vector<double> xy(const ompl::base::State* s) {
    const auto* v = s->as<ompl::base::RealVectorStateSpace::StateType>();
    return {v->values[0], v->values[1]};
}

std::string scaleSearchCsv(const std::vector<assets::Environment2D>& environments) {
    std::string out = "environment,r0,step,radius,validity_rate,valid,total,converged,r_star\n";
    for (const auto& env : environments) {
        const auto problem = assets::makeProblem2D(env);
        for (double r0 : {1e-6, 25.0}) {
            planners::ScaleSearchParams params;
            params.r0 = r0;
            params.rmin = 1e-6;
            params.rmax = 25.0;
            planners::ScaleSearch search(problem.si, params);
            const auto result = search.run(problem.pdef->getStartState(0));
            for (std::size_t i = 0; i < result.history.size(); ++i) {
                const auto& h = result.history[i];
                char line[256];
                std::snprintf(line, sizeof line, "%s,%g,%zu,%.9g,%.6g,%zu,%zu,%d,%.9g\n", env.title.c_str(), r0, i,
                              h.radius, h.validityRate, h.valid, h.total, result.converged ? 1 : 0, result.radius);
                out += line;
            }
        }
    }
    return out;
}

nlohmann::json tunnelRun(const assets::Environment2D& env, double seconds, const fs::path& tracePath) {
    const auto problem = assets::makeProblem2D(env);
    // The paper's figure: the algorithm as published (mabrrt's axis probes would solve a tunnel in one probe).
    auto planner = std::make_shared<planners::MabRrt>(problem.si, planners::MabRrtParams::paper(), "MabRrtPaper");
    planner->setTrace(true);
    planner->setProblemDefinition(problem.pdef);
    planner->setup();
    const auto status = planner->solve(seconds);
    nlohmann::json j;
    j["title"] = env.title;
    j["bounds"] = {{env.bounds[0].x(), env.bounds[0].y()}, {env.bounds[1].x(), env.bounds[1].y()}};
    j["start"] = {env.start.x(), env.start.y()};
    j["goal"] = {env.goal.x(), env.goal.y()};
    j["obstacles"] = nlohmann::json::array();
    for (const auto& poly : env.obstacles) {
        nlohmann::json p = nlohmann::json::array();
        for (const auto& v : poly) p.push_back({v.x(), v.y()});
        j["obstacles"].push_back(p);
    }
    j["solved"] = status == ompl::base::PlannerStatus::EXACT_SOLUTION;
    j["status"] = status.asString();
    j["r_star"] = planner->rStar();
    j["burn_in_radius"] = planner->scaleSearchResult().radius;
    const Eigen::VectorXd axis = planner->axis();
    j["axis"] = std::vector<double>(axis.data(), axis.data() + axis.size());
    j["cylinder_radius"] = planner->cylinderRadius();
    j["iterations"] = planner->iterations();
    ompl::base::PlannerData data(problem.si);
    planner->getPlannerData(data);
    j["edges"] = nlohmann::json::array();  // [x0, y0, x1, y1, tag of the child]
    for (unsigned int i = 0; i < data.numVertices(); ++i) {
        std::vector<unsigned int> children;
        data.getEdges(i, children);
        const auto a = xy(data.getVertex(i).getState());
        for (unsigned int c : children) {
            const auto b = xy(data.getVertex(c).getState());
            j["edges"].push_back({a[0], a[1], b[0], b[1], data.getVertex(c).getTag()});
        }
    }
    j["path"] = nlohmann::json::array();
    if (j["solved"].get<bool>())
        for (const auto* s : problem.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>()->getStates())
            j["path"].push_back(xy(s));
    planner->trace().writeCsv(tracePath.string());
    return j;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        unbolt::cli::Args args(std::vector<std::string>(argv + 1, argv + argc), {"out", "seed", "time-limit"}, {});
        if (args.help()) {
            std::printf("%s", kHelp);
            return 0;
        }
        const auto out = args.get("out");
        if (!out) throw InputError("--out", "missing", "name the folder for the figure data");
        const long seed = args.integer("seed", 1, 1, 4294967295L);
        const double seconds = args.number("time-limit", 5.0, 1e-3, 1e6);
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed));
        fs::create_directories(*out);

        std::vector<assets::Environment2D> environments = assets::paperTunnels();
        for (auto& e : assets::robustnessEnvironments()) environments.push_back(e);
        writeFileAtomic(fs::path(*out) / "scale_search.csv", scaleSearchCsv(environments));
        std::printf("wrote        %s/scale_search.csv (%zu environments x r0 = 1e-6, 25)\n", out->c_str(),
                    environments.size());
        for (const auto& env : assets::paperTunnels()) {
            std::string name = env.title;
            for (auto& c : name)
                if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
            const fs::path trace = fs::path(*out) / ("trace_" + name + ".csv");
            const auto j = tunnelRun(env, seconds, trace);
            writeFileAtomic(fs::path(*out) / (name + ".json"), j.dump() + "\n");
            std::printf("wrote        %s/%s.json (%s, %zu edges, r* %.4g), %s\n", out->c_str(), name.c_str(),
                        j["status"].get<std::string>().c_str(), j["edges"].size(), j["r_star"].get<double>(),
                        trace.c_str());
        }
        return 0;
    } catch (const InputError& e) {
        std::fprintf(stderr, "unbolt-figure-data: error: %s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "unbolt-figure-data: internal error: %s\n", e.what());
        return 3;
    }
}
