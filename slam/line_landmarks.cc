#include "slam/line_landmarks.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

namespace mrslam {
namespace slam {

namespace {

// The fit's information, scaled and with its standard deviations raised by the floors.
Eigen::Matrix2d ObservationInformation(const LineSegment& segment, const LineLandmarkOptions& o) {
  Eigen::Matrix2d information = o.information_scale * segment.information;
  if (o.min_angle_stddev > 0.0 || o.min_offset_stddev > 0.0) {
    const Eigen::Matrix2d floor = Eigen::Vector2d(o.min_angle_stddev * o.min_angle_stddev,
                                                  o.min_offset_stddev * o.min_offset_stddev)
                                      .asDiagonal();
    information = (information.inverse() + floor).inverse();
  }
  return information;
}

}  // namespace

int LineLandmarkAssociator::FindContinuedLine(const Eigen::Vector2d& first,
                                              const Eigen::Vector2d& last, double phi,
                                              const PoseGraph& graph) const {
  const LineLandmarkOptions& o = options_;
  const Eigen::Vector2d middle = 0.5 * (first + last);
  int best = -1;
  double best_offset = o.max_offset;
  for (int k = 0; k < graph.num_lines(); ++k) {
    const GraphLine& line = graph.line(k);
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
  return best;
}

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
    observation.information = ObservationInformation(segment, o);
    if (!observation.information.allFinite()) continue;
    const Eigen::Vector2d first = pose * segment.first;
    const Eigen::Vector2d last = pose * segment.last;
    const double phi = NormalizeAngle(segment.phi + pose.angle());
    int best = FindContinuedLine(first, last, phi, *graph);
    if (best < 0) {
      GraphLine line;
      line.phi = phi;
      line.c = Eigen::Vector2d(std::cos(phi), std::sin(phi)).dot(0.5 * (first + last));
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
