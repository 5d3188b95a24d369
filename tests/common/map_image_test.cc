#include "common/map_image.h"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "common/errors.h"
#include "common/rigid2.h"

namespace mrslam {
namespace {

namespace fs = std::filesystem;

fs::path TempDir() {
  const fs::path dir = fs::temp_directory_path() / ("mrslam_map_image_" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir;
}

void WritePgm(const fs::path& path, int w, int h, const std::vector<uint8_t>& pixels) {
  std::ofstream out(path, std::ios::binary);
  out << "P5\n" << w << " " << h << "\n255\n";
  out.write(reinterpret_cast<const char*>(pixels.data()), pixels.size());
}

TEST_CASE("map image: map_server trinary grey levels and row order") {
  const fs::path dir = TempDir();
  // 3 x 2 image, top row first: free, occupied, unknown / unknown, free, occupied.
  WritePgm(dir / "a.pgm", 3, 2, {254, 0, 205, 205, 254, 0});
  const LoadedMap loaded = LoadMapImage((dir / "a.pgm").string());
  const OccupancyGrid& g = loaded.grid;
  REQUIRE(g.width() == 3);
  REQUIRE(g.height() == 2);
  // Row 0 of the grid is the image's bottom row.
  CHECK(g.at(0, 1) == kCellFree);
  CHECK(g.at(1, 1) == kCellOccupied);
  CHECK(g.at(2, 1) == kCellUnknown);
  CHECK(g.at(0, 0) == kCellUnknown);
  CHECK(g.at(1, 0) == kCellFree);
  CHECK(g.at(2, 0) == kCellOccupied);
  const CellCounts counts = CountCells(g);
  CHECK(counts.free == 2);
  CHECK(counts.occupied == 2);
  CHECK(counts.unknown == 2);
}

TEST_CASE("map image: ROS yaml thresholds, negate and origin are honoured") {
  const fs::path dir = TempDir();
  WritePgm(dir / "b.pgm", 2, 1, {100, 230});
  std::ofstream(dir / "b.yaml") << "image: b.pgm\nresolution: 0.1\norigin: [1.0, 2.0, 0.0]\n"
                                   "negate: 0\noccupied_thresh: 0.5\nfree_thresh: 0.2\n";
  LoadedMap loaded = LoadMapImage((dir / "b.yaml").string());
  CHECK(loaded.grid.at(0, 0) == kCellOccupied);  // p = 0.61 > 0.5
  CHECK(loaded.grid.at(1, 0) == kCellFree);      // p = 0.098 < 0.2
  CHECK(loaded.grid.resolution() == Approx(0.1));
  CHECK(loaded.grid.geometry.origin.y() == Approx(2.0));
  std::ofstream(dir / "c.yaml") << "image: b.pgm\nresolution: 0.1\nnegate: 1\n";
  loaded = LoadMapImage((dir / "c.yaml").string());
  CHECK(loaded.grid.at(0, 0) == kCellUnknown);   // p = 0.39
  CHECK(loaded.grid.at(1, 0) == kCellOccupied);  // p = 0.90
}

TEST_CASE("map image: bad files are InputErrors that name the file and field") {
  const fs::path dir = TempDir();
  auto error_of = [](const std::string& path) {
    try {
      LoadMapImage(path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CHECK(error_of((dir / "none.png").string()).find("none.png") != std::string::npos);
  std::ofstream(dir / "junk.png") << "junk";
  CHECK(error_of((dir / "junk.png").string()).find("junk.png") != std::string::npos);
  std::ofstream(dir / "d.yaml") << "resolution: 0.1\n";
  CHECK(error_of((dir / "d.yaml").string()).find("'image'") != std::string::npos);
  std::ofstream(dir / "e.yaml") << "image: b.pgm\nresolution: fine\n";
  CHECK(error_of((dir / "e.yaml").string()).find("'resolution'") != std::string::npos);
  std::ofstream(dir / "f.yaml") << "image: b.pgm\nresolution: 0.1\norigin: [1, 2]\n";
  CHECK(error_of((dir / "f.yaml").string()).find("'origin'") != std::string::npos);
}

TEST_CASE("map image: a saved map_server pair loads back to the same grid") {
  const fs::path dir = TempDir();
  GridGeometry geometry;
  geometry.width = 40;
  geometry.height = 30;
  geometry.resolution = 0.05;
  geometry.origin = Eigen::Vector2d(-1.0, 0.5);
  OccupancyGrid grid(geometry, kCellUnknown);
  for (int x = 0; x < 40; ++x) grid.at(x, 3) = kCellOccupied;
  for (int x = 5; x < 20; ++x) grid.at(x, 10) = kCellFree;
  SaveMapServerPair(grid, (dir / "pair").string());
  const LoadedMap loaded = LoadMapImage((dir / "pair.yaml").string());
  CHECK(loaded.grid.cells == grid.cells);
  CHECK(loaded.grid.geometry.origin.x() == Approx(-1.0));
}

TEST_CASE("map image: a map_server yaml keeps every digit of the origin and resolution") {
  const fs::path dir = TempDir();
  GridGeometry geometry;
  geometry.width = 8;
  geometry.height = 6;
  geometry.resolution = 0.0504321987654321;
  geometry.origin = Eigen::Vector2d(-60.4512345678912, 1234.56789012345);
  SaveMapServerPair(OccupancyGrid(geometry, kCellFree), (dir / "precise").string());
  const LoadedMap loaded = LoadMapImage((dir / "precise.yaml").string());
  CHECK(loaded.grid.geometry.resolution == geometry.resolution);
  CHECK(loaded.grid.geometry.origin.x() == geometry.origin.x());
  CHECK(loaded.grid.geometry.origin.y() == geometry.origin.y());
}

TEST_CASE("map image: a map_server pair that cannot be written is an error naming it") {
  OccupancyGrid grid(GridGeometry{4, 4, 0.05, Eigen::Vector2d::Zero()}, kCellFree);
  CHECK_THROWS_WITH(SaveMapServerPair(grid, "/nonexistent-folder/pair"),
                    Catch::Contains("/nonexistent-folder/pair"));
}

TEST_CASE("rigid2: composition and inverse") {
  const Rigid2 a(1.0, 2.0, 0.5);
  const Rigid2 b(-0.3, 0.7, -1.2);
  const Rigid2 identity = a * a.inverse();
  CHECK(identity.translation().norm() == Approx(0.0).margin(1e-12));
  CHECK(identity.angle() == Approx(0.0).margin(1e-12));
  const Eigen::Vector2d p(0.4, -0.9);
  CHECK(((a * b) * p - a * (b * p)).norm() == Approx(0.0).margin(1e-12));
  CHECK(NormalizeAngle(3 * M_PI) == Approx(-M_PI));
}

}  // namespace
}  // namespace mrslam
