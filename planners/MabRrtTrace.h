#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

namespace unbolt::planners {

/// One MabRrt iteration, for the paper's bandit-dynamics figure.
struct MabRrtTraceRow {
    std::size_t iteration{0};
    int arm{0};                  ///< 0 uniform, 1 pc-positive, 2 pc-negative, 3 / 4 connect +/-
    bool valid{false};           ///< the steered motion was collision-free and added
    double reward{0.0};
    std::vector<double> scores;  ///< UCB score of every arm before the selection
    double rStar{0.0};           ///< r* after the iteration
    std::vector<double> axis;    ///< principal axis after the iteration
};

/// Per-iteration trace of MabRrt; filled only when the planner's `trace` flag is on.
class MabRrtTrace {
public:
    static const char* armName(int arm);

    void clear() { rows_.clear(); }
    void add(MabRrtTraceRow row) { rows_.push_back(std::move(row)); }
    const std::vector<MabRrtTraceRow>& rows() const { return rows_; }
    std::size_t size() const { return rows_.size(); }
    bool empty() const { return rows_.empty(); }

    /// CSV: iteration,arm,arm_name,valid,reward,score_0..,r_star,axis_0..
    void writeCsv(std::ostream& out) const;
    /// Writes the CSV to a file; throws std::runtime_error if it cannot be written.
    void writeCsv(const std::string& path) const;

private:
    std::vector<MabRrtTraceRow> rows_;
};

}  // namespace unbolt::planners
