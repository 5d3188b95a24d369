#include "merge/paper_matcher.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>

#include "merge/classified_grid.h"
#include "merge/distance_field.h"

namespace mrslam {
namespace merge {
namespace {

constexpr double kDeg = M_PI / 180.0;
// The refinement looks at most this far (cells) from A's walls; the symmetric wall check
// only asks whether a wall of B is within its tolerance.
constexpr int kDistanceCap = 3;

// A descriptor pair above the candidate similarity.
struct Candidate {
  float ax, ay, bx, by;
  float rotation;  // rotation predicted by the two corners' orientations (rad)
  float similarity;
  int b_index;
};

// A 2D rigid transform kept as plain numbers for the hot loops.
struct Pose {
  double c = 1.0, s = 0.0, tx = 0.0, ty = 0.0, theta = 0.0;
  static Pose FromAngle(double theta, double tx, double ty) {
    Pose p;
    p.theta = theta;
    p.c = std::cos(theta);
    p.s = std::sin(theta);
    p.tx = tx;
    p.ty = ty;
    return p;
  }
  // Rotation about b_pivot, which lands at a_pivot.
  static Pose AboutPivot(double theta, double bx, double by, double ax, double ay) {
    const double c = std::cos(theta), s = std::sin(theta);
    return FromAngle(theta, ax - (c * bx - s * by), ay - (s * bx + c * by));
  }
  double X(double x, double y) const { return c * x - s * y + tx; }
  double Y(double x, double y) const { return s * x + c * y + ty; }
};

double WrapAngle(double a) { return NormalizeAngle(a); }

struct Hypothesis {
  Pose pose;
  int inliers = 0;
};

// Least-squares rigid fit (2D Procrustes) of B points onto A points.
bool FitRigid(const std::vector<const Candidate*>& pairs, Pose* pose) {
  if (pairs.size() < 2) return false;
  double max = 0, may = 0, mbx = 0, mby = 0;
  for (const Candidate* c : pairs) {
    max += c->ax;
    may += c->ay;
    mbx += c->bx;
    mby += c->by;
  }
  const double n = static_cast<double>(pairs.size());
  max /= n;
  may /= n;
  mbx /= n;
  mby /= n;
  double sxx = 0, sxy = 0;
  for (const Candidate* c : pairs) {
    const double bx = c->bx - mbx, by = c->by - mby, ax = c->ax - max, ay = c->ay - may;
    sxx += bx * ax + by * ay;
    sxy += bx * ay - by * ax;
  }
  if (std::fabs(sxx) + std::fabs(sxy) < 1e-9) return false;
  const double theta = std::atan2(sxy, sxx);
  *pose = Pose::AboutPivot(theta, mbx, mby, max, may);
  return true;
}

// Counts distinct corners of B whose candidate lands within the inlier distance under a
// pose. With the orientation check on, only candidates whose predicted rotation is near the
// pose's can be inliers, so candidates are bucketed by that rotation and only the buckets
// within the tolerance are scanned.
class InlierCounter {
 public:
  InlierCounter(const std::vector<Candidate>& candidates, int num_b, double inlier_distance,
                double orientation_tolerance)
      : candidates_(candidates),
        inlier_sq_(inlier_distance * inlier_distance),
        tolerance_(orientation_tolerance),
        stamp_(num_b, -1) {
    const int buckets = tolerance_ > 0.0 ? kBuckets : 1;
    buckets_.resize(buckets);
    for (size_t i = 0; i < candidates.size(); ++i) {
      buckets_[BucketOf(candidates[i].rotation)].push_back(static_cast<int>(i));
    }
  }

  int Count(const Pose& pose, std::vector<const Candidate*>* inliers) {
    ++generation_;
    int count = 0;
    const int nb = static_cast<int>(buckets_.size());
    int first = 0, last = nb - 1;
    if (nb > 1) {
      const int reach = static_cast<int>(std::ceil(tolerance_ / (2.0 * M_PI / nb)));
      const int centre = BucketOf(pose.theta);
      first = centre - reach;
      last = std::min(centre + reach, first + nb - 1);
    }
    for (int k = first; k <= last; ++k) {
      for (const int index : buckets_[((k % nb) + nb) % nb]) {
        const Candidate& c = candidates_[index];
        if (stamp_[c.b_index] == generation_) continue;
        const double dx = pose.X(c.bx, c.by) - c.ax, dy = pose.Y(c.bx, c.by) - c.ay;
        if (dx * dx + dy * dy > inlier_sq_) continue;
        if (tolerance_ > 0.0 && std::fabs(WrapAngle(pose.theta - c.rotation)) > tolerance_) {
          continue;
        }
        stamp_[c.b_index] = generation_;
        ++count;
        if (inliers) inliers->push_back(&c);
      }
    }
    return count;
  }

