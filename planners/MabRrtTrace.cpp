#include "planners/MabRrtTrace.h"

#include <fstream>
#include <iomanip>
#include <limits>
#include <ostream>
#include <stdexcept>

namespace unbolt::planners {

const char* MabRrtTrace::armName(int arm) {
    switch (arm) {
        case 0:
            return "uniform";
        case 1:
            return "pc_positive";
        case 2:
            return "pc_negative";
        case 3:
            return "connect_positive";
        case 4:
            return "connect_negative";
        default:
            return "unknown";
    }
}

void MabRrtTrace::writeCsv(std::ostream& out) const {
    const std::size_t nScores = rows_.empty() ? 3 : rows_.front().scores.size();
    const std::size_t nAxis = rows_.empty() ? 0 : rows_.front().axis.size();
    out << "iteration,arm,arm_name,valid,reward";
    for (std::size_t i = 0; i < nScores; ++i) out << ",score_" << i;
    out << ",r_star";
    for (std::size_t i = 0; i < nAxis; ++i) out << ",axis_" << i;
    out << '\n';
    out << std::setprecision(std::numeric_limits<double>::max_digits10);
    for (const auto& r : rows_) {
        out << r.iteration << ',' << r.arm << ',' << armName(r.arm) << ',' << (r.valid ? 1 : 0) << ',' << r.reward;
        for (std::size_t i = 0; i < nScores; ++i) out << ',' << (i < r.scores.size() ? r.scores[i] : 0.0);
        out << ',' << r.rStar;
        for (std::size_t i = 0; i < nAxis; ++i) out << ',' << (i < r.axis.size() ? r.axis[i] : 0.0);
        out << '\n';
    }
}

void MabRrtTrace::writeCsv(const std::string& path) const {
    std::ofstream file(path);
    if (!file) throw std::runtime_error("MabRrtTrace: cannot open '" + path + "' for writing; check the directory exists");
    writeCsv(file);
    if (!file) throw std::runtime_error("MabRrtTrace: writing '" + path + "' failed (disk full?)");
}

}  // namespace unbolt::planners
