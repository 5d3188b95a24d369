#include "merge/map_matcher.h"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <stdexcept>

#include "common/errors.h"
#include "merge/feature_matcher.h"
#include "merge/paper_matcher.h"
#include "merge/staged_matcher.h"

namespace mrslam {
namespace merge {
namespace {

// 64 M cells: an 8192 x 8192 map.
constexpr double kMaxResampledCells = 64.0 * 1024 * 1024;

}  // namespace

double ThreadCpuMs() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

const char* RejectReasonName(RejectReason reason) {
  switch (reason) {
    case RejectReason::kNone:
      return "accepted";
    case RejectReason::kEmptyMap:
      return "empty_map";
    case RejectReason::kTooFewCorners:
      return "too_few_corners";
    case RejectReason::kNoCandidates:
      return "no_candidates";
    case RejectReason::kTooFewInliers:
      return "too_few_inliers";
    case RejectReason::kLowSimilarity:
      return "low_similarity";
    case RejectReason::kSmallOverlap:
      return "small_overlap";
    case RejectReason::kInconsistentOverlap:
      return "inconsistent_overlap";
    case RejectReason::kAmbiguous:
      return "ambiguous";
    case RejectReason::kLowConfidence:
      return "low_confidence";
  }
  return "unknown";
}

std::unique_ptr<MapMatcher> CreateMatcher(const std::string& method) {
  if (method == "paper") return std::make_unique<StagedMatcher>(StagedMatcherOptions(), "paper");
  if (method == "paper-first") {
    return std::make_unique<PaperMatcher>(PaperMatcherOptions(), "paper-first");
  }
  if (method == "paper-exact") {
    return std::make_unique<PaperMatcher>(PaperMatcherOptions::PaperExact(), "paper-exact");
  }
  FeatureMatcherOptions options;
  if (method == "akaze") {
    options.kind = FeatureMatcherOptions::Kind::kAkaze;
    return std::make_unique<FeatureMatcher>(options);
  }
  if (method == "orb") {
    options.kind = FeatureMatcherOptions::Kind::kOrb;
    return std::make_unique<FeatureMatcher>(options);
  }
  throw std::invalid_argument("unknown merge method '" + method + "' (expected one of " +
                              MatcherMethodList() + ")");
}

const std::vector<std::string>& MatcherMethods() {
  static const std::vector<std::string> names = {"paper", "paper-first", "paper-exact", "akaze",
                                                 "orb"};
  return names;
}

std::string MatcherMethodList() {
  std::string list;
  for (const std::string& name : MatcherMethods()) list += (list.empty() ? "" : ", ") + name;
  return list;
}

Rigid2 CellToFrameTransform(const Rigid2& cells_b_to_a, const GridGeometry& a,
                            const GridGeometry& b) {
  // p_a = origin_a + res (T((p_b - origin_b) / res - h) + h), h the half-cell offset.
  const double res = a.resolution;
  const Eigen::Vector2d h(0.5, 0.5);
  const Eigen::Rotation2Dd r = cells_b_to_a.rotation();
  const Eigen::Vector2d t =
      a.origin + res * (cells_b_to_a.translation() + h - (r * h)) - (r * b.origin);
  return Rigid2(t, cells_b_to_a.angle());
}

Rigid2 FrameToCellTransform(const Rigid2& frame_b_to_a, const GridGeometry& a,
                            const GridGeometry& b) {
  const double res = a.resolution;
  const Eigen::Vector2d h(0.5, 0.5);
  const Eigen::Rotation2Dd r = frame_b_to_a.rotation();
  // Inverse of the formula above, solved for the cell translation.
  const Eigen::Vector2d t =
      (frame_b_to_a.translation() + (r * b.origin) - a.origin) / res - h + (r * h);
  return Rigid2(t, frame_b_to_a.angle());
}

OccupancyGrid ResampleGrid(const OccupancyGrid& grid, double resolution) {
  const double scale = grid.resolution() / resolution;
  GridGeometry g = grid.geometry;
  g.resolution = resolution;
  g.width = std::max(1, static_cast<int>(std::ceil(grid.width() * scale - 1e-9)));
  g.height = std::max(1, static_cast<int>(std::ceil(grid.height() * scale - 1e-9)));
  OccupancyGrid out(g);
  std::vector<int> source_x(g.width);
  for (int x = 0; x < g.width; ++x) {
    source_x[x] = std::min(grid.width() - 1, static_cast<int>((x + 0.5) / scale));
  }
  for (int y = 0; y < g.height; ++y) {
    const int sy = std::min(grid.height() - 1, static_cast<int>((y + 0.5) / scale));
    for (int x = 0; x < g.width; ++x) out.at(x, y) = grid.at(source_x[x], sy);
  }
  return out;
}

namespace {

// Brings two grids to the finer resolution and runs `match` on them; `match` gets the two
// grids of equal resolution and returns B's cells -> A's cells.
template <typename MatchFn>
FrameEstimate AtFinerResolution(const OccupancyGrid& a, const OccupancyGrid& b,
                                const MatchFn& match) {
  FrameEstimate estimate;
  const double ra = a.resolution(), rb = b.resolution();
  if (!(ra > 0.0) || !(rb > 0.0) || !std::isfinite(ra) || !std::isfinite(rb)) {
    throw InputError("map resolution must be a positive number (got " + std::to_string(ra) +
                     " and " + std::to_string(rb) + ")");
  }
  // Resampling the coarser map must stay reasonable in size.
  const OccupancyGrid& coarse = ra < rb ? b : a;
  const double scale = std::max(ra, rb) / std::min(ra, rb);
  if (scale * coarse.width() * scale * coarse.height() > kMaxResampledCells) {
    throw InputError("map resolutions " + std::to_string(ra) + " and " + std::to_string(rb) +
                     " differ too much to resample the coarser map");
  }
  auto run = [&](const OccupancyGrid& fa, const OccupancyGrid& fb) {
    estimate.result = match(fa, fb);
    estimate.frame_b_to_a =
        CellToFrameTransform(estimate.result.cells_b_to_a, fa.geometry, fb.geometry);
  };
  if (std::fabs(ra - rb) <= 1e-9 * std::max(ra, rb)) {
    run(a, b);
  } else if (ra < rb) {
    run(a, ResampleGrid(b, ra));
  } else {
    run(ResampleGrid(a, rb), b);
  }
  return estimate;
}

}  // namespace

FrameEstimate EstimateFrameTransform(const MapMatcher& matcher, const OccupancyGrid& a,
                                     const OccupancyGrid& b) {
  return AtFinerResolution(a, b, [&](const OccupancyGrid& fa, const OccupancyGrid& fb) {
    return matcher.Match(fa, fb);
  });
}

FrameEstimate VerifyFrameTransform(const PaperMatcher& verifier, const OccupancyGrid& a,
                                   const OccupancyGrid& b, const Rigid2& frame_b_to_a) {
  return AtFinerResolution(a, b, [&](const OccupancyGrid& fa, const OccupancyGrid& fb) {
    return verifier.Verify(fa, fb, FrameToCellTransform(frame_b_to_a, fa.geometry, fb.geometry));
  });
}

}  // namespace merge
}  // namespace mrslam
