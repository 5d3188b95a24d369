#ifndef MRSLAM_LAUNCHER_PROCESS_GROUP_H_
#define MRSLAM_LAUNCHER_PROCESS_GROUP_H_

#include <sys/types.h>

#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace mrslam::launcher {

struct ProcessSpec {
  std::string name;  // prefix for its output, e.g. "slam_Jade"
  std::vector<std::string> argv;
  std::vector<std::pair<std::string, std::string>> env;  // added to the launcher's environment
};

struct ProcessGroupOptions {
  std::string log_dir;        // each child's output is also written to LOG_DIR/NAME.log
  bool echo = true;           // forward children's output to stdout with a "[name] " prefix
  double term_grace_s = 3.0;  // SIGTERM, then SIGKILL after this long
};

// Starts child processes, forwards their output line by line with a name prefix, and stops
// them all. Each child dies with the launcher (PR_SET_PDEATHSIG), so that even a killed
// launcher leaves no orphans.
class ProcessGroup {
 public:
  explicit ProcessGroup(ProcessGroupOptions options);
  ~ProcessGroup();
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;

  // Throws std::runtime_error when the program cannot be started. A name whose process has
  // ended may be started again (a restart); its log is appended to.
  pid_t Start(const ProcessSpec& spec);
  // SIGKILL, for fault injection. Returns false when no such process is running. Reap()
  // reports its end (exit code 137) as for any other child.
  bool Kill(const std::string& name);
  // Non-blocking: reaps children that ended and returns their names with exit codes
  // (128 + signal for a signalled child).
  std::vector<std::pair<std::string, int>> Reap();
  bool Running(const std::string& name) const;
  // Asks every child to stop (SIGTERM), waits up to term_grace_s, then kills what is left.
  void StopAll();
  // Exit code of a child that has ended, or -1.
  int ExitCode(const std::string& name) const;
  // CPU seconds (user + system) of every run of `name` that has ended, restarts included.
  double CpuSeconds(const std::string& name) const;

 private:
  struct Child {
    pid_t pid = -1;
    int output_fd = -1;
    bool running = false;
    int exit_code = -1;
    double cpu_s = 0.0;  // of its ended runs
    std::string partial_line;
    int log_fd = -1;
  };
  // Reaps the child when it has ended (flags: 0 to wait, WNOHANG not to); true when it did.
  static bool WaitFor(Child* child, int flags);
  void PumpOutput();
  void ForwardLine(const std::string& name, Child* child, const std::string& line);

  ProcessGroupOptions options_;
  mutable std::mutex mutex_;
  std::map<std::string, Child> children_;
  std::vector<std::pair<std::string, int>> killed_;  // by Kill(), not reported by Reap() yet
  bool pumping_ = true;
  std::thread pump_thread_;
};

}  // namespace mrslam::launcher

#endif  // MRSLAM_LAUNCHER_PROCESS_GROUP_H_
