#ifndef MRSLAM_MERGE_SPECTRUM_SEARCH_H_
#define MRSLAM_MERGE_SPECTRUM_SEARCH_H_

#include <vector>

#include "common/rigid2.h"
#include "merge/classified_grid.h"

namespace mrslam {
namespace merge {

struct SpectrumSearchOptions {
  int max_points = 6000;      // wall cells used for the spectra (evenly subsampled)
  int rotation_peaks = 3;     // spectrum correlation peaks kept, each also turned by 180 degrees
  int cell = 4;               // cells per coarse cell of the translation correlation
  int translation_peaks = 2;  // per rotation
  int max_guesses = 8;        // best correlation scores returned
  double free_penalty = 0.3;  // a wall of B on free space of A, against 1 for one on a wall
};

// Carpin's dense global search: the rotation from the circular cross-correlation of the two
// maps' Hough spectra (which do not depend on translation), then for each rotation the
// translation from the cross-correlation of the walls at a coarse resolution. Needs no
// corners, so it proposes transforms for maps with long walls and few sharp corners.
class SpectrumSearch {
 public:
  explicit SpectrumSearch(const SpectrumSearchOptions& options = SpectrumSearchOptions())
      : options_(options) {}

  // Coarse guesses of B's cells -> A's cells, best correlation first.
  std::vector<Rigid2> Propose(const ClassifiedGrid& a, const ClassifiedGrid& b) const;

 private:
  SpectrumSearchOptions options_;
};

}  // namespace merge
}  // namespace mrslam

#endif  // MRSLAM_MERGE_SPECTRUM_SEARCH_H_
