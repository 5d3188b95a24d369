#include "lcmio/node.h"

#include <catch2/catch.hpp>
#include <cstdlib>
#include <map>
#include <memory>
#include <mrslam/clock_ack_t.hpp>
#include <mrslam/clock_tick_t.hpp>
#include <mrslam/fault_t.hpp>
#include <mrslam/laser_scan_t.hpp>
#include <mrslam/nav_target_t.hpp>
#include <mrslam/participant_t.hpp>
#include <mrslam/robot_status_t.hpp>
#include <mrslam/velocity_cmd_t.hpp>

#include "common/errors.h"
#include "lcmio/channels.h"
#include "lcmio/message_counts.h"

namespace mrslam::lcmio {
namespace {

// memq:// is LCM's in-process provider: everything published on a Node is delivered back to
// its own subscriptions, which is all these tests need.
NodeOptions MemqOptions(bool lockstep = true) {
  NodeOptions options;
  options.name = "tester";
  options.lcm_url = "memq://";
  options.run_id = 42;
  options.lockstep = lockstep;
  return options;
}

void Drain(Node& node) {
  while (node.lcm().handleTimeout(0) > 0) {
  }
}

TEST_CASE("channels: robot channels are upper case") {
  CHECK(ScanChannel("Jade") == "JADE_SCAN");
  CHECK(GroundTruthChannel("mars_2") == "MARS_2_GROUND_TRUTH");
  CHECK(ResolveLcmUrl("udpm://x") == "udpm://x");
}

TEST_CASE("channels: the default LCM URL keeps traffic on this host (ttl=0)") {
  const char* saved = std::getenv("MRSLAM_LCM_URL");
  const std::string restore = saved != nullptr ? saved : "";
  const char* saved_lcm = std::getenv("LCM_DEFAULT_URL");
  const std::string restore_lcm = saved_lcm != nullptr ? saved_lcm : "";
  unsetenv("MRSLAM_LCM_URL");
  unsetenv("LCM_DEFAULT_URL");
  const std::string url = ResolveLcmUrl("");
  CHECK(url == kDefaultLcmUrl);
  CHECK(url.find("ttl=0") != std::string::npos);
  CHECK(url.find("ttl=1") == std::string::npos);
  // Asking for more is the user's choice, by flag or environment.
  CHECK(ResolveLcmUrl("udpm://239.255.76.67:7667?ttl=1") == "udpm://239.255.76.67:7667?ttl=1");
  // LCM's own variable is honoured, after mrslam's.
  setenv("LCM_DEFAULT_URL", "udpm://239.255.76.67:7100?ttl=0", 1);
  CHECK(ResolveLcmUrl("") == "udpm://239.255.76.67:7100?ttl=0");
  setenv("MRSLAM_LCM_URL", "udpm://239.255.76.67:7000?ttl=1", 1);
  CHECK(ResolveLcmUrl("") == "udpm://239.255.76.67:7000?ttl=1");
  CHECK(ResolveLcmUrl("udpm://x") == "udpm://x");
  if (saved_lcm != nullptr) {
    setenv("LCM_DEFAULT_URL", restore_lcm.c_str(), 1);
  } else {
    unsetenv("LCM_DEFAULT_URL");
  }
  if (saved != nullptr) {
    setenv("MRSLAM_LCM_URL", restore.c_str(), 1);
  } else {
    unsetenv("MRSLAM_LCM_URL");
  }
}

TEST_CASE("node: messages of another run are dropped and counted") {
  Node node(MemqOptions(false));
  std::vector<double> received;
  node.Subscribe<mrslam::velocity_cmd_t>(
      "JADE_CMD", [&](const mrslam::velocity_cmd_t& cmd) { received.push_back(cmd.linear); });
  mrslam::velocity_cmd_t cmd{};
  cmd.robot = "Jade";
  cmd.linear = 0.3;
  node.Publish("JADE_CMD", &cmd);  // stamped with run 42
  cmd.linear = 0.9;
  cmd.run_id = 7;
  node.lcm().publish("JADE_CMD", &cmd);  // raw publish keeps run 7
  Drain(node);
  REQUIRE(received.size() == 1);
  CHECK(received[0] == Approx(0.3));
  CHECK(node.counters().foreign_run == 1);
  CHECK(node.counters().received == 1);
}

TEST_CASE("node: truncated, foreign-type and garbage messages never reach handlers") {
  Node node(MemqOptions(false));
  int calls = 0;
  node.Subscribe<mrslam::velocity_cmd_t>("JADE_CMD",
                                         [&](const mrslam::velocity_cmd_t&) { ++calls; });
  mrslam::velocity_cmd_t cmd{};
  cmd.run_id = 42;
  cmd.robot = "Jade";
  std::vector<uint8_t> bytes(cmd.getEncodedSize());
  cmd.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  node.lcm().publish("JADE_CMD", bytes.data(), static_cast<unsigned>(bytes.size() / 2));
  const uint8_t garbage[] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  node.lcm().publish("JADE_CMD", garbage, sizeof garbage);
  mrslam::robot_status_t other_type{};
  other_type.run_id = 42;
  node.lcm().publish("JADE_CMD", &other_type);  // wrong fingerprint
  Drain(node);
  CHECK(calls == 0);
  CHECK(node.counters().decode_errors == 3);
}

TEST_CASE("node: hostile lengths in a message are decode errors, not exceptions") {
  Node node(MemqOptions(false));
  int calls = 0;
  node.Subscribe<mrslam::laser_scan_t>("JADE_SCAN", [&](const mrslam::laser_scan_t&) { ++calls; });
  mrslam::laser_scan_t scan{};
  scan.run_id = 42;
  scan.robot = "Jade";
  scan.num_ranges = 2;
  scan.ranges = {1.0f, 2.0f};
  std::vector<uint8_t> bytes(scan.getEncodedSize());
  scan.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  // After the 8-byte hash and two int64s comes the robot string's length: make it 0, then a
  // negative beam count, then a huge one (the count sits after the name and four floats).
  std::vector<uint8_t> zero_length = bytes;
  for (int i = 24; i < 28; ++i) zero_length[i] = 0;
  node.lcm().publish("JADE_SCAN", zero_length.data(), static_cast<unsigned>(zero_length.size()));
  const size_t count_at = 24 + 4 + 5 + 16;
  for (const uint8_t fill : {uint8_t{0xff}, uint8_t{0x7f}}) {
    std::vector<uint8_t> bad_count = bytes;
    bad_count[count_at] = fill;
    for (size_t i = count_at + 1; i < count_at + 4; ++i) bad_count[i] = 0xff;
    node.lcm().publish("JADE_SCAN", bad_count.data(), static_cast<unsigned>(bad_count.size()));
  }
  node.lcm().publish("JADE_SCAN", bytes.data(), static_cast<unsigned>(bytes.size()));
  Drain(node);
  CHECK(calls == 1);
  CHECK(node.counters().decode_errors == 3);
}

TEST_CASE("node: undecodable messages are counted per channel and reported on FAULTS") {
  Node node(MemqOptions(false));
  node.Subscribe<mrslam::velocity_cmd_t>("JADE_CMD", [](const mrslam::velocity_cmd_t&) {});
  node.Subscribe<mrslam::laser_scan_t>("JADE_SCAN", [](const mrslam::laser_scan_t&) {});
  std::vector<mrslam::fault_t> faults;
  node.Subscribe<mrslam::fault_t>(kFaultChannel,
                                  [&](const mrslam::fault_t& f) { faults.push_back(f); });
  const uint8_t garbage[] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  node.lcm().publish("JADE_CMD", garbage, sizeof garbage);
  node.lcm().publish("JADE_SCAN", garbage, sizeof garbage);
  node.lcm().publish("JADE_SCAN", garbage, 3);
  mrslam::velocity_cmd_t foreign{};
  foreign.run_id = 7;
  node.lcm().publish("JADE_CMD", &foreign);
  Drain(node);
  CHECK(node.counters().decode_errors == 3);
  CHECK(node.counters().decode_errors_by_channel.at("JADE_CMD") == 1);
  CHECK(node.counters().decode_errors_by_channel.at("JADE_SCAN") == 2);

  // Reports go out from SpinOnce when the counts changed; none once they stay the same.
  node.SpinOnce(0);
  Drain(node);
  REQUIRE(faults.size() == 1);
  CHECK(faults[0].run_id == 42);
  CHECK(faults[0].source == "tester");
  CHECK(faults[0].kind == kMessageCountsFault);
  const NodeCounters reported = CountsFromJson(faults[0].detail, "FAULTS");
  CHECK(reported.decode_errors == 3);
  CHECK(reported.foreign_run == 1);
  CHECK(reported.decode_errors_by_channel == node.counters().decode_errors_by_channel);
  node.SpinOnce(0);
  Drain(node);
  CHECK(faults.size() == 1);
  CHECK_THROWS_AS(CountsFromJson("{\"undecodable\": 1}", "FAULTS"), InputError);
  CHECK_THROWS_AS(CountsFromJson("not json", "FAULTS"), InputError);
}

TEST_CASE("node: a robot obeys commands and targets of its own run and its own name only") {
  Node node(MemqOptions(false));
  std::vector<double> commands;
  std::vector<int64_t> targets;
  node.SubscribeForRobot<mrslam::velocity_cmd_t>(
      CmdChannel("Jade"), "Jade",
      [&](const mrslam::velocity_cmd_t& cmd) { commands.push_back(cmd.linear); });
  node.SubscribeForRobot<mrslam::nav_target_t>(
      TargetChannel("Jade"), "Jade",
      [&](const mrslam::nav_target_t& t) { targets.push_back(t.target_id); });
  mrslam::velocity_cmd_t cmd{};
  cmd.robot = "Jade";
  cmd.linear = 0.1;
  node.Publish(CmdChannel("Jade"), &cmd);  // ours
  cmd.robot = "Luna";
  cmd.linear = 0.2;
  node.Publish(CmdChannel("Jade"), &cmd);  // our run, another robot
  cmd.robot = "Jade";
  cmd.linear = 0.3;
  cmd.run_id = 43;
  node.lcm().publish(CmdChannel("Jade"), &cmd);  // another run
  cmd.linear = 0.4;
  node.Publish(CmdChannel("Luna"), &cmd);  // another robot's channel: never subscribed
  mrslam::nav_target_t target{};
  target.robot = "Jade";
  target.target_id = 1;
  node.Publish(TargetChannel("Jade"), &target);
  target.robot = "jade";  // names are exact; only channels are upper-cased
  target.target_id = 2;
  node.Publish(TargetChannel("Jade"), &target);
  target.robot = "Jade";
  target.target_id = 3;
  target.run_id = 41;
  node.lcm().publish(TargetChannel("Jade"), &target);
  Drain(node);
  CHECK(commands == std::vector<double>{0.1});
  CHECK(targets == std::vector<int64_t>{1});
  CHECK(node.counters().wrong_robot == 2);
  CHECK(node.counters().foreign_run == 2);
}

TEST_CASE("node: raw subscriptions drop what does not decode as its channel's type") {
  Node node(MemqOptions(false));
  std::vector<std::string> delivered;
  node.SubscribeRaw(
      ".*", [&](const std::string& channel, const void*, int) { delivered.push_back(channel); });
  mrslam::velocity_cmd_t cmd{};
  cmd.robot = "Jade";
  node.Publish(CmdChannel("Jade"), &cmd);
  mrslam::robot_status_t status{};
  node.Publish(CmdChannel("Jade"), &status);  // the right run id, the wrong type
  node.Publish("SOMETHING_ELSE", &status);    // outside the table: only the header is checked
  Drain(node);
  CHECK(delivered == std::vector<std::string>{"JADE_CMD", "SOMETHING_ELSE"});
  CHECK(node.counters().decode_errors_by_channel.at("JADE_CMD") == 1);
  // SIM_CLOCK also has the node's own typed subscription: a bad tick is counted once.
  const uint8_t garbage[] = {1,  2,  3,  4,  5,  6,  7,  8,  9,  10, 11, 12, 13,
                             14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25};
  node.lcm().publish(kClockChannel, garbage, sizeof garbage);
  Drain(node);
  CHECK(node.counters().decode_errors_by_channel.at(kClockChannel) == 1);
  CHECK(node.counters().decode_errors == 2);
}

TEST_CASE("node: an exception in a handler is contained") {
  Node node(MemqOptions(false));
  node.Subscribe<mrslam::velocity_cmd_t>(
      "JADE_CMD", [](const mrslam::velocity_cmd_t&) { throw std::runtime_error("bad content"); });
  mrslam::velocity_cmd_t cmd{};
  node.Publish("JADE_CMD", &cmd);
  Drain(node);
  CHECK(node.counters().handler_errors == 1);
}

TEST_CASE("node: acknowledges each tick once it is listed, and re-acks repeated ticks") {
  Node node(MemqOptions(true));
  std::vector<int64_t> acks;
  std::vector<int> hellos;
  // In lockstep, what arrives between ticks is handed out at the next tick, so the node's
  // own acks show up one tick later here.
  node.Subscribe<mrslam::clock_ack_t>(kClockAckChannel, [&](const mrslam::clock_ack_t& ack) {
    CHECK(ack.participant == "tester");
    acks.push_back(ack.tick);
  });
  node.Subscribe<mrslam::participant_t>(
      kParticipantsChannel, [&](const mrslam::participant_t& p) { hellos.push_back(p.kind); });
  int handled = 0;
  node.OnTick([&](const mrslam::clock_tick_t&) { ++handled; });

  node.SendHello();
  auto publish_tick = [&](int64_t tick, bool listed) {
    mrslam::clock_tick_t msg{};
    msg.tick = tick;
    msg.utime = tick * 100000;
    msg.period_us = 100000;
    msg.lockstep = true;
    if (listed) msg.participants = {"other", "tester"};
    msg.num_participants = static_cast<int32_t>(msg.participants.size());
    node.Publish(kClockChannel, &msg);
    Drain(node);
  };
  publish_tick(0, false);  // the sim has not heard our hello yet: handle, but don't ack
  CHECK(handled == 1);
  REQUIRE(hellos.size() == 1);
  CHECK(hellos[0] == static_cast<int>(mrslam::participant_t::KIND_HELLO));
  publish_tick(1, true);
  CHECK(handled == 2);
  CHECK(acks.empty());
  CHECK(node.utime() == 100000);
  publish_tick(2, true);
  CHECK(acks == std::vector<int64_t>{1});
  publish_tick(2, true);  // our ack was lost: re-ack, don't redo the work
  CHECK(handled == 3);
  publish_tick(3, true);
  CHECK(handled == 4);
  CHECK(acks == std::vector<int64_t>{1, 2, 2});
  node.SendBye();
  publish_tick(4, true);
  REQUIRE(hellos.size() == 2);
  CHECK(hellos[1] == static_cast<int>(mrslam::participant_t::KIND_BYE));
}

TEST_CASE("node: in lockstep, messages between ticks arrive sorted by channel at the tick") {
  Node node(MemqOptions(true));
  std::vector<std::string> order;
  node.Subscribe<mrslam::velocity_cmd_t>("B_CMD", [&](const mrslam::velocity_cmd_t& c) {
    order.push_back("B" + std::to_string(static_cast<int>(c.linear)));
  });
  node.Subscribe<mrslam::velocity_cmd_t>("A_CMD", [&](const mrslam::velocity_cmd_t& c) {
    order.push_back("A" + std::to_string(static_cast<int>(c.linear)));
  });
  node.OnTick([&](const mrslam::clock_tick_t&) { order.push_back("tick"); });
  mrslam::velocity_cmd_t cmd{};
  for (const auto& [channel, value] : std::vector<std::pair<std::string, double>>{
           {"B_CMD", 1}, {"A_CMD", 2}, {"B_CMD", 3}, {"A_CMD", 4}}) {
    cmd.linear = value;
    node.Publish(channel, &cmd);
  }
  Drain(node);
  CHECK(order.empty());  // held until the tick
  mrslam::clock_tick_t tick{};
  tick.lockstep = true;
  node.Publish(kClockChannel, &tick);
  Drain(node);
  CHECK(order == std::vector<std::string>{"A2", "A4", "B1", "B3", "tick"});
}

// Publishes n commands on each channel and returns, per message, whether it arrived.
std::vector<bool> PublishAndSee(Node& node, const std::vector<std::string>& channels, int n,
                                std::map<std::string, int>* received) {
  std::vector<bool> arrived;
  for (int i = 0; i < n; ++i) {
    for (const auto& channel : channels) {
      const int before = (*received)[channel];
      mrslam::velocity_cmd_t cmd{};
      cmd.utime = i;
      node.Publish(channel, &cmd);
      Drain(node);
      arrived.push_back((*received)[channel] > before);
    }
  }
  return arrived;
}

TEST_CASE("node: drops are seeded by name, counted per channel, announced, and spare the rest") {
  auto run = [](const std::string& name, std::map<std::string, int>* received, int* faults,
                std::map<std::string, int>* announced) {
    NodeOptions options = MemqOptions(false);
    options.name = name;
    options.drop_rate = 0.3;
    options.drop_channels = {"A_CMD"};
    options.drop_seed = 5;
    auto node = std::make_unique<Node>(options);
    for (const std::string channel : {"A_CMD", "B_CMD"}) {
      node->Subscribe<mrslam::velocity_cmd_t>(
          channel, [received, channel](const mrslam::velocity_cmd_t&) { ++(*received)[channel]; });
    }
    node->Subscribe<mrslam::fault_t>(kFaultChannel, [faults, announced](const mrslam::fault_t& f) {
      CHECK(f.kind == "message_dropped");
      ++*faults;
      ++(*announced)[f.subject];
    });
    const auto arrived = PublishAndSee(*node, {"A_CMD", "B_CMD"}, 500, received);
    CHECK(node->counters().dropped == static_cast<uint64_t>(500 - (*received)["A_CMD"]));
    CHECK(node->dropped_by_channel().at("A_CMD") == node->counters().dropped);
    CHECK(node->dropped_by_channel().count("B_CMD") == 0);
    return arrived;
  };
  std::map<std::string, int> r1, r2, r3, a1, a2, a3;
  int f1 = 0, f2 = 0, f3 = 0;
  const auto first = run("slam_Jade", &r1, &f1, &a1);
  const auto again = run("slam_Jade", &r2, &f2, &a2);
  const auto other = run("slam_Luna", &r3, &f3, &a3);
  CHECK(r1["B_CMD"] == 500);  // not a drop channel
  // About 30 % of A_CMD is lost (binomial, 500 draws: 4 sigma either side).
  CHECK(500 - r1["A_CMD"] > 110);
  CHECK(500 - r1["A_CMD"] < 190);
  CHECK(f1 == 500 - r1["A_CMD"]);  // every drop is announced on FAULTS, naming its channel
  CHECK(a1["A_CMD"] == f1);
  CHECK(first == again);  // same seed and name: the same messages are lost
  CHECK(first != other);  // another participant has a stream of its own
}

TEST_CASE("node: lockstep survives lost acknowledgements: repeated ticks are re-acked") {
  NodeOptions options = MemqOptions(true);
  // The scenario parser never lets a run drop acks; here they are, to show the protocol
  // cannot deadlock on loss: the clock repeats a tick until it is acknowledged.
  options.drop_rate = 0.5;
  options.drop_channels = {kClockAckChannel};
  options.drop_seed = 3;
  Node node(options);
  int64_t acked = -1;
  // Raw, so that acks are seen at once instead of being held for the next tick.
  node.SubscribeRaw(kClockAckChannel, [&](const std::string&, const void* data, int size) {
    mrslam::clock_ack_t ack;
    REQUIRE(ack.decode(data, 0, size) >= 0);
    acked = std::max(acked, ack.tick);
  });
  int handled = 0;
  node.OnTick([&](const mrslam::clock_tick_t&) { ++handled; });
  int resent = 0;
  constexpr int kTicks = 40;
  for (int64_t tick = 0; tick < kTicks; ++tick) {
    // What the sim does (sim/app/sim_main.cc AwaitAcks): publish, and again while unacked.
    for (int attempt = 0; acked < tick; ++attempt) {
      REQUIRE(attempt < 64);  // 0.5^64: a deadlock, not bad luck
      mrslam::clock_tick_t msg{};
      msg.tick = tick;
      msg.utime = tick * 100000;
      msg.lockstep = true;
      msg.participants = {"tester"};
      msg.num_participants = 1;
      node.Publish(kClockChannel, &msg);
      Drain(node);
      resent += attempt > 0;
    }
  }
  CHECK(handled == kTicks);  // a repeated tick is acknowledged again, never handled twice
  CHECK(resent > 0);
  CHECK(node.counters().dropped >= static_cast<uint64_t>(resent));
}

}  // namespace
}  // namespace mrslam::lcmio
