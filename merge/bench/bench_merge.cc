// mrslam-bench-merge: accuracy and speed of the map mergers on real maps (see README.md).
//
// Pairs of overlapping windows are cut from each map, one is rotated and shifted by a known
// transform and both are degraded; non-overlapping pairs come from different maps. Every
// method runs on the same pairs. Tables 1 and 2 of the paper time detection and description.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <sstream>

#include "common/data_directory.h"
#include "common/errors.h"
#include "common/map_image.h"
#include "merge/bench/log_map_pairs.h"
#include "merge/classified_grid.h"
#include "merge/corner_detector.h"
#include "merge/cylindrical_descriptor.h"
#include "merge/map_matcher.h"
#include "merge/paper_matcher.h"
#include "merge/staged_matcher.h"

namespace fs = std::filesystem;
using mrslam::NormalizeAngle;
using mrslam::OccupancyGrid;
using mrslam::Rigid2;

namespace {

// The halves of docs/data_split.md, by map folder: parameters may be chosen on the tuning
// half only; the validation half is quoted, never tuned on. Keep in step with that file.
const char* const kTuningMaps[] = {"intel_lab", "mit_building31", "ut_gdc3"};
const char* const kValidationMaps[] = {"mit_stata_basement", "ut_gdc2", "willow_2010",
                                       "willow_full_stage", "izs_campus"};

// The map each listed folder stands for (its PROVENANCE.md). A folder may hold more than one:
// ut_gdc3's re-mapped 3ne and ut_gdc2's raw original are used by the real pairs alone.
struct PrimaryMap {
  const char* folder;
  const char* file;
};
const PrimaryMap kPrimaryMaps[] = {
    {"intel_lab", "intel.yaml"},
    {"mit_building31", "building_31.yaml"},
    {"ut_gdc3", "3.yaml"},
    {"mit_stata_basement", "stata_basement.yaml"},
    {"ut_gdc2", "2.yaml"},
    {"willow_2010", "willow-2010-02-18-0.10.yaml"},
    {"willow_full_stage", "willow-full.pgm"},
    {"izs_campus", "map.yaml"},
};

enum class Half { kTuning, kValidation, kMixed };
const char* HalfName(Half h) {
  return h == Half::kTuning ? "tuning" : (h == Half::kValidation ? "validation" : "mixed");
}

// A folder in neither list counts as validation: new data is never tuned on by accident.
Half HalfOf(const std::string& folder) {
  for (const char* name : kTuningMaps) {
    if (folder == name) return Half::kTuning;
  }
  return Half::kValidation;
}

// The logs of the tuning half (docs/data_split.md); every other log is validation.
const char* const kTuningLogs[] = {"intel", "aces"};

Half HalfOfLog(const std::string& log) {
  for (const char* t : kTuningLogs) {
    if (log == t) return Half::kTuning;
  }
  return Half::kValidation;
}

// Real re-mapped pairs of one floor (each folder's PROVENANCE.md): B's image pixel (c, r) is
// A's (c + dc, r + dr).
struct RealPairSpec {
  const char* folder;
  const char* file_a;
  const char* file_b;
  int dc, dr;
};
const RealPairSpec kRealPairs[] = {{"ut_gdc3", "3.yaml", "3ne.yaml", 2, 680},
                                   {"ut_gdc2", "2.yaml", "2_original.pgm", 0, 0}};

struct SourceMap {
  std::string name;
  OccupancyGrid grid;
};

struct BenchPair {
  std::string label;
  OccupancyGrid a, b;
  bool positive = true;
  Rigid2 truth;  // B cells -> A cells
  double overlap = 0.0;
  Half half = Half::kTuning;
  // "" synthetic, "real" a window pair of a real re-mapped floor, "log" two maps the SLAM
  // made from stretches of a real log.
  std::string source;
  // Correct within these of the truth: 3 cells and 2 degrees; for log pairs the live runs'
  // wrong-merge bound (0.5 m plus the SLAM maps' residual drift, and 5 degrees), since two
  // maps that each drifted have no exact truth.
  double tolerance_cells = 3.0;
  double tolerance_deg = 2.0;
};

// The map file of a folder: the one kPrimaryMaps names, else its only yaml, else its only
// image. Empty (with the reason on stderr) when an unlisted folder holds several maps.
fs::path MapFileOf(const fs::path& folder) {
  const std::string name = folder.filename().string();
  for (const PrimaryMap& primary : kPrimaryMaps) {
    if (name == primary.folder) return folder / primary.file;
  }
  std::vector<fs::path> yamls, images;
  for (const auto& f : fs::directory_iterator(folder)) {
    const fs::path ext = f.path().extension();
    if (ext == ".yaml") yamls.push_back(f.path());
    if (ext == ".pgm" || ext == ".png") images.push_back(f.path());
  }
  const std::vector<fs::path>& maps = yamls.empty() ? images : yamls;
  if (maps.size() == 1) return maps.front();
  if (maps.size() > 1) {
    std::cerr << "skipping " << folder << ": " << maps.size()
              << " maps and none named in kPrimaryMaps\n";
  }
  return {};
}

std::vector<SourceMap> LoadMaps(const std::string& dir) {
  std::vector<SourceMap> maps;
  std::vector<fs::path> folders;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.is_directory()) folders.push_back(entry.path());
  }
  std::sort(folders.begin(), folders.end());
  for (const fs::path& folder : folders) {
    const fs::path chosen = MapFileOf(folder);
    if (chosen.empty()) continue;
    try {
      SourceMap m;
      m.name = folder.filename().string();
      m.grid = mrslam::LoadMapImage(chosen.string()).grid;
      maps.push_back(std::move(m));
    } catch (const mrslam::InputError& e) {
      std::cerr << "skipping " << chosen << ": " << e.what() << "\n";
    }
  }
  return maps;
}

