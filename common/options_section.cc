#include "common/options_section.h"

#include <cmath>
#include <sstream>

namespace mrslam {
namespace {

std::string UnitSuffix(const char* unit) {
  return unit[0] == '\0' ? "" : std::string(" (") + unit + ")";
}

std::string Number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace

Section::Section(const std::string& file, const std::string& prefix, const YAML::Node& node)
    : file_(file), prefix_(prefix), node_(node) {
  if (node_ && !node_.IsMap()) Fail(prefix_, "a mapping");
}

void Section::OptionalPositive(const std::string& key, double* value, const char* unit) {
  Optional(key, value, "a number");
  if (!(*value > 0.0) || !std::isfinite(*value)) Fail(Key(key), "a number > 0" + UnitSuffix(unit));
}

void Section::OptionalNonNegative(const std::string& key, double* value, const char* unit) {
  Optional(key, value, "a number");
  if (!(*value >= 0.0) || !std::isfinite(*value)) {
    Fail(Key(key), "a number >= 0" + UnitSuffix(unit));
  }
}

void Section::OptionalNumberIn(const std::string& key, double* value, double min, double max,
                               const char* unit) {
  Optional(key, value, "a number");
  if (!(*value >= min && *value <= max)) {
    Fail(Key(key), "a number in [" + Number(min) + ", " + Number(max) + "]" + UnitSuffix(unit));
  }
}

void Section::OptionalCount(const std::string& key, int* value, int min, int max) {
  Optional(key, value, "an integer");
  if (*value < min || *value > max) {
    Fail(Key(key), max == INT_MAX ? "an integer >= " + std::to_string(min)
                                  : "an integer in [" + std::to_string(min) + ", " +
                                        std::to_string(max) + "]");
  }
}

void Section::OptionalSwitch(const std::string& key, bool* value) {
  Optional(key, value, "true or false");
}

Section Section::Nested(const std::string& key) { return Section(file_, Key(key), Raw(key)); }

void Section::RejectUnknownKeys() const {
  if (!node_) return;
  for (const auto& entry : node_) {
    if (!entry.first.IsScalar()) Fail(prefix_, "a mapping whose keys are plain words");
    const std::string key = entry.first.as<std::string>();
    if (seen_.count(key) == 0) {
      std::ostringstream known;
      for (const auto& k : seen_) known << (known.tellp() > 0 ? ", " : "") << k;
      Fail(Key(key), "one of the known keys (" + known.str() + "); unknown key, likely a typo");
    }
  }
}

void Section::Fail(const std::string& key, const std::string& expected) const {
  throw InputError(file_ + ": key '" + key + "': expected " + expected);
}

void CheckPositive(const Section& s, const std::string& key, double value) {
  if (!(value > 0.0) || !std::isfinite(value)) s.Fail(s.Key(key), "a positive number");
}

void CheckNonNegative(const Section& s, const std::string& key, double value) {
  if (!(value >= 0.0) || !std::isfinite(value)) s.Fail(s.Key(key), "a number >= 0");
}

YAML::Node LoadYamlMapping(const std::string& path, const std::string& what) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError(path + ": cannot read " + what);
  } catch (const YAML::Exception& e) {
    throw InputError(path + ": invalid YAML: " + e.what());
  }
  if (!root.IsMap()) throw InputError(path + ": expected a mapping at the top level");
  return root;
}

}  // namespace mrslam
