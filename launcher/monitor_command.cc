#include "launcher/monitor_command.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <deque>
#include <iomanip>
#include <iostream>
#include <lcm/lcm-cpp.hpp>
#include <map>
#include <mrslam/exploration_status_t.hpp>
#include <mrslam/fault_t.hpp>
#include <mrslam/map_transform_set_t.hpp>
#include <mrslam/merge_attempt_t.hpp>
#include <mrslam/pose2d_cov_t.hpp>
#include <mrslam/robot_status_t.hpp>
#include <sstream>
#include <thread>

#include "common/wall_clock.h"
#include "lcmio/channels.h"
#include "lcmio/message_counts.h"
#include "lcmio/message_types.h"
#include "lcmio/node.h"

namespace mrslam::launcher {
namespace {

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Everything the monitor shows, filled by LCM handlers and printed once per period.
class MonitorView {
 public:
  explicit MonitorView(std::optional<int64_t> run_id) : run_id_(run_id) {}

  void Handle(const lcm::ReceiveBuffer* buffer, const std::string& channel) {
    if (channel == "LCM_SELF_TEST") return;
    int64_t utime = 0, run_id = 0;
    const int size = static_cast<int>(buffer->data_size);
    const lcmio::MessageType* type = lcmio::ChannelType(channel);
    // A corrupt message counts as such, and can't make the monitor lock onto a run id that
    // it only seems to carry.
    if (!lcmio::PeekHeader(buffer->data, size, &utime, &run_id) ||
        (type != nullptr && !type->decodes(buffer->data, size))) {
      ++undecodable_;
      return;
    }
    if (!run_id_) run_id_ = run_id;  // lock onto the first run heard
    if (run_id != *run_id_) {
      ++foreign_;
      return;
    }
    sim_utime_ = std::max(sim_utime_, utime);
    Channel& c = channels_[channel];
    ++c.messages;
    c.bytes += size;
    c.last_wall_s = WallSeconds();
    Record(buffer, channel);
  }

  std::string Render(double window_s) {
    std::ostringstream out;
    const double now = WallSeconds();
    out << std::fixed << std::setprecision(1);
    RenderHeader(out);
    RenderChannels(out, window_s, now);
    RenderRobots(out);
    RenderMerge(out);
    RenderHealth(out);
    out << "\n";
    return out.str();
  }

 private:
  // Keeps what the monitor shows from a message that passed the header and run id checks.
  void Record(const lcm::ReceiveBuffer* buffer, const std::string& channel) {
    const int size = static_cast<int>(buffer->data_size);
    if (EndsWith(channel, "_STATUS")) {
      mrslam::robot_status_t status;
      if (status.decode(buffer->data, 0, size) >= 0) robots_[status.robot].status = status;
    } else if (EndsWith(channel, "_POSE")) {
      mrslam::pose2d_cov_t pose;
      if (pose.decode(buffer->data, 0, size) >= 0) {
        robots_[pose.robot].pose = pose;
        robots_[pose.robot].has_pose = true;
      }
    } else if (channel == lcmio::kMapTransformsChannel) {
      transforms_.decode(buffer->data, 0, size);
      has_transforms_ = true;
    } else if (channel == lcmio::kMergeAttemptChannel) {
      mrslam::merge_attempt_t attempt;
      if (attempt.decode(buffer->data, 0, size) >= 0) {
        last_attempt_ = attempt;
        has_attempt_ = true;
      }
    } else if (channel == lcmio::kExplorationStatusChannel) {
      exploration_.decode(buffer->data, 0, size);
      has_exploration_ = true;
    } else if (channel == lcmio::kFaultChannel) {
      RecordFault(buffer, channel);
    }
  }

