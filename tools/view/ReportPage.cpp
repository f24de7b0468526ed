#include "tools/view/ReportPage.h"

#include "tools/view/Page.h"

namespace unbolt::view {

nlohmann::json reportData(const ReportInput& in) {
    return {{"title", in.title}, {"runs_csv", in.runsCsv}, {"cells", in.cells}, {"bench", in.bench}, {"views", in.views}, {"ours", in.ours}};
}

std::string reportHtml(const ReportInput& in) {
    return fillTemplate(templateText("report.html"), {{"TITLE", htmlEscape(in.title)},
                                                      {"STYLE", std::string(templateText("page.css"))},
                                                      {"DATA", scriptSafe(reportData(in).dump())},
                                                      {"SCRIPT", std::string(templateText("report.js"))}});
}

}  // namespace unbolt::view
