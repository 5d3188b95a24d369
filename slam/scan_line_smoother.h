#ifndef MRSLAM_SLAM_SCAN_LINE_SMOOTHER_H_
#define MRSLAM_SLAM_SCAN_LINE_SMOOTHER_H_

#include <Eigen/Core>
#include <utility>
#include <vector>

#include "common/beam_directions.h"
#include "slam/sensor_data.h"

namespace mrslam {
namespace slam {

struct ScanLineSmootherOptions {
  bool enabled = true;  // off: every part of SLAM sees the raw ranges
  // The laser's range noise: standard deviation = constant + fraction * range.
  double range_noise_constant = 0.01;  // m
  double range_noise_fraction = 0.01;
  // Consecutive returns further apart than this (or a beam without a usable return) end a
  // run of returns that may lie on one wall.
  double max_point_gap = 0.2;  // m
  // A run is split while its best line explains it badly: at the return furthest from the
  // chord between its ends when the mean squared normalised residual is above
  // split_max_chi2; around a stray return more than split_max_z standard deviations off.
  double split_max_z = 4.0;
  double split_max_chi2 = 2.0;
  // ... or when some window of 3, 6, 12 or 24 consecutive returns lies to one side of it:
  // their summed normalised residuals over sqrt(window) above this (a corner's few returns).
  double split_max_window = 3.5;
  // Returns this close (in beams) to either end of a line keep their raw ranges: a corner's
  // returns could be on either wall.
  int end_guard = 2;
  // Pieces smaller than this keep their raw ranges.
  int min_points = 10;
  double min_length = 0.3;  // m, between the first and last return
  // Beams meeting the line at a grazing angle (|cos| of the angle between beam and normal
  // below this) keep their raw ranges: the line puts them poorly.
  double min_incidence_cos = 0.2;
  int fit_iterations = 4;
};

// A wall's line as one scan saw it: the returns of the piece meet n . p = c, with
// n = (cos phi, sin phi) pointing from the sensor to the wall (c > 0), in the scan's frame.
struct LineSegment {
  double phi = 0.0;
  double c = 0.0;
  Eigen::Matrix2d information = Eigen::Matrix2d::Zero();  // over (phi, c), from the range noise
  Eigen::Vector2d first = Eigen::Vector2d::Zero();        // the piece's end returns
  Eigen::Vector2d last = Eigen::Vector2d::Zero();
  int points = 0;
};

struct ScanLineSmootherStats {
  int segments = 0;        // lines found and used
  int smoothed_beams = 0;  // beams whose range was replaced by the line's
};

// Denoises a scan where it sees straight walls. Each return's range is replaced by the range
// at which its beam meets the wall's line, fitted by maximum likelihood to the returns of that
// wall under the laser's range noise (the bearing of a beam is exact; only its range is
// noisy). Walls are found by splitting runs of neighbouring returns (split-and-merge's split
// step) until each piece is explained by one line within the noise. A long wall's line averages
// hundreds of returns, so its returns end up with a fraction of the raw noise; corners, clutter
// and short pieces keep their raw ranges. It runs on the polar scan, before any matching.
class ScanLineSmoother {
 public:
  explicit ScanLineSmoother(const ScanLineSmootherOptions& options = ScanLineSmootherOptions())
      : options_(options) {}

  // Writes the scan's ranges to *ranges, those of beams on lines smoothed. A beam is smoothed
  // only when it has a return (finite, in [range_min, range_max)) and skip[i] is 0; skip may
  // be empty (skip none). A smoothed range stays below range_max, or the beam keeps its raw
  // range. With the smoother disabled, or skip of another size than the scan, *ranges is the
  // raw ranges.
  // Not const: it reuses its buffers, so that a scan costs no allocation once warmed up.
  ScanLineSmootherStats Smooth(const LaserScan& scan, const std::vector<char>& skip,
                               std::vector<float>* ranges);

  const ScanLineSmootherOptions& options() const { return options_; }
  // The lines the last Smooth() used, with their end returns.
  const std::vector<LineSegment>& segments() const { return segments_; }

  // One usable return as the line fits see it (weight = 1 / sigma^2, x and y in the scan's
  // frame). Public only so that the fitting functions in the .cc can name it.
  struct Beam {
    double angle, range, sigma, weight, x, y;
  };

 private:
  ScanLineSmootherOptions options_;
  BeamDirections directions_;
  std::vector<Beam> beams_;
  std::vector<int> index_;                    // each of beams_' beam in the scan
  std::vector<std::pair<int, int>> pending_;  // runs [first, last] into beams_, to fit
  std::vector<double> prefix_sums_;           // FitLine's scratch
  std::vector<LineSegment> segments_;
};

}  // namespace slam
}  // namespace mrslam

#endif  // MRSLAM_SLAM_SCAN_LINE_SMOOTHER_H_
