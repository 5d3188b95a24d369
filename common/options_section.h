#ifndef MRSLAM_COMMON_OPTIONS_SECTION_H_
#define MRSLAM_COMMON_OPTIONS_SECTION_H_

// The one reader of a scenario's YAML mappings: the scenario loader's own sections and every
// process's options section (slam, merge, nav, decide, render) go through it, so that every
// mistake is reported the same way ("FILE: key 'slam.map.resolution': expected ...").

#include <yaml-cpp/yaml.h>

#include <climits>
#include <set>
#include <string>
#include <type_traits>

#include "common/errors.h"

namespace mrslam {

// Reads one YAML mapping, checks types, and rejects keys nobody asked for.
class Section {
 public:
  // `prefix` is the mapping's dotted key in `file` ("" for the top level); a missing (null
  // handle) node reads as an empty mapping.
  Section(const std::string& file, const std::string& prefix, const YAML::Node& node);

  template <typename T>
  void Optional(const std::string& key, T* value, const char* expected) {
    seen_.insert(key);
    if (!node_ || !node_[key]) return;
    *value = As<T>(node_[key], Key(key), expected);
  }

  template <typename T>
  T Required(const std::string& key, const char* expected) {
    seen_.insert(key);
    if (!node_ || !node_[key]) Fail(Key(key), std::string(expected) + " (missing)");
    return As<T>(node_[key], Key(key), expected);
  }

  // Optional numbers that must be finite and within a range; `unit` names what they count
  // ("m", "rad", "s", ...) in the error.
  void OptionalPositive(const std::string& key, double* value, const char* unit);
  void OptionalNonNegative(const std::string& key, double* value, const char* unit);
  void OptionalNumberIn(const std::string& key, double* value, double min, double max,
                        const char* unit);
  void OptionalCount(const std::string& key, int* value, int min, int max = INT_MAX);
  void OptionalSwitch(const std::string& key, bool* value);

  // The nested mapping under `key` (empty when absent), read like this one.
  Section Nested(const std::string& key);

  // Whether the mapping has `key`, without reading it.
  bool Has(const std::string& key) const { return node_ && node_[key]; }

  // The value under `key` as it is (an undefined node when absent), counted as known.
  YAML::Node Raw(const std::string& key) {
    seen_.insert(key);
    return node_ ? node_[key] : YAML::Node(YAML::NodeType::Undefined);
  }

  // Throws InputError for the first key that no Optional, Required, Raw or Nested asked for.
  void RejectUnknownKeys() const;

  [[noreturn]] void Fail(const std::string& key, const std::string& expected) const;

  std::string Key(const std::string& key) const {
    return prefix_.empty() ? key : prefix_ + "." + key;
  }
  const std::string& file() const { return file_; }

 private:
  template <typename T>
  T As(const YAML::Node& value, const std::string& key, const char* expected) const {
    try {
      if constexpr (std::is_same_v<T, std::string>) {
        if (!value.IsScalar()) Fail(key, expected);
      }
      return value.as<T>();
    } catch (const YAML::Exception&) {
      Fail(key, expected);
    }
  }

  std::string file_;
  std::string prefix_;
  YAML::Node node_;
  std::set<std::string> seen_;
};

// Range checks of values already read, with the section's error format.
void CheckPositive(const Section& s, const std::string& key, double value);
void CheckNonNegative(const Section& s, const std::string& key, double value);

// A YAML file whose top level is a mapping; throws InputError naming the file ("FILE: cannot
// read <what>", "FILE: invalid YAML: ...", "FILE: expected a mapping at the top level").
YAML::Node LoadYamlMapping(const std::string& path, const std::string& what);

}  // namespace mrslam

#endif  // MRSLAM_COMMON_OPTIONS_SECTION_H_