  void RecordFault(const lcm::ReceiveBuffer* buffer, const std::string& channel) {
    const int size = static_cast<int>(buffer->data_size);
    mrslam::fault_t fault;
    if (fault.decode(buffer->data, 0, size) < 0) return;
    if (fault.kind == "message_dropped") {
      ++dropped_;
      return;
    }
    if (fault.kind == lcmio::kMessageCountsFault) {
      // Running totals, not an event: keep each process's latest.
      try {
        refused_[fault.source] = lcmio::CountsFromJson(fault.detail, channel);
      } catch (const std::exception&) {
        ++undecodable_;  // a report that is not counts JSON is shown as such, not lost
      }
      return;
    }
    std::ostringstream line;
    line << std::fixed << std::setprecision(1) << "t=" << fault.utime * 1e-6 << " " << fault.source
         << ": " << fault.kind << " " << fault.subject;
    if (!fault.detail.empty()) line << " (" << fault.detail << ")";
    faults_.push_back(line.str());
    if (faults_.size() > kFaultLines) faults_.pop_front();
  }

  // The Render* helpers share one stream, so its format state carries from one to the next.
  void RenderHeader(std::ostringstream& out) const {
    out << "mrslam monitor  run " << (run_id_ ? std::to_string(*run_id_) : "(none yet)")
        << "  sim t=" << sim_utime_ * 1e-6 << " s";
    if (foreign_ > 0) out << "  (" << foreign_ << " messages of other runs ignored)";
    if (undecodable_ > 0) out << "  (" << undecodable_ << " undecodable messages dropped)";
    out << "\n\n";
  }

  void RenderChannels(std::ostringstream& out, double window_s, double now) {
    out << std::left << std::setw(24) << "channel" << std::right << std::setw(10) << "msg/s"
        << std::setw(10) << "kB/s" << std::setw(10) << "age s" << std::setw(12) << "total"
        << "\n";
    for (auto& [name, c] : channels_) {
      const double rate = (c.messages - c.messages_at_last_render) / window_s;
      const double kbps = (c.bytes - c.bytes_at_last_render) / 1000.0 / window_s;
      out << std::left << std::setw(24) << name << std::right << std::setw(10) << rate
          << std::setw(10) << kbps << std::setw(10) << now - c.last_wall_s << std::setw(12)
          << c.messages << "\n";
      c.messages_at_last_render = c.messages;
      c.bytes_at_last_render = c.bytes;
    }
    out << "\n";
  }

  void RenderRobots(std::ostringstream& out) const {
    for (const auto& [name, r] : robots_) {
      out << "robot " << name << ": state "
          << (r.status ? lcmio::RobotStateName(r.status->state) : "(no status)");
      if (r.status) {
        out << std::setprecision(2) << "  drest " << r.status->drest << " m  mapkno "
            << r.status->mapkno << "  dtrav " << r.status->dtrav << " m";
        if (r.status->has_target) {
          out << "  target (" << r.status->target_x << ", " << r.status->target_y << ")";
        } else {
          out << "  no target";
        }
        if (!r.status->detail.empty()) out << "  [" << r.status->detail << "]";
      }
      if (r.has_pose) {
        out << std::setprecision(2) << "  pose (" << r.pose.x << ", " << r.pose.y << ", "
            << r.pose.theta << ")";
      }
      out << std::setprecision(1) << "\n";
    }
  }

  void RenderMerge(std::ostringstream& out) const {
    out << "\nmerge: ";
    if (!has_transforms_ && !has_attempt_) out << "no merge process heard";
    if (has_transforms_) {
      int merged = 0;
      for (const auto& t : transforms_.transforms) merged += t.valid ? 1 : 0;
      out << merged << "/" << transforms_.num_transforms << " robots placed in the global map";
      for (const auto& t : transforms_.transforms) {
        if (t.valid) {
          out << "\n  " << t.robot << " in " << t.group << std::setprecision(3) << "  similarity "
              << t.similarity << std::setprecision(1);
        }
      }
    }
    if (has_attempt_) {
      out << "\n  last attempt " << last_attempt_.map_a << " + " << last_attempt_.map_b << ": "
          << (last_attempt_.accepted ? "accepted" : "rejected") << std::setprecision(3)
          << " similarity " << last_attempt_.similarity << std::setprecision(1) << ", "
          << last_attempt_.time_ms << " ms";
      if (!last_attempt_.reason.empty()) out << " (" << last_attempt_.reason << ")";
    }
  }

