#include "merge/transform_hysteresis.h"

#include <algorithm>
#include <cmath>

namespace mrslam {
namespace merge {

TransformHysteresis::TransformHysteresis(const TransformHysteresisOptions& options)
    : options_(options) {}

bool TransformHysteresis::Same(const Rigid2& a, const Rigid2& b) const {
  return (a.translation() - b.translation()).norm() <= options_.same_distance &&
         std::fabs(NormalizeAngle(a.angle() - b.angle())) <= options_.same_angle_deg * M_PI / 180.0;
}

bool TransformHysteresis::Update(bool accepted, const Rigid2& estimate, double score) {
  if (!accepted) {
    challenger_count_ = 0;
    return false;
  }
  if (has_transform_ && Same(estimate, held_)) {
    // Confirms what is held: keep it as it is, so the merged map does not jitter.
    held_score_ = std::max(held_score_, score);
    challenger_count_ = 0;
    return false;
  }
  const int needed =
      has_transform_ ? options_.confirmations_to_replace : options_.confirmations_to_accept;
  if (has_transform_ && score < held_score_ + options_.improvement) {
    challenger_count_ = 0;  // different but not better: ignored
    return false;
  }
  if (challenger_count_ > 0 && Same(estimate, challenger_)) {
    ++challenger_count_;
    if (score > challenger_score_) {
      challenger_ = estimate;
      challenger_score_ = score;
    }
  } else {
    challenger_ = estimate;
    challenger_score_ = score;
    challenger_count_ = 1;
  }
  if (challenger_count_ >= std::max(1, needed)) {
    held_ = challenger_;
    held_score_ = challenger_score_;
    has_transform_ = true;
    challenger_count_ = 0;
    ++changes_;
    return true;
  }
  return false;
}

void TransformHysteresis::Replace(const Rigid2& estimate, double score) {
  held_ = estimate;
  held_score_ = score;
  has_transform_ = true;
  challenger_count_ = 0;
  ++changes_;
  ++revocations_;
}

void TransformHysteresis::Revoke() {
  has_transform_ = false;
  held_score_ = 0.0;
  challenger_count_ = 0;
  ++revocations_;
}

HysteresisState TransformHysteresis::state() const {
  return {has_transform_, held_,       held_score_,       changes_,
          revocations_,   challenger_, challenger_score_, challenger_count_};
}

void TransformHysteresis::Restore(const HysteresisState& state) {
  has_transform_ = state.has_transform;
  held_ = state.held;
  held_score_ = state.held_score;
  changes_ = state.changes;
  revocations_ = state.revocations;
  challenger_ = state.challenger;
  challenger_score_ = state.challenger_score;
  challenger_count_ = state.challenger_count;
}

}  // namespace merge
}  // namespace mrslam
