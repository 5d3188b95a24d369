#include "launcher/report_writer.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "common/robot_palette.h"
#include "launcher/plot_axes.h"

namespace mrslam::launcher {
namespace {

std::string Number(const nlohmann::json& value, int precision, const std::string& unit = "",
                   double scale = 1.0) {
  if (!value.is_number()) return "–";
  std::ostringstream out;
  out << std::fixed << std::setprecision(precision) << value.get<double>() * scale << unit;
  return out.str();
}

// object[key], or null when it is missing: a run that ended early (a crashed simulator) leaves
// fields out, and a const json's operator[] on a missing key is undefined behaviour.
const nlohmann::json& Field(const nlohmann::json& object, const char* key) {
  static const nlohmann::json kMissing;
  const auto it = object.find(key);
  return it == object.end() ? kMissing : *it;
}

// Robot r's own coverage in one coverage_series sample (0 where the sample lacks it).
double RobotCoverage(const nlohmann::json& sample, size_t r) {
  const nlohmann::json per_robot = sample.value("robots", nlohmann::json::array());
  return r < per_robot.size() && per_robot[r].is_number() ? per_robot[r].get<double>() : 0.0;
}

}  // namespace

bool WriteCoveragePlot(const nlohmann::json& report, const std::string& png_path) {
  const nlohmann::json series = report.value("coverage_series", nlohmann::json::array());
  if (series.size() < 2) return false;
  const int width = 960, height = 480;
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  PlotFrame frame;
  // Room on the right for the legend, above for the title and the y axis's title.
  frame.area = cv::Rect(80, 70, width - 80 - 230, height - 70 - 70);
  frame.x_max = std::max(1.0, series.back().value("t", 1.0));
  frame.y_max = 1.0;
  DrawAxes(&image, frame, "simulated time (s)", "coverage of the reachable free area (%)", 100.0);
  PutPlotText(&image, std::string("coverage: ") + report.value("scenario", std::string("run")),
              cv::Point(frame.area.x, 22), 0.55);
  auto draw = [&](auto value_of, const cv::Scalar& colour, int thickness) {
    for (size_t i = 1; i < series.size(); ++i) {
      cv::line(image, frame.ToPixel(series[i - 1].value("t", 0.0), value_of(series[i - 1])),
               frame.ToPixel(series[i].value("t", 0.0), value_of(series[i])), colour, thickness,
               cv::LINE_AA);
    }
  };
  std::vector<LegendEntry> legend = {{"team", cv::Scalar(0, 0, 0), 2}};
  const nlohmann::json robots = report.value("robots", nlohmann::json::array());
  for (size_t r = 0; r < robots.size(); ++r) {
    const PaletteRgb rgb = RobotPaletteRgb(static_cast<int>(r));
    const cv::Scalar colour(rgb.b, rgb.g, rgb.r);  // OpenCV is BGR
    draw([r](const nlohmann::json& s) { return RobotCoverage(s, r); }, colour, 1);
    legend.push_back({robots[r].value("name", "?") + " (own map)", colour, 1});
  }
  draw([](const nlohmann::json& s) { return s.value("team", 0.0); }, cv::Scalar(0, 0, 0), 2);
  DrawLegend(&image, cv::Point(frame.area.x + frame.area.width + 12, frame.area.y), legend);
  bool written = false;
  try {
    written = cv::imwrite(png_path, image);
  } catch (const cv::Exception&) {
    written = false;  // OpenCV throws for some unwritable paths, returns false for others
  }
  if (!written) throw std::runtime_error("cannot write " + png_path);
  return true;
}

bool WriteCoverageCsv(const nlohmann::json& report, const std::string& csv_path) {
  const nlohmann::json series = report.value("coverage_series", nlohmann::json::array());
  const nlohmann::json robots = report.value("robots", nlohmann::json::array());
  std::ofstream csv(csv_path);
  csv << "t_s,team";
  for (const auto& r : robots) csv << "," << r.value("name", "?");
  csv << "\n";
  for (const auto& sample : series) {
    csv << sample.value("t", 0.0) << "," << sample.value("team", 0.0);
    for (size_t r = 0; r < robots.size(); ++r) csv << "," << RobotCoverage(sample, r);
    csv << "\n";
  }
  return static_cast<bool>(csv.flush());
}

// Where the run's CPU went: each process's user + system seconds, restarts included.
void WriteCpuTable(const nlohmann::json& report, std::ostream& md) {
  md << "## CPU\n\n"
     << Number(report.value("cpu_s", nlohmann::json()), 1, " s") << " of CPU in all, for "
     << Number(Field(report, "sim_time_s"), 1, " s")
     << " of simulated time.\n\n| process | CPU | restarts | exit code |\n|---|---|---|---|\n";
  const nlohmann::json sim = report.value("sim", nlohmann::json::object());
  md << "| sim | " << Number(sim.value("cpu_s", nlohmann::json()), 1, " s") << " | – | "
     << sim.value("exit_code", -1) << " |\n";
  md << "| launcher (monitor and report) | "
     << Number(report.value("launcher_cpu_s", nlohmann::json()), 1, " s") << " | – | – |\n";
  for (const auto& p : report.value("processes", nlohmann::json::array())) {
    md << "| " << p.value("name", "?") << " | "
       << Number(p.value("cpu_s", nlohmann::json()), 1, " s") << " | " << p.value("restarts", 0)
       << " | " << p.value("exit_code", -1) << " |\n";
  }
  md << "\n";
}

// Which participant holds the lockstep clock up: a tick's wall time is the owner's step plus
// the wait for the slowest acknowledgement. Absent when the run was not lockstep.
void WriteLockstepTable(const nlohmann::json& report, std::ostream& md) {
  const nlohmann::json& lockstep = Field(Field(report, "sim"), "lockstep");
  const double ticks = Field(lockstep, "ticks").is_number() ? lockstep["ticks"].get<double>() : 0;
  if (ticks <= 0) return;
  const double wait_s =
      Field(lockstep, "wait_s").is_number() ? lockstep["wait_s"].get<double>() : 0;
  md << "## Lockstep clock\n\n"
     << Number(ticks, 0) << " ticks: " << Number(wait_s, 1, " s") << " of wall time waiting for "
     << "acknowledgements (" << Number(wait_s / ticks * 1e3, 1, " ms") << " per tick), "
     << Number(Field(lockstep, "owner_s"), 1, " s") << " in the clock owner's own steps.\n\n"
     << "| participant | median ack | 95th percentile | last to acknowledge |\n"
     << "|---|---|---|---|\n";
  std::vector<nlohmann::json> participants;
  for (const auto& p : Field(lockstep, "participants")) participants.push_back(p);
  std::stable_sort(participants.begin(), participants.end(), [](const auto& x, const auto& y) {
    return x.value("last_share", 0.0) > y.value("last_share", 0.0);
  });
  for (const auto& p : participants) {
    md << "| " << p.value("name", "?") << " | " << Number(Field(p, "median_ms"), 1, " ms") << " | "
       << Number(Field(p, "p95_ms"), 1, " ms") << " | "
       << Number(Field(p, "last_share"), 0, " % of ticks", 100.0) << " |\n";
  }
  md << "\n";
}

void WriteRobotTable(const nlohmann::json& report, std::ostream& md) {
  md << "| robot | state | distance | ATE RMSE | own coverage | in global map | placement error "
        "| map kB/s | time near its start |\n"
     << "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : report.value("robots", nlohmann::json::array())) {
    const nlohmann::json& state = Field(r, "state");
    md << "| " << r.value("name", "?") << " | "
       << (state.is_string() ? state.get<std::string>() : "–") << " | "
       << Number(Field(r, "distance_m"), 1, " m") << " | "
       << Number(Field(r, "ate_rmse_m"), 1, " cm", 100.0) << " | "
       << Number(Field(r, "coverage"), 1, " %", 100.0) << " | "
       << (Field(r, "merged").is_boolean() && Field(r, "merged").get<bool>() ? "yes" : "no")
       << " | " << Number(Field(r, "placement_error_m"), 1, " cm", 100.0) << " | "
       << Number(Field(r, "map_kbps"), 2) << " | " << Number(Field(r, "near_start_s"), 0, " s")
       << (Field(r, "left_start").is_boolean() && !Field(r, "left_start").get<bool>()
               ? " (never left)"
               : "")
       << " |\n";
  }
}