OccupancyGrid Crop(const OccupancyGrid& g, int x0, int y0, int w, int h) {
  mrslam::GridGeometry geometry;
  geometry.width = w;
  geometry.height = h;
  geometry.resolution = 0.05;
  OccupancyGrid out(geometry);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) out.at(x, y) = g.ValueOr(x0 + x, y0 + y);
  }
  return out;
}

struct Content {
  int known = 0, occupied = 0;
};
Content CountContent(const OccupancyGrid& g, int x0, int y0, int w, int h) {
  Content c;
  for (int y = y0; y < y0 + h; ++y) {
    for (int x = x0; x < x0 + w; ++x) {
      const int8_t v = g.ValueOr(x, y);
      if (v >= 0) ++c.known;
      if (v >= 50) ++c.occupied;
    }
  }
  return c;
}

// Rotates src by theta about its centre into a canvas of size w x h (nearest neighbour) and
// returns the transform from canvas cells to src cells.
OccupancyGrid Rotate(const OccupancyGrid& src, double theta, int w, int h, double shift_x,
                     double shift_y, Rigid2* canvas_to_src) {
  mrslam::GridGeometry geometry;
  geometry.width = w;
  geometry.height = h;
  geometry.resolution = src.resolution();
  OccupancyGrid out(geometry);
  const double scx = (src.width() - 1) * 0.5, scy = (src.height() - 1) * 0.5;
  const double ccx = (w - 1) * 0.5 + shift_x, ccy = (h - 1) * 0.5 + shift_y;
  // canvas p -> src q = R(-theta) (p - cc) + sc
  const Rigid2 to_src = Rigid2(scx, scy, 0.0) * Rigid2(0, 0, -theta) * Rigid2(-ccx, -ccy, 0.0);
  const double c = std::cos(-theta), s = std::sin(-theta);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const double qx = c * (x - ccx) - s * (y - ccy) + scx;
      const double qy = s * (x - ccx) + c * (y - ccy) + scy;
      out.at(x, y) =
          src.ValueOr(static_cast<int>(std::lround(qx)), static_cast<int>(std::lround(qy)));
    }
  }
  *canvas_to_src = to_src;
  return out;
}

// Unexplored blobs, dropped wall cells and speckle.
void Degrade(OccupancyGrid* g, std::mt19937_64& rng, double strength) {
  if (strength <= 0.0) return;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int blobs = static_cast<int>(std::lround(3 * strength));
  for (int k = 0; k < blobs; ++k) {
    const int cx = static_cast<int>(u(rng) * g->width()),
              cy = static_cast<int>(u(rng) * g->height());
    const int r = 6 + static_cast<int>(u(rng) * 14);
    for (int y = cy - r; y <= cy + r; ++y) {
      for (int x = cx - r; x <= cx + r; ++x) {
        if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r && g->geometry.Contains(x, y)) {
          g->at(x, y) = mrslam::kCellUnknown;
        }
      }
    }
  }
  const double drop = 0.05 * strength, speckle = 0.002 * strength;
  for (int8_t& v : g->cells) {
    if (v >= 50) {
      if (u(rng) < drop) v = mrslam::kCellFree;
    } else if (v == 0) {
      if (u(rng) < speckle) v = mrslam::kCellOccupied;
    }
  }
}

// Finds a window of the map with enough content; false when none is found.
bool PickWindow(const OccupancyGrid& g, int w, int h, std::mt19937_64& rng, int* x0, int* y0) {
  if (g.width() < w || g.height() < h) return false;
  std::uniform_int_distribution<int> px(0, g.width() - w), py(0, g.height() - h);
  for (int attempt = 0; attempt < 200; ++attempt) {
    *x0 = px(rng);
    *y0 = py(rng);
    const Content c = CountContent(g, *x0, *y0, w, h);
    if (c.known > 0.3 * w * h && c.occupied > 0.01 * w * h) return true;
  }
  return false;
}

// A pair of windows overlapping by `overlap` of their area, B rotated and shifted.
bool MakePositive(const SourceMap& map, int size, double overlap, std::mt19937_64& rng,
                  double degrade, bool square_canvas, BenchPair* pair) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int d = static_cast<int>(std::lround((1.0 - overlap) * size));
  for (int attempt = 0; attempt < 50; ++attempt) {
    int dir = static_cast<int>(u(rng) * 4) % 4;
    // Shift along an axis the map is long enough for.
    if (dir < 2 && map.grid.width() < size + d) dir += 2;
    if (dir >= 2 && map.grid.height() < size + d) dir -= 2;
    const int dx = dir == 0 ? d : (dir == 1 ? -d : 0), dy = dir == 2 ? d : (dir == 3 ? -d : 0);
    const int span_w = size + std::abs(dx), span_h = size + std::abs(dy);
    int sx, sy;
    if (!PickWindow(map.grid, span_w, span_h, rng, &sx, &sy)) return false;
    const int ax = sx + (dx < 0 ? -dx : 0), ay = sy + (dy < 0 ? -dy : 0);
    const int bx = ax + dx, by = ay + dy;
    // The overlap itself must hold walls, or no method could place B.
    const int ox0 = std::max(ax, bx), oy0 = std::max(ay, by);
    const int ow = size - std::abs(dx), oh = size - std::abs(dy);
    const Content oc = CountContent(map.grid, ox0, oy0, ow, oh);
    const Content ac = CountContent(map.grid, ax, ay, size, size);
    const Content bc = CountContent(map.grid, bx, by, size, size);
    if (oc.occupied < 0.004 * size * size || oc.known < 0.25 * ow * oh) continue;
    if (ac.known < 0.3 * size * size || bc.known < 0.3 * size * size) continue;
    pair->a = Crop(map.grid, ax, ay, size, size);
    const OccupancyGrid b_window = Crop(map.grid, bx, by, size, size);
    const double theta = NormalizeAngle(u(rng) * 2.0 * M_PI);
    int cw = size, ch = size;
    if (!square_canvas) {
      const double ext = size * (std::fabs(std::cos(theta)) + std::fabs(std::sin(theta)));
      cw = ch = static_cast<int>(std::ceil(ext)) + 20;
    }
    const double shx = (u(rng) - 0.5) * 20.0, shy = (u(rng) - 0.5) * 20.0;
    Rigid2 canvas_to_window;
    pair->b = Rotate(b_window, theta, cw, ch, shx, shy, &canvas_to_window);
    // window B cells -> A cells: + (bx - ax, by - ay).
    pair->truth = Rigid2(bx - ax, by - ay, 0.0) * canvas_to_window;
    Degrade(&pair->a, rng, degrade);
    Degrade(&pair->b, rng, degrade);
    pair->positive = true;
    pair->overlap = overlap;
    char label[128];
    std::snprintf(label, sizeof(label), "%s ov%.0f%% th%.1f", map.name.c_str(), overlap * 100,
                  theta * 180 / M_PI);
    pair->label = label;
    return true;
  }
  return false;
}

