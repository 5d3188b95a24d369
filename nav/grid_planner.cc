#include "nav/grid_planner.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

namespace mrslam::nav {
namespace {

constexpr double kSqrt2 = 1.4142135623730951;
constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};

struct QueueEntry {
  double priority;
  size_t index;
  bool operator>(const QueueEntry& other) const { return priority > other.priority; }
};

// A binary min-heap on storage that outlives one search, with the very push_heap / pop_heap
// calls std::priority_queue makes, so entries come out in the same order.
class MinQueue {
 public:
  explicit MinQueue(std::vector<QueueEntry>* storage) : heap_(*storage) { heap_.clear(); }
  bool empty() const { return heap_.empty(); }
  const QueueEntry& top() const { return heap_.front(); }
  void push(const QueueEntry& entry) {
    heap_.push_back(entry);
    std::push_heap(heap_.begin(), heap_.end(), std::greater<>());
  }
  void pop() {
    std::pop_heap(heap_.begin(), heap_.end(), std::greater<>());
    heap_.pop_back();
  }
  void clear() { heap_.clear(); }

 private:
  std::vector<QueueEntry>& heap_;
};

// A monotone min-queue (a radix heap over the priorities' bit patterns, which order as the
// non-negative doubles do) for Dijkstra's wavefront, whose pushes never go below the last
// pop: pushes are O(1) and each entry moves down at most 64 buckets, where a binary heap's
// sift costs log n comparisons on every push and pop. Entries of equal priority come out in
// another order than the heap's, which leaves the wavefront's costs as they were: each is the
// least over its neighbours' settled costs, whatever order they settled in.
class RadixQueue {
 public:
  explicit RadixQueue(std::vector<std::vector<QueueEntry>>* buckets) : buckets_(*buckets) {
    buckets_.resize(kBuckets);
    clear();
  }
  bool empty() const { return size_ == 0; }
  void push(const QueueEntry& entry) {
    buckets_[BucketOf(Key(entry.priority))].push_back(entry);
    ++size_;
  }
  // Removes and returns an entry of least priority; the queue must not be empty.
  QueueEntry pop() {
    if (buckets_[0].empty()) Redistribute();
    const QueueEntry entry = buckets_[0].back();
    buckets_[0].pop_back();
    --size_;
    return entry;
  }
  void clear() {
    for (auto& bucket : buckets_) bucket.clear();
    size_ = 0;
    last_ = 0;
  }

 private:
  static constexpr int kBuckets = 65;
  static uint64_t Key(double priority) {
    uint64_t key;
    std::memcpy(&key, &priority, sizeof key);
    return key;
  }
  // Bucket 0 holds keys equal to the last popped one; bucket b, keys whose highest bit that
  // differs from it is bit b - 1.
  int BucketOf(uint64_t key) const {
    const uint64_t differs = key ^ last_;
    return differs == 0 ? 0 : 64 - __builtin_clzll(differs);
  }
  // Moves the lowest non-empty bucket's entries down, around its least key.
  void Redistribute() {
    int b = 1;
    while (buckets_[b].empty()) ++b;
    std::vector<QueueEntry>& from = buckets_[b];
    uint64_t least = Key(from.front().priority);
    for (const QueueEntry& e : from) least = std::min(least, Key(e.priority));
    last_ = least;
    for (const QueueEntry& e : from) buckets_[BucketOf(Key(e.priority))].push_back(e);
    from.clear();
  }

