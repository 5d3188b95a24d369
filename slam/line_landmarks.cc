#include "slam/line_landmarks.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

namespace mrslam {
namespace slam {

int LineLandmarkAssociator::Observe(int node, const std::vector<LineSegment>& segments,
                                    PoseGraph* graph) {
  const LineLandmarkOptions& o = options_;
  const Rigid2& pose = graph->pose(node);
  int continued = 0;
  for (const LineSegment& segment : segments) {
    if (segment.points < o.min_points || (segment.last - segment.first).norm() < o.min_length) {
      continue;
    }
    LineObservation observation;
    observation.information = o.information_scale * segment.information;
    if (o.min_angle_stddev > 0.0 || o.min_offset_stddev > 0.0) {
      const Eigen::Matrix2d floor = Eigen::Vector2d(o.min_angle_stddev * o.min_angle_stddev,
                                                    o.min_offset_stddev * o.min_offset_stddev)
                                        .asDiagonal();
      observation.information = (observation.information.inverse() + floor).inverse();
    }
    if (!observation.information.allFinite()) continue;
    const Eigen::Vector2d first = pose * segment.first;
    const Eigen::Vector2d last = pose * segment.last;
    const Eigen::Vector2d middle = 0.5 * (first + last);
    const double phi = NormalizeAngle(segment.phi + pose.angle());
    const Eigen::Vector2d normal(std::cos(phi), std::sin(phi));
    int best = -1;
    double best_offset = o.max_offset;
    for (int k = 0; k < graph->num_lines(); ++k) {
      const GraphLine& line = graph->line(k);
      if (std::abs(NormalizeAngle(line.phi - phi)) > o.max_angle) continue;
      const Eigen::Vector2d line_normal(std::cos(line.phi), std::sin(line.phi));
      const double offset = std::abs(line_normal.dot(middle) - line.c);
      if (offset >= best_offset) continue;
      const Eigen::Vector2d direction(-line_normal.y(), line_normal.x());
      const double a = direction.dot(first), b = direction.dot(last);
      if (std::max(a, b) < extents_[k].low - o.max_gap ||
          std::min(a, b) > extents_[k].high + o.max_gap) {
        continue;
      }
      best = k;
      best_offset = offset;
    }
    if (best < 0) {
      GraphLine line;
      line.phi = phi;
      line.c = normal.dot(middle);
      best = graph->AddLine(line);
      extents_.push_back(
          {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()});
    } else {
      ++continued;
    }
    const GraphLine& line = graph->line(best);
    const Eigen::Vector2d direction(-std::sin(line.phi), std::cos(line.phi));
    const double a = direction.dot(first), b = direction.dot(last);
    extents_[best].low = std::min({extents_[best].low, a, b});
    extents_[best].high = std::max({extents_[best].high, a, b});
    observation.node = node;
    observation.line = best;
    observation.phi = segment.phi;
    observation.c = segment.c;
    graph->AddLineObservation(observation);
  }
  return continued;
}

}  // namespace slam
}  // namespace mrslam