bool MakeNegative(const SourceMap& ma, const SourceMap& mb, int size, std::mt19937_64& rng,
                  double degrade, BenchPair* pair) {
  int ax, ay, bx, by;
  if (!PickWindow(ma.grid, size, size, rng, &ax, &ay)) return false;
  if (!PickWindow(mb.grid, size, size, rng, &bx, &by)) return false;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  pair->a = Crop(ma.grid, ax, ay, size, size);
  const OccupancyGrid b_window = Crop(mb.grid, bx, by, size, size);
  const double theta = NormalizeAngle(u(rng) * 2.0 * M_PI);
  const double ext = size * (std::fabs(std::cos(theta)) + std::fabs(std::sin(theta)));
  const int cw = static_cast<int>(std::ceil(ext)) + 20;
  Rigid2 unused;
  pair->b = Rotate(b_window, theta, cw, cw, 0.0, 0.0, &unused);
  Degrade(&pair->a, rng, degrade);
  Degrade(&pair->b, rng, degrade);
  pair->positive = false;
  pair->label = ma.name + " vs " + mb.name;
  return true;
}

// Windows of a real re-mapped pair: A from map_a, B from map_b at the place that overlaps A's
// window by `overlap`, rotated by theta. No synthetic degradation: the maps differ as real
// re-mapped maps do. b_to_a takes map_b's cells to map_a's (an integer shift).
bool MakeRealPositive(const SourceMap& map_a, const SourceMap& map_b, int b_to_a_x, int b_to_a_y,
                      int size, double overlap, double theta, std::mt19937_64& rng,
                      BenchPair* pair) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int d = static_cast<int>(std::lround((1.0 - overlap) * size));
  for (int attempt = 0; attempt < 200; ++attempt) {
    const int dir = static_cast<int>(u(rng) * 4) % 4;
    const int dx = dir == 0 ? d : (dir == 1 ? -d : 0), dy = dir == 2 ? d : (dir == 3 ? -d : 0);
    int ax, ay;
    if (!PickWindow(map_a.grid, size, size, rng, &ax, &ay)) return false;
    const int bx = ax + dx, by = ay + dy;  // B's window, in map_a's cells
    const int ox0 = std::max(ax, bx), oy0 = std::max(ay, by);
    const int ow = size - std::abs(dx), oh = size - std::abs(dy);
    const Content oc = CountContent(map_a.grid, ox0, oy0, ow, oh);
    const Content bc = CountContent(map_b.grid, bx - b_to_a_x, by - b_to_a_y, size, size);
    if (oc.occupied < 0.004 * size * size || oc.known < 0.25 * ow * oh) continue;
    if (bc.known < 0.3 * size * size || bc.occupied < 0.01 * size * size) continue;
    pair->a = Crop(map_a.grid, ax, ay, size, size);
    const OccupancyGrid b_window = Crop(map_b.grid, bx - b_to_a_x, by - b_to_a_y, size, size);
    const double ext = size * (std::fabs(std::cos(theta)) + std::fabs(std::sin(theta)));
    const int cw = static_cast<int>(std::ceil(ext)) + 20;
    Rigid2 canvas_to_window;
    pair->b = Rotate(b_window, theta, cw, cw, 0.0, 0.0, &canvas_to_window);
    pair->truth = Rigid2(bx - ax, by - ay, 0.0) * canvas_to_window;
    pair->positive = true;
    pair->source = "real";
    pair->overlap = overlap;
    char label[128];
    std::snprintf(label, sizeof(label), "real %s ov%.0f%% th%.1f", map_a.name.c_str(),
                  overlap * 100, theta * 180 / M_PI);
    pair->label = label;
    return true;
  }
  return false;
}

// The five rotations of B in the real and log pairs: 13 degrees plus multiples of 72.
double RealPairTheta(int k) { return NormalizeAngle((13.0 + 72.0 * k) * M_PI / 180.0); }
constexpr int kRealPairRotations = 5;

// Five rotated window pairs from each real re-mapped pair found under maps_dir.
std::vector<BenchPair> MakeRealPairs(const std::string& maps_dir, int size, std::mt19937_64& rng) {
  std::vector<BenchPair> pairs;
  for (const RealPairSpec& spec : kRealPairs) {
    const fs::path folder = fs::path(maps_dir) / spec.folder;
    SourceMap a, b;
    try {
      a = {spec.folder, mrslam::LoadMapImage((folder / spec.file_a).string()).grid};
      b = {spec.folder, mrslam::LoadMapImage((folder / spec.file_b).string()).grid};
    } catch (const mrslam::InputError& e) {
      std::cerr << "skipping the real pair in " << folder << ": " << e.what() << "\n";
      continue;
    }
    // Grid rows count from the image's bottom: B's row y is A's y + (Ha - Hb - dr).
    const int shift_x = spec.dc, shift_y = a.grid.height() - b.grid.height() - spec.dr;
    for (int k = 0; k < kRealPairRotations; ++k) {
      BenchPair p;
      const double theta = RealPairTheta(k);
      if (MakeRealPositive(a, b, shift_x, shift_y, size, 0.5, theta, rng, &p)) {
        p.half = HalfOf(spec.folder);
        pairs.push_back(std::move(p));
      }
    }
  }
  return pairs;
}