  std::vector<std::vector<QueueEntry>>& buckets_;
  size_t size_ = 0;
  uint64_t last_ = 0;
};

// The searches' per-cell arrays, kept per thread and reused: on a large map, allocating them
// afresh for every robot and round cost decide more in page faults than the search itself.
// A search never runs inside another on one thread, so one set serves them all.
struct SearchScratch {
  std::vector<double> cost;
  std::vector<int32_t> parent;
  std::vector<uint8_t> flags;  // closed cells (A*) or targets (wavefront)
  std::vector<QueueEntry> heap;
  std::vector<std::vector<QueueEntry>> buckets;  // the wavefront's RadixQueue
  std::vector<float> entry;                      // the wavefront's EntryCosts
};

SearchScratch& ThreadScratch() {
  thread_local SearchScratch scratch;
  return scratch;
}

double Octile(int dx, int dy) {
  dx = std::abs(dx);
  dy = std::abs(dy);
  return (dx + dy) + (kSqrt2 - 2.0) * std::min(dx, dy);
}

// Which cells may be entered: traversable ones, plus lethal ones near the start.
class Passability {
 public:
  Passability(const CostMap& map, const Eigen::Vector2i& start, const GridPlannerOptions& options)
      : map_(map), start_(start) {
    const double radius_cells = options.start_escape_radius_m / map.geometry.resolution;
    escape_radius_sq_ = radius_cells * radius_cells;
    const double footprint_cells = options.start_footprint_radius_m / map.geometry.resolution;
    footprint_radius_sq_ = footprint_cells * footprint_cells;
    allow_unknown_ = options.allow_unknown;
  }
  bool CanEnter(int cx, int cy) const {
    if (!map_.Contains(cx, cy)) return false;
    if (!map_.IsLethal(cx, cy)) {
      if (allow_unknown_ || !map_.unknown[map_.geometry.Index(cx, cy)]) return true;
    }
    const double dx = cx - start_.x();
    const double dy = cy - start_.y();
    const double sq = dx * dx + dy * dy;
    if (sq <= footprint_radius_sq_) return true;
    if (!allow_unknown_ && map_.unknown[map_.geometry.Index(cx, cy)]) return false;
    // Otherwise never through an obstacle cell itself, only through its inflation.
    return sq <= escape_radius_sq_ && map_.Clearance(cx, cy) > 0.0f;
  }
  // Cost of entering a cell; escape cells cost like the inflated band.
  double Cost(int cx, int cy) const { return map_.IsLethal(cx, cy) ? 10.0 : map_.Cost(cx, cy); }

 private:
  const CostMap& map_;
  Eigen::Vector2i start_;
  double escape_radius_sq_;
  double footprint_radius_sq_;
  bool allow_unknown_ = true;
};

bool DiagonalAllowed(const Passability& pass, int x, int y, int dx, int dy) {
  if (dx == 0 || dy == 0) return true;
  return pass.CanEnter(x + dx, y) && pass.CanEnter(x, y + dy);
}

}  // namespace

