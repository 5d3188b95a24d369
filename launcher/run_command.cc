#include "launcher/run_command.h"

#include <netinet/in.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <mrslam/clock_tick_t.hpp>
#include <mutex>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <thread>

#include "common/errors.h"
#include "common/wall_clock.h"
#include "datasets/log_team.h"
#include "launcher/fault_schedule.h"
#include "launcher/process_group.h"
#include "launcher/process_sections.h"
#include "launcher/report_writer.h"
#include "launcher/run_monitor.h"
#include "lcmio/channels.h"
#include "lcmio/node.h"
#include "sim/scenario/scenario.h"

namespace mrslam::launcher {
namespace {

// A process that could not be started, or a simulator that crashed.
constexpr int kExitFailedToStart = 3;
// A file of the run's output folder that could not be written.
constexpr int kExitOutputNotWritten = 4;

namespace fs = std::filesystem;

// A UDP port nobody on this host has bound, so that the run's multicast group is its own.
int PickFreePort(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> port_dist(20000, 59999);
  for (int attempt = 0; attempt < 200; ++attempt) {
    const int port = port_dist(rng);
    const int fd = socket(AF_INET, SOCK_DGRAM, 0);
    if (fd < 0) continue;
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_ANY);
    addr.sin_port = htons(static_cast<uint16_t>(port));
    const bool free = bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0;
    close(fd);
    if (free) return port;
  }
  throw std::runtime_error("no free UDP port found for the run's LCM URL");
}

bool HasBinary(const std::string& bin_dir, const std::string& name) {
  return access((bin_dir + "/" + name).c_str(), X_OK) == 0;
}

bool Contains(const std::vector<std::string>& list, const std::string& item) {
  return std::find(list.begin(), list.end(), item) != list.end();
}

bool Without(const RunArgs& args, const std::string& component) {
  return Contains(args.without, component);
}

// Whether this host starts the component (for slam and nav: of that robot), or another host
// of the same run does.
bool StartsHere(const RunArgs& args, const std::string& component, const std::string& robot = "") {
  if (!args.only.empty() && !Contains(args.only, component)) return false;
  return robot.empty() || args.robots.empty() || Contains(args.robots, robot);
}

// This host's share of a run whose sim (and monitor) run elsewhere: start the processes, keep
// them until the run's clock falls silent, a signal, or until they have all ended.
int RunShare(const RunArgs& args, const std::vector<ProcessSpec>& specs, const std::string& lcm_url,
             int64_t run_id, const std::string& out_dir) {
  lcmio::NodeOptions node_options;
  node_options.name = "launcher_share";
  node_options.lcm_url = lcm_url;
  node_options.run_id = run_id;
  node_options.lockstep = false;  // watches the clock, takes no part in it
  std::unique_ptr<lcmio::Node> node;
  try {
    node = std::make_unique<lcmio::Node>(node_options);
  } catch (const std::exception& e) {
    std::cerr << "mrslam run: " << e.what() << "\n";
    return kExitFailedToStart;
  }
  double last_tick_wall = -1.0;
  node->Subscribe<mrslam::clock_tick_t>(
      lcmio::kClockChannel, [&](const mrslam::clock_tick_t&) { last_tick_wall = WallSeconds(); });
  lcmio::InstallStopSignalHandlers();
  ProcessGroupOptions group_options;
  group_options.log_dir = (fs::path(out_dir) / "logs").string();
  group_options.echo = !args.quiet;
  ProcessGroup group(group_options);
  try {
    for (const auto& spec : specs) group.Start(spec);
  } catch (const std::exception& e) {
    std::cerr << "mrslam run: " << e.what() << "\n";
    return kExitFailedToStart;
  }
  bool failed = false, interrupted = false;
  size_t ended = 0;
  while (ended < specs.size()) {
    for (const auto& [name, code] : group.Reap()) {
      std::cerr << "mrslam run: " << name << " exited with code " << code << "\n";
      failed = failed || code != 0;
      ++ended;
    }
    if (!node->SpinOnce(50) || lcmio::StopSignalReceived()) {
      interrupted = true;
      break;
    }
    if (last_tick_wall >= 0 && WallSeconds() - last_tick_wall > args.clock_silence_s) {
      std::cout << "mrslam run: the run's clock has been silent for " << args.clock_silence_s
                << " s; the run is over\n";
      break;
    }
  }
  group.StopAll();
  if (interrupted) return 130;
  return failed ? 1 : 0;
}

}  // namespace

