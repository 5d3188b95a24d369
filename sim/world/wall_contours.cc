#include "sim/world/wall_contours.h"

#include <cstdint>
#include <vector>

namespace mrslam {
namespace sim {
namespace {

// Directions, counter-clockwise: a left turn is +1.
constexpr int kDx[4] = {1, 0, -1, 0};
constexpr int kDy[4] = {0, 1, 0, -1};

// The boundary edges between wall and free cells of the padded grid (one cell of wall round
// the raster), with the wall on their left: a bit per outgoing direction at each cell corner
// (px, py), 0 <= px <= pw, 0 <= py <= ph, row-major with (pw + 1) corners per row.
std::vector<uint8_t> BoundaryEdges(const WallRaster& walls, int pw, int ph) {
  auto wall = [&](int px, int py) { return walls.IsWall(px - 1, py - 1); };
  const int vw = pw + 1;
  std::vector<uint8_t> out(static_cast<size_t>(vw) * (ph + 1), 0);
  auto add_edge = [&](int x, int y, int dir) {
    out[static_cast<size_t>(y) * vw + x] |= static_cast<uint8_t>(1u << dir);
  };
  for (int py = 0; py < ph; ++py) {
    for (int px = 0; px + 1 < pw; ++px) {
      const bool a = wall(px, py), b = wall(px + 1, py);
      if (a && !b) add_edge(px + 1, py, 1);      // up along x = px + 1
      if (!a && b) add_edge(px + 1, py + 1, 3);  // down
    }
  }
  for (int py = 0; py + 1 < ph; ++py) {
    for (int px = 0; px < pw; ++px) {
      const bool a = wall(px, py), b = wall(px, py + 1);
      if (a && !b) add_edge(px + 1, py + 1, 2);  // wall below: leftwards along y = py + 1
      if (!a && b) add_edge(px, py + 1, 0);      // wall above: rightwards
    }
  }
  return out;
}

// Follows the edges from corner (vx, vy) back to it, removing them from `out`, and records
// each corner passed with the direction it leaves by.
void WalkLoop(int vx, int vy, int vw, std::vector<uint8_t>* out, std::vector<int>* xs,
              std::vector<int>* ys, std::vector<int>* dirs) {
  xs->clear();
  ys->clear();
  dirs->clear();
  int x = vx, y = vy;
  uint8_t bits = (*out)[static_cast<size_t>(y) * vw + x];
  int dir = 0;
  while (!(bits & (1u << dir))) ++dir;
  for (;;) {
    (*out)[static_cast<size_t>(y) * vw + x] &= static_cast<uint8_t>(~(1u << dir));
    xs->push_back(x);
    ys->push_back(y);
    dirs->push_back(dir);
    x += kDx[dir];
    y += kDy[dir];
    bits = (*out)[static_cast<size_t>(y) * vw + x];
    if (bits == 0) break;  // back at the start: in- and out-degrees match everywhere
    // Prefer turning left (towards the wall), then straight, then right.
    const int left = (dir + 1) & 3, right = (dir + 3) & 3;
    if (bits & (1u << left)) {
      dir = left;
    } else if (bits & (1u << dir)) {
      // keep dir
    } else {
      dir = right;
    }
  }
}

// The walked corners where the direction changes, in world coordinates (padded corner
// (1, 1) is the raster's origin).
WallLoop CornersOf(const GridGeometry& g, const std::vector<int>& xs, const std::vector<int>& ys,
                   const std::vector<int>& dirs) {
  WallLoop loop;
  const size_t n = dirs.size();
  for (size_t i = 0; i < n; ++i) {
    const int incoming = dirs[(i + n - 1) % n];
    if (incoming == dirs[i]) continue;
    loop.push_back(g.origin + g.resolution * Eigen::Vector2d(xs[i] - 1, ys[i] - 1));
  }
  return loop;
}

}  // namespace

std::vector<WallLoop> TraceWallContours(const WallRaster& walls) {
  const int pw = walls.width() + 2;
  const int ph = walls.height() + 2;
  const int vw = pw + 1;
  std::vector<uint8_t> out = BoundaryEdges(walls, pw, ph);
  std::vector<WallLoop> loops;
  std::vector<int> xs, ys, dirs;
  for (int vy = 0; vy <= ph; ++vy) {
    for (int vx = 0; vx <= pw; ++vx) {
      while (out[static_cast<size_t>(vy) * vw + vx] != 0) {
        WalkLoop(vx, vy, vw, &out, &xs, &ys, &dirs);
        loops.push_back(CornersOf(walls.geometry(), xs, ys, dirs));
      }
    }
  }
  return loops;
}

}  // namespace sim
}  // namespace mrslam