// The frontiers of decide's last round that no robot was sent to, with why (decide/README.md).
void WriteFrontiersLeft(const nlohmann::json& report, std::ostream& md) {
  const nlohmann::json frontiers = report.value("frontiers_at_end", nlohmann::json::object());
  if (!frontiers.is_object() || !frontiers.contains("left")) return;
  md << "## Frontiers at the end\n\n"
     << "Decide's last round (t = " << Number(Field(frontiers, "time_s"), 1, " s") << ") offered "
     << frontiers.value("offered", 0) << " frontier(s) and left " << frontiers.value("left", 0)
     << ", drawn as crossed rings in final.png.\n\n";
  const nlohmann::json items = frontiers.value("left_items", nlohmann::json::array());
  if (items.empty()) return;
  md << "| map | why | size | world x, y |\n|---|---|---|---|\n";
  for (const auto& f : items) {
    md << "| " << f.value("map", "?") << " | " << f.value("reason", "?") << " | "
       << Number(Field(f, "size_m"), 2, " m") << " | " << Number(Field(f, "world_x"), 2) << ", "
       << Number(Field(f, "world_y"), 2) << " |\n";
  }
  md << "\n";
}

// Where the reachable area was left unknown: the largest pieces, and coverage_map.png.
void WriteCoverageMissed(const nlohmann::json& report, const std::string& dir, std::ostream& md) {
  const nlohmann::json missed = report.value("coverage_missed", nlohmann::json::object());
  if (!missed.is_object() || !missed.contains("area_m2")) return;
  md << "## Reachable area left unknown\n\n"
     << Number(Field(missed, "area_m2"), 1, " m²") << " in " << missed.value("regions", 0)
     << " piece(s), red in coverage_map.png (known reachable area green, frontiers left ringed "
        "in blue).\n\n";
  if (std::filesystem::exists(std::filesystem::path(dir) / "coverage_map.png")) {
    md << "![coverage map](coverage_map.png)\n\n";
  }
  const nlohmann::json largest = missed.value("largest", nlohmann::json::array());
  if (largest.empty()) return;
  md << "| area | world x, y (centroid) |\n|---|---|\n";
  for (const auto& r : largest) {
    md << "| " << Number(Field(r, "area_m2"), 2, " m²") << " | " << Number(Field(r, "world_x"), 2)
       << ", " << Number(Field(r, "world_y"), 2) << " |\n";
  }
  md << "\n";
}

