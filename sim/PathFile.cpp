#include "sim/PathFile.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/Errors.h"

namespace unbolt::sim {

namespace {
std::string trim(const std::string& s) {
    const auto a = s.find_first_not_of(" \t\r");
    if (a == std::string::npos) return {};
    return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}
std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> out;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) out.push_back(trim(cell));
    if (!line.empty() && line.back() == ',') out.push_back("");
    return out;
}
}  // namespace

std::vector<Pose> parsePathCsv(const std::string& text, const std::string& where, const ExtractionProblem& problem) {
    const std::size_t dim = problem.rotation ? 7 : 3;
    const std::string space = problem.rotation ? "SE(3), 7 columns x,y,z,qx,qy,qz,qw" : "R^3, 3 columns x,y,z";
    std::vector<Pose> path;
    std::istringstream in(text);
    std::string line;
    long lineNo = 0;
    bool header = false;
    ompl::base::ScopedState<> state(problem.si);
    while (std::getline(in, line)) {
        ++lineNo;
        line = trim(line);
        if (line.empty()) continue;
        const std::string at = where + ":" + std::to_string(lineNo);
        const auto cells = split(line);
        if (!header) {
            header = true;
            if (!cells.empty() && !cells[0].empty() && (std::isalpha(static_cast<unsigned char>(cells[0][0])))) {
                if (cells.size() != dim)
                    throw InputError(at, "header has " + std::to_string(cells.size()) + " columns, the problem is " + space,
                                     problem.rotation ? "replay an SE(3) path, or drop --rotation"
                                                      : "replay an R^3 path, or pass --rotation for an SE(3) one");
                continue;
            }
        }
        if (cells.size() != dim)
            throw InputError(at, "has " + std::to_string(cells.size()) + " values, the problem is " + space,
                             "write one state per line with " + std::to_string(dim) + " comma-separated numbers");
        double v[7];
        for (std::size_t i = 0; i < dim; ++i) {
            char* end = nullptr;
            v[i] = std::strtod(cells[i].c_str(), &end);
            if (cells[i].empty() || end != cells[i].c_str() + cells[i].size())
                throw InputError(at, "column " + std::to_string(i + 1) + " \"" + cells[i] + "\" is not a number",
                                 "write plain decimal numbers");
            if (!std::isfinite(v[i]))
                throw InputError(at, "column " + std::to_string(i + 1) + " is not finite (" + cells[i] + ")",
                                 "a path must hold finite numbers only");
        }
        Pose p;
        p.translation = {v[0], v[1], v[2]};
        if (problem.rotation) {
            Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);
            if (std::abs(q.norm() - 1.0) > 1e-3)
                throw InputError(at, "quaternion has norm " + std::to_string(q.norm()) + ", not 1",
                                 "write unit quaternions (qx,qy,qz,qw)");
            p.rotation = q.normalized();
        }
        problem.setState(state.get(), p);
        if (!problem.si->satisfiesBounds(state.get()))
            throw InputError(at, "state is outside the problem's bounds",
                             "check the path belongs to this assembly (same scene, units and clearance)");
        path.push_back(p);
    }
    if (path.empty()) throw InputError(where, "holds no states", "pass a path.csv written by `unbolt plan`");
    return path;
}

std::vector<Pose> readPathCsv(const std::string& file, const ExtractionProblem& problem) {
    std::ifstream in(file);
    if (!in) throw InputError(file, "cannot be read", "check the path");
    std::stringstream ss;
    ss << in.rdbuf();
    return parsePathCsv(ss.str(), file, problem);
}

std::string formatPathCsv(const std::vector<Pose>& path, bool rotation) {
    std::ostringstream out;
    out.precision(17);
    out << (rotation ? "x,y,z,qx,qy,qz,qw\n" : "x,y,z\n");
    for (const auto& p : path) {
        out << p.translation.x() << "," << p.translation.y() << "," << p.translation.z();
        if (rotation) out << "," << p.rotation.x() << "," << p.rotation.y() << "," << p.rotation.z() << "," << p.rotation.w();
        out << "\n";
    }
    return out.str();
}

}  // namespace unbolt::sim