// Each pair of log maps at the real pairs' five rotations (B turned on a canvas of its own).
std::vector<BenchPair> MakeLogPairs(const std::string& logs_dir) {
  std::vector<BenchPair> pairs;
  for (mrslam::merge::LogMapPair& log_pair :
       mrslam::merge::MakeLogMapPairs(logs_dir, mrslam::merge::LogMapPairOptions())) {
    const OccupancyGrid& b = log_pair.b;
    for (int k = 0; k < kRealPairRotations; ++k) {
      const double theta = RealPairTheta(k);
      const double ext = std::max(b.width(), b.height()) *
                         (std::fabs(std::cos(theta)) + std::fabs(std::sin(theta)));
      const int canvas = static_cast<int>(std::ceil(ext)) + 20;
      BenchPair p;
      Rigid2 canvas_to_b;
      p.a = log_pair.a;
      p.b = Rotate(b, theta, canvas, canvas, 0.0, 0.0, &canvas_to_b);
      p.truth = log_pair.truth * canvas_to_b;
      p.source = "log";
      p.half = HalfOfLog(log_pair.log);
      p.tolerance_cells = (0.5 + log_pair.truth_uncertainty_m) / b.resolution();
      p.tolerance_deg = 5.0;
      char label[128];
      std::snprintf(label, sizeof(label), "%s (%.0f m2, drift %.2f m) th%.1f",
                    log_pair.label.c_str(), log_pair.shared_m2, log_pair.truth_uncertainty_m,
                    theta * 180 / M_PI);
      p.label = label;
      pairs.push_back(std::move(p));
    }
  }
  return pairs;
}

// Mean distance between where the estimate and the truth put B's known cells.
double MeanPointError(const OccupancyGrid& b, const Rigid2& estimate, const Rigid2& truth) {
  double sum = 0;
  int n = 0;
  for (int y = 0; y < b.height(); y += 4) {
    for (int x = 0; x < b.width(); x += 4) {
      if (b.at(x, y) < 0) continue;
      sum += (estimate * Eigen::Vector2d(x, y) - truth * Eigen::Vector2d(x, y)).norm();
      ++n;
    }
  }
  return n > 0 ? sum / n : 0.0;
}

double Median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The figures of one method on one group of pairs (a half, or a half's real pairs).
struct GroupStats {
  int positives = 0, correct = 0, wrong_accepts = 0, negatives = 0, false_accepts = 0;
  std::vector<double> err_cells, err_deg, ms;
  std::map<std::string, int> correct_by_stage;  // which stage made each correct merge
};

struct MethodStats {
  std::string method;
  std::map<std::string, GroupStats> groups;  // "tuning", "validation", "mixed", "real ..."
  std::vector<double> ms_1024, wall, wall_1024;
  std::vector<double> stages_1024[8];
  std::vector<double> best_1024;
  int positives_1024 = 0, correct_1024 = 0;
  std::map<std::string, int> reasons;
};

std::string GroupOf(const BenchPair& pair) {
  return pair.source.empty() ? HalfName(pair.half) : pair.source + " " + HalfName(pair.half);
}

void Record(const BenchPair& pair, const mrslam::merge::MergeResult& r, bool correct, double err,
            double err_deg, GroupStats* g) {
  g->ms.push_back(r.cpu_ms);
  if (pair.positive) {
    ++g->positives;
    g->correct += correct;
    if (r.accepted && !correct) ++g->wrong_accepts;
    if (correct) {
      g->err_cells.push_back(err);
      g->err_deg.push_back(err_deg);
      ++g->correct_by_stage[r.stage.empty() ? "first" : r.stage];
    }
  } else {
    ++g->negatives;
    if (r.accepted) ++g->false_accepts;
  }
}

void Evaluate(const mrslam::merge::MapMatcher& matcher, const BenchPair& pair, bool big,
              bool verbose, int repeats, MethodStats* stats) {
  const mrslam::merge::MergeResult r = matcher.Match(pair.a, pair.b);
  if (big) {
    stats->ms_1024.push_back(r.cpu_ms);
    // Best of `repeats` runs: the cost of the merge itself, without other processes'
    // interference on a shared machine.
    double best = r.cpu_ms;
    for (int k = 1; k < repeats; ++k) best = std::min(best, matcher.Match(pair.a, pair.b).cpu_ms);
    stats->best_1024.push_back(best);
    for (int k = 0; k < 8; ++k) stats->stages_1024[k].push_back(r.stage_ms[k]);
  }
  (big ? stats->wall_1024 : stats->wall).push_back(r.time_ms);
  if (!r.accepted) ++stats->reasons[mrslam::merge::RejectReasonName(r.reason)];
  bool correct = false;
  double err = 0, err_deg = 0;
  if (pair.positive) {
    err = MeanPointError(pair.b, r.cells_b_to_a, pair.truth);
    err_deg = std::fabs(NormalizeAngle(r.cells_b_to_a.angle() - pair.truth.angle())) * 180 / M_PI;
    correct = r.accepted && err <= pair.tolerance_cells && err_deg <= pair.tolerance_deg;
  }
  if (big) {
    ++stats->positives_1024;
    stats->correct_1024 += correct;
  } else {
    Record(pair, r, correct, err, err_deg, &stats->groups[GroupOf(pair)]);
  }
  if (verbose) {
    std::printf(
        "  %-6s %-40s %s %-22s %-8s c %4d/%4d cand %5d sim %.3f inl %3d wall %.2f err %.2f/%.2f "
        "%.1f ms %s\n",
        stats->method.c_str(), pair.label.c_str(), r.accepted ? "ACC" : "rej",
        mrslam::merge::RejectReasonName(r.reason), r.stage.c_str(), r.corners_a, r.corners_b,
        r.candidates, r.similarity, r.inliers, r.wall_agreement, err, err_deg, r.cpu_ms,
        pair.positive ? (correct ? "ok" : (r.accepted ? "WRONG" : ""))
                      : (r.accepted ? "FALSE" : ""));
    if (!r.accepted) std::printf("         %s\n", r.detail.c_str());
  }
}

// The synthetic pairs of every half together, mixed negatives included.
GroupStats AllSynthetic(const MethodStats& s) {
  GroupStats all;
  for (const auto& [name, g] : s.groups) {
    if (name.rfind("real", 0) == 0 || name.rfind("log", 0) == 0) continue;
    all.positives += g.positives;
    all.correct += g.correct;
    all.wrong_accepts += g.wrong_accepts;
    all.negatives += g.negatives;
    all.false_accepts += g.false_accepts;
    all.err_cells.insert(all.err_cells.end(), g.err_cells.begin(), g.err_cells.end());
    all.err_deg.insert(all.err_deg.end(), g.err_deg.begin(), g.err_deg.end());
    all.ms.insert(all.ms.end(), g.ms.begin(), g.ms.end());
    for (const auto& [stage, n] : g.correct_by_stage) all.correct_by_stage[stage] += n;
  }
  return all;
}

cv::Mat ToGrey(const OccupancyGrid& g) {
  cv::Mat m(g.height(), g.width(), CV_8UC1);
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      const int8_t v = g.at(x, y);
      m.at<unsigned char>(y, x) = v < 0 ? 205 : (v >= 50 ? 0 : 254);
    }
  }
  return m;
}

