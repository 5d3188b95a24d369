#include "slam/scan_spacing.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mrslam {
namespace slam {

ScanSpacing::ScanSpacing(int window) : window_(window) {
  if (window < 1) throw std::invalid_argument("ScanSpacing: window must be >= 1");
}

void ScanSpacing::Add(double step) {
  if (!std::isfinite(step) || step < 0.0) return;
  steps_.push_back(step);
  while (static_cast<int>(steps_.size()) > window_) steps_.pop_front();
}

double ScanSpacing::Median() const {
  if (steps_.empty()) return 0.0;
  std::vector<double> sorted(steps_.begin(), steps_.end());
  const size_t middle = sorted.size() / 2;
  std::nth_element(sorted.begin(), sorted.begin() + middle, sorted.end());
  return sorted[middle];
}

double ScanSpacing::RatioTo(double map_update_distance) const {
  if (!(map_update_distance > 0.0)) return 1.0;
  return std::max(1.0, Median() / map_update_distance);
}

void ScanSpacing::Restore(const std::vector<double>& steps) {
  steps_.clear();
  for (const double step : steps) Add(step);
}

}  // namespace slam
}  // namespace mrslam