 private:
  static constexpr int kBuckets = 32;
  int BucketOf(double angle) const {
    const int nb = static_cast<int>(buckets_.size());
    if (nb <= 1) return 0;
    int k = static_cast<int>(std::floor((WrapAngle(angle) + M_PI) / (2.0 * M_PI) * nb));
    return std::min(nb - 1, std::max(0, k));
  }

  const std::vector<Candidate>& candidates_;
  double inlier_sq_;
  double tolerance_;
  std::vector<int> stamp_;
  int generation_ = 0;
  std::vector<std::vector<int>> buckets_;
};

// Known cells of B sampled on a lattice, for Eq. 2 over the overlap.
struct SampledCells {
  std::vector<float> x, y;
  std::vector<uint8_t> cls;
};

SampledCells SampleKnownCells(const ClassifiedGrid& g, int stride) {
  SampledCells s;
  stride = std::max(1, stride);
  for (int y = g.min_y; y <= g.max_y; y += stride) {
    for (int x = g.min_x; x <= g.max_x; x += stride) {
      const uint8_t c = g.At(x, y);
      if (c == kClassUnknown) continue;
      s.x.push_back(static_cast<float>(x));
      s.y.push_back(static_cast<float>(y));
      s.cls.push_back(c);
    }
  }
  return s;
}

// Eq. 2 over the overlap: the fraction of sampled cells of B whose class equals A's cell
// under the transform, among those known in both.
double OverlapSimilarity(const ClassifiedGrid& a, const SampledCells& b, const Pose& pose,
                         int* overlap) {
  int equal = 0, known = 0;
  const size_t n = b.x.size();
  for (size_t i = 0; i < n; ++i) {
    const int x = RoundToInt(pose.X(b.x[i], b.y[i]));
    const int y = RoundToInt(pose.Y(b.x[i], b.y[i]));
    const uint8_t ca = a.AtOr(x, y);
    if (ca == kClassUnknown) continue;
    ++known;
    equal += ca == b.cls[i];
  }
  *overlap = known;
  return known > 0 ? static_cast<double>(equal) / known : 0.0;
}

struct WallCheck {
  int agreeing = 0;
  int conflicting = 0;
  double Agreement() const {
    return agreeing + conflicting > 0 ? static_cast<double>(agreeing) / (agreeing + conflicting)
                                      : 0.0;
  }
};

// Walls of `from` (its occupied cells) under the transform, classified against `to`: near a
// wall of `to` (agreeing), in free space of `to` far from any wall (conflicting), or unknown.
WallCheck CheckWalls(const std::vector<float>& wx, const std::vector<float>& wy,
                     const ClassifiedGrid& to, const DistanceField& to_distance, const Pose& pose,
                     double tolerance) {
  WallCheck check;
  for (size_t i = 0; i < wx.size(); ++i) {
    const int x = RoundToInt(pose.X(wx[i], wy[i]));
    const int y = RoundToInt(pose.Y(wx[i], wy[i]));
    const uint8_t c = to.AtOr(x, y);
    if (c == kClassUnknown) continue;
    if (to_distance.At(x, y) <= tolerance) {
      ++check.agreeing;
    } else {
      ++check.conflicting;
    }
  }
  return check;
}

void WallCells(const ClassifiedGrid& g, std::vector<float>* wx, std::vector<float>* wy) {
  for (int y = g.min_y; y <= g.max_y; ++y) {
    const uint8_t* row = g.cells.data() + static_cast<size_t>(y) * g.width;
    for (int x = g.min_x; x <= g.max_x; ++x) {
      if (row[x] == kClassOccupied) {
        wx->push_back(static_cast<float>(x));
        wy->push_back(static_cast<float>(y));
      }
    }
  }
}

// Gauss-Newton on the distance from B's walls to A's walls, over (theta, tx, ty) about the
// walls' centroid. Walls landing in A's unknown space or far from A's walls are ignored.
Pose RefineOnDistanceField(const ClassifiedGrid& a, const DistanceField& da,
                           const std::vector<float>& wx, const std::vector<float>& wy,
                           const Pose& start, int iterations, int max_points) {
  if (wx.size() < 10) return start;
  const size_t step = std::max<size_t>(1, wx.size() / std::max(1, max_points));
  double cx = 0, cy = 0;
  int n = 0;
  for (size_t i = 0; i < wx.size(); i += step, ++n) {
    cx += wx[i];
    cy += wy[i];
  }
  cx /= n;
  cy /= n;
  double theta = start.theta;
  double px = start.X(cx, cy), py = start.Y(cx, cy);
  double max_distance = 3.0;
  for (int it = 0; it < iterations; ++it) {
    const double c = std::cos(theta), s = std::sin(theta);
    double h[3][3] = {{0}}, g[3] = {0};
    int used = 0;
    for (size_t i = 0; i < wx.size(); i += step) {
      const double bx = wx[i] - cx, by = wy[i] - cy;
      const double rx = c * bx - s * by, ry = s * bx + c * by;
      const double x = px + rx, y = py + ry;
      const int ix = RoundToInt(x), iy = RoundToInt(y);
      if (a.AtOr(ix, iy) == kClassUnknown) continue;
      double gx, gy;
      const double d = da.InterpolateWithGradient(x, y, &gx, &gy);
      if (d > max_distance) continue;
      // d(x)/d(theta) = (-ry, rx).
      const double j[3] = {gx * -ry + gy * rx, gx, gy};
      for (int r = 0; r < 3; ++r) {
        g[r] += j[r] * d;
        for (int k = 0; k < 3; ++k) h[r][k] += j[r] * j[k];
      }
      ++used;
    }
    if (used < 10) break;
    // Levenberg damping keeps steps small where the field is flat.
    for (int r = 0; r < 3; ++r) h[r][r] += 1e-3 * used + 1e-9;
    // Solve the 3x3 system by Cramer's rule.
    const double det = h[0][0] * (h[1][1] * h[2][2] - h[1][2] * h[2][1]) -
                       h[0][1] * (h[1][0] * h[2][2] - h[1][2] * h[2][0]) +
                       h[0][2] * (h[1][0] * h[2][1] - h[1][1] * h[2][0]);
    if (std::fabs(det) < 1e-12) break;
    double delta[3];
    for (int col = 0; col < 3; ++col) {
      double m[3][3];
      for (int r = 0; r < 3; ++r) {
        for (int k = 0; k < 3; ++k) m[r][k] = (k == col) ? -g[r] : h[r][k];
      }
      delta[col] = (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                    m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                    m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])) /
                   det;
    }
    // Never move far from the hypothesis: this refines, it does not search.
    delta[0] = std::max(-1.0 * kDeg, std::min(1.0 * kDeg, delta[0]));
    delta[1] = std::max(-1.0, std::min(1.0, delta[1]));
    delta[2] = std::max(-1.0, std::min(1.0, delta[2]));
    theta += delta[0];
    px += delta[1];
    py += delta[2];
    if (it >= 2) max_distance = 2.0;
    if (std::fabs(delta[0]) < 1e-4 && std::fabs(delta[1]) < 1e-3 && std::fabs(delta[2]) < 1e-3) {
      break;
    }
  }
  return Pose::AboutPivot(theta, cx, cy, px, py);
}

double ElapsedMs(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

std::string Format(const char* fmt, double a, double b = 0.0) {
  char buf[200];
  std::snprintf(buf, sizeof(buf), fmt, a, b);
  return buf;
}

// The decision on one transform of B onto A: overlap, Eq. 2 similarity and the optional
// overlap-consistency check. Match runs it on each hypothesis; Verify on a held transform.
// The walls and distance fields are computed once per pair of grids.
class PairJudge {
 public:
  PairJudge(const ClassifiedGrid& a, const ClassifiedGrid& b, const PaperMatcherOptions& options)
      : a_(a), b_(b), options_(options) {
    samples_ = SampleKnownCells(b, options.similarity_stride);
    if (options.subcell_refinement || options.consistency.enabled) {
      WallCells(b, &wall_bx_, &wall_by_);
      dist_a_ = DistanceField(a, kDistanceCap);
    }
    if (options.consistency.enabled && options.consistency.symmetric) {
      WallCells(a, &wall_ax_, &wall_ay_);
      dist_b_ = DistanceField(
          b, std::max(1, static_cast<int>(std::ceil(options.consistency.wall_tolerance))));
    }
    check_bx_ = wall_bx_;
    check_by_ = wall_by_;
    check_ax_ = wall_ax_;
    check_ay_ = wall_ay_;
    if (options.consistency.enabled && options.consistency.structural_walls_only) {
      const StructuralWalls structural(options.consistency.structural);
      structural.Filter(b, &check_bx_, &check_by_);
      structural.Filter(a, &check_ax_, &check_ay_);
    }
  }

  Pose Refine(const Pose& pose) const {
    return RefineOnDistanceField(a_, dist_a_, wall_bx_, wall_by_, pose,
                                 options_.refinement_iterations, options_.refinement_points);
  }

  // Fills the transform, similarity, overlap and the decision into `r`.
  void Judge(const Pose& pose, MergeResult* r) const {
    int overlap = 0;
    const double similarity = OverlapSimilarity(a_, samples_, pose, &overlap);
    r->cells_b_to_a = Rigid2(pose.tx, pose.ty, pose.theta);
    r->has_transform = true;
    r->similarity = similarity;
    r->overlap_cells = overlap;
    r->accepted = true;
    r->reason = RejectReason::kNone;
    if (overlap < options_.min_overlap_cells) {
      Reject(RejectReason::kSmallOverlap,
             Format("%g sampled cells known in both maps (need %g)", overlap,
                    options_.min_overlap_cells),
             r);
    } else if (similarity < options_.accept_similarity) {
      Reject(RejectReason::kLowSimilarity,
             Format("similarity %.3f below %.3f", similarity, options_.accept_similarity), r);
    }
    if (!r->accepted || !options_.consistency.enabled) return;
    const OverlapConsistencyOptions& co = options_.consistency;
    const WallCheck ab = CheckWalls(check_bx_, check_by_, a_, dist_a_, pose, co.wall_tolerance);
    WallCheck check = ab;
    r->wall_agreement = ab.Agreement();
    if (co.symmetric) {
      const Pose inv = Pose::FromAngle(-pose.theta, 0, 0);
      const Pose inverse =
          Pose::FromAngle(-pose.theta, -inv.X(pose.tx, pose.ty), -inv.Y(pose.tx, pose.ty));
      const WallCheck ba =
          CheckWalls(check_ax_, check_ay_, b_, dist_b_, inverse, co.wall_tolerance);
      if (ba.Agreement() < r->wall_agreement) {
        r->wall_agreement = ba.Agreement();
        check = ba;
      }
      check.agreeing = std::min(ab.agreeing, ba.agreeing);
    }
    if (check.agreeing < co.min_agreeing_walls) {
      Reject(RejectReason::kInconsistentOverlap,
             Format("only %g wall cells agree (need %g)", check.agreeing, co.min_agreeing_walls),
             r);
    } else if (r->wall_agreement < co.min_wall_agreement) {
      Reject(RejectReason::kInconsistentOverlap,
             Format("walls agree at %.3f, below %.3f: walls land in free space", r->wall_agreement,
                    co.min_wall_agreement),
             r);
    }
  }

  static void Reject(RejectReason reason, std::string detail, MergeResult* r) {
    r->accepted = false;
    r->reason = reason;
    r->detail = std::move(detail);
  }

 private:
  const ClassifiedGrid& a_;
  const ClassifiedGrid& b_;
  const PaperMatcherOptions& options_;
  SampledCells samples_;
  std::vector<float> wall_bx_, wall_by_, wall_ax_, wall_ay_;
  std::vector<float> check_bx_, check_by_, check_ax_, check_ay_;  // the walls checked
  DistanceField dist_a_, dist_b_;
};

// The most similar pose (Eq. 2 on `samples`) within +-cells and +-deg of `guess`, rotating
// about B's sample centroid.
Pose LocalSearch(const ClassifiedGrid& a, const SampledCells& samples, const Pose& guess, int cells,
                 double deg, double deg_step) {
  double bx = 0, by = 0;
  for (size_t i = 0; i < samples.x.size(); ++i) {
    bx += samples.x[i];
    by += samples.y[i];
  }
  bx /= std::max<size_t>(1, samples.x.size());
  by /= std::max<size_t>(1, samples.x.size());
  const double ax = guess.X(bx, by), ay = guess.Y(bx, by);
  const int angle_steps = RoundToInt(deg / std::max(1e-3, deg_step));
  Pose best = guess;
  double best_sim = -1.0;
  for (int k = -angle_steps; k <= angle_steps; ++k) {
    for (int dy = -cells; dy <= cells; ++dy) {
      for (int dx = -cells; dx <= cells; ++dx) {
        const Pose trial =
            Pose::AboutPivot(guess.theta + k * deg_step * kDeg, bx, by, ax + dx, ay + dy);
        int overlap = 0;
        const double sim = OverlapSimilarity(a, samples, trial, &overlap);
        if (sim > best_sim) {
          best_sim = sim;
          best = trial;
        }
      }
    }
  }
  return best;
}

}  // namespace

MergeResult PaperMatcher::JudgeGuesses(const OccupancyGrid& grid_a, const OccupancyGrid& grid_b,
                                       const std::vector<Rigid2>& guesses, int search_cells,
                                       double search_deg) const {
  const double cpu_start = ThreadCpuMs();
  const auto start = std::chrono::steady_clock::now();
  const ClassifiedGrid a = ClassifyGrid(grid_a);
  const ClassifiedGrid b = ClassifyGrid(grid_b);
  MergeResult best;
  PairJudge::Reject(RejectReason::kTooFewInliers, "no guess to judge", &best);
  if (a.HasKnownCells() && b.HasKnownCells()) {
    const PairJudge judge(a, b, options_);
    const SampledCells coarse = SampleKnownCells(b, 2 * options_.similarity_stride);
    double best_score = -1.0;
    for (const Rigid2& guess : guesses) {
      Pose pose = LocalSearch(a, coarse, Pose::FromAngle(guess.angle(), guess.x(), guess.y()),
                              search_cells, search_deg, options_.theta_step_deg);
      if (options_.subcell_refinement) pose = judge.Refine(pose);
      MergeResult r;
      judge.Judge(pose, &r);
      const double score = (r.accepted ? 10.0 : 0.0) + r.similarity + 0.5 * r.wall_agreement;
      if (score > best_score) {
        best_score = score;
        best = r;
      }
      if (r.accepted) break;
    }
  }
  best.time_ms = ElapsedMs(start);
  best.cpu_ms = ThreadCpuMs() - cpu_start;
  return best;
}

PaperMatcherOptions PaperMatcherOptions::PaperExact() {
  PaperMatcherOptions o;
  o.max_candidates_per_corner = 0;
  o.ransac.orientation_tolerance_deg = 0.0;
  o.ransac.hypotheses = 1;
  o.ransac.confidence = 0.0;
  o.subcell_refinement = false;
  o.consistency.enabled = false;
  return o;
}

PaperMatcher::PaperMatcher(const PaperMatcherOptions& options, std::string name)
    : options_(options),
      name_(std::move(name)),
      detector_(options.corners),
      descriptor_(options.descriptor) {}

MergeResult PaperMatcher::Match(const OccupancyGrid& grid_a, const OccupancyGrid& grid_b) const {
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = ThreadCpuMs();
  MergeResult result;
  auto reject = [&](RejectReason reason, std::string detail) {
    result.accepted = false;
    result.reason = reason;
    result.detail = std::move(detail);
    result.time_ms = ElapsedMs(start);
    result.cpu_ms = ThreadCpuMs() - cpu_start;
    return result;
  };
  double stage_start = cpu_start;
  auto stage = [&](int index) {
    const double now = ThreadCpuMs();
    result.stage_ms[index] = now - stage_start;
    stage_start = now;
  };
  const ClassifiedGrid a = ClassifyGrid(grid_a);
  const ClassifiedGrid b = ClassifyGrid(grid_b);
  if (!a.HasKnownCells() || !b.HasKnownCells()) {
    return reject(RejectReason::kEmptyMap, "a map has no known cell");
  }

  // 1. Corners.
  const std::vector<Corner> corners_a = detector_.Detect(a);
  const std::vector<Corner> corners_b = detector_.Detect(b);
  result.corners_a = static_cast<int>(corners_a.size());
  result.corners_b = static_cast<int>(corners_b.size());
  if (corners_a.size() < 2 || corners_b.size() < 2) {
    return reject(RejectReason::kTooFewCorners,
                  Format("too few corners (%g in A, %g in B)", corners_a.size(), corners_b.size()));
  }

  stage(0);
  // 2. Descriptors; B's also at +-k sectors to absorb orientation quantisation.
  const std::vector<Descriptor> desc_a = descriptor_.DescribeAll(a, corners_a);
  const int shifts = std::max(0, std::min(16, options_.sector_search));
  const double sector = 2.0 * M_PI / kDescriptorSectors;
  const std::vector<Descriptor> base_b = descriptor_.DescribeAll(b, corners_b);
  std::vector<std::vector<Descriptor>> desc_b(2 * shifts + 1);
  for (int k = -shifts; k <= shifts; ++k) {
    std::vector<Descriptor>& turned = desc_b[k + shifts];
    turned.reserve(base_b.size());
    for (const Descriptor& d : base_b) turned.push_back(descriptor_.RotateSectors(d, k));
  }

  stage(1);
  // 3. Candidates: pairs above the similarity threshold (Eq. 2), best first per B corner.
  const int bins = descriptor_.bins();
  const int max_mismatch =
      static_cast<int>(std::ceil((1.0 - options_.candidate_similarity) * bins)) - 1;
  // Flat copies of the bit planes: occupied words then free words, per descriptor.
  const int words = descriptor_.words();
  const int stride = 2 * words;
  std::vector<uint64_t> flat_a(desc_a.size() * stride);
  for (size_t i = 0; i < desc_a.size(); ++i) {
    for (int w = 0; w < words; ++w) {
      flat_a[i * stride + w] = desc_a[i].occupied[w];
      flat_a[i * stride + words + w] = desc_a[i].free[w];
    }
  }
  std::vector<uint64_t> flat_b(desc_b.size() * corners_b.size() * stride);
  for (size_t k = 0; k < desc_b.size(); ++k) {
    for (size_t j = 0; j < corners_b.size(); ++j) {
      uint64_t* dst = flat_b.data() + (k * corners_b.size() + j) * stride;
      for (int w = 0; w < words; ++w) {
        dst[w] = desc_b[k][j].occupied[w];
        dst[words + w] = desc_b[k][j].free[w];
      }
    }
  }
  auto mismatches = [words](const uint64_t* x, const uint64_t* y) {
    int m = 0;
    if (words == 4) {  // the default 8 rings: unrolled
      m = __builtin_popcountll((x[0] ^ y[0]) | (x[4] ^ y[4])) +
          __builtin_popcountll((x[1] ^ y[1]) | (x[5] ^ y[5])) +
          __builtin_popcountll((x[2] ^ y[2]) | (x[6] ^ y[6])) +
          __builtin_popcountll((x[3] ^ y[3]) | (x[7] ^ y[7]));
    } else {
      for (int w = 0; w < words; ++w) {
        m += __builtin_popcountll((x[w] ^ y[w]) | (x[words + w] ^ y[words + w]));
      }
    }
    return m;
  };
  std::vector<Candidate> candidates;
  std::vector<Candidate> per_corner;
  const int keep_per_corner = options_.max_candidates_per_corner;
  const size_t num_shifts = desc_b.size();
  for (size_t j = 0; j < corners_b.size(); ++j) {
    per_corner.clear();
    const uint64_t* pb[2 * 16 + 1];
    for (size_t k = 0; k < num_shifts; ++k) {
      pb[k] = flat_b.data() + (k * corners_b.size() + j) * stride;
    }
    // With a per-corner limit, a pair must beat the worst one kept so far.
    int limit = max_mismatch;
    for (size_t i = 0; i < corners_a.size(); ++i) {
      const uint64_t* da = flat_a.data() + i * stride;
      int best = bins + 1, best_k = 0;
      for (size_t k = 0; k < num_shifts; ++k) {
        const int m = mismatches(da, pb[k]);
        if (m < best) {
          best = m;
          best_k = static_cast<int>(k) - shifts;
        }
      }
      if (best > limit) continue;
      Candidate c;
      c.ax = corners_a[i].x;
      c.ay = corners_a[i].y;
      c.bx = corners_b[j].x;
      c.by = corners_b[j].y;
      c.rotation = static_cast<float>(
          WrapAngle(corners_a[i].orientation - corners_b[j].orientation - best_k * sector));
      c.similarity = 1.0f - static_cast<float>(best) / bins;
      c.b_index = static_cast<int>(j);
      if (keep_per_corner <= 0) {
        per_corner.push_back(c);
        continue;
      }
      // Sorted insertion, best first; equals keep their order of arrival.
      size_t pos = per_corner.size();
      while (pos > 0 && per_corner[pos - 1].similarity < c.similarity) --pos;
      if (static_cast<int>(pos) >= keep_per_corner) continue;
      per_corner.insert(per_corner.begin() + static_cast<std::ptrdiff_t>(pos), c);
      if (static_cast<int>(per_corner.size()) > keep_per_corner) per_corner.pop_back();
      if (static_cast<int>(per_corner.size()) == keep_per_corner) {
        limit = std::min(limit, RoundToInt((1.0 - per_corner.back().similarity) * bins));
      }
    }
    if (keep_per_corner <= 0) {
      std::stable_sort(
          per_corner.begin(), per_corner.end(),
          [](const Candidate& x, const Candidate& y) { return x.similarity > y.similarity; });
    }
    candidates.insert(candidates.end(), per_corner.begin(), per_corner.end());
  }
  if (options_.max_candidates > 0 &&
      static_cast<int>(candidates.size()) > options_.max_candidates) {
    std::vector<Candidate> sorted = candidates;
    std::stable_sort(sorted.begin(), sorted.end(), [](const Candidate& x, const Candidate& y) {
      return x.similarity > y.similarity;
    });
    const float cut = sorted[options_.max_candidates - 1].similarity;
    std::vector<Candidate> kept;
    for (const Candidate& c : candidates) {
      if (c.similarity >= cut && static_cast<int>(kept.size()) < options_.max_candidates) {
        kept.push_back(c);
      }
    }
    candidates.swap(kept);
  }
  result.candidates = static_cast<int>(candidates.size());
  if (candidates.size() < 2) {
    return reject(RejectReason::kNoCandidates,
                  Format("%g descriptor pairs above similarity %g", candidates.size(),
                         options_.candidate_similarity));
  }

  stage(2);
  // 4. RANSAC over all candidate pairs with 2-point rigid hypotheses.
  const RansacOptions& ro = options_.ransac;
  const double orientation_tol = ro.orientation_tolerance_deg * kDeg;
  const double min_pair_sq = ro.min_pair_distance * ro.min_pair_distance;
  InlierCounter counter(candidates, static_cast<int>(corners_b.size()), ro.inlier_distance,
                        orientation_tol);
  std::vector<Hypothesis> best;
  const int keep = std::max(1, ro.hypotheses);
  auto consider = [&](const Candidate& p, const Candidate& q) {
    if (p.b_index == q.b_index) return;
    const double dax = q.ax - p.ax, day = q.ay - p.ay, dbx = q.bx - p.bx, dby = q.by - p.by;
    const double la = dax * dax + day * day, lb = dbx * dbx + dby * dby;
    if (la < min_pair_sq || lb < min_pair_sq) return;
    if (std::fabs(std::sqrt(la) - std::sqrt(lb)) > ro.pair_length_tolerance) return;
    const double theta = WrapAngle(std::atan2(day, dax) - std::atan2(dby, dbx));
    if (orientation_tol > 0.0 && (std::fabs(WrapAngle(theta - p.rotation)) > orientation_tol ||
                                  std::fabs(WrapAngle(theta - q.rotation)) > orientation_tol)) {
      return;
    }
    const Pose pose = Pose::AboutPivot(theta, 0.5 * (p.bx + q.bx), 0.5 * (p.by + q.by),
                                       0.5 * (p.ax + q.ax), 0.5 * (p.ay + q.ay));
    const int n = counter.Count(pose, nullptr);
    if (n < ro.min_inliers) return;
    if (static_cast<int>(best.size()) == keep && n <= best.back().inliers) return;
    // Distinct from the kept ones? Compare where both put B's centre.
    const double bx = 0.5 * (b.min_x + b.max_x), by = 0.5 * (b.min_y + b.max_y);
    for (Hypothesis& h : best) {
      const double ex = h.pose.X(bx, by) - pose.X(bx, by), ey = h.pose.Y(bx, by) - pose.Y(bx, by);
      if (std::fabs(WrapAngle(h.pose.theta - theta)) < 3.0 * kDeg && ex * ex + ey * ey < 36.0) {
        if (n > h.inliers) {
          h.pose = pose;
          h.inliers = n;
          std::stable_sort(best.begin(), best.end(), [](const Hypothesis& x, const Hypothesis& y) {
            return x.inliers > y.inliers;
          });
        }
        return;
      }
    }
    best.push_back({pose, n});
    std::stable_sort(best.begin(), best.end(), [](const Hypothesis& x, const Hypothesis& y) {
      return x.inliers > y.inliers;
    });
    if (static_cast<int>(best.size()) > keep) best.pop_back();
  };
  const size_t m = candidates.size();
  if (m * (m - 1) / 2 <= static_cast<size_t>(ro.iterations)) {
    for (size_t i = 0; i < m; ++i) {
      for (size_t j = i + 1; j < m; ++j) consider(candidates[i], candidates[j]);
    }
  } else {
    std::mt19937_64 rng(ro.seed);
    std::uniform_int_distribution<size_t> pick(0, m - 1);
    // Adaptive stop: enough draws that an all-inlier pair was drawn with the requested
    // confidence, given the best inlier ratio so far (counted per corner of B).
    const double log_miss = std::log(1.0 - std::min(0.999999, std::max(0.0, ro.confidence)));
    const double num_b = static_cast<double>(corners_b.size());
    int needed = ro.iterations;
    int best_seen = 0;
    for (int it = 0; it < std::min(ro.iterations, needed); ++it) {
      const size_t i = pick(rng), j = pick(rng);
      if (i != j) consider(candidates[i], candidates[j]);
      if (ro.confidence > 0.0 && !best.empty() && best.front().inliers > best_seen) {
        best_seen = best.front().inliers;
        // A draw is two candidates; the chance both are inliers is about (inliers / m)^2.
        const double w = std::min(1.0, best_seen / static_cast<double>(m)) *
                         std::min(1.0, num_b / static_cast<double>(m));
        const double p_good = std::max(1e-12, w * w);
        needed = p_good >= 1.0 ? 1 : static_cast<int>(std::ceil(log_miss / std::log1p(-p_good)));
        needed = std::max(needed, ro.min_iterations);
      }
    }
  }
  if (best.empty()) {
    return reject(RejectReason::kTooFewInliers,
                  Format("no hypothesis with more than %g inliers", ro.min_inliers - 1));
  }

  stage(3);
  // 5. Per hypothesis: least squares on its inliers, theta search, optional sub-cell
  // refinement, then the decision.
  const PairJudge judge(a, b, options_);
  // The theta search ranks 29 angles: a sparser sample is enough for that.
  const SampledCells coarse_samples = SampleKnownCells(b, 2 * options_.similarity_stride);
  bool have_best = false;
  MergeResult best_result = result;
  double best_score = -1.0;
  std::vector<const Candidate*> inliers;
  for (const Hypothesis& h : best) {
    Pose pose = h.pose;
    inliers.clear();
    counter.Count(pose, &inliers);
    Pose fitted;
    if (FitRigid(inliers, &fitted)) pose = fitted;
    inliers.clear();
    const int n_inliers = counter.Count(pose, &inliers);
    double pivot_bx = 0, pivot_by = 0;
    for (const Candidate* c : inliers) {
      pivot_bx += c->bx;
      pivot_by += c->by;
    }
    pivot_bx /= std::max<size_t>(1, inliers.size());
    pivot_by /= std::max<size_t>(1, inliers.size());
    const double pivot_ax = pose.X(pivot_bx, pivot_by), pivot_ay = pose.Y(pivot_bx, pivot_by);
    // Theta search: rotate about the inliers' centroid, keep the most similar.
    const int steps =
        RoundToInt(options_.theta_search_deg / std::max(1e-3, options_.theta_step_deg));
    double best_sim = -1.0;
    Pose best_pose = pose;
    for (int k = -steps; k <= steps; ++k) {
      const Pose trial = Pose::AboutPivot(pose.theta + k * options_.theta_step_deg * kDeg, pivot_bx,
                                          pivot_by, pivot_ax, pivot_ay);
      int overlap = 0;
      const double sim = OverlapSimilarity(a, coarse_samples, trial, &overlap);
      if (sim > best_sim) {
        best_sim = sim;
        best_pose = trial;
      }
    }
    pose = best_pose;
    if (options_.subcell_refinement) pose = judge.Refine(pose);
    MergeResult r = result;
    r.inliers = n_inliers;
    judge.Judge(pose, &r);
    if (n_inliers < ro.min_inliers) {
      PairJudge::Reject(RejectReason::kTooFewInliers,
                        Format("%g inliers after refitting", n_inliers), &r);
    }
    // Accepted beats rejected; then the more similar.
    const double score = (r.accepted ? 10.0 : 0.0) + r.similarity + 0.5 * r.wall_agreement;
    if (!have_best || score > best_score) {
      have_best = true;
      best_score = score;
      best_result = r;
    }
    // Hypotheses come best first: the first one that passes every check is taken.
    if (r.accepted && options_.stop_at_first_accepted) break;
  }
  stage(4);
  for (int k = 0; k < 5; ++k) best_result.stage_ms[k] = result.stage_ms[k];
  best_result.time_ms = ElapsedMs(start);
  best_result.cpu_ms = ThreadCpuMs() - cpu_start;
  return best_result;
}

MergeResult PaperMatcher::Verify(const OccupancyGrid& grid_a, const OccupancyGrid& grid_b,
                                 const Rigid2& cells_b_to_a) const {
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = ThreadCpuMs();
  MergeResult result;
  const ClassifiedGrid a = ClassifyGrid(grid_a);
  const ClassifiedGrid b = ClassifyGrid(grid_b);
  if (!a.HasKnownCells() || !b.HasKnownCells()) {
    PairJudge::Reject(RejectReason::kEmptyMap, "a map has no known cell", &result);
  } else {
    PairJudge(a, b, options_)
        .Judge(Pose::FromAngle(cells_b_to_a.angle(), cells_b_to_a.x(), cells_b_to_a.y()), &result);
  }
  result.time_ms = ElapsedMs(start);
  result.cpu_ms = ThreadCpuMs() - cpu_start;
  return result;
}

}  // namespace merge
}  // namespace mrslam
