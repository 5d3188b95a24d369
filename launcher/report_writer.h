#ifndef MRSLAM_LAUNCHER_REPORT_WRITER_H_
#define MRSLAM_LAUNCHER_REPORT_WRITER_H_

#include <nlohmann/json.hpp>
#include <string>

namespace mrslam::launcher {

// Plots coverage against simulation time (the team's and each robot's own) from a report's
// coverage_series into a PNG. Returns false when there is nothing to plot; throws
// std::runtime_error naming the file when it cannot be written.
bool WriteCoveragePlot(const nlohmann::json& report, const std::string& png_path);

// Writes the coverage series as CSV: t_s, team, then one column per robot (fractions of the
// reachable free area). Returns false when the file cannot be written.
bool WriteCoverageCsv(const nlohmann::json& report, const std::string& csv_path);

// Writes DIR/report.md: the report's figures in readable form, the final image (when
// DIR/final.png exists) and the coverage plot (DIR/coverage.png), and DIR/coverage.csv.
// Throws std::runtime_error naming the file when one of them cannot be written.
void WriteMarkdownReport(const nlohmann::json& report, const std::string& dir);

}  // namespace mrslam::launcher

#endif  // MRSLAM_LAUNCHER_REPORT_WRITER_H_
