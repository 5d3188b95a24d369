#ifndef MRSLAM_MERGE_TRANSFORM_HYSTERESIS_H_
#define MRSLAM_MERGE_TRANSFORM_HYSTERESIS_H_

#include "common/rigid2.h"

namespace mrslam {
namespace merge {

struct TransformHysteresisOptions {
  // Two estimates within these bounds are the same transform.
  double same_distance = 0.25;  // m (frame units)
  double same_angle_deg = 2.0;
  // A different transform replaces the held one only after this many consecutive accepted
  // estimates that agree with each other and each score at least `improvement` above it.
  int confirmations_to_replace = 3;
  double improvement = 0.01;
  // Accepted estimates needed before the first transform is held.
  int confirmations_to_accept = 1;
};

// Keeps an accepted transform stable: m-explore's maps jump whenever a new estimate comes
// in; this holds the current one until a consistently better one has been seen.
// What a TransformHysteresis remembers, as plain data for a checkpoint.
struct HysteresisState {
  bool has_transform = false;
  Rigid2 held;
  double held_score = 0.0;
  int changes = 0;
  int revocations = 0;
  // The challenger: the latest run of agreeing estimates that differ from the held one.
  Rigid2 challenger;
  double challenger_score = 0.0;
  int challenger_count = 0;
};

class TransformHysteresis {
 public:
  explicit TransformHysteresis(const TransformHysteresisOptions& options = {});

  // Feeds one estimate (rejected ones too: they break a challenger's streak). Returns true
  // when the held transform changed.
  bool Update(bool accepted, const Rigid2& estimate, double score);
  // Forgets the held transform (it was found wrong) and any streak; the next estimates start
  // over as for a new pair.
  void Revoke();
  // Holds `estimate` at once (the held transform was found wrong and this one passed).
  void Replace(const Rigid2& estimate, double score);
  // Whether an estimate agrees with the held transform.
  bool Confirms(const Rigid2& estimate) const {
    return state_.has_transform && Same(estimate, state_.held);
  }

  bool has_transform() const { return state_.has_transform; }
  const Rigid2& transform() const { return state_.held; }
  double score() const { return state_.held_score; }
  int changes() const { return state_.changes; }
  int revocations() const { return state_.revocations; }

  const HysteresisState& state() const { return state_; }
  // Continues from a state taken by state(), under this object's options.
  void Restore(const HysteresisState& state) { state_ = state; }

 private:
  bool Same(const Rigid2& a, const Rigid2& b) const;

  TransformHysteresisOptions options_;
  HysteresisState state_;
};

}  // namespace merge
}  // namespace mrslam

#endif  // MRSLAM_MERGE_TRANSFORM_HYSTERESIS_H_
