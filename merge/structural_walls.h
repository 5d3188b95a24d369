#ifndef MRSLAM_MERGE_STRUCTURAL_WALLS_H_
#define MRSLAM_MERGE_STRUCTURAL_WALLS_H_

#include <vector>

#include "merge/classified_grid.h"

namespace mrslam {
namespace merge {

struct StructuralWallOptions {
  // The neighbourhood is read on a grid pooled by `pool` cells (any occupied cell makes the
  // pooled cell occupied), `radius` pooled cells either way: at 0.05 m and pool 2, 1 m.
  int pool = 2;
  int radius = 5;
  // A straight wall crosses the whole neighbourhood: at least this many pooled cells ...
  int min_cells = 7;
  // ... spread along one direction: smallest / largest eigenvalue of their scatter at most
  // this (a 1-cell line scores about 0.01, a thick or ragged real wall up to 0.15, an
  // L-shaped corner 0.3-1, a blob about 1).
  double max_eigen_ratio = 0.2;
  // ... and the cell on their line: at most this many pooled cells from it.
  double max_off_line = 1.5;
};

// Picks the wall cells that lie on long straight walls. Furniture, clutter and people leave
// short or blob-like marks that moved between two mappings of a floor; the building's walls
// are long and straight, and they are what two maps of one place must agree on.
class StructuralWalls {
 public:
  explicit StructuralWalls(const StructuralWallOptions& options = StructuralWallOptions())
      : options_(options) {}

  // Keeps the cells (wx[i], wy[i]) of `grid`'s walls that are structural.
  void Filter(const ClassifiedGrid& grid, std::vector<float>* wx, std::vector<float>* wy) const;

 private:
  StructuralWallOptions options_;
};

}  // namespace merge
}  // namespace mrslam

#endif  // MRSLAM_MERGE_STRUCTURAL_WALLS_H_
