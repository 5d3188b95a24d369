#ifndef MRSLAM_COMMON_RIGID2_H_
#define MRSLAM_COMMON_RIGID2_H_

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace mrslam {

// Wraps an angle into [-pi, pi).
inline double NormalizeAngle(double angle) {
  angle = std::fmod(angle + M_PI, 2.0 * M_PI);
  if (angle < 0.0) angle += 2.0 * M_PI;
  return angle - M_PI;
}

// A rigid transform in the plane: a rotation followed by a translation. Poses are Rigid2s
// that take points from the body frame into the parent frame.
class Rigid2 {
 public:
  Rigid2() : translation_(Eigen::Vector2d::Zero()), angle_(0.0) {}
  Rigid2(const Eigen::Vector2d& translation, double angle)
      : translation_(translation), angle_(NormalizeAngle(angle)) {}
  Rigid2(double x, double y, double angle) : Rigid2(Eigen::Vector2d(x, y), angle) {}

  static Rigid2 Identity() { return Rigid2(); }

  const Eigen::Vector2d& translation() const { return translation_; }
  double x() const { return translation_.x(); }
  double y() const { return translation_.y(); }
  double angle() const { return angle_; }
  Eigen::Rotation2Dd rotation() const { return Eigen::Rotation2Dd(angle_); }

  Rigid2 inverse() const {
    const Eigen::Vector2d inv_t = -(rotation().inverse() * translation_);
    return Rigid2(inv_t, -angle_);
  }

  Eigen::Vector2d operator*(const Eigen::Vector2d& point) const {
    return rotation() * point + translation_;
  }

  Rigid2 operator*(const Rigid2& other) const {
    return Rigid2(rotation() * other.translation_ + translation_, angle_ + other.angle_);
  }

 private:
  Eigen::Vector2d translation_;
  double angle_;
};

// One Rigid2 applied to many points. Rigid2's operator* takes the sine and cosine of its
// angle at every point; this takes them once, and gives the same points to the bit.
class PointTransform {
 public:
  explicit PointTransform(const Rigid2& transform)
      : rotation_(transform.rotation().toRotationMatrix()), translation_(transform.translation()) {}

  Eigen::Vector2d operator()(const Eigen::Vector2d& point) const {
    return rotation_ * point + translation_;
  }

 private:
  Eigen::Matrix2d rotation_;
  Eigen::Vector2d translation_;
};

}  // namespace mrslam

#endif  // MRSLAM_COMMON_RIGID2_H_
