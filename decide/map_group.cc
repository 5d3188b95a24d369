#include "decide/map_group.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "nav/cost_map.h"

namespace mrslam::decide {

const GroupMember* MapGroup::Find(const std::string& robot) const {
  for (const GroupMember& m : members) {
    if (m.robot == robot) return &m;
  }
  return nullptr;
}

Eigen::Vector2d GroupToRobotFrame(const MapGroup& group, const std::string& robot,
                                  const Eigen::Vector2d& point_in_group) {
  const GroupMember* member = group.Find(robot);
  if (member == nullptr) throw std::out_of_range(robot + " is not in group " + group.name);
  return member->map_to_group.inverse() * point_in_group;
}

Eigen::Vector2d RobotToGroupFrame(const MapGroup& group, const std::string& robot,
                                  const Eigen::Vector2d& point_in_robot_map) {
  const GroupMember* member = group.Find(robot);
  if (member == nullptr) throw std::out_of_range(robot + " is not in group " + group.name);
  return member->map_to_group * point_in_robot_map;
}

OccupancyGrid ComposeGrids(const std::vector<PlacedGrid>& inputs, double resolution,
                           int occupied_threshold) {
  // Bounding box of every input's known cells, in the output frame.
  Eigen::Vector2d lo(std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (const PlacedGrid& in : inputs) {
    const OccupancyGrid& grid = *in.grid;
    int min_x = grid.width(), min_y = grid.height(), max_x = -1, max_y = -1;
    for (int y = 0; y < grid.height(); ++y) {
      for (int x = 0; x < grid.width(); ++x) {
        if (grid.at(x, y) < 0) continue;
        min_x = std::min(min_x, x);
        max_x = std::max(max_x, x);
        min_y = std::min(min_y, y);
        max_y = std::max(max_y, y);
      }
    }
    if (max_x < 0) continue;
    const GridGeometry& g = grid.geometry;
    for (const Eigen::Vector2d& corner :
         {Eigen::Vector2d(min_x, min_y), Eigen::Vector2d(max_x + 1, min_y),
          Eigen::Vector2d(min_x, max_y + 1), Eigen::Vector2d(max_x + 1, max_y + 1)}) {
      const Eigen::Vector2d p = in.grid_to_output * (g.origin + g.resolution * corner);
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  GridGeometry out_geometry;
  out_geometry.resolution = resolution;
  if (!std::isfinite(lo.x())) return OccupancyGrid(out_geometry);
  const double margin = 2.0 * resolution;
  out_geometry.origin = lo - Eigen::Vector2d::Constant(margin);
  out_geometry.width = static_cast<int>(std::ceil((hi.x() - lo.x() + 2 * margin) / resolution));
  out_geometry.height = static_cast<int>(std::ceil((hi.y() - lo.y() + 2 * margin) / resolution));
  OccupancyGrid out(out_geometry, kCellUnknown);
  for (const PlacedGrid& in : inputs) {
    const OccupancyGrid& grid = *in.grid;
    const Rigid2 output_to_grid = in.grid_to_output.inverse();
    for (int y = 0; y < out_geometry.height; ++y) {
      for (int x = 0; x < out_geometry.width; ++x) {
        const Eigen::Vector2d p = output_to_grid * out_geometry.CellCenter(x, y);
        const Eigen::Vector2i c = grid.geometry.CellOf(p);
        const int8_t v = grid.ValueOr(c.x(), c.y());
        if (v < 0) continue;
        int8_t& o = out.at(x, y);
        if (v >= occupied_threshold) {
          o = kCellOccupied;
        } else if (o < 0) {
          o = kCellFree;
        }
      }
    }
  }
  return out;
}

void ClearTrail(const std::deque<Eigen::Vector2d>& points, const Rigid2& own_to_grid,
                const OccupancyGrid* own_map, double radius, int occupied_threshold,
                OccupancyGrid* grid) {
  const GridGeometry& g = grid->geometry;
  const Rigid2 grid_to_own = own_to_grid.inverse();
  nav::MayFreeCell free_in_own_map;
  if (own_map != nullptr) {
    free_in_own_map = [&](int x, int y) {
      const Eigen::Vector2i c = own_map->geometry.CellOf(grid_to_own * g.CellCenter(x, y));
      if (!own_map->geometry.Contains(c.x(), c.y())) return false;
      const int8_t v = own_map->at(c.x(), c.y());
      return v >= kCellFree && v < occupied_threshold;
    };
  }
  for (const Eigen::Vector2d& own_point : points) {
    nav::FreeOccupiedNear(own_to_grid * own_point, radius, free_in_own_map, grid);
  }
}

}  // namespace mrslam::decide