template <typename F>
double TimeMs(F&& f, int repeats) {
  std::vector<double> times;
  for (int i = 0; i < repeats; ++i) {
    const double t0 = mrslam::merge::ThreadCpuMs();
    f();
    times.push_back(mrslam::merge::ThreadCpuMs() - t0);
  }
  return Median(times);
}

// One map's row of Tables 1 and 2.
struct TableRow {
  std::string name;
  double ours, harris, shi, fast, desc_ours, desc_orb, desc_sift;
  size_t n_ours, n_harris, n_shi, n_fast;
};

TableRow MeasureTableRow(const SourceMap& m, int repeats) {
  using namespace mrslam::merge;
  const CornerDetector detector{CornerDetectorOptions()};
  const CylindricalDescriptor descriptor{CylindricalDescriptorOptions()};
  TableRow row;
  row.name = m.name;
  const ClassifiedGrid cg = ClassifyGrid(m.grid);
  const cv::Mat grey = ToGrey(m.grid);
  std::vector<Corner> corners;
  row.ours = TimeMs([&] { corners = detector.Detect(ClassifyGrid(m.grid)); }, repeats);
  row.n_ours = corners.size();
  cv::Mat harris;
  row.harris = TimeMs([&] { cv::cornerHarris(grey, harris, 2, 3, 0.04); }, repeats);
  {
    double maxv;
    cv::minMaxLoc(harris, nullptr, &maxv);
    row.n_harris = static_cast<size_t>(cv::countNonZero(harris > 0.01 * maxv));
  }
  std::vector<cv::Point2f> shi;
  row.shi = TimeMs([&] { cv::goodFeaturesToTrack(grey, shi, 5000, 0.01, 3); }, repeats);
  row.n_shi = shi.size();
  std::vector<cv::KeyPoint> fast;
  cv::Ptr<cv::ORB> orb = cv::ORB::create(5000);
  row.fast = TimeMs([&] { orb->detect(grey, fast); }, repeats);
  row.n_fast = fast.size();
  // Table 2: describing the same number of points with each descriptor.
  std::vector<cv::KeyPoint> kps;
  for (const Corner& c : corners)
    kps.emplace_back(cv::Point2f(c.x, c.y), 31.f, c.orientation * 180 / M_PI);
  std::vector<Descriptor> desc;
  row.desc_ours = TimeMs([&] { desc = descriptor.DescribeAll(cg, corners); }, repeats);
  cv::Mat d;
  row.desc_orb = TimeMs(
      [&] {
        std::vector<cv::KeyPoint> k = kps;
        orb->compute(grey, k, d);
      },
      repeats);
  cv::Ptr<cv::SIFT> sift = cv::SIFT::create();
  row.desc_sift = TimeMs(
      [&] {
        std::vector<cv::KeyPoint> k = kps;
        for (auto& p : k) p.size = 8.f;
        sift->compute(grey, k, d);
      },
      repeats);
  return row;
}

void PrintTables(const std::vector<SourceMap>& maps, int repeats) {
  std::printf(
      "\nTable 1: corner detection on whole maps (median CPU ms over %d runs; points found)\n",
      repeats);
  std::printf("%-20s %11s %16s %16s %16s %16s\n", "map", "size", "ours", "Harris", "Shi-Tomasi",
              "FAST(ORB)");
  std::vector<TableRow> rows;
  for (const SourceMap& m : maps) rows.push_back(MeasureTableRow(m, repeats));
  for (size_t i = 0; i < rows.size(); ++i) {
    const TableRow& r = rows[i];
    char size[32];
    std::snprintf(size, sizeof(size), "%dx%d", maps[i].grid.width(), maps[i].grid.height());
    std::printf("%-20s %11s %8.2f (%5zu) %8.2f (%5zu) %8.2f (%5zu) %8.2f (%5zu)\n", r.name.c_str(),
                size, r.ours, r.n_ours, r.harris, r.n_harris, r.shi, r.n_shi, r.fast, r.n_fast);
  }
  std::printf("\nTable 2: describing our corners (median CPU ms over %d runs)\n", repeats);
  std::printf("%-20s %8s %12s %12s %12s\n", "map", "corners", "cylindrical", "ORB", "SIFT");
  for (const TableRow& r : rows) {
    std::printf("%-20s %8zu %12.2f %12.2f %12.2f\n", r.name.c_str(), r.n_ours, r.desc_ours,
                r.desc_orb, r.desc_sift);
  }
}