  // Exploration progress, messages the run's processes refused, and the latest faults.
  void RenderHealth(std::ostringstream& out) const {
    if (has_exploration_) {
      out << "\nexploration: " << (exploration_.finished ? "finished" : "running") << ", "
          << exploration_.num_frontiers << " frontiers";
    }
    uint64_t refused_undecodable = 0, refused_foreign = 0;
    for (const auto& [name, c] : refused_) {
      refused_undecodable += c.decode_errors;
      refused_foreign += c.foreign_run;
    }
    if (refused_undecodable + refused_foreign > 0) {
      out << "\nrefused by the run's processes: " << refused_undecodable << " undecodable, "
          << refused_foreign << " of other runs";
    }
    if (dropped_ > 0 || !faults_.empty()) {
      out << "\nfaults: " << dropped_ << " messages dropped by their senders";
      for (const auto& line : faults_) out << "\n  " << line;
    }
  }

  struct Channel {
    uint64_t messages = 0, bytes = 0;
    uint64_t messages_at_last_render = 0, bytes_at_last_render = 0;
    double last_wall_s = 0.0;
  };
  struct Robot {
    std::optional<mrslam::robot_status_t> status;
    mrslam::pose2d_cov_t pose;
    bool has_pose = false;
  };
  static constexpr size_t kFaultLines = 5;  // the latest FAULTS events shown
  std::optional<int64_t> run_id_;
  uint64_t foreign_ = 0;
  uint64_t undecodable_ = 0;
  uint64_t dropped_ = 0;
  std::deque<std::string> faults_;
  std::map<std::string, lcmio::NodeCounters> refused_;  // message_counts, by process
  int64_t sim_utime_ = 0;
  std::map<std::string, Channel> channels_;
  std::map<std::string, Robot> robots_;
  mrslam::map_transform_set_t transforms_;
  bool has_transforms_ = false;
  mrslam::merge_attempt_t last_attempt_;
  bool has_attempt_ = false;
  mrslam::exploration_status_t exploration_;
  bool has_exploration_ = false;
};

void OnMessage(const lcm::ReceiveBuffer* buffer, const std::string& channel, MonitorView* view) {
  view->Handle(buffer, channel);
}

}  // namespace

void AddMonitorOptions(CLI::App* command, MonitorArgs* args) {
  command->add_option("--lcm-url", args->lcm_url, "LCM URL of the run (printed by mrslam run)");
  command->add_option("--run-id", args->run_id, "Show this run only (default: the first heard)");
  command->add_flag("--plain", args->plain,
                    "Print a block per period, for logs (the default when stdout is not a "
                    "terminal)");
  command->add_option("--period", args->period_s, "Seconds between updates")
      ->check(CLI::PositiveNumber);
  command->add_option("--duration", args->duration_s, "Stop after this many seconds (0: never)");
}

int RunMonitorCommand(const MonitorArgs& args) {
  const std::string url = lcmio::ResolveLcmUrl(args.lcm_url);
  lcm::LCM lcm(url);
  if (!lcm.good()) {
    std::cerr << "mrslam monitor: cannot open LCM at " << url << "\n";
    return 1;
  }
  MonitorView view(args.run_id);
  lcm.subscribeFunction(".*", &OnMessage, &view)->setQueueCapacity(100000);
  lcmio::InstallStopSignalHandlers();
  const double start = WallSeconds();
  double next = start + args.period_s;
  // Like mrslam run: redraw in place only on a terminal, never into a file or a pipe.
  const bool plain = args.plain || isatty(STDOUT_FILENO) == 0;
  if (!plain) std::cout << "\033[2J";
  while (!lcmio::StopSignalReceived()) {
    const double now = WallSeconds();
    if (args.duration_s > 0 && now - start >= args.duration_s) break;
    if (now >= next) {
      const std::string text = view.Render(args.period_s);
      if (plain) {
        std::cout << text << "----\n";
      } else {
        std::cout << "\033[H\033[J" << text;  // redraw in place
      }
      std::cout << std::flush;
      next += args.period_s;
    }
    lcm.handleTimeout(std::max(1, static_cast<int>((next - WallSeconds()) * 1000)));
  }
  return 0;
}

}  // namespace mrslam::launcher
