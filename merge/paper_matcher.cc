#include "merge/paper_matcher.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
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

// Calls visit(x, y, distance) for every step-th wall of `from` (its occupied cells) under the
// transform that lands on a known cell (x, y) of `to`, with that cell's distance to a wall.
template <typename Visit>
void ForEachWallOnKnown(const std::vector<float>& wx, const std::vector<float>& wy,
                        const ClassifiedGrid& to, const DistanceField& to_distance,
                        const Pose& pose, size_t step, Visit visit) {
  for (size_t i = 0; i < wx.size(); i += step) {
    const int x = RoundToInt(pose.X(wx[i], wy[i]));
    const int y = RoundToInt(pose.Y(wx[i], wy[i]));
    if (to.AtOr(x, y) == kClassUnknown) continue;
    visit(x, y, to_distance.At(x, y));
  }
}

// Walls of `from` under the transform, classified against `to`: near a wall of `to`
// (agreeing), in free space of `to` far from any wall (conflicting), or unknown.
WallCheck CheckWalls(const std::vector<float>& wx, const std::vector<float>& wy,
                     const ClassifiedGrid& to, const DistanceField& to_distance, const Pose& pose,
                     double tolerance, size_t step = 1) {
  WallCheck check;
  ForEachWallOnKnown(wx, wy, to, to_distance, pose, step, [&](int, int, int distance) {
    ++(distance <= tolerance ? check.agreeing : check.conflicting);
  });
  return check;
}

// Like CheckWalls, but a wall's tolerance grows with its distance from the anchor, the centroid
// of the walls that agree rigidly: two maps of one floor drift apart with the path between
// their parts, so a correct transform fits where it was pinned and less well far from there.
WallCheck CheckWallsWithDrift(const std::vector<float>& wx, const std::vector<float>& wy,
                              const ClassifiedGrid& to, const DistanceField& to_distance,
                              const Pose& pose, double tolerance, double drift_per_cell,
                              double max_tolerance) {
  if (drift_per_cell <= 0.0) return CheckWalls(wx, wy, to, to_distance, pose, tolerance);
  double sum_x = 0.0, sum_y = 0.0;
  int anchored = 0;
  ForEachWallOnKnown(wx, wy, to, to_distance, pose, 1, [&](int x, int y, int distance) {
    if (distance > tolerance) return;
    sum_x += x;
    sum_y += y;
    ++anchored;
  });
  if (anchored == 0) return CheckWalls(wx, wy, to, to_distance, pose, tolerance);
  const double anchor_x = sum_x / anchored, anchor_y = sum_y / anchored;
  WallCheck check;
  ForEachWallOnKnown(wx, wy, to, to_distance, pose, 1, [&](int x, int y, int distance) {
    const double allowed = std::min(
        max_tolerance, tolerance + drift_per_cell * std::hypot(x - anchor_x, y - anchor_y));
    ++(distance <= allowed ? check.agreeing : check.conflicting);
  });
  return check;
}

// The least loss of net support when the transform is shifted (in A's frame) by each of the
// options' distances along 8 directions, scaled back to every wall.
int DistinguishingWalls(const std::vector<float>& wx, const std::vector<float>& wy,
                        const ClassifiedGrid& to, const DistanceField& to_distance,
                        const Pose& pose, double tolerance, const UniquenessOptions& options) {
  const size_t step =
      std::max<size_t>(1, wx.size() / static_cast<size_t>(std::max(1, options.max_walls)));
  // Net support: walls on walls minus walls in free space.
  const auto net_support = [&](const Pose& p) {
    const WallCheck check = CheckWalls(wx, wy, to, to_distance, p, tolerance, step);
    return check.agreeing - check.conflicting;
  };
  const int at_pose = net_support(pose);
  int least = std::numeric_limits<int>::max();
  for (const int cells : options.shift_cells) {
    for (int k = 0; k < 8; ++k) {
      const double angle = k * M_PI / 4.0;
      Pose shifted = pose;
      shifted.tx += cells * std::cos(angle);
      shifted.ty += cells * std::sin(angle);
      least = std::min(least, at_pose - net_support(shifted));
    }
  }
  return least == std::numeric_limits<int>::max() ? 0 : least * static_cast<int>(step);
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

// The normal equations of one Gauss-Newton step on (theta, tx, ty), before damping.
struct NormalEquations {
  double h[3][3] = {{0}};
  double g[3] = {0};
  int used = 0;  // wall points that took part
};

// The sampled walls of B (every `step`-th, relative to their centroid cx, cy) under the pose
// (theta, px, py), against A's distance field; walls in A's unknown space or farther than
// max_distance from A's walls are left out.
NormalEquations AccumulateNormalEquations(const ClassifiedGrid& a, const DistanceField& da,
                                          const std::vector<float>& wx,
                                          const std::vector<float>& wy, size_t step, double cx,
                                          double cy, double theta, double px, double py,
                                          double max_distance) {
  NormalEquations ne;
  const double c = std::cos(theta), s = std::sin(theta);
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
      ne.g[r] += j[r] * d;
      for (int k = 0; k < 3; ++k) ne.h[r][k] += j[r] * j[k];
    }
    ++ne.used;
  }
  return ne;
}

