// `mrslam monitor` and `mrslam spy` attached to a running scenario (own network namespace).
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <catch2/catch.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace {

std::string Capture(const std::string& command) {
  std::string output;
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::array<char, 4096> buffer;
  size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) output.append(buffer.data(), n);
  pclose(pipe);
  return output;
}

TEST_CASE("monitor --plain shows every robot's state of a running scenario") {
  const std::string bin = std::string(MRSLAM_BINARY_DIR) + "/bin/mrslam";
  const std::string out =
      std::filesystem::temp_directory_path() / ("mrslam_monitor_" + std::to_string(getpid()));
  // The run is paced to the wall clock and long, so that it is still going while the monitor
  // listens however slowly it starts on a loaded machine; it is interrupted at the end.
  const std::string run = bin + " run " + MRSLAM_SOURCE_DIR +
                          "/scenarios/small.yaml --controller wander --realtime 1 "
                          "--time-limit 600 --quiet --lcm-url \"$MRSLAM_LCM_URL\" --out " +
                          out + " > /dev/null 2>&1 & echo $! > " + out + ".pid";
  REQUIRE(std::system(run.c_str()) == 0);
  auto seen_all = [](const std::string& text) {
    for (const char* robot : {"Jade", "Luna", "Mars"}) {
      if (text.find(std::string("robot ") + robot + ": state operation") == std::string::npos) {
        return false;
      }
    }
    return true;
  };
  // Listen in windows of 3.5 s until every robot has been seen (the run may still be starting).
  std::string text;
  for (int window = 0; window < 20 && !seen_all(text); ++window) {
    text = Capture(bin + " monitor --plain --duration 3.5 --period 1");
  }
  std::system(("pid=$(cat " + out + ".pid); kill -INT $pid; while kill -0 $pid 2>/dev/null; do " +
               "sleep 0.1; done")
                  .c_str());
  INFO(text);
  for (const char* robot : {"Jade", "Luna", "Mars"}) {
    CHECK(text.find(std::string("robot ") + robot + ": state operation") != std::string::npos);
  }
  CHECK(text.find("JADE_SCAN") != std::string::npos);
  CHECK(text.find("SIM_CLOCK") != std::string::npos);
  CHECK(text.find("\033[") == std::string::npos);  // plain mode: no terminal codes
  CHECK(text.find("----") != std::string::npos);
}

TEST_CASE("spy starts lcm.spy.Spy on java with the jars it needs and the run's URL") {
  const std::string bin = std::string(MRSLAM_BINARY_DIR) + "/bin/mrslam";
  const std::string text =
      Capture(bin + " spy --print --lcm-url 'udpm://239.255.76.67:7777?ttl=0'");
  INFO(text);
  for (const char* jar : {"/lcm.jar:", "mrslam_lcmtypes.jar", "mrslam_spy.jar", "jchart2d.jar"}) {
    CHECK(text.find(jar) != std::string::npos);
  }
  // Debian's lcm-spy script passes -Xincgc, which Java 17 refuses: the class is started itself.
  CHECK(text.find("'lcm.spy.Spy' '--lcm-url=udpm://239.255.76.67:7777?ttl=0'") !=
        std::string::npos);
  CHECK(text.find("LCM_DEFAULT_URL='udpm://239.255.76.67:7777?ttl=0'") != std::string::npos);
  CHECK(text.find("-Xincgc") == std::string::npos);
  CHECK(std::filesystem::exists(std::string(MRSLAM_BINARY_DIR) + "/share/java/mrslam_spy.jar"));
}

TEST_CASE("spy without a display names xvfb-run and fails to start") {
  const std::string bin = std::string(MRSLAM_BINARY_DIR) + "/bin/mrslam";
  const std::string command = "env -u DISPLAY -u WAYLAND_DISPLAY " + bin + " spy 2>&1";
  const std::string text = Capture(command);
  INFO(text);
  CHECK(text.find("no display") != std::string::npos);
  CHECK(text.find("xvfb-run") != std::string::npos);
  CHECK(WEXITSTATUS(std::system((command + " > /dev/null").c_str())) == 3);
}

TEST_CASE("monitor writes plain blocks into a pipe and redraws in place on a terminal") {
  const std::string bin = std::string(MRSLAM_BINARY_DIR) + "/bin/mrslam";
  const std::string monitor = bin + " monitor --duration 1.6 --period 0.5";
  const std::string piped = Capture(monitor + " | cat");
  CHECK(piped.find("\033[") == std::string::npos);
  CHECK(piped.find("----") != std::string::npos);
  // util-linux's script gives the monitor a pseudo-terminal as its stdout.
  const std::string on_tty = Capture("script -qec '" + monitor + "' /dev/null");
  CHECK(on_tty.find("\033[H\033[J") != std::string::npos);
}

}  // namespace