void AddRunOptions(CLI::App* command, RunArgs* args) {
  command->add_option("scenario", args->scenario_path, "Scenario YAML file")->required();
  command->add_option("--out", args->out_dir, "Output folder (default runs/<scenario name>)");
  command->add_option("--seed", args->seed, "Override the scenario's seed");
  command->add_option("--time-limit", args->time_limit, "Override the time limit (sim s)");
  command
      ->add_option("--realtime", args->realtime,
                   "Pace to the wall clock (factor, default 1) instead of lockstep")
      ->expected(0, 1)
      ->default_str("1");
  command->add_option("--lcm-url", args->lcm_url,
                      "LCM URL for the run (default: a free port on 239.255.76.67, ttl=0)");
  command->add_option("--run-id", args->run_id,
                      "Run id stamped on every message (default: random); another run on the "
                      "same URL must have another id");
  command
      ->add_option("--controller", args->controller,
                   "Who drives: explore (nav + decide), wander (random walk in the sim), none, "
                   "or auto (explore when built, else wander)")
      ->check(CLI::IsMember({"auto", "explore", "wander", "none"}));
  command
      ->add_option("--without", args->without, "Leave out components: slam,merge,nav,decide,render")
      ->delimiter(',');
  command->add_option("--snapshots", args->snapshot_every_s,
                      "Rendered snapshot every this many simulated seconds");
  command->add_flag("--video", args->video, "Also render an animation of the run");
  command->add_option("--policy", args->policy, "Decision policy: paper, nearest or utility")
      ->check(CLI::IsMember({"paper", "nearest", "utility"}));
  command->add_flag("--quiet", args->quiet, "Don't echo the processes' output");
  command->add_flag("--json", args->json,
                    "Print the summary as one JSON object on stdout (implies --quiet; the "
                    "run's header goes to stderr)");
  command->add_option("--log", args->log_path,
                      "Record every channel into this LCM event log (see mrslam replay)");
  command
      ->add_option("--only", args->only,
                   "Start only these here: sim,slam,nav,merge,decide,render; the others are "
                   "started on other hosts (without sim: join the run given by --lcm-url and "
                   "--run-id)")
      ->delimiter(',')
      ->check(CLI::IsMember({"sim", "slam", "nav", "merge", "decide", "render"}));
  command->add_option("--robots", args->robots, "Start slam and nav only for these robots here")
      ->delimiter(',');
  command
      ->add_option("--clock-silence", args->clock_silence_s,
                   "Without sim in --only: seconds of a silent clock that end the run here")
      ->default_val(args->clock_silence_s)
      ->check(CLI::PositiveNumber);
}