// Solves h delta = -g; LDLT since the damped normal equations are symmetric positive
// definite. False when h is (nearly) singular.
bool SolveStep(const double h[3][3], const double g[3], double delta[3]) {
  Eigen::Matrix3d hm;
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) hm(r, k) = h[r][k];
  }
  if (std::fabs(hm.determinant()) < 1e-12) return false;
  const Eigen::Vector3d d = hm.ldlt().solve(-Eigen::Vector3d(g[0], g[1], g[2]));
  for (int r = 0; r < 3; ++r) delta[r] = d[r];
  return true;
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
    NormalEquations ne =
        AccumulateNormalEquations(a, da, wx, wy, step, cx, cy, theta, px, py, max_distance);
    if (ne.used < 10) break;
    // Levenberg damping keeps steps small where the field is flat.
    for (int r = 0; r < 3; ++r) ne.h[r][r] += 1e-3 * ne.used + 1e-9;
    double delta[3];
    if (!SolveStep(ne.h, ne.g, delta)) break;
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
    const OverlapConsistencyOptions& co = options.consistency;
    const int check_cap = static_cast<int>(
        std::ceil(co.drift_per_cell > 0.0 ? co.max_wall_tolerance : co.wall_tolerance));
    if (co.enabled && co.drift_per_cell > 0.0) check_dist_a_ = DistanceField(a, check_cap);
    if (options.consistency.enabled && options.consistency.symmetric) {
      WallCells(a, &wall_ax_, &wall_ay_);
      dist_b_ = DistanceField(b, std::max(1, check_cap));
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
    JudgeConsistency(pose, r);
    if (!r->accepted || !options_.uniqueness.enabled) return;
    JudgeUniqueness(pose, r);
  }

  static void Reject(RejectReason reason, std::string detail, MergeResult* r) {
    r->accepted = false;
    r->reason = reason;
    r->detail = std::move(detail);
  }

 private:
  // The overlap-consistency check: walls of each map against the other's.
  void JudgeConsistency(const Pose& pose, MergeResult* r) const {
    const OverlapConsistencyOptions& co = options_.consistency;
    const DistanceField& check_a = co.drift_per_cell > 0.0 ? check_dist_a_ : dist_a_;
    const WallCheck ab =
        CheckWallsWithDrift(check_bx_, check_by_, a_, check_a, pose, co.wall_tolerance,
                            co.drift_per_cell, co.max_wall_tolerance);
    WallCheck check = ab;
    r->wall_agreement = ab.Agreement();
    r->conflicting_walls = ab.conflicting;
    if (co.symmetric) {
      const Pose inv = Pose::FromAngle(-pose.theta, 0, 0);
      const Pose inverse =
          Pose::FromAngle(-pose.theta, -inv.X(pose.tx, pose.ty), -inv.Y(pose.tx, pose.ty));
      const WallCheck ba =
          CheckWallsWithDrift(check_ax_, check_ay_, b_, dist_b_, inverse, co.wall_tolerance,
                              co.drift_per_cell, co.max_wall_tolerance);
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

  // The uniqueness check: shifted transforms must lose support, more than the conflicts.
  void JudgeUniqueness(const Pose& pose, MergeResult* r) const {
    r->distinguishing_walls =
        DistinguishingWalls(check_bx_, check_by_, a_, dist_a_, pose,
                            options_.consistency.wall_tolerance, options_.uniqueness);
    if (r->distinguishing_walls < options_.uniqueness.min_distinguishing_walls) {
      Reject(RejectReason::kAmbiguous,
             Format("a shifted transform loses only %g wall cells (need %g): the overlap does "
                    "not pin it",
                    r->distinguishing_walls, options_.uniqueness.min_distinguishing_walls),
             r);
    } else if (r->distinguishing_walls <
               options_.uniqueness.min_support_per_conflict * r->conflicting_walls) {
      Reject(RejectReason::kAmbiguous,
             Format("a shifted transform loses only %g wall cells, fewer than the %g that land "
                    "in free space",
                    r->distinguishing_walls, r->conflicting_walls),
             r);
    }
  }

  const ClassifiedGrid& a_;
  const ClassifiedGrid& b_;
  const PaperMatcherOptions& options_;
  SampledCells samples_;
  std::vector<float> wall_bx_, wall_by_, wall_ax_, wall_ay_;
  std::vector<float> check_bx_, check_by_, check_ax_, check_ay_;  // the walls checked
  DistanceField dist_a_, dist_b_;
  DistanceField check_dist_a_;  // capped at the largest tolerance, when it grows with drift
};

// The mean of the samples' cells (0, 0 when there are none).
void SampleCentroid(const SampledCells& samples, double* cx, double* cy) {
  double x = 0, y = 0;
  for (size_t i = 0; i < samples.x.size(); ++i) {
    x += samples.x[i];
    y += samples.y[i];
  }
  *cx = x / std::max<size_t>(1, samples.x.size());
  *cy = y / std::max<size_t>(1, samples.x.size());
}

// The most similar pose (Eq. 2 on `samples`) within +-cells and +-deg of `guess`, rotating
// about B's sample centroid.
Pose LocalSearch(const ClassifiedGrid& a, const SampledCells& samples, const Pose& guess, int cells,
                 double deg, double deg_step) {
  double bx = 0, by = 0;
  SampleCentroid(samples, &bx, &by);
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

// Wall-clock and CPU time of one Match call, and the CPU time of each of its stages.
class MatchClock {
 public:
  MatchClock() : start_(std::chrono::steady_clock::now()), cpu_start_(ThreadCpuMs()) {
    stage_start_ = cpu_start_;
  }

  void EndStage(int index, MergeResult* r) {
    const double now = ThreadCpuMs();
    r->stage_ms[index] = now - stage_start_;
    stage_start_ = now;
  }

  void Stamp(MergeResult* r) const {
    r->time_ms = ElapsedMs(start_);
    r->cpu_ms = ThreadCpuMs() - cpu_start_;
  }

  // Marks `r` rejected and returns a stamped copy, for the early exits of Match.
  MergeResult Reject(RejectReason reason, std::string detail, MergeResult* r) const {
    r->accepted = false;
    r->reason = reason;
    r->detail = std::move(detail);
    Stamp(r);
    return *r;
  }

 private:
  std::chrono::steady_clock::time_point start_;
  double cpu_start_;
  double stage_start_;
};

// Stage 2's output: A's descriptors, and B's turned by each sector shift.
struct CornerDescriptors {
  std::vector<Descriptor> a;
  std::vector<std::vector<Descriptor>> b_turned;  // [shift + shifts][corner of B]
  int shifts = 0;
};

// B's descriptors are also turned by +-sector_search sectors to absorb orientation
// quantisation.
CornerDescriptors DescribeCorners(const CylindricalDescriptor& descriptor, const ClassifiedGrid& a,
                                  const std::vector<Corner>& corners_a, const ClassifiedGrid& b,
                                  const std::vector<Corner>& corners_b, int sector_search) {
  CornerDescriptors d;
  d.a = descriptor.DescribeAll(a, corners_a);
  d.shifts = std::max(0, std::min(16, sector_search));
  const std::vector<Descriptor> base_b = descriptor.DescribeAll(b, corners_b);
  d.b_turned.resize(2 * d.shifts + 1);
  for (int k = -d.shifts; k <= d.shifts; ++k) {
    std::vector<Descriptor>& turned = d.b_turned[k + d.shifts];
    turned.reserve(base_b.size());
    for (const Descriptor& one : base_b) turned.push_back(descriptor.RotateSectors(one, k));
  }
  return d;
}

// Copies the bit planes of `descriptors` to `flat` from `offset` on: per descriptor, its
// occupied words then its free words, so that the candidate loop reads them contiguously.
void CopyBitPlanes(const std::vector<Descriptor>& descriptors, int words, size_t offset,
                   std::vector<uint64_t>* flat) {
  const int stride = 2 * words;
  for (size_t i = 0; i < descriptors.size(); ++i) {
    uint64_t* dst = flat->data() + offset + i * stride;
    for (int w = 0; w < words; ++w) {
      dst[w] = descriptors[i].occupied[w];
      dst[words + w] = descriptors[i].free[w];
    }
  }
}

// Bins whose classes differ between two flat descriptors.
inline int FlatMismatches(const uint64_t* x, const uint64_t* y, int words) {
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
}

bool MoreSimilar(const Candidate& x, const Candidate& y) { return x.similarity > y.similarity; }

// Stage 3: the descriptor pairs above the candidate similarity (Eq. 2), best first per corner
// of B.
class CandidateFinder {
 public:
  CandidateFinder(const CylindricalDescriptor& descriptor, const CornerDescriptors& descriptors,
                  const std::vector<Corner>& corners_a, const std::vector<Corner>& corners_b,
                  const PaperMatcherOptions& options)
      : corners_a_(corners_a),
        corners_b_(corners_b),
        shifts_(descriptors.shifts),
        num_shifts_(descriptors.b_turned.size()),
        bins_(descriptor.bins()),
        words_(descriptor.words()),
        stride_(2 * words_),
        max_mismatch_(static_cast<int>(std::ceil((1.0 - options.candidate_similarity) * bins_)) -
                      1),
        keep_per_corner_(options.max_candidates_per_corner),
        sector_(2.0 * M_PI / kDescriptorSectors) {
    flat_a_.resize(descriptors.a.size() * stride_);
    CopyBitPlanes(descriptors.a, words_, 0, &flat_a_);
    flat_b_.resize(num_shifts_ * corners_b.size() * stride_);
    for (size_t k = 0; k < num_shifts_; ++k) {
      CopyBitPlanes(descriptors.b_turned[k], words_, k * corners_b.size() * stride_, &flat_b_);
    }
  }

  std::vector<Candidate> FindAll() const {
    std::vector<Candidate> candidates;
    std::vector<Candidate> per_corner;
    for (size_t j = 0; j < corners_b_.size(); ++j) {
      per_corner.clear();
      FindForCornerOfB(j, &per_corner);
      candidates.insert(candidates.end(), per_corner.begin(), per_corner.end());
    }
    return candidates;
  }

 private:
  void FindForCornerOfB(size_t j, std::vector<Candidate>* per_corner) const {
    const uint64_t* pb[2 * 16 + 1];
    for (size_t k = 0; k < num_shifts_; ++k) {
      pb[k] = flat_b_.data() + (k * corners_b_.size() + j) * stride_;
    }
    // With a per-corner limit, a pair must beat the worst one kept so far.
    int limit = max_mismatch_;
    for (size_t i = 0; i < corners_a_.size(); ++i) {
      const uint64_t* da = flat_a_.data() + i * stride_;
      int best = bins_ + 1, best_k = 0;
      for (size_t k = 0; k < num_shifts_; ++k) {
        const int m = FlatMismatches(da, pb[k], words_);
        if (m < best) {
          best = m;
          best_k = static_cast<int>(k) - shifts_;
        }
      }
      if (best > limit) continue;
      const Candidate c = MakeCandidate(i, j, best, best_k);
      if (keep_per_corner_ <= 0) {
        per_corner->push_back(c);
      } else {
        KeepIfAmongBest(c, per_corner, &limit);
      }
    }
    if (keep_per_corner_ <= 0)
      std::stable_sort(per_corner->begin(), per_corner->end(), MoreSimilar);
  }

  Candidate MakeCandidate(size_t i, size_t j, int mismatches, int shift) const {
    Candidate c;
    c.ax = corners_a_[i].x;
    c.ay = corners_a_[i].y;
    c.bx = corners_b_[j].x;
    c.by = corners_b_[j].y;
    c.rotation = static_cast<float>(
        WrapAngle(corners_a_[i].orientation - corners_b_[j].orientation - shift * sector_));
    c.similarity = 1.0f - static_cast<float>(mismatches) / bins_;
    c.b_index = static_cast<int>(j);
    return c;
  }

  // Sorted insertion, best first; equals keep their order of arrival. Once the list is full,
  // `limit` tightens to its worst.
  void KeepIfAmongBest(const Candidate& c, std::vector<Candidate>* per_corner, int* limit) const {
    size_t pos = per_corner->size();
    while (pos > 0 && (*per_corner)[pos - 1].similarity < c.similarity) --pos;
    if (static_cast<int>(pos) >= keep_per_corner_) return;
    per_corner->insert(per_corner->begin() + static_cast<std::ptrdiff_t>(pos), c);
    if (static_cast<int>(per_corner->size()) > keep_per_corner_) per_corner->pop_back();
    if (static_cast<int>(per_corner->size()) == keep_per_corner_) {
      *limit = std::min(*limit, RoundToInt((1.0 - per_corner->back().similarity) * bins_));
    }
  }

  const std::vector<Corner>& corners_a_;
  const std::vector<Corner>& corners_b_;
  const int shifts_;
  const size_t num_shifts_;
  const int bins_;
  const int words_;
  const int stride_;
  const int max_mismatch_;
  const int keep_per_corner_;
  const double sector_;
  std::vector<uint64_t> flat_a_, flat_b_;
};

// The safety cap on the candidate list: the best `max_candidates` are kept, in their order.
void CapCandidates(int max_candidates, std::vector<Candidate>* candidates) {
  if (max_candidates <= 0 || static_cast<int>(candidates->size()) <= max_candidates) return;
  std::vector<Candidate> sorted = *candidates;
  std::stable_sort(sorted.begin(), sorted.end(), MoreSimilar);
  const float cut = sorted[max_candidates - 1].similarity;
  std::vector<Candidate> kept;
  for (const Candidate& c : *candidates) {
    if (c.similarity >= cut && static_cast<int>(kept.size()) < max_candidates) kept.push_back(c);
  }
  candidates->swap(kept);
}

bool MoreInliers(const Hypothesis& x, const Hypothesis& y) { return x.inliers > y.inliers; }

// Stage 4: RANSAC over the candidate pairs with 2-point rigid hypotheses, keeping the best
// distinct ones, best first.
class HypothesisSearch {
 public:
  HypothesisSearch(const RansacOptions& options, const ClassifiedGrid& b, InlierCounter* counter)
      : ro_(options),
        orientation_tol_(options.orientation_tolerance_deg * kDeg),
        min_pair_sq_(options.min_pair_distance * options.min_pair_distance),
        keep_(std::max(1, options.hypotheses)),
        centre_bx_(0.5 * (b.min_x + b.max_x)),
        centre_by_(0.5 * (b.min_y + b.max_y)),
        counter_(counter) {}

  std::vector<Hypothesis> Run(const std::vector<Candidate>& candidates, int num_b) {
    const size_t m = candidates.size();
    if (m * (m - 1) / 2 <= static_cast<size_t>(ro_.iterations)) {
      for (size_t i = 0; i < m; ++i) {
        for (size_t j = i + 1; j < m; ++j) Consider(candidates[i], candidates[j]);
      }
    } else {
      DrawPairs(candidates, num_b);
    }
    return best_;
  }

 private:
  // Adaptive stop: enough draws that an all-inlier pair was drawn with the requested
  // confidence, given the best inlier ratio so far (counted per corner of B).
  void DrawPairs(const std::vector<Candidate>& candidates, int num_b_corners) {
    const size_t m = candidates.size();
    std::mt19937_64 rng(ro_.seed);
    std::uniform_int_distribution<size_t> pick(0, m - 1);
    const double log_miss = std::log(1.0 - std::min(0.999999, std::max(0.0, ro_.confidence)));
    const double num_b = static_cast<double>(num_b_corners);
    int needed = ro_.iterations;
    int best_seen = 0;
    for (int it = 0; it < std::min(ro_.iterations, needed); ++it) {
      const size_t i = pick(rng), j = pick(rng);
      if (i != j) Consider(candidates[i], candidates[j]);
      if (ro_.confidence > 0.0 && !best_.empty() && best_.front().inliers > best_seen) {
        best_seen = best_.front().inliers;
        // A draw is two candidates; the chance both are inliers is about (inliers / m)^2.
        const double w = std::min(1.0, best_seen / static_cast<double>(m)) *
                         std::min(1.0, num_b / static_cast<double>(m));
        const double p_good = std::max(1e-12, w * w);
        needed = p_good >= 1.0 ? 1 : static_cast<int>(std::ceil(log_miss / std::log1p(-p_good)));
        needed = std::max(needed, ro_.min_iterations);
      }
    }
  }

  void Consider(const Candidate& p, const Candidate& q) {
    Pose pose;
    if (!PoseOfPair(p, q, &pose)) return;
    const int n = counter_->Count(pose, nullptr);
    if (n < ro_.min_inliers) return;
    if (static_cast<int>(best_.size()) == keep_ && n <= best_.back().inliers) return;
    Keep(pose, n);
  }

  // The rigid transform that takes the pair's B points onto its A points; false when the
  // pair is too short, the two lengths disagree or the corners' rotations disagree with it.
  bool PoseOfPair(const Candidate& p, const Candidate& q, Pose* pose) const {
    if (p.b_index == q.b_index) return false;
    const double dax = q.ax - p.ax, day = q.ay - p.ay, dbx = q.bx - p.bx, dby = q.by - p.by;
    const double la = dax * dax + day * day, lb = dbx * dbx + dby * dby;
    if (la < min_pair_sq_ || lb < min_pair_sq_) return false;
    if (std::fabs(std::sqrt(la) - std::sqrt(lb)) > ro_.pair_length_tolerance) return false;
    const double theta = WrapAngle(std::atan2(day, dax) - std::atan2(dby, dbx));
    if (orientation_tol_ > 0.0 && (std::fabs(WrapAngle(theta - p.rotation)) > orientation_tol_ ||
                                   std::fabs(WrapAngle(theta - q.rotation)) > orientation_tol_)) {
      return false;
    }
    *pose = Pose::AboutPivot(theta, 0.5 * (p.bx + q.bx), 0.5 * (p.by + q.by), 0.5 * (p.ax + q.ax),
                             0.5 * (p.ay + q.ay));
    return true;
  }

  // A pose close to a kept one (compared where both put B's centre) replaces it when it has
  // more inliers; a distinct one joins the list.
  void Keep(const Pose& pose, int n) {
    const double bx = centre_bx_, by = centre_by_;
    for (Hypothesis& h : best_) {
      const double ex = h.pose.X(bx, by) - pose.X(bx, by), ey = h.pose.Y(bx, by) - pose.Y(bx, by);
      if (std::fabs(WrapAngle(h.pose.theta - pose.theta)) < 3.0 * kDeg &&
          ex * ex + ey * ey < 36.0) {
        if (n > h.inliers) {
          h.pose = pose;
          h.inliers = n;
          std::stable_sort(best_.begin(), best_.end(), MoreInliers);
        }
        return;
      }
    }
    best_.push_back({pose, n});
    std::stable_sort(best_.begin(), best_.end(), MoreInliers);
    if (static_cast<int>(best_.size()) > keep_) best_.pop_back();
  }

  const RansacOptions& ro_;
  const double orientation_tol_;
  const double min_pair_sq_;
  const int keep_;
  const double centre_bx_, centre_by_;
  InlierCounter* counter_;
  std::vector<Hypothesis> best_;
};

// The least-squares fit on the inliers of `pose`; `inliers` and `count` are those of the fit.
Pose RefitOnInliers(const Pose& pose, InlierCounter* counter,
                    std::vector<const Candidate*>* inliers, int* count) {
  inliers->clear();
  counter->Count(pose, inliers);
  Pose fitted = pose;
  Pose least_squares;
  if (FitRigid(*inliers, &least_squares)) fitted = least_squares;
  inliers->clear();
  *count = counter->Count(fitted, inliers);
  return fitted;
}

// The most similar rotation of `pose` within +-theta_search_deg, about the inliers' centroid.
Pose ThetaSearch(const ClassifiedGrid& a, const SampledCells& samples, const Pose& pose,
                 const std::vector<const Candidate*>& inliers, const PaperMatcherOptions& options) {
  double pivot_bx = 0, pivot_by = 0;
  for (const Candidate* c : inliers) {
    pivot_bx += c->bx;
    pivot_by += c->by;
  }
  pivot_bx /= std::max<size_t>(1, inliers.size());
  pivot_by /= std::max<size_t>(1, inliers.size());
  const double pivot_ax = pose.X(pivot_bx, pivot_by), pivot_ay = pose.Y(pivot_bx, pivot_by);
  const int steps = RoundToInt(options.theta_search_deg / std::max(1e-3, options.theta_step_deg));
  double best_sim = -1.0;
  Pose best_pose = pose;
  for (int k = -steps; k <= steps; ++k) {
    const Pose trial = Pose::AboutPivot(pose.theta + k * options.theta_step_deg * kDeg, pivot_bx,
                                        pivot_by, pivot_ax, pivot_ay);
    int overlap = 0;
    const double sim = OverlapSimilarity(a, samples, trial, &overlap);
    if (sim > best_sim) {
      best_sim = sim;
      best_pose = trial;
    }
  }
  return best_pose;
}

// One hypothesis refined (least squares on its inliers, theta search, optional sub-cell
// refinement) and judged; `so_far` carries the earlier stages' figures.
MergeResult RefineAndJudge(const ClassifiedGrid& a, const PaperMatcherOptions& options,
                           const PairJudge& judge, const SampledCells& coarse_samples,
                           const Hypothesis& h, const MergeResult& so_far, InlierCounter* counter) {
  std::vector<const Candidate*> inliers;
  int n_inliers = 0;
  Pose pose = RefitOnInliers(h.pose, counter, &inliers, &n_inliers);
  pose = ThetaSearch(a, coarse_samples, pose, inliers, options);
  if (options.subcell_refinement) pose = judge.Refine(pose);
  MergeResult r = so_far;
  r.inliers = n_inliers;
  judge.Judge(pose, &r);
  if (n_inliers < options.ransac.min_inliers) {
    PairJudge::Reject(RejectReason::kTooFewInliers, Format("%g inliers after refitting", n_inliers),
                      &r);
  }
  return r;
}

// Whether two transforms of B put its centre (cx, cy) within `cells` of each other and turn
// it alike within `deg`.
bool SameTransform(const Pose& x, const Pose& y, double cx, double cy, double cells, double deg) {
  const double dx = x.X(cx, cy) - y.X(cx, cy), dy = x.Y(cx, cy) - y.Y(cx, cy);
  return std::hypot(dx, dy) <= cells && std::abs(WrapAngle(x.theta - y.theta)) <= deg * kDeg;
}

// The uniqueness check's second half: the hypotheses from `first` on that put B elsewhere are
// judged too, and when one of them passes as well the accepted result is rejected, since
// two places of A fit B (repeated offices, a symmetric floor).
void RejectIfAnotherPlaceFits(const ClassifiedGrid& a, const PaperMatcherOptions& options,
                              const PairJudge& judge, const SampledCells& coarse_samples,
                              const std::vector<Hypothesis>& hypotheses, size_t first,
                              InlierCounter* counter, MergeResult* accepted) {
  double cx = 0, cy = 0;
  SampleCentroid(coarse_samples, &cx, &cy);
  const Rigid2& t = accepted->cells_b_to_a;
  const Pose held = Pose::FromAngle(t.angle(), t.x(), t.y());
  const UniquenessOptions& u = options.uniqueness;
  for (size_t k = first; k < hypotheses.size(); ++k) {
    const Hypothesis& h = hypotheses[k];
    if (SameTransform(h.pose, held, cx, cy, u.same_place_cells, u.same_place_deg)) continue;
    const MergeResult other =
        RefineAndJudge(a, options, judge, coarse_samples, h, *accepted, counter);
    const Pose place =
        Pose::FromAngle(other.cells_b_to_a.angle(), other.cells_b_to_a.x(), other.cells_b_to_a.y());
    if (!other.accepted ||
        SameTransform(place, held, cx, cy, u.same_place_cells, u.same_place_deg)) {
      continue;
    }
    const double away =
        std::hypot(held.X(cx, cy) - place.X(cx, cy), held.Y(cx, cy) - place.Y(cx, cy));
    PairJudge::Reject(RejectReason::kAmbiguous,
                      Format("another transform, %.0f cells and %.1f deg away, passes as well",
                             away, std::abs(WrapAngle(place.theta - held.theta)) / kDeg),
                      accepted);
    return;
  }
}

// Stage 5: per hypothesis, best first, RefineAndJudge; the first accepted one is then checked
// against the others when the uniqueness check is on.
MergeResult VerifyHypotheses(const ClassifiedGrid& a, const ClassifiedGrid& b,
                             const PaperMatcherOptions& options,
                             const std::vector<Hypothesis>& hypotheses, const MergeResult& so_far,
                             InlierCounter* counter) {
  const PairJudge judge(a, b, options);
  // The theta search ranks 29 angles: a sparser sample is enough for that.
  const SampledCells coarse_samples = SampleKnownCells(b, 2 * options.similarity_stride);
  bool have_best = false;
  MergeResult best_result = so_far;
  double best_score = -1.0;
  for (size_t k = 0; k < hypotheses.size(); ++k) {
    MergeResult r =
        RefineAndJudge(a, options, judge, coarse_samples, hypotheses[k], so_far, counter);
    // Accepted beats rejected; then the more similar.
    const double score = (r.accepted ? 10.0 : 0.0) + r.similarity + 0.5 * r.wall_agreement;
    if (!have_best || score > best_score) {
      have_best = true;
      best_score = score;
      best_result = r;
    }
    // Hypotheses come best first: the first one that passes every check is taken.
    if (r.accepted && options.stop_at_first_accepted) {
      if (options.uniqueness.enabled && options.uniqueness.judge_other_hypotheses) {
        RejectIfAnotherPlaceFits(a, options, judge, coarse_samples, hypotheses, k + 1, counter,
                                 &best_result);
      }
      break;
    }
  }
  return best_result;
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
  o.uniqueness.enabled = false;
  return o;
}

PaperMatcher::PaperMatcher(const PaperMatcherOptions& options, std::string name)
    : options_(options),
      name_(std::move(name)),
      detector_(options.corners),
      descriptor_(options.descriptor) {}

MergeResult PaperMatcher::Match(const OccupancyGrid& grid_a, const OccupancyGrid& grid_b) const {
  MatchClock clock;
  MergeResult result;
  const ClassifiedGrid a = ClassifyGrid(grid_a);
  const ClassifiedGrid b = ClassifyGrid(grid_b);
  if (!a.HasKnownCells() || !b.HasKnownCells()) {
    return clock.Reject(RejectReason::kEmptyMap, "a map has no known cell", &result);
  }

  // 1. Corners.
  const std::vector<Corner> corners_a = detector_.Detect(a);
  const std::vector<Corner> corners_b = detector_.Detect(b);
  result.corners_a = static_cast<int>(corners_a.size());
  result.corners_b = static_cast<int>(corners_b.size());
  if (corners_a.size() < 2 || corners_b.size() < 2) {
    return clock.Reject(
        RejectReason::kTooFewCorners,
        Format("too few corners (%g in A, %g in B)", corners_a.size(), corners_b.size()), &result);
  }

  clock.EndStage(0, &result);
  // 2. Descriptors.
  const CornerDescriptors descriptors =
      DescribeCorners(descriptor_, a, corners_a, b, corners_b, options_.sector_search);

  clock.EndStage(1, &result);
  // 3. Candidates.
  std::vector<Candidate> candidates =
      CandidateFinder(descriptor_, descriptors, corners_a, corners_b, options_).FindAll();
  CapCandidates(options_.max_candidates, &candidates);
  result.candidates = static_cast<int>(candidates.size());
  if (candidates.size() < 2) {
    return clock.Reject(RejectReason::kNoCandidates,
                        Format("%g descriptor pairs above similarity %g", candidates.size(),
                               options_.candidate_similarity),
                        &result);
  }

  clock.EndStage(2, &result);
  // 4. RANSAC.
  const RansacOptions& ro = options_.ransac;
  const int num_b = static_cast<int>(corners_b.size());
  InlierCounter counter(candidates, num_b, ro.inlier_distance, ro.orientation_tolerance_deg * kDeg);
  const std::vector<Hypothesis> hypotheses =
      HypothesisSearch(ro, b, &counter).Run(candidates, num_b);
  if (hypotheses.empty()) {
    return clock.Reject(RejectReason::kTooFewInliers,
                        Format("no hypothesis with more than %g inliers", ro.min_inliers - 1),
                        &result);
  }

  clock.EndStage(3, &result);
  // 5. Verification.
  MergeResult best = VerifyHypotheses(a, b, options_, hypotheses, result, &counter);
  clock.EndStage(4, &result);
  for (int k = 0; k < 5; ++k) best.stage_ms[k] = result.stage_ms[k];
  clock.Stamp(&best);
  return best;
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
