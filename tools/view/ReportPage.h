#pragma once
// report.html: one self-contained page over a bench's runs.csv, its charts drawn in the page (SVG, no library)
// from the embedded CSV: success rate against time, time distributions, the medians table, clearance sweeps, and
// links to the runs' view.html.
#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <vector>

namespace unbolt::view {

struct ReportInput {
    std::string title;
    std::string runsCsv;    ///< runs.csv as `unbolt bench` writes it (header first)
    std::vector<std::string> cells;  ///< the cell (scenario or scenario@clearance) of each row, in order
    nlohmann::json bench;   ///< bench.json (time limit, planners, ...), or null
    /// Run "cell/planner/run" -> the href of its view.html, relative to the report.
    std::map<std::string, std::string> views;
    std::string ours = "mabrrt";  ///< the planner the table compares with the best other
};

/// The page's data (what report.html embeds as JSON).
nlohmann::json reportData(const ReportInput& input);
/// The whole page.
std::string reportHtml(const ReportInput& input);

}  // namespace unbolt::view
