#include "launcher/spy_command.h"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "lcmio/channels.h"

namespace mrslam::launcher {
namespace {

namespace fs = std::filesystem;

// Debian installs every Java library here (liblcm-java, libjchart2d-java, libzstd-jni-java).
constexpr char kSystemJavaDir[] = "/usr/share/java";

bool Readable(const std::string& path) { return access(path.c_str(), R_OK) == 0; }

// The first executable `name` on PATH, or "" when there is none.
std::string FindOnPath(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::string dirs = path != nullptr ? path : "/usr/bin:/bin";
  size_t start = 0;
  while (start <= dirs.size()) {
    size_t end = dirs.find(':', start);
    if (end == std::string::npos) end = dirs.size();
    const fs::path candidate = fs::path(dirs.substr(start, end - start)) / name;
    if (!candidate.parent_path().empty() && access(candidate.c_str(), X_OK) == 0) {
      return candidate.string();
    }
    start = end + 1;
  }
  return "";
}

// A headless JRE (openjdk-17-jre-headless alone) has no X11 toolkit library, and lcm-spy
// would die with a HeadlessException; say so before starting it.
bool JavaHasGui(const std::string& java) {
  std::error_code error;
  const fs::path real = fs::canonical(java, error);
  if (error) return true;  // cannot tell; let java report it
  const fs::path home = real.parent_path().parent_path();
  return fs::exists(home / "lib" / "libawt_xawt.so", error);
}

bool HaveDisplay() {
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  return (display != nullptr && display[0]) || (wayland != nullptr && wayland[0]);
}

// Why lcm-spy cannot start here ("" when java, a GUI toolkit and a display are there).
std::string JavaProblem(const std::string& java) {
  if (java.empty()) return "java not found on PATH (install the package openjdk-17-jre)";
  if (!JavaHasGui(java)) {
    return java + " is a headless Java runtime (install the package openjdk-17-jre)";
  }
  if (!HaveDisplay()) {
    return "no display: DISPLAY is not set (on a machine without one, run it under xvfb-run, "
           "package xvfb)";
  }
  return "";
}

std::string ShellQuoted(const std::string& word) {
  std::string quoted = "'";
  for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

}  // namespace

std::string TypesJarPath(const std::string& bin_dir) {
  return (fs::path(bin_dir) / ".." / "share" / "java" / "mrslam_lcmtypes.jar")
      .lexically_normal()
      .string();
}

std::string SpyPluginJarPath(const std::string& bin_dir) {
  return (fs::path(TypesJarPath(bin_dir)).parent_path() / "mrslam_spy.jar").string();
}

void AddSpyOptions(CLI::App* command, SpyArgs* args) {
  command->add_option("--lcm-url", args->lcm_url, "LCM URL of the run (printed by mrslam run)");
  command->add_flag("--print", args->print_only, "Print the command instead of starting it");
}

std::string SpyClasspath(const std::string& bin_dir, const std::string& java_dir,
                         std::string* problem) {
  const std::string lcm_jar = java_dir + "/lcm.jar";
  const std::string chart_jar = java_dir + "/jchart2d.jar";
  const std::string zstd_jar = java_dir + "/zstd-jni.jar";
  const std::pair<std::string, std::string> required[] = {
      {lcm_jar, "install the package liblcm-java"},
      {TypesJarPath(bin_dir), "build the project first"},
      {SpyPluginJarPath(bin_dir), "build the project first"},
      {chart_jar, "install the package libjchart2d-java; lcm-spy draws its charts with it"}};
  std::string classpath;
  for (const auto& [jar, remedy] : required) {
    if (!Readable(jar)) {
      *problem = jar + " not found (" + remedy + ")";
      return "";
    }
    classpath += (classpath.empty() ? "" : ":") + jar;
  }
  // Without zstd-jni the map plugin still starts and says why it cannot draw zstd grids.
  if (Readable(zstd_jar)) classpath += ":" + zstd_jar;
  if (const char* existing = std::getenv("CLASSPATH"); existing != nullptr && existing[0]) {
    classpath += ":" + std::string(existing);
  }
  return classpath;
}

std::vector<std::string> SpyCommandLine(const std::string& java, const std::string& classpath,
                                        const std::string& url) {
  return {java, "-cp", classpath, "lcm.spy.Spy", "--lcm-url=" + url};
}

int RunSpyCommand(const SpyArgs& args, const std::string& bin_dir) {
  std::string problem;
  const std::string classpath = SpyClasspath(bin_dir, kSystemJavaDir, &problem);
  const std::string java = FindOnPath("java");
  if (problem.empty()) problem = args.print_only && !java.empty() ? "" : JavaProblem(java);
  if (!problem.empty()) {
    std::cerr << "mrslam spy: cannot start lcm-spy: " << problem << "\n";
    return 3;
  }
  const std::string url = lcmio::ResolveLcmUrl(args.lcm_url);
  const std::vector<std::string> argv = SpyCommandLine(java, classpath, url);
  if (args.print_only) {
    std::cout << "LCM_DEFAULT_URL=" << ShellQuoted(url);
    for (const std::string& word : argv) std::cout << " " << ShellQuoted(word);
    std::cout << "\n";
    return 0;
  }
  // The map plugin subscribes through LCM.getSingleton(), which reads LCM_DEFAULT_URL.
  setenv("LCM_DEFAULT_URL", url.c_str(), 1);
  std::vector<char*> c_argv;
  for (const std::string& word : argv) c_argv.push_back(const_cast<char*>(word.c_str()));
  c_argv.push_back(nullptr);
  execv(java.c_str(), c_argv.data());
  std::cerr << "mrslam spy: cannot start " << java << ": " << strerror(errno) << "\n";
  return 3;
}

}  // namespace mrslam::launcher
