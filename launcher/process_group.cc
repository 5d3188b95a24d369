#include "launcher/process_group.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <iostream>
#include <stdexcept>

namespace mrslam::launcher {

ProcessGroup::ProcessGroup(ProcessGroupOptions options) : options_(std::move(options)) {
  pump_thread_ = std::thread([this] { PumpOutput(); });
}

ProcessGroup::~ProcessGroup() {
  StopAll();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    pumping_ = false;
  }
  pump_thread_.join();
  for (auto& [name, child] : children_) {
    if (child.output_fd >= 0) close(child.output_fd);
    if (child.log_fd >= 0) close(child.log_fd);
  }
}

namespace {

// The launcher's environment with spec.env added, as "KEY=VALUE" strings in the order
// setenv would leave them: a key already set keeps its place, new keys go at the end.
std::vector<std::string> ChildEnvironment(
    const std::vector<std::pair<std::string, std::string>>& additions) {
  std::vector<std::string> entries;
  for (char** e = environ; *e != nullptr; ++e) entries.emplace_back(*e);
  for (const auto& [key, value] : additions) {
    const std::string prefix = key + "=";
    const auto it = std::find_if(entries.begin(), entries.end(), [&](const std::string& entry) {
      return entry.compare(0, prefix.size(), prefix) == 0;
    });
    if (it == entries.end()) {
      entries.push_back(prefix + value);
    } else {
      *it = prefix + value;
    }
  }
  return entries;
}

// write(2) that ignores failure: what the child can still do once exec has failed.
void WriteToStderr(const char* text, size_t size) {
  const ssize_t ignored = write(STDERR_FILENO, text, size);
  (void)ignored;
}

// Null-terminated char* views of strings, for execve.
std::vector<char*> CStrings(std::vector<std::string>& strings) {
  std::vector<char*> pointers;
  for (auto& s : strings) pointers.push_back(s.data());
  pointers.push_back(nullptr);
  return pointers;
}

// The child's side of Start: die with the launcher, write both streams into the pipe, become
// the program. Only async-signal-safe calls: the launcher's other threads may have held the
// allocator's or the environment's locks at the fork.
[[noreturn]] void ExecChild(pid_t parent, int output_fd, const std::vector<char*>& argv,
                            const std::vector<char*>& envp, const std::string& exec_failed) {
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (getppid() != parent) _exit(127);
  setpgid(0, 0);
  dup2(output_fd, STDOUT_FILENO);
  dup2(output_fd, STDERR_FILENO);
  execve(argv[0], argv.data(), envp.data());
  // strerrordesc_np, unlike strerror, reads a fixed table: no locale, no allocation.
  const char* reason = strerrordesc_np(errno);
  if (reason == nullptr) reason = "unknown error";
  WriteToStderr(exec_failed.data(), exec_failed.size());
  WriteToStderr(reason, strlen(reason));
  WriteToStderr("\n", 1);
  _exit(127);
}

}  // namespace

pid_t ProcessGroup::Start(const ProcessSpec& spec) {
  if (spec.argv.empty()) throw std::runtime_error(spec.name + ": empty command");
  if (Running(spec.name)) throw std::runtime_error(spec.name + ": already running");
  if (access(spec.argv[0].c_str(), X_OK) != 0) {
    throw std::runtime_error(spec.name + ": cannot execute " + spec.argv[0]);
  }
  // Everything the child needs is built before the fork (see ExecChild).
  std::vector<std::string> argv_strings = spec.argv;
  std::vector<std::string> env_strings = ChildEnvironment(spec.env);
  const std::vector<char*> argv = CStrings(argv_strings);
  const std::vector<char*> envp = CStrings(env_strings);
  const std::string exec_failed = "exec " + spec.argv[0] + " failed: ";
  int pipe_fds[2];
  if (pipe2(pipe_fds, O_CLOEXEC) != 0)
    throw std::runtime_error("pipe: " + std::string(strerror(errno)));
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork: " + std::string(strerror(errno)));
  if (pid == 0) ExecChild(parent, pipe_fds[1], argv, envp, exec_failed);
  close(pipe_fds[1]);
  fcntl(pipe_fds[0], F_SETFL, O_NONBLOCK);
  Child child;
  child.pid = pid;
  child.output_fd = pipe_fds[0];
  child.running = true;
  std::lock_guard<std::mutex> lock(mutex_);
  const auto previous = children_.find(spec.name);
  const bool restart = previous != children_.end();
  if (restart) {
    // The pump may still hold the old pipe: forward what is left of it, then let it go.
    Child& old = previous->second;
    if (old.output_fd >= 0) {
      char buffer[4096];
      ssize_t n;
      while ((n = read(old.output_fd, buffer, sizeof buffer)) > 0)
        old.partial_line.append(buffer, n);
      if (!old.partial_line.empty()) ForwardLine(spec.name, &old, old.partial_line);
      close(old.output_fd);
    }
    if (old.log_fd >= 0) close(old.log_fd);
  }
  if (!options_.log_dir.empty()) {
    const std::string log_path = options_.log_dir + "/" + spec.name + ".log";
    child.log_fd = open(log_path.c_str(),
                        O_WRONLY | O_CREAT | (restart ? O_APPEND : O_TRUNC) | O_CLOEXEC, 0644);
  }
  if (restart) child.cpu_s = previous->second.cpu_s;
  children_[spec.name] = child;
  return pid;
}