// The bench's command line.
struct BenchConfig {
  std::string maps_dir =
      mrslam::DataDirectory(std::string(MRSLAM_SOURCE_DIR) + "/../shared") + "/maps";
  std::string methods = "paper,akaze,orb";
  bool json = false, quick = false, verbose = false, no_tables = false;
  int pairs_per_cell = 6, window = 360, negatives_per_map = 12, big_pairs = 6, repeats_1024 = 3;
  double degrade = 1.0;
  uint64_t seed = 7;
  std::string split = "all";
  int real_window = 512;
  std::string logs_dir =
      mrslam::DataDirectory(std::string(MRSLAM_SOURCE_DIR) + "/../shared") + "/logs";
  bool no_logs = false;
  // Tuning knobs of the paper matcher (defaults: PaperMatcherOptions' own).
  mrslam::merge::PaperMatcherOptions tuned;
};

void AddOptions(CLI::App* app, BenchConfig* c) {
  app->add_option("--maps-dir", c->maps_dir,
                  "folder of map folders (default $MRSLAM_DATA_DIR/maps, else ../shared/maps)");
  app->add_option(
      "--methods", c->methods,
      "comma-separated: paper,paper-first,paper-fallback,paper-rigid,paper-exact,akaze,orb");
  app->add_option("--pairs", c->pairs_per_cell, "positive pairs per map and overlap");
  app->add_option("--negatives", c->negatives_per_map, "non-overlapping pairs per map");
  app->add_option("--window", c->window, "window size in cells");
  app->add_option("--big-pairs", c->big_pairs, "1024 x 1024 pairs");
  app->add_option("--repeat-1024", c->repeats_1024,
                  "runs per 1024 x 1024 pair for the best-of time");
  app->add_option("--degrade", c->degrade, "degradation strength (0: none)");
  app->add_option("--seed", c->seed, "random seed");
  app->add_option("--split", c->split,
                  "tuning | validation | all: the halves of docs/data_split.md to run on")
      ->check(CLI::IsMember({"tuning", "validation", "all"}));
  app->add_option("--real-window", c->real_window, "window size of the real re-mapped pairs");
  app->add_option("--logs-dir", c->logs_dir,
                  "CARMEN logs whose stretches the SLAM maps into log pairs (default "
                  "$MRSLAM_DATA_DIR/logs, else ../shared/logs)");
  app->add_flag("--no-logs", c->no_logs, "skip the log pairs (and their SLAM runs)");
  app->add_flag("--json", c->json, "print one JSON object");
  app->add_flag("--quick", c->quick, "fewer pairs, no tables");
  app->add_flag("--verbose", c->verbose, "print every pair");
  app->add_flag("--no-tables", c->no_tables, "skip Tables 1 and 2");
}

void AddPaperOptions(CLI::App* app, mrslam::merge::PaperMatcherOptions* t) {
  app->add_option("--max-unknown", t->corners.max_unknown_fraction, "paper: corner ring unknown");
  app->add_option("--min-angle", t->corners.min_corner_angle_deg, "paper: corner angle min");
  app->add_option("--max-angle", t->corners.max_corner_angle_deg, "paper: corner angle max");
  app->add_option("--ring-radius", t->corners.ring_radius, "paper: corner ring radius");
  app->add_option("--radius", t->descriptor.max_radius, "paper: descriptor radius");
  app->add_option("--max-corners", t->corners.max_corners, "paper: corners kept");
  app->add_option("--rings", t->descriptor.rings, "paper: descriptor rings");
  app->add_option("--per-corner", t->max_candidates_per_corner, "paper: candidates per corner");
  app->add_option("--min-agree", t->consistency.min_wall_agreement, "paper: wall agreement");
  app->add_option("--min-walls", t->consistency.min_agreeing_walls, "paper: agreeing walls");
  app->add_option("--drift", t->consistency.drift_per_cell,
                  "paper: wall tolerance growth per cell from the anchor");
  app->add_option("--max-tolerance", t->consistency.max_wall_tolerance,
                  "paper: largest wall tolerance (cells)");
  app->add_option("--iterations", t->ransac.iterations, "paper: RANSAC iterations");
  app->add_option("--hypotheses", t->ransac.hypotheses, "paper: hypotheses");
}

void ApplyQuick(BenchConfig* c) {
  if (!c->quick) return;
  c->pairs_per_cell = 2;
  c->negatives_per_map = 2;
  c->big_pairs = 2;
  c->repeats_1024 = 1;
  c->no_tables = true;
}

// The matchers named in `methods`; false (with the reason on stderr) on an unknown name.
bool CreateMatchers(const BenchConfig& c,
                    std::vector<std::unique_ptr<mrslam::merge::MapMatcher>>* matchers) {
  std::stringstream ss(c.methods);
  std::string token;
  while (std::getline(ss, token, ',')) {
    try {
      if (token == "paper" || token == "paper-first" || token == "paper-fallback" ||
          token == "paper-rigid") {
        // paper-first: the first stage alone; paper-fallback: without the dense and drift
        // stages; paper-rigid: without the drift stage.
        mrslam::merge::StagedMatcherOptions staged;
        staged.first = c.tuned;
        staged.fallback_enabled = token != "paper-first";
        staged.dense_enabled = token == "paper" || token == "paper-rigid";
        staged.drift_enabled = token == "paper";
        matchers->push_back(std::make_unique<mrslam::merge::StagedMatcher>(staged, token));
      } else {
        matchers->push_back(mrslam::merge::CreateMatcher(token));
      }
    } catch (const std::invalid_argument& e) {
      std::cerr << e.what() << "\n";
      return false;
    }
  }
  return true;
}

