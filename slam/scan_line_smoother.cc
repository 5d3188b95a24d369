#include "slam/scan_line_smoother.h"

#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <utility>

#include "common/rigid2.h"

namespace mrslam {
namespace slam {
namespace {

// The line n . p = c with n = (cos phi, sin phi), fitted to beams [first, last].
struct LineFit {
  bool ok = false;
  double phi = 0.0;
  double c = 0.0;
  double max_z = 0.0;  // largest |normalised range residual|
  int max_z_index = -1;
  double chi2 = 0.0;                                      // mean squared normalised residual
  int used = 0;                                           // beams not grazing the line
  Eigen::Matrix2d information = Eigen::Matrix2d::Zero();  // over (phi, c), at the last step
  // The window of consecutive beams whose summed normalised residual, over sqrt(window
  // length), is largest.
  double max_window = 0.0;
  int window_first = -1, window_last = -1;
};

using Beam = ScanLineSmoother::Beam;

// The principal axes of beams [first, last], weighted by their noise, as the line the
// maximum-likelihood fit starts from; false when the line passes through the sensor.
bool InitialLine(const std::vector<Beam>& beams, int first, int last, double* phi_out,
                 double* c_out) {
  double sw = 0, sx = 0, sy = 0;
  for (int i = first; i <= last; ++i) {
    const double w = beams[i].weight;
    sw += w;
    sx += w * beams[i].x;
    sy += w * beams[i].y;
  }
  const double mx = sx / sw, my = sy / sw;
  double a = 0, b = 0, cc = 0;
  for (int i = first; i <= last; ++i) {
    const double w = beams[i].weight;
    const double dx = beams[i].x - mx, dy = beams[i].y - my;
    a += w * dx * dx;
    b += w * dx * dy;
    cc += w * dy * dy;
  }
  // The eigenvector of the smaller eigenvalue of [[a, b], [b, cc]] is the normal.
  const double along = 0.5 * std::atan2(2.0 * b, a - cc);
  double phi = along + M_PI / 2.0;
  double c = std::cos(phi) * mx + std::sin(phi) * my;
  if (c < 0.0) {
    phi += M_PI;
    c = -c;
  }
  *phi_out = phi;
  *c_out = c;
  return c > 1e-3;
}

// Gauss-Newton on (phi, c) under range noise, since only a beam's range is noisy: beam i
// meets the line at c / cos(phi - angle_i). False when the fit degenerates.
bool RefineLine(const std::vector<Beam>& beams, int first, int last,
                const ScanLineSmootherOptions& o, double* phi, double* c, LineFit* fit) {
  for (int iteration = 0; iteration < o.fit_iterations; ++iteration) {
    Eigen::Matrix2d h = Eigen::Matrix2d::Zero();
    Eigen::Vector2d g = Eigen::Vector2d::Zero();
    int used = 0;
    for (int i = first; i <= last; ++i) {
      const double cosine = std::cos(*phi - beams[i].angle);
      if (cosine < o.min_incidence_cos) continue;
      const double predicted = *c / cosine;
      const Eigen::Vector2d jacobian(*c * std::sin(*phi - beams[i].angle) / (cosine * cosine),
                                     1.0 / cosine);
      const double w = beams[i].weight;
      h += w * jacobian * jacobian.transpose();
      g += w * jacobian * (beams[i].range - predicted);
      ++used;
    }
    if (used < 2 || std::abs(h.determinant()) < 1e-12) return false;
    fit->information = h;
    const Eigen::Vector2d step = h.inverse() * g;
    *phi += step.x();
    *c += step.y();
    if (!(*c > 1e-3)) return false;
    if (std::abs(step.x()) < 1e-7 && std::abs(step.y()) < 1e-7) break;
  }
  return true;
}

// Sums the squared normalised residuals into the returned chi2 and fills fit's used and max_z,
// and the prefix sums of the signed residuals (grazing beams count as 0).
double ScoreResiduals(const std::vector<Beam>& beams, int first, int last,
                      const ScanLineSmootherOptions& o, double phi, double c, LineFit* fit,
                      std::vector<double>* prefix_sums) {
  double chi2 = 0.0;
  std::vector<double>& prefix = *prefix_sums;
  prefix.assign(last - first + 2, 0.0);
  for (int i = first; i <= last; ++i) {
    const double cosine = std::cos(phi - beams[i].angle);
    double signed_z = 0.0;
    if (cosine >= o.min_incidence_cos) {
      signed_z = (beams[i].range - c / cosine) / beams[i].sigma;
      const double z = std::abs(signed_z);
      chi2 += z * z;
      ++fit->used;
      if (z > fit->max_z) {
        fit->max_z = z;
        fit->max_z_index = i;
      }
    }
    prefix[i - first + 1] = prefix[i - first] + signed_z;
  }
  return chi2;
}

// A corner or bend at a few returns hides in the mean and stays under max_z per return, but
// the sum over a window of k returns is k standard deviations of one sign, against sqrt(k)
// for noise: finds the window with the largest such sum.
void FindKinkWindow(int first, int last, const std::vector<double>& prefix, LineFit* fit) {
  for (const int k : {3, 6, 12, 24}) {
    if (k > last - first + 1) break;
    const double norm = 1.0 / std::sqrt(static_cast<double>(k));
    for (int start = 0; start + k <= last - first + 1; ++start) {
      const double statistic = std::abs(prefix[start + k] - prefix[start]) * norm;
      if (statistic > fit->max_window) {
        fit->max_window = statistic;
        fit->window_first = first + start;
        fit->window_last = first + start + k - 1;
      }
    }
  }
}

// prefix is scratch space, kept by the caller so that fits do not allocate.
LineFit FitLine(const std::vector<Beam>& beams, int first, int last,
                const ScanLineSmootherOptions& o, std::vector<double>* prefix_sums) {
  LineFit fit;
  double phi = 0.0, c = 0.0;
  if (!InitialLine(beams, first, last, &phi, &c)) return fit;
  if (!RefineLine(beams, first, last, o, &phi, &c, &fit)) return fit;
  const double chi2 = ScoreResiduals(beams, first, last, o, phi, c, &fit, prefix_sums);
  if (fit.used < 2) return fit;
  FindKinkWindow(first, last, *prefix_sums, &fit);
  fit.ok = true;
  fit.phi = phi;
  fit.c = c;
  fit.chi2 = chi2 / fit.used;
  return fit;
}

// The beam in (first, last) furthest from the chord between the two ends, or -1.
int FurthestFromChord(const std::vector<Beam>& beams, int first, int last) {
  const double ax = beams[first].x, ay = beams[first].y;
  const double dx = beams[last].x - ax, dy = beams[last].y - ay;
  const double length = std::hypot(dx, dy);
  if (length < 1e-9) return -1;
  int best = -1;
  double best_distance = -1.0;
  for (int i = first + 1; i < last; ++i) {
    const double distance = std::abs(dx * (beams[i].y - ay) - dy * (beams[i].x - ax)) / length;
    if (distance > best_distance) {
      best_distance = distance;
      best = i;
    }
  }
  return best;
}

// Splits the scan's usable returns into runs of neighbouring returns: beams gets the usable
// ones, index their beam in the scan, pending the runs [first, last] into beams.
void CollectRuns(const LaserScan& scan, const std::vector<char>& skip,
                 const ScanLineSmootherOptions& o, const BeamDirections& directions,
                 std::vector<Beam>* beams, std::vector<int>* index,
                 std::vector<std::pair<int, int>>* pending) {
  beams->clear();
  index->clear();
  pending->clear();
  const int n = static_cast<int>(scan.ranges.size());
  int run_start = 0;
  for (int i = 0; i < n; ++i) {
    const float r = scan.ranges[i];
    const bool usable = (skip.empty() || !skip[i]) && IsReturn(scan, r);
    if (!usable) {
      if (static_cast<int>(beams->size()) > run_start) {
        pending->emplace_back(run_start, static_cast<int>(beams->size()) - 1);
      }
      run_start = static_cast<int>(beams->size());
      continue;
    }
    const double angle = scan.angle_min + i * static_cast<double>(scan.angle_increment);
    const double sigma = o.range_noise_constant + o.range_noise_fraction * r;
    const Beam beam{
        angle, r, sigma, 1.0 / (sigma * sigma), r * directions.Cos(i), r * directions.Sin(i)};
    if (static_cast<int>(beams->size()) > run_start &&
        std::hypot(beam.x - beams->back().x, beam.y - beams->back().y) > o.max_point_gap) {
      pending->emplace_back(run_start, static_cast<int>(beams->size()) - 1);
      run_start = static_cast<int>(beams->size());
    }
    beams->push_back(beam);
    index->push_back(i);
  }
  if (static_cast<int>(beams->size()) > run_start) {
    pending->emplace_back(run_start, static_cast<int>(beams->size()) - 1);
  }
}

// When one line does not explain run [first, last], queues its pieces (or drops it where no
// split point exists) and returns true; false when the fit is one wall.
bool SplitRun(const LineFit& fit, const std::vector<Beam>& beams, int first, int last,
              const ScanLineSmootherOptions& o, std::vector<std::pair<int, int>>* pending) {
  if (fit.chi2 > o.split_max_chi2) {
    // Two walls (or more): split at the corner.
    const int k = FurthestFromChord(beams, first, last);
    if (k < 0) return true;
    pending->emplace_back(first, k);
    pending->emplace_back(k + 1, last);
    return true;
  }
  if (fit.max_window > o.split_max_window) {
    // A kink: cut the window off where it touches an end, else cut through its middle.
    int k = (fit.window_first + fit.window_last) / 2;
    if (fit.window_first == first) k = fit.window_last;
    if (fit.window_last == last) k = fit.window_first - 1;
    if (k < first || k >= last) return true;
    pending->emplace_back(first, k);
    pending->emplace_back(k + 1, last);
    return true;
  }
  if (fit.max_z > o.split_max_z) {
    // One wall with a stray return: leave that return out.
    const int k = fit.max_z_index;
    pending->emplace_back(first, k - 1);
    pending->emplace_back(k + 1, last);
    return true;
  }
  return false;
}

LineSegment SegmentOf(const LineFit& fit, const std::vector<Beam>& beams, int first, int last) {
  LineSegment segment;
  segment.phi = NormalizeAngle(fit.phi);
  segment.c = fit.c;
  segment.information = fit.information;
  segment.first = Eigen::Vector2d(beams[first].x, beams[first].y);
  segment.last = Eigen::Vector2d(beams[last].x, beams[last].y);
  segment.points = last - first + 1;
  return segment;
}

// Moves the returns of run [first, last] onto the fitted line, except end_guard returns at
// either end (they may belong to the next wall round a corner); returns how many moved.
int SmoothOntoLine(const LineFit& fit, const std::vector<Beam>& beams,
                   const std::vector<int>& index, int first, int last,
                   const ScanLineSmootherOptions& o, float range_max, std::vector<float>* ranges) {
  int smoothed_beams = 0;
  for (int i = first + o.end_guard; i <= last - o.end_guard; ++i) {
    const double cosine = std::cos(fit.phi - beams[i].angle);
    const double smoothed = fit.c / cosine;
    if (cosine < o.min_incidence_cos || !(smoothed < range_max)) continue;
    (*ranges)[index[i]] = static_cast<float>(smoothed);
    ++smoothed_beams;
  }
  return smoothed_beams;
}

}  // namespace

ScanLineSmootherStats ScanLineSmoother::Smooth(const LaserScan& scan, const std::vector<char>& skip,
                                               std::vector<float>* ranges) {
  const ScanLineSmootherOptions& o = options_;
  ScanLineSmootherStats stats;
  *ranges = scan.ranges;
  segments_.clear();
  const int n = static_cast<int>(scan.ranges.size());
  if (!o.enabled || (!skip.empty() && static_cast<int>(skip.size()) != n)) return stats;

  directions_.Update(scan);
  CollectRuns(scan, skip, o, directions_, &beams_, &index_, &pending_);
  while (!pending_.empty()) {
    const auto [first, last] = pending_.back();
    pending_.pop_back();
    if (last - first + 1 < o.min_points) continue;
    if (std::hypot(beams_[last].x - beams_[first].x, beams_[last].y - beams_[first].y) <
        o.min_length) {
      continue;
    }
    const LineFit fit = FitLine(beams_, first, last, o, &prefix_sums_);
    if (!fit.ok || SplitRun(fit, beams_, first, last, o, &pending_)) continue;
    ++stats.segments;
    segments_.push_back(SegmentOf(fit, beams_, first, last));
    stats.smoothed_beams +=
        SmoothOntoLine(fit, beams_, index_, first, last, o, scan.range_max, ranges);
  }
  return stats;
}

}  // namespace slam
}  // namespace mrslam
