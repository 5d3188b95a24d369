#include "launcher/process_group.h"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace mrslam::launcher {
namespace {

namespace fs = std::filesystem;

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Waits (without a deadline of its own; ctest's timeout applies) until the log reads `text`.
std::string AwaitLog(const fs::path& path, const std::string& text) {
  std::string log = ReadFile(path);
  while (log != text) {
    usleep(10000);
    log = ReadFile(path);
  }
  return log;
}

TEST_CASE("process group: a killed process is reported once and can be started again") {
  const fs::path dir =
      fs::temp_directory_path() / ("mrslam_process_group_" + std::to_string(getpid()));
  fs::create_directories(dir);
  ProcessGroupOptions options;
  options.log_dir = dir.string();
  options.echo = false;
  ProcessGroup group(options);
  const ProcessSpec spec{"worker", {"/bin/sh", "-c", "echo started; exec sleep 60"}, {}};
  group.Start(spec);
  AwaitLog(dir / "worker.log", "started\n");
  CHECK_THROWS(group.Start(spec));  // one process per name
  CHECK(group.Running("worker"));

  REQUIRE(group.Kill("worker"));
  CHECK_FALSE(group.Running("worker"));  // reaped at once: a restart may follow right away
  CHECK(group.ExitCode("worker") == 128 + 9);
  const auto ended = group.Reap();
  REQUIRE(ended.size() == 1);
  CHECK(ended[0] == std::make_pair(std::string("worker"), 128 + 9));
  CHECK(group.Reap().empty());
  CHECK_FALSE(group.Kill("worker"));  // nothing left to kill

  group.Start(spec);
  CHECK(group.Running("worker"));
  // Both lives share one log, the second appended to the first.
  CHECK(AwaitLog(dir / "worker.log", "started\nstarted\n") == "started\nstarted\n");
  group.StopAll();
  CHECK_FALSE(group.Running("worker"));
  fs::remove_all(dir);
}

TEST_CASE("process group: a child gets the launcher's environment with the spec's added") {
  const fs::path dir =
      fs::temp_directory_path() / ("mrslam_process_group_env_" + std::to_string(getpid()));
  fs::create_directories(dir);
  setenv("MRSLAM_TEST_KEPT", "kept", 1);
  setenv("MRSLAM_TEST_REPLACED", "old", 1);
  ProcessGroupOptions options;
  options.log_dir = dir.string();
  options.echo = false;
  ProcessGroup group(options);
  group.Start(
      {"env",
       {"/bin/sh", "-c", "echo \"$MRSLAM_TEST_KEPT $MRSLAM_TEST_REPLACED $MRSLAM_TEST_ADDED\""},
       {{"MRSLAM_TEST_REPLACED", "new"}, {"MRSLAM_TEST_ADDED", "added"}}});
  CHECK(AwaitLog(dir / "env.log", "kept new added\n") == "kept new added\n");
  group.StopAll();
  // The launcher's own environment is left as it was.
  CHECK(std::string(getenv("MRSLAM_TEST_REPLACED")) == "old");
  CHECK(getenv("MRSLAM_TEST_ADDED") == nullptr);
  unsetenv("MRSLAM_TEST_KEPT");
  unsetenv("MRSLAM_TEST_REPLACED");
  fs::remove_all(dir);
}

TEST_CASE("process group: a program that cannot be executed says why in its log") {
  const fs::path dir =
      fs::temp_directory_path() / ("mrslam_process_group_exec_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path script = dir / "no_interpreter";
  std::ofstream(script) << "#!/nonexistent/interpreter\n";
  fs::permissions(script, fs::perms::owner_all);
  ProcessGroupOptions options;
  options.log_dir = dir.string();
  options.echo = false;
  ProcessGroup group(options);
  group.Start({"broken", {script.string()}, {}});
  const std::string expected = "exec " + script.string() + " failed: No such file or directory\n";
  CHECK(AwaitLog(dir / "broken.log", expected) == expected);
  // The log is written before the child exits: StopAll now could still find it running.
  while (group.Running("broken")) {
    group.Reap();
    usleep(10000);
  }
  CHECK(group.ExitCode("broken") == 127);
  group.StopAll();
  fs::remove_all(dir);
}

TEST_CASE("process group: a process's CPU seconds are summed over its restarts") {
  const fs::path dir =
      fs::temp_directory_path() / ("mrslam_process_group_cpu_" + std::to_string(getpid()));
  fs::create_directories(dir);
  ProcessGroupOptions options;
  options.log_dir = dir.string();
  options.echo = false;
  ProcessGroup group(options);
  // Busy for a fixed amount of work, not of time: about half a CPU second.
  const ProcessSpec busy{
      "busy", {"/bin/sh", "-c", "i=0; while [ $i -lt 300000 ]; do i=$((i+1)); done"}, {}};
  CHECK(group.CpuSeconds("busy") == 0.0);
  double after_each[2] = {0.0, 0.0};
  for (double& cpu : after_each) {
    group.Start(busy);
    while (group.Running("busy")) {
      group.Reap();
      usleep(10000);
    }
    CHECK(group.ExitCode("busy") == 0);
    cpu = group.CpuSeconds("busy");
  }
  CHECK(after_each[0] > 0.05);
  CHECK(after_each[1] > 1.5 * after_each[0]);
  group.StopAll();
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mrslam::launcher
