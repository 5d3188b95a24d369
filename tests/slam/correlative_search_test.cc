#include "slam/correlative_search.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

namespace mrslam {
namespace slam {
namespace {

// A grid of random walls and free cells, with few distinct probabilities, so that many
// poses tie and the tie rule is exercised.
LogOddsGrid RandomGrid(std::mt19937_64* rng) {
  LogOddsGrid grid(0.1, LogOddsOptions{});
  grid.GrowToContain(-20, -15, 25, 30, 0);
  std::uniform_int_distribution<int> x(-20, 25), y(-15, 30), kind(0, 3);
  for (int scan = 0; scan < 6; ++scan) {
    grid.BeginScan();
    for (int k = 0; k < 400; ++k) {
      const int cx = x(*rng), cy = y(*rng);
      if (kind(*rng) == 0) {
        grid.MarkHit(cx, cy);
      } else {
        grid.MarkMiss(cx, cy);
      }
    }
  }
  return grid;
}

struct Exhaustive {
  std::vector<SearchCandidate> all;  // in the order an exhaustive scan meets them
  SearchCandidate best;
};

// Scores every pose of the window directly, the way the search claims to be equal to.
Exhaustive ScoreEveryPose(const LogOddsGrid& grid, const std::vector<Eigen::Vector2d>& points,
                          const Rigid2& initial, const SearchWindow& window) {
  Exhaustive result;
  const double inv = 1.0 / grid.resolution();
  const int steps = static_cast<int>(std::ceil(window.linear * inv));
  const int rotations = static_cast<int>(std::ceil(window.angular / window.angular_step));
  for (int a = -rotations; a <= rotations; ++a) {
    const double angle = initial.angle() + a * window.angular_step;
    const Rigid2 rotated(initial.translation(), angle);
    for (int dy = -steps; dy <= steps; ++dy) {
      for (int dx = -steps; dx <= steps; ++dx) {
        double sum = 0.0;
        for (const Eigen::Vector2d& point : points) {
          const Eigen::Vector2d p = rotated * point;
          sum += grid.Probability(static_cast<int>(std::floor(p.x() * inv)) + dx,
                                  static_cast<int>(std::floor(p.y() * inv)) + dy);
        }
        SearchCandidate c;
        c.score = sum / static_cast<double>(points.size());
        c.offset = Eigen::Vector2d(dx, dy) * grid.resolution();
        c.angle = angle;
        result.all.push_back(c);
        if (c.score > result.best.score) result.best = c;
      }
    }
  }
  return result;
}

bool ExhaustiveRival(const Exhaustive& e, double distance, double ratio) {
  for (const SearchCandidate& c : e.all) {
    if ((c.offset - e.best.offset).norm() > distance && e.best.score < ratio * c.score) return true;
  }
  return false;
}

TEST_CASE("correlative search finds what scoring every pose finds, ties included",
          "[slam][correlative_search]") {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> coordinate(-1.5, 2.5), turn(-3.0, 3.0);
  CorrelativeSearch search;
  int rivals = 0, cases = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const LogOddsGrid grid = RandomGrid(&rng);
    std::vector<Eigen::Vector2d> points;
    for (int k = 0; k < 40; ++k) points.emplace_back(coordinate(rng), coordinate(rng));
    const Rigid2 initial(coordinate(rng), coordinate(rng), turn(rng));
    for (const double linear : {0.0, 0.3, 0.75, 1.6}) {
      SearchWindow window;
      window.linear = linear;
      window.angular = 0.03 * (trial % 3);
      window.angular_step = 0.01;
      search.Prepare(grid, points, initial, window);
      const SearchCandidate best = search.Best();
      const Exhaustive expected = ScoreEveryPose(grid, points, initial, window);
      INFO("trial " << trial << ", window " << linear);
      REQUIRE(best.found());
      CHECK(best.score == expected.best.score);
      CHECK(best.angle == expected.best.angle);
      CHECK(best.offset == expected.best.offset);
      for (const double ratio : {1.0, 1.05, 1.3}) {
        const bool rival = search.HasRival(best, 0.25, ratio);
        CHECK(rival == ExhaustiveRival(expected, 0.25, ratio));
        rivals += rival ? 1 : 0;
        ++cases;
      }
    }
  }
  // Both answers occur, so that the comparison above says something about each.
  CHECK(rivals > 0);
  CHECK(rivals < cases);
}

TEST_CASE("correlative search breaks ties as an exhaustive scan does",
          "[slam][correlative_search]") {
  // One block of equal walls and two points: dozens of poses reach the same best score.
  LogOddsGrid grid(0.1, LogOddsOptions{});
  grid.GrowToContain(-10, -10, 10, 10, 0);
  grid.BeginScan();
  for (int y = 2; y < 6; ++y) {
    for (int x = -3; x < 2; ++x) grid.MarkHit(x, y);
  }
  const std::vector<Eigen::Vector2d> points = {{0.33, 0.12}, {0.41, 0.18}};
  CorrelativeSearch search;
  for (const double angle : {0.0, 0.7, -2.0}) {
    SearchWindow window;
    window.linear = 0.6;
    window.angular = 0.05;
    const Rigid2 initial(0.05, -0.1, angle);
    search.Prepare(grid, points, initial, window);
    const SearchCandidate best = search.Best();
    const Exhaustive expected = ScoreEveryPose(grid, points, initial, window);
    int ties = 0;
    for (const SearchCandidate& c : expected.all) ties += c.score == expected.best.score ? 1 : 0;
    INFO("angle " << angle);
    CHECK(ties > 10);
    CHECK(best.angle == expected.best.angle);
    CHECK(best.offset == expected.best.offset);
  }
}

TEST_CASE("correlative search finds a scan's offset metres away", "[slam][correlative_search]") {
  LogOddsGrid grid(0.1, LogOddsOptions{});
  grid.GrowToContain(-60, -60, 60, 60, 0);
  // An L of walls with a notch: one place fits.
  std::vector<Eigen::Vector2d> walls;
  for (int i = -30; i <= 30; ++i) walls.emplace_back(i * 0.1, -3.0);
  for (int i = -30; i <= 10; ++i) walls.emplace_back(-3.0, i * 0.1);
  for (int i = 0; i <= 5; ++i) walls.emplace_back(1.0 + i * 0.1, -2.5);
  for (int scan = 0; scan < 3; ++scan) {
    grid.BeginScan();
    for (const Eigen::Vector2d& w : walls) {
      grid.MarkHit(static_cast<int>(std::floor(w.x() * 10)),
                   static_cast<int>(std::floor(w.y() * 10)));
    }
  }
  const Rigid2 truth(0.5, 0.2, 0.3);
  std::vector<Eigen::Vector2d> points;
  for (const Eigen::Vector2d& w : walls)
    points.push_back(truth.inverse() * (w + Eigen::Vector2d(0.05, 0.05)));
  const Rigid2 initial(truth.x() + 3.2, truth.y() - 2.6, truth.angle() + 0.06);
  SearchWindow window;
  window.linear = 4.0;
  window.angular = 0.1;
  CorrelativeSearch search;
  search.Prepare(grid, points, initial, window);
  const SearchCandidate best = search.Best();
  CHECK((initial.translation() + best.offset - truth.translation()).norm() < 0.15);
  CHECK(std::abs(best.angle - truth.angle()) < 0.011);
  CHECK(best.score > 0.85);
  CHECK_FALSE(search.HasRival(best, 0.25, 1.05));
}

TEST_CASE("correlative search without points finds nothing", "[slam][correlative_search]") {
  LogOddsGrid grid(0.1, LogOddsOptions{});
  grid.GrowToContain(0, 0, 9, 9, 0);
  CorrelativeSearch search;
  search.Prepare(grid, {}, Rigid2(), SearchWindow{});
  CHECK_FALSE(search.Best().found());
  CHECK_FALSE(search.HasRival(search.Best(), 0.25, 1.05));
}

}  // namespace
}  // namespace slam
}  // namespace mrslam
