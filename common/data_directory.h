#ifndef MRSLAM_COMMON_DATA_DIRECTORY_H_
#define MRSLAM_COMMON_DATA_DIRECTORY_H_

#include <cstdlib>
#include <string>

namespace mrslam {

// The folder of the real maps/ and logs/ (public datasets, never part of the repository):
// the environment's MRSLAM_DATA_DIR when set, else `fallback` (a program's built-in default,
// ../shared beside the source tree).
inline std::string DataDirectory(const std::string& fallback) {
  const char* from_environment = std::getenv("MRSLAM_DATA_DIR");
  if (from_environment != nullptr && *from_environment != '\0') return from_environment;
  return fallback;
}

}  // namespace mrslam

#endif  // MRSLAM_COMMON_DATA_DIRECTORY_H_