namespace {

// Everything a run is started with, decided before any process starts.
struct RunPlan {
  sim::Scenario scenario;
  uint64_t seed = 0;
  double time_limit = 0.0;
  std::string out_dir;
  int64_t run_id = 0;
  std::string lcm_url;
  std::string controller;
  std::vector<std::string> robots;
  fs::path scenario_abs;
  std::string summary_path;
  bool lockstep = true;
};

// The run's processes: those started here, and the participants the sim waits for.
struct RunProcesses {
  std::vector<ProcessSpec> specs;
  std::vector<std::string> expect;
  std::vector<std::string> sim_argv;
  std::vector<std::string> common_flags;  // every process's, the sim's too: URL, run id, drops
};

// How the run's processes ended, as the report gives it.
struct RunOutcome {
  int sim_exit = -1;
  bool interrupted = false;
  double wall_time = 0.0;
  double sim_cpu_s = 0.0;
  double launcher_cpu_s = 0.0;  // its own threads: the monitor, the pump, the supervisor
  nlohmann::json ended_early = nlohmann::json::array();
  nlohmann::json processes = nlohmann::json::array();
};

double OwnCpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const auto seconds = [](const timeval& t) { return t.tv_sec + t.tv_usec * 1e-6; };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

std::string JoinComma(const std::vector<std::string>& items) {
  std::string joined;
  for (const auto& item : items) joined += (joined.empty() ? "" : ",") + item;
  return joined;
}

// Validates the scenario here too, so that bad input exits 2 before anything starts.
int LoadRunScenario(const RunArgs& args, sim::Scenario* scenario) {
  try {
    // With log robots, their start poses and (without a floor plan) the reference map too.
    *scenario = datasets::LoadScenarioWithLogs(args.scenario_path);
    CheckProcessSections(*scenario);
  } catch (const InputError& e) {
    std::cerr << "mrslam run: " << e.what() << "\n";
    return kExitBadInput;
  }
  for (const auto& robot : args.robots) {
    const bool known = std::any_of(scenario->robots.begin(), scenario->robots.end(),
                                   [&](const auto& r) { return r.name == robot; });
    if (!known) {
      std::cerr << "mrslam run: --robots: " << robot << " is not a robot of " << args.scenario_path
                << "\n";
      return kExitBadInput;
    }
  }
  if (!StartsHere(args, "sim") &&
      (!args.run_id.has_value() ||
       (args.lcm_url.empty() && std::getenv("MRSLAM_LCM_URL") == nullptr &&
        std::getenv("LCM_DEFAULT_URL") == nullptr))) {
    std::cerr << "mrslam run: --only without sim joins a run started elsewhere: give that "
                 "run's --lcm-url and --run-id\n";
    return kExitBadInput;
  }
  return 0;
}

// The run's own LCM URL: --lcm-url, else MRSLAM_LCM_URL, else LCM_DEFAULT_URL (LCM's own
// variable), else a free port of this host.
std::string ChooseLcmUrl(const RunArgs& args, std::mt19937_64& rng) {
  if (!args.lcm_url.empty()) return args.lcm_url;
  for (const char* variable : {"MRSLAM_LCM_URL", "LCM_DEFAULT_URL"}) {
    const char* env = std::getenv(variable);
    if (env != nullptr && env[0] != '\0') return env;
  }
  return "udpm://239.255.76.67:" + std::to_string(PickFreePort(rng)) + "?ttl=0";
}

// Resolves --controller auto; returns false when the chosen controller is not built.
bool ChooseController(const RunArgs& args, const std::string& bin_dir, std::string* controller) {
  *controller = args.controller;
  const bool can_explore = HasBinary(bin_dir, "mrslam-nav") && HasBinary(bin_dir, "mrslam-decide");
  if (*controller == "auto") {
    *controller = can_explore ? "explore" : "wander";
    // Said even with --quiet: a wandering team never finishes, which would otherwise look
    // like a stalled exploration.
    if (!can_explore) {
      std::cerr << "mrslam run: mrslam-nav or mrslam-decide is not in " << bin_dir
                << "; the robots wander instead of exploring\n";
    }
  }
  if (*controller == "explore" && !can_explore) {
    std::cerr << "mrslam run: --controller explore needs mrslam-nav and mrslam-decide, which "
                 "are not built\n";
    return false;
  }
  return true;
}

int PlanRun(const RunArgs& args, const std::string& bin_dir, RunPlan* plan) {
  if (const int code = LoadRunScenario(args, &plan->scenario); code != 0) return code;
  const sim::Scenario& scenario = plan->scenario;
  plan->seed = args.seed.value_or(scenario.seed);
  plan->time_limit = args.time_limit.value_or(scenario.time_limit);
  plan->out_dir = args.out_dir.empty() ? "runs/" + scenario.name : args.out_dir;
  std::error_code ec;
  // A checkpoint left by an earlier run into this folder is not this run's state.
  fs::remove_all(fs::path(plan->out_dir) / "state", ec);
  fs::create_directories(fs::path(plan->out_dir) / "logs", ec);
  if (ec) {
    std::cerr << "mrslam run: cannot create output folder " << plan->out_dir << ": " << ec.message()
              << "\n";
    return kExitBadInput;
  }
  std::random_device entropy;
  std::mt19937_64 rng((static_cast<uint64_t>(entropy()) << 32) ^ entropy() ^ getpid());
  const int64_t random_id = static_cast<int64_t>(rng() >> 1);
  plan->run_id = args.run_id.value_or(random_id);
  plan->lcm_url = ChooseLcmUrl(args, rng);
  if (scenario.log_robots()) {
    plan->controller = "log";  // the logs drive: no nav, no decide
  } else if (!ChooseController(args, bin_dir, &plan->controller)) {
    return kExitBadInput;
  }
  for (const auto& r : scenario.robots) plan->robots.push_back(r.name);
  plan->scenario_abs = fs::absolute(args.scenario_path);
  plan->summary_path = (fs::path(plan->out_dir) / "logs" / "sim_summary.json").string();
  plan->lockstep = !args.realtime.has_value();
  return 0;
}

// Sender-side message loss (faults.drop_rate): every process gets the same flags and drops
// only what it publishes itself on those channels.
std::vector<std::string> DropFlags(const RunPlan& plan) {
  const sim::FaultOptions& faults = plan.scenario.fault_options;
  if (!(faults.drop_rate > 0.0)) return {};
  std::ostringstream rate;
  rate << std::setprecision(17) << faults.drop_rate;
  return {"--drop-rate=" + rate.str(),
          "--drop-channels=" + JoinComma(DropChannelNames(faults, plan.robots)),
          "--drop-seed=" + std::to_string(plan.seed)};
}

// Adds the processes of the run with their common flags. Processes of other hosts are not
// started here, but the sim still waits for them.
class ProcessListBuilder {
 public:
  ProcessListBuilder(const RunPlan& plan, RunProcesses* out) : out_(out) {
    out_->common_flags = {"--lcm-url=" + plan.lcm_url, "--run-id=" + std::to_string(plan.run_id)};
    const std::vector<std::string> drop = DropFlags(plan);
    out_->common_flags.insert(out_->common_flags.end(), drop.begin(), drop.end());
  }
  void Add(const std::string& name, std::vector<std::string> argv, bool participant, bool here) {
    argv.insert(argv.end(), out_->common_flags.begin(), out_->common_flags.end());
    if (here) out_->specs.push_back({name, std::move(argv), {}});
    if (participant) out_->expect.push_back(name);
  }

