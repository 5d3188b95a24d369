#ifndef MRSLAM_SLAM_SCAN_TO_SCAN_MATCHER_H_
#define MRSLAM_SLAM_SCAN_TO_SCAN_MATCHER_H_

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "common/rigid2.h"

namespace mrslam {
namespace slam {

struct ScanToScanMatcherOptions {
  // A return's surface normal is fitted (principal axes) to the returns within
  // normal_radius of it, walking along the beams either way (at most normal_max_beams) until
  // two consecutive returns are further than normal_max_step apart (a depth break). A
  // radius, not a beam count: at 1 m the beams are 6 mm apart and the noise is 2 cm. It is
  // used only when the fit is line-like: at least min_normal_points, a spread along the line
  // of at least min_line_length, and across it at most line_thickness_constant plus
  // line_thickness_noise times the return's range noise.
  double normal_radius = 0.15;   // m
  double normal_max_step = 0.1;  // m
  int normal_max_beams = 40;
  int min_normal_points = 5;
  double min_line_length = 0.03;           // m, standard deviation along the line
  double line_thickness_constant = 0.005;  // m
  double line_thickness_noise = 1.2;
  // Correspondences: the nearest reference return within the distance, which shrinks
  // linearly from the first to the last value over the iterations, with normals at most
  // max_normal_angle apart (the two faces of a thin wall point opposite ways).
  double initial_correspondence_distance = 0.3;  // m
  double final_correspondence_distance = 0.08;   // m
  double max_normal_angle = 0.6;                 // rad
  int max_iterations = 25;
  double min_translation_step = 1e-5;  // m
  double min_angle_step = 1e-6;        // rad
  // Returns are moved onto their fitted line (along its normal) before matching, for the
  // reference line's position and for the query's own return: the fit averages the noise of
  // its neighbours. Their weights still use the raw range noise (neighbouring fits share
  // returns, so their errors are correlated). It helps on raw scans; after the line
  // smoother it only bends corners (SlamProcessor turns it off).
  bool fit_returns_to_lines = true;
  // Range noise of the laser (standard deviation = constant + fraction * range), which
  // weighs each point-to-line residual by both returns' noise.
  double range_noise_constant = 0.01;  // m
  double range_noise_fraction = 0.01;
  // Huber loss on the whitened residual.
  double huber_scale = 2.0;
  // Acceptance: at least this share of the query's line-like returns found a reference
  // line, at least min_correspondences of them, and the match moved the initial guess by
  // at most the limits (beyond them a wrong local minimum is likelier than a good match).
  double min_overlap = 0.35;
  int min_correspondences = 80;
  double max_correction_distance = 0.25;  // m
  double max_correction_angle = 0.08;     // rad
};

// One scan prepared for point-to-line matching: its returns (robot frame, in beam order),
// their normals (zero where no line fits) and a bucket grid over the returns with a normal.
struct PreparedScan {
  // The returns, as measured: correspondences are searched among these, which did better
  // on the benchmark than searching among the fitted ones (docs/decisions.md).
  std::vector<Eigen::Vector2d> points;
  // What the residuals use: each return moved onto its fitted line when
  // fit_returns_to_lines, the return itself otherwise.
  std::vector<Eigen::Vector2d> fitted;
  std::vector<Eigen::Vector2d> normals;  // unit, pointing towards the sensor, or zero
  std::vector<float> range_stddev;       // each return's range noise
  double bucket_size = 0.3;
  int bucket_min_x = 0, bucket_min_y = 0, bucket_width = 0, bucket_height = 0;
  std::vector<int> bucket_start;  // CSR over buckets: indices into bucket_points
  std::vector<int> bucket_points;
  int line_points = 0;  // returns with a normal
};

struct ScanToScanMatch {
  Rigid2 relative;  // the query scan's pose in the reference scan's frame
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();  // over (x, y, theta), reference frame
  int correspondences = 0;
  double overlap = 0.0;       // correspondences / the query's line-like returns
  double rms_residual = 0.0;  // m, point to line
  int iterations = 0;
};

// Point-to-line ICP between two scans (Censi's PL-ICP in spirit): each query return is
// paired with the nearest reference return on a compatible line, and the pose minimises
// the weighted, Huber-robust distances to those lines by Gauss-Newton. Two raw scans carry
// no map's discretisation and no error of other poses, so their relative pose is accurate
// to a few millimetres; along a corridor the Hessian is flat and the covariance says so.
class ScanToScanMatcher {
 public:
  explicit ScanToScanMatcher(const ScanToScanMatcherOptions& options = ScanToScanMatcherOptions())
      : options_(options) {}

  // points: returns in the robot frame, in beam order (neighbours are neighbouring beams).
  PreparedScan Prepare(const std::vector<Eigen::Vector2d>& points) const;
  // The query's pose in the reference's frame, starting from `initial`; empty when the
  // match is poor (too little overlap, too few lines, or too far from `initial`).
  std::optional<ScanToScanMatch> Match(const PreparedScan& reference, const PreparedScan& query,
                                       const Rigid2& initial) const;

  const ScanToScanMatcherOptions& options() const { return options_; }

 private:
  ScanToScanMatcherOptions options_;
};

}  // namespace slam
}  // namespace mrslam

#endif  // MRSLAM_SLAM_SCAN_TO_SCAN_MATCHER_H_
