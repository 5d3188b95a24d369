#ifndef MRSLAM_TESTS_SECTION_READER_TEST_UTIL_H_
#define MRSLAM_TESTS_SECTION_READER_TEST_UTIL_H_

// The options readers' tests feed a scenario section as YAML text and look at the options
// read or at the error's message.
#include <yaml-cpp/yaml.h>

#include <string>

#include "common/errors.h"
#include "common/options_section.h"

namespace mrslam {
namespace testing {

// `read` applied to section `name` of a scenario "s.yaml" holding `yaml`.
template <typename Reader>
auto ReadSectionText(const std::string& name, const std::string& yaml, Reader read) {
  Section section("s.yaml", name, YAML::Load(yaml));
  return read(section);
}

// The InputError that reading the section throws, or "" when it reads.
template <typename Reader>
std::string SectionErrorText(const std::string& name, const std::string& yaml, Reader read) {
  try {
    ReadSectionText(name, yaml, read);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace testing
}  // namespace mrslam

#endif  // MRSLAM_TESTS_SECTION_READER_TEST_UTIL_H_