// Positive pairs of every map at each overlap, then negative pairs of different maps.
std::vector<BenchPair> MakeSyntheticPairs(const std::vector<SourceMap>& maps, const BenchConfig& c,
                                          std::mt19937_64& rng) {
  std::vector<BenchPair> pairs;
  const double overlaps[] = {0.3, 0.5, 0.7};
  for (const SourceMap& m : maps) {
    for (double overlap : overlaps) {
      for (int k = 0; k < c.pairs_per_cell; ++k) {
        BenchPair p;
        if (MakePositive(m, c.window, overlap, rng, c.degrade, false, &p)) {
          p.half = HalfOf(m.name);
          pairs.push_back(std::move(p));
        }
      }
    }
  }
  for (size_t i = 0; i < maps.size(); ++i) {
    for (int k = 0; k < c.negatives_per_map; ++k) {
      const size_t j = (i + 1 + k % (maps.size() - 1)) % maps.size();
      BenchPair p;
      if (MakeNegative(maps[i], maps[j], c.window, rng, c.degrade, &p)) {
        const Half hi = HalfOf(maps[i].name), hj = HalfOf(maps[j].name);
        p.half = hi == hj ? hi : Half::kMixed;
        pairs.push_back(std::move(p));
      }
    }
  }
  return pairs;
}

// 1024 x 1024 positive pairs from the maps large enough for them, for the timings.
std::vector<BenchPair> MakeBigPairs(const std::vector<SourceMap>& maps, const BenchConfig& c,
                                    std::mt19937_64& rng) {
  std::vector<BenchPair> big;
  std::vector<const SourceMap*> large;
  for (const SourceMap& m : maps) {
    if (m.grid.width() >= 1536 && m.grid.height() >= 1024) large.push_back(&m);
  }
  for (int k = 0; k < c.big_pairs && !large.empty(); ++k) {
    BenchPair p;
    if (MakePositive(*large[k % large.size()], 1024, 0.5, rng, c.degrade, true, &p)) {
      big.push_back(std::move(p));
    }
  }
  return big;
}

// The pairs are drawn for every map, then filtered: a half's pairs are the same whichever
// --split is asked for.
void KeepSplit(const std::string& split, std::vector<BenchPair>* pairs) {
  const auto wanted = [&](const BenchPair& p) {
    if (split == "all") return true;
    return p.half == (split == "tuning" ? Half::kTuning : Half::kValidation);
  };
  pairs->erase(
      std::remove_if(pairs->begin(), pairs->end(), [&](const BenchPair& p) { return !wanted(p); }),
      pairs->end());
}

// The groups that some method has pairs of, in report order.
std::vector<std::string> GroupNames(const std::vector<MethodStats>& stats) {
  std::vector<std::string> group_names;
  for (const char* g : {"tuning", "validation", "mixed", "real tuning", "real validation",
                        "log tuning", "log validation"}) {
    for (const MethodStats& s : stats) {
      if (s.groups.count(g)) {
        group_names.push_back(g);
        break;
      }
    }
  }
  return group_names;
}

nlohmann::json Num(double v) { return std::isnan(v) ? nlohmann::json() : nlohmann::json(v); }

nlohmann::json GroupJson(const GroupStats& g) {
  nlohmann::json j;
  j["positives"] = g.positives;
  j["correct"] = g.correct;
  j["wrong_accepts"] = g.wrong_accepts;
  j["negatives"] = g.negatives;
  j["false_accepts"] = g.false_accepts;
  j["median_err_cells"] = Num(Median(g.err_cells));
  j["median_err_deg"] = Num(Median(g.err_deg));
  j["median_ms"] = Num(Median(g.ms));
  j["correct_by_stage"] = g.correct_by_stage;
  return j;
}

void PrintJson(const std::string& split, const std::vector<MethodStats>& stats) {
  const std::vector<std::string> group_names = GroupNames(stats);
  nlohmann::json out;
  out["split"] = split;
  out["tuning_maps"] = kTuningMaps;
  out["validation_maps"] = kValidationMaps;
  out["methods"] = nlohmann::json::array();
  for (const MethodStats& s : stats) {
    nlohmann::json j = GroupJson(AllSynthetic(s));
    j["method"] = s.method;
    j["median_ms_1024"] = Num(Median(s.ms_1024));
    j["best_ms_1024"] = Num(Median(s.best_1024));
    for (const std::string& g : group_names) {
      if (s.groups.count(g)) j["groups"][g] = GroupJson(s.groups.at(g));
    }
    out["methods"].push_back(j);
  }
  std::cout << out.dump() << std::endl;
}

void PrintHeader(const BenchConfig& c, size_t num_maps, size_t num_pairs, size_t num_big) {
  std::printf(
      "mrslam-bench-merge: split %s, %zu maps, %zu pairs (%d cells, overlap 30/50/70%%; real "
      "pairs %d cells, 50%%), %zu 1024x1024 pairs, degrade %.1f, seed %llu, one thread\n",
      c.split.c_str(), num_maps, num_pairs, c.window, c.real_window, num_big, c.degrade,
      static_cast<unsigned long long>(c.seed));
  std::printf("tuning maps:");
  for (const char* m : kTuningMaps) std::printf(" %s", m);
  std::printf("; validation maps:");
  for (const char* m : kValidationMaps) std::printf(" %s", m);
}

void PrintGroupRow(const std::string& method, const std::string& name, const GroupStats& g) {
  std::printf("%-12s %-16s %9d %9d %6.1f%% %10d %7d %10d %9.2f %9.2f %10.1f ", method.c_str(),
              name.c_str(), g.positives, g.correct,
              g.positives ? 100.0 * g.correct / g.positives : 0.0, g.wrong_accepts, g.negatives,
              g.false_accepts, Median(g.err_cells), Median(g.err_deg), Median(g.ms));
  for (const auto& [stage, n] : g.correct_by_stage) std::printf(" %s=%d", stage.c_str(), n);
  std::printf("\n");
}