double PathLength(const std::vector<Eigen::Vector2d>& points) {
  double length = 0.0;
  for (size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  return length;
}

std::optional<Eigen::Vector2i> NearestTraversableCell(const CostMap& map,
                                                      const Eigen::Vector2i& cell,
                                                      int radius_cells) {
  std::optional<Eigen::Vector2i> best;
  double best_sq = std::numeric_limits<double>::infinity();
  for (int ring = 0; ring <= radius_cells; ++ring) {
    // A cell at Chebyshev ring r is at least r away, so stop once r^2 exceeds the best.
    if (best && static_cast<double>(ring) * ring > best_sq) break;
    for (int dy = -ring; dy <= ring; ++dy) {
      for (int dx = -ring; dx <= ring; ++dx) {
        if (std::max(std::abs(dx), std::abs(dy)) != ring) continue;
        const double sq = static_cast<double>(dx) * dx + static_cast<double>(dy) * dy;
        if (sq > static_cast<double>(radius_cells) * radius_cells || sq >= best_sq) continue;
        if (map.IsTraversable(cell.x() + dx, cell.y() + dy)) {
          best = Eigen::Vector2i(cell.x() + dx, cell.y() + dy);
          best_sq = sq;
        }
      }
    }
  }
  return best;
}

namespace {

// The path from the start to the goal cell along the search's parent links.
GridPath TracePath(const GridGeometry& g, const std::vector<int32_t>& parent, size_t start_index,
                   size_t goal_index, const Eigen::Vector2d& start, double cost) {
  GridPath path;
  path.cost = cost;
  for (int64_t i = static_cast<int64_t>(goal_index);
       i >= 0 && static_cast<size_t>(i) != start_index; i = parent[i]) {
    path.points.push_back(
        g.CellCenter(static_cast<int>(i % g.width), static_cast<int>(i / g.width)));
  }
  path.points.push_back(start);
  std::reverse(path.points.begin(), path.points.end());
  return path;
}

}  // namespace

std::optional<GridPath> PlanPath(const CostMap& map, const Eigen::Vector2d& start,
                                 const Eigen::Vector2d& goal, const GridPlannerOptions& options) {
  const GridGeometry& g = map.geometry;
  const Eigen::Vector2i start_cell = g.CellOf(start);
  Eigen::Vector2i goal_cell = g.CellOf(goal);
  if (!g.Contains(start_cell.x(), start_cell.y()) || !g.Contains(goal_cell.x(), goal_cell.y())) {
    return std::nullopt;
  }
  const Passability pass(map, start_cell, options);
  if (!pass.CanEnter(goal_cell.x(), goal_cell.y())) {
    const int snap = static_cast<int>(std::ceil(options.goal_snap_radius_m / g.resolution));
    const auto snapped = NearestTraversableCell(map, goal_cell, snap);
    if (!snapped) return std::nullopt;
    goal_cell = *snapped;
  }
  const size_t n = g.NumCells();
  SearchScratch& scratch = ThreadScratch();
  std::vector<double>& cost = scratch.cost;
  std::vector<int32_t>& parent = scratch.parent;
  std::vector<uint8_t>& closed = scratch.flags;
  cost.assign(n, std::numeric_limits<double>::infinity());
  parent.assign(n, -1);
  closed.assign(n, 0);
  MinQueue open(&scratch.heap);
  const size_t start_index = g.Index(start_cell.x(), start_cell.y());
  const size_t goal_index = g.Index(goal_cell.x(), goal_cell.y());
  cost[start_index] = 0.0;
  open.push({Octile(goal_cell.x() - start_cell.x(), goal_cell.y() - start_cell.y()), start_index});
  while (!open.empty()) {
    const QueueEntry top = open.top();
    open.pop();
    if (closed[top.index]) continue;
    closed[top.index] = 1;
    if (top.index == goal_index) break;
    const int x = static_cast<int>(top.index % g.width);
    const int y = static_cast<int>(top.index / g.width);
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kDx[k];
      const int ny = y + kDy[k];
      if (!pass.CanEnter(nx, ny) || !DiagonalAllowed(pass, x, y, kDx[k], kDy[k])) continue;
      const size_t ni = g.Index(nx, ny);
      if (closed[ni]) continue;
      const double step = (k < 4 ? 1.0 : kSqrt2) * pass.Cost(nx, ny);
      const double candidate = cost[top.index] + step;
      if (candidate < cost[ni]) {
        cost[ni] = candidate;
        parent[ni] = static_cast<int32_t>(top.index);
        open.push({candidate + Octile(goal_cell.x() - nx, goal_cell.y() - ny), ni});
      }
    }
  }
  if (!closed[goal_index]) return std::nullopt;
  return TracePath(g, parent, start_index, goal_index, start, cost[goal_index]);
}

float DistanceField::At(int cx, int cy) const {
  if (!geometry.Contains(cx, cy)) return std::numeric_limits<float>::infinity();
  return cost_m[geometry.Index(cx, cy)];
}

float DistanceField::At(const Eigen::Vector2d& point) const {
  const Eigen::Vector2i cell = geometry.CellOf(point);
  return At(cell.x(), cell.y());
}

