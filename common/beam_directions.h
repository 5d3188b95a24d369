#ifndef MRSLAM_COMMON_BEAM_DIRECTIONS_H_
#define MRSLAM_COMMON_BEAM_DIRECTIONS_H_

#include <cmath>
#include <cstddef>
#include <vector>

namespace mrslam {

// Each beam's direction (cos, sin of angle_min + i * angle_increment) for the scans of one
// laser: computed again only when the beam count or the angles change, so a scan costs no
// trigonometry.
class BeamDirections {
 public:
  void Update(size_t beams, float angle_min, float angle_increment) {
    if (cos_.size() == beams && angle_min_ == angle_min && angle_increment_ == angle_increment) {
      return;
    }
    cos_.resize(beams);
    sin_.resize(beams);
    for (size_t i = 0; i < beams; ++i) {
      const double angle = angle_min + static_cast<double>(i) * angle_increment;
      cos_[i] = std::cos(angle);
      sin_[i] = std::sin(angle);
    }
    angle_min_ = angle_min;
    angle_increment_ = angle_increment;
  }
  // A scan type with ranges, angle_min and angle_increment.
  template <typename Scan>
  void Update(const Scan& scan) {
    Update(scan.ranges.size(), scan.angle_min, scan.angle_increment);
  }
  double Cos(size_t beam) const { return cos_[beam]; }
  double Sin(size_t beam) const { return sin_[beam]; }

 private:
  std::vector<double> cos_, sin_;
  float angle_min_ = 0.0f, angle_increment_ = 0.0f;
};

}  // namespace mrslam

#endif  // MRSLAM_COMMON_BEAM_DIRECTIONS_H_
