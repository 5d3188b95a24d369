#include "slam/bench/trajectory_metrics.h"

#include <algorithm>
#include <cmath>

namespace mrslam {
namespace slam {

AbsoluteError AbsoluteTrajectoryError(const std::vector<Rigid2>& truth,
                                      const std::vector<Rigid2>& estimate, const Rigid2& align) {
  AbsoluteError error;
  const size_t n = std::min(truth.size(), estimate.size());
  if (n == 0) return error;
  double sum2 = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const double e = ((align * estimate[i]).translation() - truth[i].translation()).norm();
    sum2 += e * e;
    error.max = std::max(error.max, e);
  }
  error.rmse = std::sqrt(sum2 / n);
  return error;
}

RelativeError RelativePoseError(const std::vector<Rigid2>& truth,
                                const std::vector<Rigid2>& estimate, double distance) {
  RelativeError error;
  const size_t n = std::min(truth.size(), estimate.size());
  std::vector<double> along(n, 0.0);
  for (size_t i = 1; i < n; ++i) {
    along[i] = along[i - 1] + (truth[i].translation() - truth[i - 1].translation()).norm();
  }
  double translation_sum = 0.0, rotation_sum = 0.0;
  size_t j = 0;
  for (size_t i = 0; i < n; ++i) {
    j = std::max(j, i);
    while (j < n && along[j] - along[i] < distance) ++j;
    if (j >= n) break;
    const Rigid2 true_delta = truth[i].inverse() * truth[j];
    const Rigid2 estimated_delta = estimate[i].inverse() * estimate[j];
    const Rigid2 difference = estimated_delta.inverse() * true_delta;
    translation_sum += difference.translation().norm();
    rotation_sum += std::abs(difference.angle());
    ++error.pairs;
  }
  if (error.pairs > 0) {
    error.translation = translation_sum / error.pairs;
    error.rotation = rotation_sum / error.pairs;
  }
  return error;
}

double Percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const size_t i = std::min(values.size() - 1, static_cast<size_t>(q * (values.size() - 1) + 0.5));
  return values[i];
}

}  // namespace slam
}  // namespace mrslam