void WriteMarkdownReport(const nlohmann::json& report, const std::string& dir) {
  namespace fs = std::filesystem;
  const bool have_plot = WriteCoveragePlot(report, (fs::path(dir) / "coverage.png").string());
  if (!WriteCoverageCsv(report, (fs::path(dir) / "coverage.csv").string())) {
    throw std::runtime_error("cannot write " + (fs::path(dir) / "coverage.csv").string());
  }
  std::ofstream md(fs::path(dir) / "report.md");
  md << "# mrslam run: " << report.value("scenario", "?") << "\n\n";
  md << "Seed " << report.value("seed", 0) << ", controller `" << report.value("controller", "?")
     << "`, ended by **" << report.value("end_reason", "?") << "** at "
     << Number(Field(report, "sim_time_s"), 1, " s") << " of simulated time ("
     << Number(Field(report, "wall_time_s"), 1, " s") << " wall, "
     << Number(Field(report, "realtime_factor"), 1, "×") << " real time).\n\n";
  if (fs::exists(fs::path(dir) / "final.png")) md << "![final state](final.png)\n\n";
  md << "| figure | value |\n|---|---|\n";
  md << "| finished | " << (report.value("finished", false) ? "yes" : "no") << " |\n";
  md << "| exploration time | " << Number(Field(report, "exploration_time_s"), 1, " s") << " |\n";
  md << "| T90 (90 % of the reachable free area known) | "
     << Number(Field(report, "t90_s"), 1, " s") << " |\n";
  md << "| coverage at the end | " << Number(Field(report, "coverage"), 1, " %", 100.0) << " |\n";
  md << "| coverage of every free cell joined to a start (older figure) | "
     << Number(report.value("coverage_connected_free", nlohmann::json()), 1, " %", 100.0) << " |\n";
  md << "| the reachable free area the lasers saw from the true poses (exploration without map "
        "error) | "
     << Number(report.value("coverage_seen", nlohmann::json()), 1, " %", 100.0) << " |\n";
  md << "| reconstruction error | "
     << Number(Field(report, "reconstruction_error_m"), 1, " cm", 100.0) << " |\n";
  const nlohmann::json merge = report.value("merge", nlohmann::json::object());
  md << "| merges accepted / attempts | " << merge.value("accepted", 0) << " / "
     << merge.value("attempts", 0) << " |\n";
  md << "| wrong merges (robots placed > 0.5 m or 5° off beyond SLAM drift) | "
     << merge.value("wrong_merges", 0) << " |\n";
  md << "| merge time, median / max | " << Number(merge.value("median_ms", nlohmann::json()), 1)
     << " / " << Number(merge.value("max_ms", nlohmann::json()), 1) << " ms |\n";
  const nlohmann::json messages = report.value("messages", nlohmann::json::object());
  const nlohmann::json stuck = report.value("stuck_near_start", nlohmann::json::object());
  md << "| robots that stayed within " << Number(stuck.value("radius_m", nlohmann::json()), 1, " m")
     << " of their start for over " << Number(stuck.value("after_s", nlohmann::json()), 0, " s")
     << " | " << stuck.value("robots", 0) << " |\n";
  md << "| messages dropped: undecodable / of other runs / for other robots | "
     << messages.value("undecodable", 0) << " / " << messages.value("foreign_run", 0) << " / "
     << messages.value("wrong_robot", 0) << " |\n\n";
  WriteRobotTable(report, md);
  md << "\n";
  WriteFrontiersLeft(report, md);
  WriteCoverageMissed(report, dir, md);
  if (have_plot) md << "## Coverage over time\n\n![coverage](coverage.png)\n\n";
  WriteCpuTable(report, md);
  WriteLockstepTable(report, md);
  md << "The coverage series is also in `coverage.csv` (t_s, then the team's and each robot's "
        "coverage as fractions of the reachable free area).\n\n";
  md << "Maps: `maps/` holds each robot's final map and the merged map (map_server pairs) and "
        "`transforms.json`. The figures come from `report.json`.\n";
  if (!md.flush())
    throw std::runtime_error("cannot write " + (fs::path(dir) / "report.md").string());
}

}  // namespace mrslam::launcher
