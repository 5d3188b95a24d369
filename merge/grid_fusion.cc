#include "merge/grid_fusion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "common/errors.h"

namespace mrslam {
namespace merge {
namespace {

// 100 M cells: beyond this the transforms, not the maps, are wrong.
constexpr double kMaxFusedCells = 100.0 * 1000 * 1000;

double Evidence(int8_t v, const FusionOptions& o) {
  if (v < 0) return 0.0;
  if (v == 0) return o.free_log_odds;
  if (v >= 100) return o.occupied_log_odds;
  const double p = v / 100.0;
  return std::max(o.free_log_odds, std::min(o.occupied_log_odds, std::log(p / (1.0 - p))));
}

void CheckResolutions(const std::vector<FusionInput>& inputs) {
  for (const FusionInput& in : inputs) {
    const double r = in.grid->resolution();
    if (!(r > 0.0) || !std::isfinite(r)) throw InputError("fused map resolution must be > 0");
  }
}

// The output lattice: the finest input resolution, aligned to the first input's lattice, over
// the bounding box of every non-empty input. Width 0 when every input is empty.
GridGeometry FusedGeometry(const std::vector<FusionInput>& inputs) {
  double resolution = std::numeric_limits<double>::max();
  double min_x = std::numeric_limits<double>::max(), min_y = min_x;
  double max_x = std::numeric_limits<double>::lowest(), max_y = max_x;
  for (const FusionInput& in : inputs) {
    const GridGeometry& g = in.grid->geometry;
    if (g.width == 0 || g.height == 0) continue;
    resolution = std::min(resolution, g.resolution);
    for (int corner = 0; corner < 4; ++corner) {
      const Eigen::Vector2d local =
          g.origin + Eigen::Vector2d((corner & 1) ? g.width * g.resolution : 0.0,
                                     (corner & 2) ? g.height * g.resolution : 0.0);
      const Eigen::Vector2d p = in.frame_to_target * local;
      min_x = std::min(min_x, p.x());
      min_y = std::min(min_y, p.y());
      max_x = std::max(max_x, p.x());
      max_y = std::max(max_y, p.y());
    }
  }
  GridGeometry out_geometry;
  if (min_x > max_x) return out_geometry;
  const Eigen::Vector2d anchor =
      inputs.front().frame_to_target * inputs.front().grid->geometry.origin;
  out_geometry.resolution = resolution;
  const double ox = anchor.x() + resolution * std::floor((min_x - anchor.x()) / resolution + 1e-6);
  const double oy = anchor.y() + resolution * std::floor((min_y - anchor.y()) / resolution + 1e-6);
  out_geometry.origin = Eigen::Vector2d(ox, oy);
  const double width = std::max(1.0, std::ceil((max_x - ox) / resolution - 1e-6));
  const double height = std::max(1.0, std::ceil((max_y - oy) / resolution - 1e-6));
  if (!(width * height <= kMaxFusedCells)) {
    throw InputError("fused map would have " + std::to_string(width) + " x " +
                     std::to_string(height) + " cells: transforms too far apart");
  }
  out_geometry.width = static_cast<int>(width);
  out_geometry.height = static_cast<int>(height);
  return out_geometry;
}

// Adds one input's evidence to each output cell whose centre lands on a known cell of it.
void AddEvidence(const FusionInput& in, const GridGeometry& out_geometry,
                 const FusionOptions& options, std::vector<float>* evidence,
                 std::vector<uint8_t>* known) {
  const GridGeometry& g = in.grid->geometry;
  if (g.width == 0 || g.height == 0) return;
  const double resolution = out_geometry.resolution;
  const double ox = out_geometry.origin.x(), oy = out_geometry.origin.y();
  // Output cell centre -> input cell: q = R^T (p - t), then cell = (q - origin) / res.
  const Rigid2 inverse = in.frame_to_target.inverse();
  const double c = std::cos(inverse.angle()), s = std::sin(inverse.angle());
  const double inv_res = 1.0 / g.resolution;
  for (int y = 0; y < out_geometry.height; ++y) {
    const double py = oy + resolution * (y + 0.5);
    for (int x = 0; x < out_geometry.width; ++x) {
      const double px = ox + resolution * (x + 0.5);
      const double qx = c * px - s * py + inverse.x(), qy = s * px + c * py + inverse.y();
      const int cx = static_cast<int>(std::floor((qx - g.origin.x()) * inv_res));
      const int cy = static_cast<int>(std::floor((qy - g.origin.y()) * inv_res));
      if (cx < 0 || cy < 0 || cx >= g.width || cy >= g.height) continue;
      const int8_t v = in.grid->cells[static_cast<size_t>(cy) * g.width + cx];
      if (v < 0) continue;
      const size_t i = static_cast<size_t>(y) * out_geometry.width + x;
      (*evidence)[i] += static_cast<float>(Evidence(v, options));
      (*known)[i] = 1;
    }
  }
}

}  // namespace

OccupancyGrid FuseGrids(const std::vector<FusionInput>& inputs, const FusionOptions& options) {
  if (inputs.empty()) return OccupancyGrid();
  CheckResolutions(inputs);
  const GridGeometry out_geometry = FusedGeometry(inputs);
  if (out_geometry.width == 0) return OccupancyGrid();
  OccupancyGrid out(out_geometry);
  std::vector<float> evidence(out.cells.size(), 0.f);
  std::vector<uint8_t> known(out.cells.size(), 0);
  for (const FusionInput& in : inputs) AddEvidence(in, out_geometry, options, &evidence, &known);
  for (size_t i = 0; i < out.cells.size(); ++i) {
    if (!known[i]) continue;
    out.cells[i] = evidence[i] >= 0.f ? kCellOccupied : kCellFree;
  }
  return out;
}

}  // namespace merge
}  // namespace mrslam