void PrintGroupTable(const std::vector<MethodStats>& stats) {
  std::printf("\n\n%-12s %-16s %9s %9s %7s %10s %7s %10s %9s %9s %10s  %s\n", "method", "pairs",
              "positives", "correct", "rate", "wrong_acc", "negat.", "false_acc", "err_cell",
              "err_deg", "median_ms", "correct by stage");
  const std::vector<std::string> group_names = GroupNames(stats);
  for (const MethodStats& s : stats) {
    for (const std::string& g : group_names) {
      if (s.groups.count(g)) PrintGroupRow(s.method, g, s.groups.at(g));
    }
    PrintGroupRow(s.method, "all synthetic", AllSynthetic(s));
  }
}

void PrintTimings(const std::vector<MethodStats>& stats, int repeats_1024) {
  std::printf("\n1024x1024 pairs (all maps; timing): median CPU ms");
  for (const MethodStats& s : stats) std::printf("  %s %.1f", s.method.c_str(), Median(s.ms_1024));
  // The speed target is relative to m-explore's pipeline in the same run.
  for (const MethodStats& s : stats) {
    if (s.method == "akaze" || stats.empty() || Median(s.ms_1024) <= 0.0) continue;
    for (const MethodStats& k : stats) {
      if (k.method == "akaze") {
        std::printf("  (akaze / %s: %.1fx)", s.method.c_str(),
                    Median(k.ms_1024) / Median(s.ms_1024));
      }
    }
  }
  std::printf(
      "\nms are CPU time of the merging thread; median wall-clock ms (this machine's load"
      " included):");
  for (const MethodStats& s : stats) {
    std::printf("  %s %.1f / %.1f (1024)", s.method.c_str(), Median(s.wall), Median(s.wall_1024));
  }
  for (const MethodStats& s : stats) {
    if (s.method.rfind("paper", 0) != 0 || s.stages_1024[0].empty()) continue;
    std::printf(
        "\n%s stages at 1024x1024 (median CPU ms): detect %.1f, describe %.1f, "
        "candidates %.1f, RANSAC %.1f, verify %.1f, fallback %.1f, dense %.1f, drift %.1f",
        s.method.c_str(), Median(s.stages_1024[0]), Median(s.stages_1024[1]),
        Median(s.stages_1024[2]), Median(s.stages_1024[3]), Median(s.stages_1024[4]),
        Median(s.stages_1024[5]), Median(s.stages_1024[6]), Median(s.stages_1024[7]));
  }
  std::printf("\nmedian over the 1024x1024 pairs of each pair's best of %d runs (CPU ms):",
              repeats_1024);
  for (const MethodStats& s : stats)
    std::printf("  %s %.1f", s.method.c_str(), Median(s.best_1024));
}

void PrintCorrectAndReasons(const std::vector<MethodStats>& stats) {
  std::printf("\n1024x1024 pairs correct:");
  for (const MethodStats& s : stats)
    std::printf("  %s %d/%d", s.method.c_str(), s.correct_1024, s.positives_1024);
  std::printf("\nrejection reasons:\n");
  for (const MethodStats& s : stats) {
    std::printf("  %-12s", s.method.c_str());
    for (const auto& kv : s.reasons) std::printf(" %s=%d", kv.first.c_str(), kv.second);
    std::printf("\n");
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Benchmark of the map mergers on real maps"};
  BenchConfig config;
  AddOptions(&app, &config);
  AddPaperOptions(&app, &config.tuned);
  CLI11_PARSE(app, argc, argv);
  ApplyQuick(&config);
  cv::setNumThreads(1);  // one core, as the target says

  std::vector<SourceMap> maps;
  try {
    maps = LoadMaps(config.maps_dir);
  } catch (const std::exception& e) {
    std::cerr << "cannot read maps from " << config.maps_dir << ": " << e.what() << "\n";
    return mrslam::kExitBadInput;
  }
  if (maps.size() < 2) {
    std::cerr << "need at least two maps in " << config.maps_dir << "\n";
    return mrslam::kExitBadInput;
  }
  std::vector<std::unique_ptr<mrslam::merge::MapMatcher>> matchers;
  if (!CreateMatchers(config, &matchers)) return mrslam::kExitBadInput;

  std::mt19937_64 rng(config.seed);
  std::vector<BenchPair> pairs = MakeSyntheticPairs(maps, config, rng);
  const std::vector<BenchPair> big = MakeBigPairs(maps, config, rng);
  // The real pairs draw from their own generator, so that they do not move the others.
  std::mt19937_64 real_rng(config.seed + 1);
  for (BenchPair& p : MakeRealPairs(config.maps_dir, config.real_window, real_rng)) {
    pairs.push_back(std::move(p));
  }
  if (!config.no_logs && fs::is_directory(config.logs_dir)) {
    try {
      for (BenchPair& p : MakeLogPairs(config.logs_dir)) pairs.push_back(std::move(p));
    } catch (const mrslam::InputError& e) {
      std::cerr << "cannot make the log pairs: " << e.what() << "\n";
      return mrslam::kExitBadInput;
    }
  } else if (!config.no_logs) {
    std::cerr << "no log pairs: " << config.logs_dir << " is not a folder\n";
  }
  KeepSplit(config.split, &pairs);

  std::vector<MethodStats> stats;
  for (const auto& matcher : matchers) {
    MethodStats s;
    s.method = matcher->name();
    for (const BenchPair& p : pairs) Evaluate(*matcher, p, false, config.verbose, 1, &s);
    for (const BenchPair& p : big) {
      Evaluate(*matcher, p, true, config.verbose, config.repeats_1024, &s);
    }
    stats.push_back(std::move(s));
  }

  if (config.json) {
    PrintJson(config.split, stats);
    return 0;
  }
  PrintHeader(config, maps.size(), pairs.size(), big.size());
  PrintGroupTable(stats);
  PrintTimings(stats, config.repeats_1024);
  PrintCorrectAndReasons(stats);
  if (!config.no_tables) PrintTables(maps, 5);
  return 0;
}