namespace {

// Flags the cells of the targets inside the grid; returns how many distinct cells.
size_t MarkTargets(const GridGeometry& g, const std::vector<Eigen::Vector2d>& targets,
                   std::vector<uint8_t>* is_target) {
  size_t count = 0;
  is_target->assign(g.NumCells(), 0);
  for (const Eigen::Vector2d& t : targets) {
    const Eigen::Vector2i c = g.CellOf(t);
    if (!g.Contains(c.x(), c.y())) continue;
    uint8_t& flag = (*is_target)[g.Index(c.x(), c.y())];
    if (!flag) ++count;
    flag = 1;
  }
  return count;
}

// Passability's cost of entering each cell, or -1 where it may not be entered: one lookup for
// each of the 16 CanEnter calls (8 neighbours, and two per diagonal) a settled cell makes.
void EntryCosts(const CostMap& map, const Passability& pass, std::vector<float>* entry) {
  const GridGeometry& g = map.geometry;
  entry->resize(g.NumCells());
  for (int y = 0; y < g.height; ++y) {
    float* row = entry->data() + g.Index(0, y);
    for (int x = 0; x < g.width; ++x) {
      row[x] = pass.CanEnter(x, y) ? static_cast<float>(pass.Cost(x, y)) : -1.0f;
    }
  }
}

// Relaxes the 8 neighbours of a settled cell, queueing those it reaches more cheaply. No
// corner cutting: a diagonal step needs both cells beside it enterable, as in PlanPath.
void RelaxNeighbours(const GridGeometry& g, const std::vector<float>& entry, const QueueEntry& top,
                     std::vector<double>* cost, RadixQueue* open) {
  const int x = static_cast<int>(top.index % g.width);
  const int y = static_cast<int>(top.index / g.width);
  const auto enter = [&](int cx, int cy) {
    return g.Contains(cx, cy) ? entry[g.Index(cx, cy)] : -1.0f;
  };
  for (int k = 0; k < 8; ++k) {
    const int nx = x + kDx[k];
    const int ny = y + kDy[k];
    const float enter_cost = enter(nx, ny);
    if (enter_cost < 0.0f) continue;
    if (k >= 4 && (enter(x + kDx[k], y) < 0.0f || enter(x, y + kDy[k]) < 0.0f)) continue;
    const size_t ni = g.Index(nx, ny);
    const double candidate = top.priority + (k < 4 ? 1.0 : kSqrt2) * enter_cost;
    if (candidate < (*cost)[ni]) {
      (*cost)[ni] = candidate;
      open->push({candidate, ni});
    }
  }
}

// Copies the costs below `limit` (in cells) into the field, in metres.
void StoreCosts(const std::vector<double>& cost, double limit, DistanceField* field) {
  for (size_t i = 0; i < cost.size(); ++i) {
    if (cost[i] < limit)
      field->cost_m[i] = static_cast<float>(cost[i] * field->geometry.resolution);
  }
}

}  // namespace

void ComputeDistanceField(const CostMap& map, const Eigen::Vector2d& source,
                          const GridPlannerOptions& options,
                          const std::vector<Eigen::Vector2d>* targets, DistanceField* out) {
  const GridGeometry& g = map.geometry;
  DistanceField& field = *out;
  field.geometry = g;
  field.cost_m.assign(g.NumCells(), std::numeric_limits<float>::infinity());
  const Eigen::Vector2i source_cell = g.CellOf(source);
  if (!g.Contains(source_cell.x(), source_cell.y())) return;
  const Passability pass(map, source_cell, options);
  SearchScratch& scratch = ThreadScratch();
  std::vector<double>& cost = scratch.cost;
  cost.assign(g.NumCells(), std::numeric_limits<double>::infinity());
  RadixQueue open(&scratch.buckets);
  EntryCosts(map, pass, &scratch.entry);
  const size_t source_index = g.Index(source_cell.x(), source_cell.y());
  cost[source_index] = 0.0;
  open.push({0.0, source_index});
  std::vector<uint8_t>& is_target = scratch.flags;
  size_t targets_left = 0;
  if (targets != nullptr) {
    targets_left = MarkTargets(g, *targets, &is_target);
    if (targets_left == 0) open.clear();
  }
  while (!open.empty()) {
    const QueueEntry top = open.pop();
    if (top.priority > cost[top.index]) continue;
    if (targets_left > 0 && is_target[top.index]) {
      is_target[top.index] = 0;
      if (--targets_left == 0) {
        // Everything still queued is farther than every target: leave it at +infinity.
        field.cost_m[top.index] = static_cast<float>(top.priority * g.resolution);
        StoreCosts(cost, top.priority, &field);
        return;
      }
    }
    RelaxNeighbours(g, scratch.entry, top, &cost, &open);
  }
  StoreCosts(cost, std::numeric_limits<double>::infinity(), &field);
}

DistanceField ComputeDistanceField(const CostMap& map, const Eigen::Vector2d& source,
                                   const GridPlannerOptions& options,
                                   const std::vector<Eigen::Vector2d>* targets) {
  DistanceField field;
  ComputeDistanceField(map, source, options, targets, &field);
  return field;
}

}  // namespace mrslam::nav
