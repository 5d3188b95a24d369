#ifndef MRSLAM_LAUNCHER_SPY_COMMAND_H_
#define MRSLAM_LAUNCHER_SPY_COMMAND_H_

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace mrslam::launcher {

struct SpyArgs {
  std::string lcm_url;
  bool print_only = false;  // print the command instead of running it
};

void AddSpyOptions(CLI::App* command, SpyArgs* args);
// `mrslam spy`: lcm-spy (lcm.spy.Spy on `java`, not Debian's lcm-spy script, which Java 17
// refuses) with the types and map-plugin jars on its classpath and the run's URL.
int RunSpyCommand(const SpyArgs& args, const std::string& bin_dir);

// Where the build put the types jar, relative to the programs' folder.
std::string TypesJarPath(const std::string& bin_dir);
// The lcm-spy plugin jar that draws occupancy_grid_t channels, beside the types jar.
std::string SpyPluginJarPath(const std::string& bin_dir);

// lcm-spy's classpath: lcm.jar, the types jar, the plugin jar, jchart2d, zstd-jni when
// present, then $CLASSPATH. Empty, with `problem` set (naming the package), when a required
// jar is missing.
std::string SpyClasspath(const std::string& bin_dir, const std::string& java_dir,
                         std::string* problem);

// The argv that starts lcm-spy with `java` (argv[0] is the java found on PATH).
std::vector<std::string> SpyCommandLine(const std::string& java, const std::string& classpath,
                                        const std::string& url);

}  // namespace mrslam::launcher

#endif  // MRSLAM_LAUNCHER_SPY_COMMAND_H_