 private:
  RunProcesses* out_;
};

// Where restarted processes find their checkpoints (cleared at the start of a run): a merger
// keeps the maps of robots that died meanwhile, a SLAM continues in the map frame it had.
std::string StateFolder(const RunPlan& plan) {
  return (fs::absolute(plan.out_dir) / "state").string();
}

void AddRobotProcesses(const RunArgs& args, const std::string& bin_dir, const RunPlan& plan,
                       ProcessListBuilder* add) {
  const std::string scenario = plan.scenario_abs.string();
  const bool use_slam = HasBinary(bin_dir, "mrslam-slam") && !Without(args, "slam");
  const std::string state = StateFolder(plan);
  for (const auto& robot : plan.robots) {
    if (use_slam) {
      add->Add("slam_" + robot,
               {bin_dir + "/mrslam-slam", "--robot", robot, "--state", state, scenario}, true,
               StartsHere(args, "slam", robot));
    }
    if (plan.controller == "explore" && !Without(args, "nav")) {
      add->Add("nav_" + robot, {bin_dir + "/mrslam-nav", "--robot", robot, scenario}, true,
               StartsHere(args, "nav", robot));
    }
  }
}

void AddTeamProcesses(const RunArgs& args, const std::string& bin_dir, const RunPlan& plan,
                      ProcessListBuilder* add) {
  const std::string scenario = plan.scenario_abs.string();
  const std::string robot_list = JoinComma(plan.robots);
  if (HasBinary(bin_dir, "mrslam-merge") && !Without(args, "merge")) {
    add->Add(
        "merge",
        {bin_dir + "/mrslam-merge", "--robots", robot_list, "--state", StateFolder(plan), scenario},
        true, StartsHere(args, "merge"));
  }
  if (plan.controller == "explore" && !Without(args, "decide")) {
    std::vector<std::string> decide_argv = {bin_dir + "/mrslam-decide", "--robots", robot_list,
                                            scenario};
    if (!args.policy.empty()) decide_argv.push_back("--policy=" + args.policy);
    add->Add("decide", decide_argv, true, StartsHere(args, "decide"));
  }
  if (HasBinary(bin_dir, "mrslam-render") && !Without(args, "render")) {
    std::vector<std::string> render_argv = {bin_dir + "/mrslam-render",
                                            scenario,
                                            "--robots",
                                            robot_list,
                                            "--out",
                                            fs::absolute(plan.out_dir).string(),
                                            "--every",
                                            std::to_string(args.snapshot_every_s)};
    if (args.video) render_argv.push_back("--video");
    add->Add("render", render_argv, true, StartsHere(args, "render"));
  }
}

// The command line of the clock's owner: mrslam-sim, or mrslam-logplay for log robots. Its
// --expect is added once every participant is known.
std::vector<std::string> SimArgv(const RunArgs& args, const std::string& bin_dir,
                                 const RunPlan& plan) {
  const std::string program = plan.scenario.log_robots() ? "mrslam-logplay" : "mrslam-sim";
  std::vector<std::string> argv = {
      bin_dir + "/" + program, plan.scenario_abs.string(), "--seed=" + std::to_string(plan.seed),
      "--time-limit=" + std::to_string(plan.time_limit), "--summary=" + plan.summary_path};
  if (plan.controller == "wander") argv.push_back("--controller=wander");
  if (args.realtime) argv.push_back("--realtime=" + std::to_string(*args.realtime));
  return argv;
}

RunProcesses ListProcesses(const RunArgs& args, const std::string& bin_dir, const RunPlan& plan) {
  RunProcesses processes;
  ProcessListBuilder add(plan, &processes);
  AddRobotProcesses(args, bin_dir, plan, &add);
  AddTeamProcesses(args, bin_dir, plan, &add);
  processes.sim_argv = SimArgv(args, bin_dir, plan);
  return processes;
}

RunMonitor::Config MonitorConfig(const RunPlan& plan) {
  RunMonitor::Config config;
  config.lcm_url = plan.lcm_url;
  config.run_id = plan.run_id;
  config.lockstep = plan.lockstep;
  config.robots = plan.robots;
  for (const auto& r : plan.scenario.robots) config.starts.push_back(r.start);
  config.robot_radius_m = plan.scenario.robot.radius;
  config.floor_plan = &plan.scenario.floor_plan;
  config.unknown_is_wall = plan.scenario.sim.unknown_is_wall;
  // No simulator drives into a log run's unknown cells: only what the logs saw is reachable.
  config.unknown_is_unseen = plan.scenario.log_robots();
  return config;
}

// --log: every channel into an LCM log, with a sidecar naming the scenario and robots that
// the replay needs. Returns false when the log or its sidecar cannot be written.
bool StartRecording(const RunArgs& args, const RunPlan& plan, RunMonitor* monitor) {
  if (args.log_path.empty()) return true;
  try {
    monitor->RecordTo(args.log_path);
  } catch (const std::exception& e) {
    std::cerr << "mrslam run: " << e.what() << "\n";
    return false;
  }
  nlohmann::json sidecar = {{"scenario_file", plan.scenario_abs.string()},
                            {"robots", plan.robots},
                            {"run_id", plan.run_id},
                            {"seed", plan.seed}};
  std::ofstream sidecar_file(args.log_path + ".json");
  sidecar_file << sidecar.dump(2) << "\n";
  if (!sidecar_file.flush()) {
    std::cerr << "mrslam run: cannot write " << args.log_path << ".json\n";
    return false;
  }
  std::cout << "mrslam run: recording every channel into " << args.log_path << "\n";
  return true;
}

// Starts the run's processes and the sim, acts on fault events and restart policies while
// they run, and stops them all once the sim has ended or on Ctrl-C. Fault events act on the
// monitor's thread at their tick, restarts by the policy on the main thread; both share the
// schedule and the process group under mutex_.
class RunSupervisor {
 public:
  RunSupervisor(const RunArgs& args, const RunPlan& plan, RunProcesses* processes,
                RunMonitor* monitor)
      : args_(args),
        plan_(plan),
        processes_(processes),
        monitor_(monitor),
        schedule_(plan.scenario.fault_options) {}

