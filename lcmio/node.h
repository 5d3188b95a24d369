#ifndef MRSLAM_LCMIO_NODE_H_
#define MRSLAM_LCMIO_NODE_H_

#include <CLI/CLI.hpp>
#include <atomic>
#include <cstdint>
#include <functional>
#include <iostream>
#include <lcm/lcm-cpp.hpp>
#include <map>
#include <memory>
#include <mrslam/clock_tick_t.hpp>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace mrslam::lcmio {

struct NodeOptions {
  std::string name;             // participant name, unique in the run, e.g. "slam_Jade"
  std::string lcm_url;          // "" -> $MRSLAM_LCM_URL -> kDefaultLcmUrl
  int64_t run_id = 0;           // messages stamped with another run id are dropped and counted
  bool lockstep = true;         // say hello, acknowledge every tick, say bye
  double hello_period_s = 0.5;  // wall time between hellos until the sim lists us
  // Wall seconds between reports of the dropped-message counters on FAULTS (sent first at
  // start-up, then when they changed, and once more on bye), which is how they reach the
  // run's report.
  double counts_report_period_s = 1.0;
  // Fault injection (scenario `faults:`, passed by the launcher): each message published on
  // one of drop_channels (full names) is dropped with probability drop_rate, by a generator
  // seeded from drop_seed and the participant name, so that a lockstep run drops the same
  // messages every time. Each drop is counted and announced on FAULTS.
  double drop_rate = 0.0;
  std::vector<std::string> drop_channels;
  uint64_t drop_seed = 0;
};

// Adds --lcm-url, --run-id, --no-lockstep and the drop options (--drop-rate,
// --drop-channels, --drop-seed) to a process's command line.
void AddNodeOptions(CLI::App& app, NodeOptions* options);

struct NodeCounters {
  uint64_t received = 0;        // decoded and delivered
  uint64_t foreign_run = 0;     // dropped: another run's message
  uint64_t decode_errors = 0;   // dropped: truncated, wrong fingerprint, bad payload
  uint64_t handler_errors = 0;  // a handler threw (bad content), message dropped
  uint64_t wrong_robot = 0;     // dropped: on a robot's channel, but naming another robot
  std::map<std::string, uint64_t> decode_errors_by_channel;
  uint64_t published = 0;
  uint64_t dropped = 0;  // not sent: fault injection (NodeOptions::drop_rate)
  uint64_t ticks = 0;
};

// One process's link to the run: typed subscriptions that never throw, run-id isolation,
// and the lockstep clock. Single-threaded: every handler runs inside Run().
class Node {
 public:
  explicit Node(NodeOptions options);  // throws std::runtime_error when LCM cannot start
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;
  ~Node();

  // Decodes each message and hands it to handler. Undecodable messages and messages from
  // another run are counted and dropped; an exception from the handler is logged, counted
  // and the message dropped, so that bad input never takes the process down.
  template <typename Msg>
  void Subscribe(const std::string& channel, std::function<void(const Msg&)> handler) {
    SubscribeTyped<Msg>(channel, std::move(handler), /*hold_for_tick=*/true);
  }

  // Like Subscribe, but each message is handled as it arrives, also in lockstep: for a
  // listener that publishes nothing from its handlers (the launcher's monitor), so that the
  // messages sent after the run's last tick are handled too.
  template <typename Msg>
  void SubscribeUnheld(const std::string& channel, std::function<void(const Msg&)> handler) {
    SubscribeTyped<Msg>(channel, std::move(handler), /*hold_for_tick=*/false);
  }

  // Like Subscribe, for a robot's own channel: a message whose `robot` field names another
  // robot is counted (wrong_robot) and dropped, so a robot obeys only orders meant for it.
  template <typename Msg>
  void SubscribeForRobot(const std::string& channel, const std::string& robot,
                         std::function<void(const Msg&)> handler) {
    Subscribe<Msg>(channel, [this, channel, robot, handler](const Msg& msg) {
      if (msg.robot != robot) {
        NoteWrongRobot(channel, msg.robot);
        return;
      }
      handler(msg);
    });
  }

  // Delivers every message on channels matching the regex undecoded, with its size, after
  // checking the run id that every mrslam message carries at the same offset and, on a
  // channel of the table (message_types.h), that it decodes as that channel's type. A drop
  // on a channel that also has a typed subscription is counted there only.
  void SubscribeRaw(
      const std::string& channel_regex,
      std::function<void(const std::string& channel, const void* data, int size)> handler);

  // Stamps the run id and publishes (unless fault injection drops it).
  template <typename Msg>
  void Publish(const std::string& channel, Msg* msg) {
    msg->run_id = options_.run_id;
    if (ShouldDrop(channel)) {
      NoteDropped(channel, msg->utime);
      return;
    }
    lcm_->publish(channel, msg);
    ++counters_.published;
  }

  // Called once per clock tick, after every message stamped <= tick.utime was handled.
  // Publish outputs inside it; in lockstep the ack goes out when it returns.
  void OnTick(std::function<void(const mrslam::clock_tick_t&)> handler) {
    tick_handler_ = std::move(handler);
  }