bool ProcessGroup::Kill(const std::string& name) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = children_.find(name);
  if (it == children_.end() || !it->second.running) return false;
  Child& child = it->second;
  if (kill(child.pid, SIGKILL) != 0) return false;
  // Reaped here, so that a restart right after finds it gone; Reap() still reports it.
  WaitFor(&child, 0);
  killed_.emplace_back(name, child.exit_code);
  return true;
}

void ProcessGroup::ForwardLine(const std::string& name, Child* child, const std::string& line) {
  if (child->log_fd >= 0) {
    const std::string with_newline = line + "\n";
    ssize_t ignored = write(child->log_fd, with_newline.data(), with_newline.size());
    (void)ignored;
  }
  if (options_.echo) std::cout << "[" << name << "] " << line << "\n" << std::flush;
}

void ProcessGroup::PumpOutput() {
  char buffer[4096];
  while (true) {
    std::vector<pollfd> fds;
    std::vector<std::string> names;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!pumping_) {
        // Drain what is left before leaving.
        for (auto& [name, child] : children_) {
          if (child.output_fd < 0) continue;
          ssize_t n;
          while ((n = read(child.output_fd, buffer, sizeof buffer)) > 0) {
            child.partial_line.append(buffer, n);
          }
          if (!child.partial_line.empty()) ForwardLine(name, &child, child.partial_line);
          child.partial_line.clear();
        }
        return;
      }
      for (auto& [name, child] : children_) {
        if (child.output_fd >= 0) {
          fds.push_back({child.output_fd, POLLIN, 0});
          names.push_back(name);
        }
      }
    }
    if (fds.empty()) {
      usleep(20000);
      continue;
    }
    if (poll(fds.data(), fds.size(), 50) <= 0) continue;
    std::lock_guard<std::mutex> lock(mutex_);
    for (size_t i = 0; i < fds.size(); ++i) {
      if (!(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      Child& child = children_[names[i]];
      const ssize_t n = read(child.output_fd, buffer, sizeof buffer);
      if (n <= 0) {
        if (n == 0 || (errno != EAGAIN && errno != EINTR)) {
          if (!child.partial_line.empty()) ForwardLine(names[i], &child, child.partial_line);
          child.partial_line.clear();
          close(child.output_fd);
          child.output_fd = -1;
        }
        continue;
      }
      child.partial_line.append(buffer, n);
      size_t newline;
      while ((newline = child.partial_line.find('\n')) != std::string::npos) {
        ForwardLine(names[i], &child, child.partial_line.substr(0, newline));
        child.partial_line.erase(0, newline + 1);
      }
    }
  }
}

std::vector<std::pair<std::string, int>> ProcessGroup::Reap() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::pair<std::string, int>> ended;
  ended.swap(killed_);
  for (auto& [name, child] : children_) {
    if (!child.running) continue;
    if (WaitFor(&child, WNOHANG)) ended.emplace_back(name, child.exit_code);
  }
  return ended;
}

bool ProcessGroup::Running(const std::string& name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = children_.find(name);
  return it != children_.end() && it->second.running;
}

double ProcessGroup::CpuSeconds(const std::string& name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = children_.find(name);
  return it == children_.end() ? 0.0 : it->second.cpu_s;
}

bool ProcessGroup::WaitFor(Child* child, int flags) {
  int status = 0;
  rusage usage{};
  if (wait4(child->pid, &status, flags, &usage) != child->pid) return false;
  child->running = false;
  child->exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  const auto seconds = [](const timeval& t) { return t.tv_sec + t.tv_usec * 1e-6; };
  child->cpu_s += seconds(usage.ru_utime) + seconds(usage.ru_stime);
  return true;
}

int ProcessGroup::ExitCode(const std::string& name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = children_.find(name);
  return it == children_.end() ? -1 : it->second.exit_code;
}

void ProcessGroup::StopAll() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto& [name, child] : children_) {
      if (child.running) kill(child.pid, SIGTERM);
    }
  }
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(options_.term_grace_s);
  while (std::chrono::steady_clock::now() < deadline) {
    Reap();
    bool any = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (const auto& [name, child] : children_) any = any || child.running;
    }
    if (!any) return;
    usleep(20000);
  }
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto& [name, child] : children_) {
    if (!child.running) continue;
    std::cerr << "mrslam: " << name << " ignored SIGTERM; killing it\n";
    kill(child.pid, SIGKILL);
    WaitFor(&child, 0);
  }
}

}  // namespace mrslam::launcher