  // Set before the monitor starts: fault events happen at their tick.
  void InstallTickCallback() {
    monitor_->SetTickCallback([this](double t) { OnTick(t); });
  }

  // Returns false when a process could not be started.
  bool Run(RunOutcome* outcome);

 private:
  const ProcessSpec* SpecOf(const std::string& name) const {
    for (const auto& spec : processes_->specs) {
      if (spec.name == name) return &spec;
    }
    return nullptr;
  }
  bool Expected(const std::string& name) const {
    return std::find(processes_->expect.begin(), processes_->expect.end(), name) !=
           processes_->expect.end();
  }
  void Restart(const std::string& name, const std::string& why);
  void OnTick(double t);
  bool StartAll(ProcessGroup* group);
  void Supervise(ProcessGroup* group, double wall_start, RunOutcome* outcome);
  void HandleEnded(const std::string& name, int code, RunOutcome* outcome);

  const RunArgs& args_;
  const RunPlan& plan_;
  RunProcesses* processes_;
  RunMonitor* monitor_;
  std::mutex mutex_;
  FaultSchedule schedule_;
  ProcessGroup* live_group_ = nullptr;  // null outside the run's processes' lifetime
};

void RunSupervisor::Restart(const std::string& name, const std::string& why) {
  const ProcessSpec* spec = SpecOf(name);
  if (spec == nullptr) return;
  // The clock waits for it to join, so that it misses the same simulated time on every run.
  if (Expected(name)) monitor_->AwaitJoin(name);
  try {
    live_group_->Start(*spec);
  } catch (const std::exception& e) {
    std::cerr << "mrslam run: cannot restart " << name << ": " << e.what() << "\n";
    return;
  }
  schedule_.NoteRestarted(name);
  monitor_->ForgetGone(name);
  monitor_->AnnounceFault("process_restarted", name, why);
  std::cerr << "mrslam run: restarted " << name << " (" << why << ")\n";
}

void RunSupervisor::OnTick(double t) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (live_group_ == nullptr) return;
  for (const FaultSchedule::Action& a : schedule_.Due(t)) {
    switch (a.kind) {
      case FaultSchedule::Action::Kind::kKill:
        if (live_group_->Kill(a.process)) {
          std::cerr << "mrslam run: t=" << t << " killed " << a.process << " (" << a.detail
                    << ")\n";
          monitor_->AnnounceFault("process_killed", a.process, a.detail);
          if (Expected(a.process)) monitor_->AnnounceGone(a.process);
          // The policy's answer to a kill comes at its tick, not when the supervisor next
          // looks, so that the process misses the same simulated time on every run.
          if (schedule_.ShouldRestartNow(a.process, 128 + SIGKILL)) {
            Restart(a.process, "launcher.restart: on-failure after exit code 137");
          }
        }
        break;
      case FaultSchedule::Action::Kind::kRestart:
        if (!live_group_->Running(a.process)) Restart(a.process, a.detail);
        break;
      case FaultSchedule::Action::Kind::kAnnounceFailure:
        monitor_->AnnounceFault("failure_injected", a.subject, a.detail);
        break;
    }
  }
}

bool RunSupervisor::StartAll(ProcessGroup* group) {
  try {
    for (const auto& spec : processes_->specs) group->Start(spec);
    std::vector<std::string> sim_argv = processes_->sim_argv;
    sim_argv.insert(sim_argv.end(), processes_->common_flags.begin(),
                    processes_->common_flags.end());
    processes_->specs.push_back({"sim", std::move(sim_argv), {}});
    group->Start(processes_->specs.back());
  } catch (const std::exception& e) {
    std::cerr << "mrslam run: " << e.what() << "\n";
    return false;
  }
  return true;
}

