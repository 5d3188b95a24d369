#ifndef MRSLAM_TESTS_DATA_DIR_H_
#define MRSLAM_TESTS_DATA_DIR_H_

// The real maps and logs live outside the repository (they come from public datasets and
// are never committed): tests read them from one data directory, MRSLAM_DATA_DIR, whose
// value at run time wins over the one CMake compiled in (../shared beside the source tree).
#include <filesystem>
#include <iostream>
#include <string>

#include "common/data_directory.h"

namespace mrslam {
namespace testing {

inline std::string DataDir() { return DataDirectory(MRSLAM_DATA_DIR); }

// The file DataDir()/relative_path.
inline std::string DataFile(const std::string& relative_path) {
  return DataDir() + "/" + relative_path;
}

// True when DataDir()/relative_path is missing; then the test should return at once. It
// prints the marker that ctest's SKIP_REGULAR_EXPRESSION (cmake/MrslamTesting.cmake) turns
// into "skipped", so a missing data set is never counted as a pass.
inline bool SkipWithoutData(const std::string& relative_path) {
  const std::string path = DataFile(relative_path);
  if (std::filesystem::exists(path)) return false;
  std::cout << "MRSLAM_SKIPPED: " << path
            << " is missing (set MRSLAM_DATA_DIR to a copy of the shared maps and logs)\n";
  return true;
}

}  // namespace testing
}  // namespace mrslam

#endif  // MRSLAM_TESTS_DATA_DIR_H_
