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
    state_.challenger_count = 0;
    return false;
  }
  if (state_.has_transform && Same(estimate, state_.held)) {
    // Confirms what is held: keep it as it is, so the merged map does not jitter.
    state_.held_score = std::max(state_.held_score, score);
    state_.challenger_count = 0;
    return false;
  }
  const int needed =
      state_.has_transform ? options_.confirmations_to_replace : options_.confirmations_to_accept;
  if (state_.has_transform && score < state_.held_score + options_.improvement) {
    state_.challenger_count = 0;  // different but not better: ignored
    return false;
  }
  if (state_.challenger_count > 0 && Same(estimate, state_.challenger)) {
    ++state_.challenger_count;
    if (score > state_.challenger_score) {
      state_.challenger = estimate;
      state_.challenger_score = score;
    }
  } else {
    state_.challenger = estimate;
    state_.challenger_score = score;
    state_.challenger_count = 1;
  }
  if (state_.challenger_count >= std::max(1, needed)) {
    state_.held = state_.challenger;
    state_.held_score = state_.challenger_score;
    state_.has_transform = true;
    state_.challenger_count = 0;
    ++state_.changes;
    return true;
  }
  return false;
}

void TransformHysteresis::Replace(const Rigid2& estimate, double score) {
  state_.held = estimate;
  state_.held_score = score;
  state_.has_transform = true;
  state_.challenger_count = 0;
  ++state_.changes;
  ++state_.revocations;
}

void TransformHysteresis::Revoke() {
  state_.has_transform = false;
  state_.held_score = 0.0;
  state_.challenger_count = 0;
  ++state_.revocations;
}

}  // namespace merge
}  // namespace mrslam
