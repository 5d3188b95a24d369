#include "sim/app/clock_server.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <mrslam/clock_ack_t.hpp>
#include <mrslam/clock_tick_t.hpp>
#include <mrslam/participant_t.hpp>

#include "common/wall_clock.h"
#include "lcmio/channels.h"

namespace mrslam::sim {
namespace {

bool Contains(const std::vector<std::string>& list, const std::string& item) {
  return std::find(list.begin(), list.end(), item) != list.end();
}

}  // namespace

ClockServer::ClockServer(const ClockServerOptions& options, lcmio::Node* node)
    : options_(options), node_(node), barrier_({options.participant_timeout_s}) {
  node_->Subscribe<mrslam::participant_t>(lcmio::kParticipantsChannel,
                                          [this](const mrslam::participant_t& p) {
                                            if (p.kind == mrslam::participant_t::KIND_HELLO)
                                              OnParticipant(p.participant, true);
                                            if (p.kind == mrslam::participant_t::KIND_BYE)
                                              OnParticipant(p.participant, false);
                                          });
  node_->Subscribe<mrslam::clock_ack_t>(lcmio::kClockAckChannel,
                                        [this](const mrslam::clock_ack_t& ack) {
                                          const double now = WallSeconds();
                                          barrier_.Ack(ack.participant, ack.tick, now);
                                          timing_.Ack(ack.participant, ack.tick, now);
                                        });
}

void ClockServer::OnParticipant(const std::string& name, bool hello) {
  if (hello) {
    if (barrier_.Hello(name, WallSeconds())) {
      std::cerr << options_.owner << ": participant " << name << " joined\n";
    }
    return;
  }
  const bool known = Contains(barrier_.Participants(), name) || Contains(options_.expect, name);
  barrier_.Bye(name);
  // An expected participant that left (or whose process died) is not waited for.
  options_.expect.erase(std::remove(options_.expect.begin(), options_.expect.end(), name),
                        options_.expect.end());
  if (known) std::cerr << options_.owner << ": participant " << name << " left\n";
}

bool ClockServer::WaitForExpected() {
  const double deadline = WallSeconds() + options_.startup_timeout_s;
  while (WallSeconds() < deadline) {
    const auto present = barrier_.Participants();
    const bool all = std::all_of(options_.expect.begin(), options_.expect.end(),
                                 [&](const std::string& name) { return Contains(present, name); });
    if (all) return true;
    if (!node_->SpinOnce(50)) return false;
  }
  std::cerr << options_.owner << ": not every expected participant said hello within "
            << options_.startup_timeout_s << " s; starting with those present\n";
  return true;
}

bool ClockServer::CompleteTick(int64_t tick, int64_t utime) {
  if (options_.realtime_factor <= 0.0) return AwaitAcks(tick, utime);
  return PaceToWallClock(tick, utime);
}

void ClockServer::PublishTick(int64_t tick, int64_t utime, bool lockstep) {
  mrslam::clock_tick_t msg{};
  msg.utime = utime;
  msg.tick = tick;
  msg.period_us = options_.period_us;
  msg.lockstep = lockstep;
  msg.participants = barrier_.Participants();
  msg.num_participants = static_cast<int32_t>(msg.participants.size());
  node_->Publish(lcmio::kClockChannel, &msg);
}

// Publishes the tick and waits until every participant has acknowledged it. The tick is
// published again every resend period, so a lost tick or ack only costs time.
bool ClockServer::AwaitAcks(int64_t tick, int64_t utime) {
  constexpr double kResendPeriodS = 0.25;
  const double opened = WallSeconds();
  barrier_.OpenTick(tick, opened);
  timing_.Open(tick, opened);
  PublishTick(tick, utime, true);
  double last_sent = WallSeconds();
  while (!barrier_.Ready()) {
    if (!node_->SpinOnce(5)) return false;
    const double now = WallSeconds();
    for (const auto& name : barrier_.DropSilent(now)) {
      std::cerr << options_.owner << ": participant " << name << " silent for more than "
                << options_.participant_timeout_s << " s at t=" << utime * 1e-6
                << " s; dropped from the lockstep clock\n";
      dropped_.push_back(name);
    }
    if (!barrier_.Ready() && now - last_sent > kResendPeriodS) {
      PublishTick(tick, utime, true);
      ++resent_ticks_;
      last_sent = now;
    }
  }
  timing_.Close(WallSeconds());
  return true;
}

bool ClockServer::PaceToWallClock(int64_t tick, int64_t utime) {
  if (wall_start_ < 0.0) wall_start_ = WallSeconds() - utime * 1e-6 / options_.realtime_factor;
  PublishTick(tick, utime, false);
  const double due = wall_start_ + utime * 1e-6 / options_.realtime_factor;
  while (WallSeconds() < due) {
    if (!node_->SpinOnce(std::max(1, static_cast<int>((due - WallSeconds()) * 1000)))) {
      return false;
    }
  }
  while (node_->lcm().handleTimeout(0) > 0) {
  }
  return true;
}

}  // namespace mrslam::sim