void RunSupervisor::HandleEnded(const std::string& name, int code, RunOutcome* outcome) {
  if (name == "sim") {
    outcome->sim_exit = code;
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  std::cerr << "mrslam run: " << name << " exited with code " << code << "\n";
  outcome->ended_early.push_back({{"process", name}, {"exit_code", code}});
  // Killed by an event and already restarted at its tick.
  if (live_group_ != nullptr && live_group_->Running(name)) return;
  if (Expected(name)) monitor_->AnnounceGone(name);
  if (schedule_.ShouldRestartNow(name, code)) {
    Restart(name, "launcher.restart: on-failure after exit code " + std::to_string(code));
  }
}

void RunSupervisor::Supervise(ProcessGroup* group, double wall_start, RunOutcome* outcome) {
  const bool show_progress = isatty(STDOUT_FILENO) != 0;
  double next_progress = WallSeconds();
  while (true) {
    if (show_progress && WallSeconds() >= next_progress) {
      std::cout << "\r\033[K" << monitor_->ProgressLine(WallSeconds() - wall_start) << std::flush;
      next_progress += 0.5;
    }
    for (const auto& [name, code] : group->Reap()) HandleEnded(name, code, outcome);
    if (outcome->sim_exit >= 0) break;
    if (lcmio::StopSignalReceived()) {
      outcome->interrupted = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (show_progress) std::cout << "\r\033[K" << std::flush;
}

bool RunSupervisor::Run(RunOutcome* outcome) {
  const std::string expect_list = JoinComma(processes_->expect);
  if (!expect_list.empty()) processes_->sim_argv.push_back("--expect=" + expect_list);
  lcmio::InstallStopSignalHandlers();
  const double wall_start = WallSeconds();
  ProcessGroupOptions group_options;
  group_options.log_dir = (fs::path(plan_.out_dir) / "logs").string();
  group_options.echo = !args_.quiet;
  ProcessGroup group(group_options);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    live_group_ = &group;
  }
  if (!StartAll(&group)) {
    std::lock_guard<std::mutex> lock(mutex_);
    live_group_ = nullptr;
    return false;
  }
  Supervise(&group, wall_start, outcome);
  {
    // No fault acts once the run is over.
    std::lock_guard<std::mutex> lock(mutex_);
    live_group_ = nullptr;
  }
  group.StopAll();
  for (const auto& spec : processes_->specs) {
    if (spec.name == "sim") continue;
    outcome->processes.push_back({{"name", spec.name},
                                  {"restarts", schedule_.restarts(spec.name)},
                                  {"killed_by_fault", schedule_.WasKilled(spec.name)},
                                  {"exit_code", group.ExitCode(spec.name)},
                                  {"cpu_s", group.CpuSeconds(spec.name)}});
  }
  outcome->sim_cpu_s = group.CpuSeconds("sim");
  outcome->launcher_cpu_s = OwnCpuSeconds();
  outcome->wall_time = WallSeconds() - wall_start;
  return true;
}

nlohmann::json ReadSimSummary(const std::string& path) {
  std::ifstream in(path);
  if (!in) return nlohmann::json::object();
  try {
    nlohmann::json summary;
    in >> summary;
    return summary;
  } catch (const nlohmann::json::exception&) {
    return nlohmann::json::object();
  }
}

// Each robot's entry: what the sim says of its true motion, and what the monitor heard.
nlohmann::json RobotReports(const RunPlan& plan, const nlohmann::json& sim_summary,
                            const nlohmann::json& heard) {
  nlohmann::json robot_list_json = nlohmann::json::array();
  const nlohmann::json sim_robots = sim_summary.value("robots", nlohmann::json::array());
  for (const auto& robot : plan.robots) {
    nlohmann::json r = {{"name", robot}};
    for (const auto& s : sim_robots) {
      if (s.value("name", "") != robot) continue;
      r["distance_m"] = s.value("distance_m", 0.0);
      r["collisions"] = s.value("collisions", 0);
      r["start_pose"] = s.value("start", nlohmann::json::array());
      r["final_pose"] = s.value("final_pose", nlohmann::json::array());
    }
    const nlohmann::json& h = heard["robots"][robot];
    for (const char* key : {"ate_rmse_m", "ate_max_m", "ate_samples", "near_start_s", "left_start"})
      r[key] = h.value(key, nlohmann::json());
    r["map_kbps"] = h["map_kbps"];
    r["state"] = h["state"];
    r["coverage"] = h.value("coverage", nlohmann::json(nullptr));
    r["overlap_with_team_m2"] = h.value("overlap_with_team_m2", nlohmann::json(nullptr));
    r["merged"] = h.value("merged", false);
    for (const char* key : {"placement_error_m", "placement_error_deg", "placement_error_max_m",
                            "placement_error_max_deg", "wrong_merge_time_s"}) {
      r[key] = h.value(key, nlohmann::json(nullptr));
    }
    robot_list_json.push_back(r);
  }
  return robot_list_json;
}

// Team totals, as Explore-Bench defines them: overlap = sum of own coverages - 1.
void AddTeamTotals(nlohmann::json* report) {
  double total_distance = 0.0, coverage_sum = 0.0;
  bool have_coverage = false;
  for (const auto& r : (*report)["robots"]) {
    total_distance += r.value("distance_m", 0.0);
    if (r["coverage"].is_number()) {
      coverage_sum += r["coverage"].get<double>();
      have_coverage = true;
    }
  }
  (*report)["distance_m"] = total_distance;
  (*report)["overlap"] =
      have_coverage ? nlohmann::json(coverage_sum - 1.0) : nlohmann::json(nullptr);
}

nlohmann::json RunHeader(const RunArgs& args, const RunPlan& plan, const std::string& end_reason,
                         double sim_time) {
  nlohmann::json report;
  report["schema_version"] = 1;
  report["scenario"] = plan.scenario.name;
  report["scenario_file"] = plan.scenario_abs.string();
  report["seed"] = plan.seed;
  report["controller"] = plan.controller;
  report["policy"] = args.policy.empty() ? "paper" : args.policy;
  report["lcm_url"] = plan.lcm_url;
  report["run_id"] = plan.run_id;
  report["end_reason"] = end_reason;
  report["finished"] = end_reason == "finished";
  report["time_limit_s"] = plan.time_limit;
  report["sim_time_s"] = sim_time;
  report["exploration_time_s"] = end_reason == "finished" ? nlohmann::json(sim_time) : nullptr;
  return report;
}

nlohmann::json BuildReport(const RunArgs& args, const RunPlan& plan, const RunOutcome& outcome,
                           RunMonitor* monitor, std::string* end_reason) {
  const nlohmann::json sim_summary = ReadSimSummary(plan.summary_path);
  *end_reason = outcome.interrupted ? "interrupted"
                                    : sim_summary.value("end_reason", std::string("sim_failed"));
  const double sim_time = sim_summary.value("sim_time_s", monitor->last_utime() * 1e-6);
  nlohmann::json heard = monitor->Summary(sim_time);
  nlohmann::json report = RunHeader(args, plan, *end_reason, sim_time);
  report["t90_s"] = heard.value("t90_s", nlohmann::json(nullptr));
  report["coverage"] = heard.value("coverage", nlohmann::json(nullptr));
  report["coverage_connected_free"] = heard.value("coverage_connected_free", nlohmann::json());
  report["reconstruction_error_m"] = heard.value("reconstruction_error_m", nlohmann::json(nullptr));
  report["coverage_series"] = heard.value("coverage_series", nlohmann::json::array());
  report["coverage_missed"] = heard.value("coverage_missed", nlohmann::json(nullptr));
  report["coverage_seen"] = heard.value("coverage_seen", nlohmann::json(nullptr));
  report["wall_time_s"] = outcome.wall_time;
  report["realtime_factor"] = outcome.wall_time > 0 ? sim_time / outcome.wall_time : 0.0;
  report["merge"] = heard["merge"];
  report["sim"] = {
      {"ticks", sim_summary.value("ticks", 0)},
      {"resent_ticks", sim_summary.value("resent_ticks", 0)},
      {"dropped_participants", sim_summary.value("dropped_participants", nlohmann::json::array())},
      {"exit_code", outcome.sim_exit},
      {"cpu_s", outcome.sim_cpu_s},
      {"lockstep", sim_summary.value("lockstep", nlohmann::json(nullptr))}};
  report["processes_ended_early"] = outcome.ended_early;
  report["processes"] = outcome.processes;
  report["launcher_cpu_s"] = outcome.launcher_cpu_s;
  double cpu = outcome.sim_cpu_s + outcome.launcher_cpu_s;
  for (const auto& p : outcome.processes) cpu += p.value("cpu_s", 0.0);
  report["cpu_s"] = cpu;
  report["messages"] = heard["messages"];
  report["faults"] = heard["faults"];
  report["robots"] = RobotReports(plan, sim_summary, heard);
  AddTeamTotals(&report);
  report["stuck_near_start"] = heard["stuck_near_start"];
  report["frontiers_at_end"] = heard["frontiers_at_end"];
  report["channels"] = heard["channels"];
  report["foreign_messages"] = heard["foreign_messages"];
  if (!args.log_path.empty()) {
    report["log"] = {{"path", args.log_path}, {"events", monitor->logged_events()}};
  }
  return report;
}

int ExitCodeOf(const std::string& end_reason, const RunOutcome& outcome) {
  if (outcome.interrupted) return 130;
  if (end_reason == "finished") return 0;
  if (end_reason == "time_limit") return 1;
  std::cerr << "mrslam run: the simulator failed (exit code " << outcome.sim_exit << ")\n";
  return outcome.sim_exit == kExitBadInput ? kExitBadInput : kExitFailedToStart;
}

// `mrslam run --json`: the report's headline figures, where the report is, and the exit code.
nlohmann::json RunSummaryJson(const nlohmann::json& report, const std::string& report_path,
                              const std::string& end_reason, int exit_code) {
  nlohmann::json summary = {
      {"end_reason", end_reason}, {"exit_code", exit_code}, {"report", report_path}};
  for (const char* key : {"scenario", "seed", "run_id", "lcm_url", "sim_time_s", "wall_time_s",
                          "realtime_factor", "finished", "exploration_time_s", "t90_s", "coverage",
                          "coverage_seen", "reconstruction_error_m"}) {
    summary[key] = report.value(key, nlohmann::json());
  }
  return summary;
}

void PrintRunHeader(const RunPlan& plan, std::ostream& out) {
  out << "mrslam run: scenario " << plan.scenario.name << ", seed " << plan.seed << ", "
      << plan.robots.size() << " robot(s), controller " << plan.controller << "\n"
      << "mrslam run: LCM URL " << plan.lcm_url << "  run id " << plan.run_id << "\n"
      << "mrslam run: output in " << plan.out_dir << "\n"
      << std::flush;
}

// Writes the maps, the trajectories, report.json, coverage_map.png, and report.md with
// coverage.csv and coverage.png. Returns false, having named the file, when one of them cannot be
// written.
bool WriteRunOutputs(const RunPlan& plan, const RunMonitor& monitor, const nlohmann::json& report,
                     const std::string& report_path) {
  try {
    monitor.WriteMaps((fs::path(plan.out_dir) / "maps").string());
    const std::string trajectories = (fs::path(plan.out_dir) / "trajectories").string();
    if (!monitor.WriteTrajectories(trajectories)) {
      throw std::runtime_error("cannot write " + trajectories);
    }
    std::ofstream out(report_path);
    out << std::setw(2) << report << "\n";
    if (!out.flush()) throw std::runtime_error("cannot write " + report_path);
    monitor.WriteCoverageMap((fs::path(plan.out_dir) / "coverage_map.png").string());
    WriteMarkdownReport(report, plan.out_dir);
  } catch (const std::exception& e) {
    std::cerr << "mrslam run: " << e.what() << "\n";
    return false;
  }
  return true;
}

// The run with its sim here: the monitor listens, the processes run, the report is written.
int RunWithSim(const RunArgs& args, const RunPlan& plan, RunProcesses* processes) {
  // With --json, stdout carries only the summary object.
  PrintRunHeader(plan, args.json ? std::cerr : std::cout);
  if (plan.lockstep) processes->expect.push_back(RunMonitor::kParticipantName);
  RunMonitor monitor(MonitorConfig(plan));
  if (!StartRecording(args, plan, &monitor)) return kExitBadInput;
  RunOutcome outcome;
  {
    RunSupervisor supervisor(args, plan, processes, &monitor);
    supervisor.InstallTickCallback();
    monitor.Start();
    if (!supervisor.Run(&outcome)) return kExitFailedToStart;
  }
  // Let the last messages arrive before the summary is taken.
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  monitor.Stop();
  std::string end_reason;
  const nlohmann::json report = BuildReport(args, plan, outcome, &monitor, &end_reason);
  const std::string report_path = (fs::path(plan.out_dir) / "report.json").string();
  if (!WriteRunOutputs(plan, monitor, report, report_path)) return kExitOutputNotWritten;
  const int exit_code = ExitCodeOf(end_reason, outcome);
  if (args.json) {
    std::cout << RunSummaryJson(report, report_path, end_reason, exit_code).dump() << "\n";
    return exit_code;
  }
  std::cout << "mrslam run: " << end_reason << " at t=" << report["sim_time_s"].get<double>()
            << " s (" << std::fixed << std::setprecision(1)
            << report["realtime_factor"].get<double>() << "x real time); report: " << report_path
            << "\n";
  return exit_code;
}

}  // namespace

int RunScenario(const RunArgs& given_args, const std::string& bin_dir) {
  RunArgs args = given_args;
  args.quiet = args.quiet || args.json;  // the processes' echo would mix into the JSON
  RunPlan plan;
  if (const int code = PlanRun(args, bin_dir, &plan); code != 0) return code;
  RunProcesses processes = ListProcesses(args, bin_dir, plan);
  if (!StartsHere(args, "sim")) {
    std::cout << "mrslam run: " << processes.specs.size() << " process(es) of run " << plan.run_id
              << " on " << plan.lcm_url << ", output in " << plan.out_dir << "\n"
              << std::flush;
    return RunShare(args, processes.specs, plan.lcm_url, plan.run_id, plan.out_dir);
  }
  return RunWithSim(args, plan, &processes);
}

}  // namespace mrslam::launcher
