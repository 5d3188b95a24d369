#include "lcmio/node.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <mrslam/clock_ack_t.hpp>
#include <mrslam/fault_t.hpp>
#include <mrslam/participant_t.hpp>
#include <stdexcept>

#include "common/wall_clock.h"
#include "lcmio/channels.h"
#include "lcmio/message_counts.h"
#include "lcmio/message_types.h"

namespace mrslam::lcmio {
namespace {

volatile std::sig_atomic_t g_stop_signal = 0;

void OnStopSignal(int) { g_stop_signal = 1; }

constexpr int kQueueCapacity = 100000;

// FNV-1a of the name mixed into the seed: std::hash may differ between builds, and every
// participant needs its own stream of drops.
uint64_t DropSeed(uint64_t seed, const std::string& name) {
  uint64_t h = 1469598103934665603ull ^ seed;
  for (const char c : name) h = (h ^ static_cast<uint8_t>(c)) * 1099511628211ull;
  return h;
}

// Logs the first few drops per kind, then every 1000th, so a flood can't fill the log.
bool ShouldLog(uint64_t count) { return count <= 5 || count % 1000 == 0; }

}  // namespace

bool PeekHeader(const void* data, int size, int64_t* utime, int64_t* run_id) {
  if (size < 24) return false;
  const auto* bytes = static_cast<const uint8_t*>(data);
  auto read64 = [bytes](int offset) {
    uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v = (v << 8) | bytes[offset + i];
    return static_cast<int64_t>(v);
  };
  *utime = read64(8);
  *run_id = read64(16);
  return true;
}

bool StopSignalReceived() { return g_stop_signal != 0; }

void InstallStopSignalHandlers() {
  struct sigaction action {};
  action.sa_handler = OnStopSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

void AddNodeOptions(CLI::App& app, NodeOptions* options) {
  app.add_option("--lcm-url", options->lcm_url,
                 "LCM URL (default: $MRSLAM_LCM_URL, else $LCM_DEFAULT_URL, else "
                 "udpm://239.255.76.67:7667?ttl=0)");
  app.add_option("--run-id", options->run_id, "Run id; messages of other runs are ignored");
  app.add_flag("!--no-lockstep", options->lockstep, "Don't take part in the lockstep clock");
  app.add_option("--drop-rate", options->drop_rate,
                 "Fault injection: drop this share of the messages on --drop-channels")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--drop-channels", options->drop_channels, "Channels --drop-rate applies to")
      ->delimiter(',');
  app.add_option("--drop-seed", options->drop_seed, "Seed of the drops (with the node's name)");
}

Node::Node(NodeOptions options) : options_(std::move(options)) {
  options_.lcm_url = ResolveLcmUrl(options_.lcm_url);
  lcm_ = std::make_unique<lcm::LCM>(options_.lcm_url);
  if (!lcm_->good()) {
    throw std::runtime_error("cannot open LCM at " + options_.lcm_url +
                             " (is multicast routed? see README)");
  }
  // The clock is never held back: it is what releases the held messages.
  AddSubscription(kClockChannel, [this](const void* data, int size) {
    mrslam::clock_tick_t tick;
    if (tick.decode(data, 0, size) < 0) {
      NoteDecodeError(kClockChannel, size);
      return;
    }
    if (tick.run_id != options_.run_id) {
      NoteForeignRun(kClockChannel, tick.run_id);
      return;
    }
    ++counters_.received;
    HandleTick(tick);
  });
  drop_channels_.insert(options_.drop_channels.begin(), options_.drop_channels.end());
  drop_rng_.seed(DropSeed(options_.drop_seed, options_.name));
}

Node::~Node() {
  if (options_.lockstep && !said_bye_) {
    SendBye();
  } else if (ReceiveDropsTotal() != reported_receive_drops_) {
    ReportCounters();
  }
}

void Node::Dispatch(const lcm::ReceiveBuffer* buffer, const std::string&,
                    Subscription* subscription) {
  subscription->deliver(buffer->data, static_cast<int>(buffer->data_size));
}

void Node::AddSubscription(const std::string& channel, std::function<void(const void*, int)> f) {
  typed_channels_.insert(channel);
  subscriptions_.push_back(std::make_unique<Subscription>(Subscription{std::move(f)}));
  lcm::Subscription* sub =
      lcm_->subscribeFunction(channel, &Node::Dispatch, subscriptions_.back().get());
  // LCM drops messages beyond a subscription's queue (30 by default) when the handler falls
  // behind a burst; one tick's burst can be longer than that.
  sub->setQueueCapacity(kQueueCapacity);
}

void Node::SubscribeRaw(
    const std::string& channel_regex,
    std::function<void(const std::string& channel, const void* data, int size)> handler) {
  raw_handler_ = std::move(handler);
  lcm_->subscribeFunction(channel_regex, &Node::DispatchRaw, this)
      ->setQueueCapacity(kQueueCapacity);
}

void Node::DispatchRaw(const lcm::ReceiveBuffer* buffer, const std::string& channel, Node* self) {
  if (channel == "LCM_SELF_TEST") return;  // LCM's own start-up probe
  int64_t utime = 0, run_id = 0;
  const int size = static_cast<int>(buffer->data_size);
  const bool counted_elsewhere = self->typed_channels_.count(channel) > 0;
  const MessageType* type = ChannelType(channel);
  if (!PeekHeader(buffer->data, size, &utime, &run_id) ||
      (type != nullptr && !type->decodes(buffer->data, size))) {
    if (!counted_elsewhere) self->NoteDecodeError(channel, size);
    return;
  }
  if (run_id != self->options_.run_id) {
    if (!counted_elsewhere) self->NoteForeignRun(channel, run_id);
    return;
  }
  self->raw_handler_(channel, buffer->data, size);
}

void Node::NoteDecodeError(const std::string& channel, int size) {
  ++counters_.decode_errors;
  const uint64_t on_channel = ++counters_.decode_errors_by_channel[channel];
  if (ShouldLog(on_channel)) {
    std::cerr << options_.name << ": dropped undecodable message on " << channel << " (" << size
              << " bytes; " << on_channel << " on this channel, " << counters_.decode_errors
              << " in all)\n";
  }
}

void Node::NoteForeignRun(const std::string& channel, int64_t run_id) {
  ++counters_.foreign_run;
  if (ShouldLog(counters_.foreign_run)) {
    std::cerr << options_.name << ": ignored message of run " << run_id << " on " << channel
              << " (this run is " << options_.run_id << "; " << counters_.foreign_run
              << " so far)\n";
  }
}

void Node::NoteHandlerError(const std::string& channel, const std::string& what) {
  ++counters_.handler_errors;
  if (ShouldLog(counters_.handler_errors)) {
    std::cerr << options_.name << ": dropped bad message on " << channel << ": " << what << "\n";
  }
}

void Node::NoteWrongRobot(const std::string& channel, const std::string& robot) {
  ++counters_.wrong_robot;
  if (ShouldLog(counters_.wrong_robot)) {
    std::cerr << options_.name << ": ignored message for robot '" << robot << "' on " << channel
              << " (" << counters_.wrong_robot << " so far)\n";
  }
}

uint64_t Node::ReceiveDropsTotal() const {
  return counters_.decode_errors + counters_.foreign_run + counters_.handler_errors +
         counters_.wrong_robot;
}

void Node::ReportCounters() {
  mrslam::fault_t report{};
  report.utime = last_tick_utime_;
  report.source = options_.name;
  report.kind = kMessageCountsFault;
  report.detail = CountsToJson(counters_);
  reported_receive_drops_ = ReceiveDropsTotal();
  last_counts_report_wall_s_ = WallSeconds();
  Publish(kFaultChannel, &report);
}

void Node::SendHello() {
  mrslam::participant_t hello{};
  hello.utime = last_tick_utime_;
  hello.participant = options_.name;
  hello.kind = mrslam::participant_t::KIND_HELLO;
  hello.pid = static_cast<int32_t>(getpid());
  Publish(kParticipantsChannel, &hello);
  last_hello_wall_s_ = WallSeconds();
}

void Node::SendBye() {
  // The last word on the messages this node refused, before it leaves.
  if (ReceiveDropsTotal() != reported_receive_drops_) ReportCounters();
  mrslam::participant_t bye{};
  bye.utime = last_tick_utime_;
  bye.participant = options_.name;
  bye.kind = mrslam::participant_t::KIND_BYE;
  bye.pid = static_cast<int32_t>(getpid());
  Publish(kParticipantsChannel, &bye);
  said_bye_ = true;
}

void Node::SendAck(int64_t tick) {
  mrslam::clock_ack_t ack{};
  ack.utime = last_tick_utime_;
  ack.participant = options_.name;
  ack.tick = tick;
  Publish(kClockAckChannel, &ack);
}

void Node::Deliver(const std::string& channel, std::function<void()> call) {
  if (!options_.lockstep) {
    call();
    return;
  }
  pending_.push_back({channel, pending_sequence_++, std::move(call)});
}

void Node::FlushPending() {
  std::vector<Pending> batch;
  batch.swap(pending_);
  std::stable_sort(batch.begin(), batch.end(),
                   [](const Pending& a, const Pending& b) { return a.channel < b.channel; });
  for (auto& p : batch) p.call();
}

void Node::HandleTick(const mrslam::clock_tick_t& tick) {
  if (tick.lockstep && options_.lockstep) {
    listed_by_sim_ = std::find(tick.participants.begin(), tick.participants.end(), options_.name) !=
                     tick.participants.end();
  }
  last_tick_lockstep_ = tick.lockstep && options_.lockstep;
  if (tick.tick <= last_tick_) {
    // A repeated tick means our ack was lost: acknowledge again, but don't redo the work.
    if (last_tick_lockstep_ && listed_by_sim_ && !acks_held_) SendAck(last_tick_);
    return;
  }
  last_tick_ = tick.tick;
  last_tick_utime_ = tick.utime;
  ++counters_.ticks;
  FlushPending();
  if (tick_handler_) {
    try {
      tick_handler_(tick);
    } catch (const std::exception& e) {
      NoteHandlerError(kClockChannel, e.what());
    }
  }
  if (last_tick_lockstep_ && listed_by_sim_ && !acks_held_) SendAck(tick.tick);
}

void Node::ReleaseAcks() {
  if (!acks_held_.exchange(false)) return;
  if (last_tick_lockstep_ && listed_by_sim_ && last_tick_ >= 0) SendAck(last_tick_);
}

bool Node::SpinOnce(int timeout_ms) {
  if (StopSignalReceived()) stop_requested_ = true;
  if (stop_requested_) return false;
  if (options_.lockstep && !listed_by_sim_ &&
      WallSeconds() - last_hello_wall_s_ >= options_.hello_period_s) {
    SendHello();
  }
  if (ReceiveDropsTotal() != reported_receive_drops_ &&
      WallSeconds() - last_counts_report_wall_s_ >= options_.counts_report_period_s) {
    ReportCounters();
  }
  const int status = lcm_->handleTimeout(timeout_ms);
  if (StopSignalReceived()) stop_requested_ = true;
  if (status < 0 && !stop_requested_) {
    std::cerr << options_.name << ": LCM receive failed; retrying\n";
    usleep(10000);
  }
  if (StopSignalReceived()) stop_requested_ = true;
  return !stop_requested_;
}

int Node::Run() {
  InstallStopSignalHandlers();
  if (options_.lockstep) SendHello();
  while (SpinOnce(100)) {
  }
  if (options_.lockstep) SendBye();
  return 0;
}

// Fault injection, sender side: see NodeOptions::drop_rate.
bool Node::ShouldDrop(const std::string& channel) {
  if (options_.drop_rate <= 0.0 || drop_channels_.count(channel) == 0) return false;
  // 53 random bits as a double in [0, 1): the same on every platform, unlike the
  // distributions of <random>.
  return static_cast<double>(drop_rng_() >> 11) * 0x1.0p-53 < options_.drop_rate;
}

void Node::NoteDropped(const std::string& channel, int64_t utime) {
  ++counters_.dropped;
  const uint64_t n = ++dropped_by_channel_[channel];
  // One announcement per drop, so that the launcher's count survives this process being
  // killed; FAULTS itself is never dropped.
  mrslam::fault_t fault{};
  fault.utime = utime;
  fault.run_id = options_.run_id;
  fault.source = options_.name;
  fault.kind = "message_dropped";
  fault.subject = channel;
  fault.detail = std::to_string(n);
  lcm_->publish(kFaultChannel, &fault);
  ++counters_.published;
}

}  // namespace mrslam::lcmio