  // Handles messages until SIGINT/SIGTERM or RequestStop(). Returns the exit code (0).
  int Run();
  // Handles what is pending for at most timeout_ms; returns false once a stop was requested.
  bool SpinOnce(int timeout_ms);
  void RequestStop() { stop_requested_ = true; }

  void SendHello();
  void SendBye();
  // Lockstep: withholds this node's acknowledgements, from the current tick on, until
  // ReleaseAcks, so that the clock waits for whatever this node waits for (a restarted
  // participant to join). Safe from another thread; ReleaseAcks is not.
  void HoldAcks() { acks_held_ = true; }
  // Acknowledges the latest tick if it was held.
  void ReleaseAcks();
  bool acks_held() const { return acks_held_; }
  // Publishes the dropped-message counters as a fault_t (kind kMessageCountsFault) on FAULTS.
  void ReportCounters();

  int64_t utime() const { return last_tick_utime_; }
  int64_t run_id() const { return options_.run_id; }
  const std::string& name() const { return options_.name; }
  const NodeCounters& counters() const { return counters_; }
  const std::map<std::string, uint64_t>& dropped_by_channel() const { return dropped_by_channel_; }
  lcm::LCM& lcm() { return *lcm_; }

 private:
  template <typename Msg>
  void SubscribeTyped(const std::string& channel, std::function<void(const Msg&)> handler,
                      bool hold_for_tick) {
    AddSubscription(channel, [this, channel, handler, hold_for_tick](const void* data, int size) {
      Msg msg;
      if (msg.decode(data, 0, size) < 0) {
        NoteDecodeError(channel, size);
        return;
      }
      if (msg.run_id != options_.run_id) {
        NoteForeignRun(channel, msg.run_id);
        return;
      }
      ++counters_.received;
      auto call = [this, channel, handler, msg = std::move(msg)]() {
        try {
          handler(msg);
        } catch (const std::exception& e) {
          NoteHandlerError(channel, e.what());
        }
      };
      if (hold_for_tick) {
        Deliver(channel, std::move(call));
      } else {
        call();
      }
    });
  }
  struct Subscription {
    std::function<void(const void*, int)> deliver;
  };
  static void Dispatch(const lcm::ReceiveBuffer* buffer, const std::string& channel,
                       Subscription* subscription);
  void AddSubscription(const std::string& channel, std::function<void(const void*, int)> f);
  // In lockstep, messages that arrive between two ticks are held and handed out, sorted by
  // channel (arrival order within a channel), just before the next tick's handler: messages
  // of different senders interleave differently from run to run, and handlers must see them
  // in one order for a seed to give the same run every time.
  void Deliver(const std::string& channel, std::function<void()> call);
  void FlushPending();
  static void DispatchRaw(const lcm::ReceiveBuffer* buffer, const std::string& channel, Node* self);
  void HandleTick(const mrslam::clock_tick_t& tick);
  void SendAck(int64_t tick);
  void NoteDecodeError(const std::string& channel, int size);
  void NoteForeignRun(const std::string& channel, int64_t run_id);
  void NoteHandlerError(const std::string& channel, const std::string& what);
  void NoteWrongRobot(const std::string& channel, const std::string& robot);
  uint64_t ReceiveDropsTotal() const;
  bool ShouldDrop(const std::string& channel);
  void NoteDropped(const std::string& channel, int64_t utime);

  NodeOptions options_;
  std::unique_ptr<lcm::LCM> lcm_;
  std::vector<std::unique_ptr<Subscription>> subscriptions_;
  std::set<std::string> typed_channels_;
  std::function<void(const mrslam::clock_tick_t&)> tick_handler_;
  std::function<void(const std::string&, const void*, int)> raw_handler_;
  struct Pending {
    std::string channel;
    uint64_t sequence;
    std::function<void()> call;
  };
  std::vector<Pending> pending_;
  uint64_t pending_sequence_ = 0;
  NodeCounters counters_;
  int64_t last_tick_ = -1;
  int64_t last_tick_utime_ = 0;
  bool listed_by_sim_ = false;
  bool last_tick_lockstep_ = false;
  std::atomic<bool> acks_held_{false};
  double last_hello_wall_s_ = -1e9;
  double last_counts_report_wall_s_ = -1e9;
  // What the last report said; none yet: every node reports at least once, so that the
  // run's report lists every process, also those that dropped nothing.
  uint64_t reported_receive_drops_ = UINT64_MAX;
  bool stop_requested_ = false;
  bool said_bye_ = false;
  std::set<std::string> drop_channels_;
  std::mt19937_64 drop_rng_;
  std::map<std::string, uint64_t> dropped_by_channel_;
};

// Reads utime and run_id from an encoded mrslam message (they follow LCM's 8-byte
// fingerprint in every type). False when the buffer is too short.
bool PeekHeader(const void* data, int size, int64_t* utime, int64_t* run_id);

// True once SIGINT or SIGTERM arrived (handlers are installed by Node::Run or by this call).
bool StopSignalReceived();
void InstallStopSignalHandlers();

}  // namespace mrslam::lcmio

#endif  // MRSLAM_LCMIO_NODE_H_
