#include "runtime/launch/launcher.h"

#include <poll.h>
#include <signal.h>
#include <spdlog/spdlog.h>
#include <time.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "runtime/dds/table.h"
#include "runtime/launch/child_process.h"
#include "runtime/launch/merge.h"
#include "runtime/launch/table_recovery.h"
#include "runtime/run_folder.h"

namespace tether::launch {
namespace fs = std::filesystem;

const char* const kComponents[6] = {"relay",  "environment", "slave",
                                    "master", "operator",    "controller"};

namespace {

std::atomic<bool> g_interrupted{false};
void on_signal(int) {
  g_interrupted.store(true);
}

std::int64_t now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

using Children = std::vector<std::unique_ptr<ChildProcess>>;

// Polls the children's stdout for up to `ms`, returning the lines each printed.
std::vector<std::pair<ChildProcess*, std::string>> poll_lines(Children& cs, int ms) {
  std::vector<pollfd> fds;
  for (auto& c : cs) {
    if (c->running()) fds.push_back({c->stdout_fd(), POLLIN, 0});
  }
  if (!fds.empty()) poll(fds.data(), fds.size(), ms);
  std::vector<std::pair<ChildProcess*, std::string>> out;
  for (auto& c : cs) {
    std::vector<std::string> lines;
    c->read_lines(lines);
    for (auto& l : lines) out.emplace_back(c.get(), l);
  }
  return out;
}

// SIGTERM, then SIGKILL after `grace_s`; reaps everything. No process is left behind.
void stop_all(Children& cs, double grace_s) {
  for (auto& c : cs) c->signal(SIGTERM);
  const std::int64_t until = now_ns() + static_cast<std::int64_t>(grace_s * 1e9);
  for (;;) {
    bool all = true;
    for (auto& c : cs) all = c->reap() && all;
    if (all) return;
    if (now_ns() > until) break;
    poll_lines(cs, 20);
  }
  for (auto& c : cs) {
    if (c->running()) {
      c->signal(SIGKILL);
      while (!c->reap()) poll(nullptr, 0, 5);
    }
  }
}

std::string read_file(const std::string& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The member of a component's stats JSON, or "null".
std::string member(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\": ");
  if (at == std::string::npos) return "null";
  const auto from = at + key.size() + 4;
  const auto to = json.find_first_of(",\n}", from);
  return json.substr(from, to - from);
}

// Fast DDS's SHM ports of a domain: /dev/shm/fastrtps_port<P> and its mutex, with P in the
// domain's port range (7400 + 250 domain + [0, 250)).
void remove_domain_ports(int domain) {
  const int base = 7400 + 250 * domain;
  std::error_code ec;
  for (int p = base; p < base + 250; ++p) {
    const std::string port = "/dev/shm/fastrtps_port" + std::to_string(p);
    fs::remove(port, ec);
    fs::remove("/dev/shm/sem.fastrtps_port" + std::to_string(p) + "_mutex", ec);
  }
}

class ChildrenControl final : public RunControl {
 public:
  explicit ChildrenControl(Children& cs) : cs_(cs) {}
  bool kill(const std::string& name, int sig) override {
    ChildProcess* c = find(name);
    if (!c || !c->running()) return false;
    c->signal(sig);
    return true;
  }
  bool send(const std::string& name, const std::string& line) override {
    ChildProcess* c = find(name);
    return c && c->running() && c->send(line);
  }
  pid_t pid(const std::string& name) const override {
    const ChildProcess* c = find(name);
    return c && c->running() ? c->pid() : -1;
  }
  int restarts(const std::string& name) const override {
    const ChildProcess* c = find(name);
    return c ? c->restarts : 0;
  }

 private:
  ChildProcess* find(const std::string& name) const {
    for (auto& c : cs_) {
      if (c->name() == name) return c.get();
    }
    return nullptr;
  }
  Children& cs_;
};

}  // namespace

int run_distributed(const runtime::Deployment& d, const LaunchOptions& o) {
  auto log = spdlog::get("run");
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  signal(SIGPIPE, SIG_IGN);

  runtime::RunFolder folder(o.out.empty() ? runtime::RunFolder::default_path(d.name) : o.out);
  const std::string dir = folder.file("");
  fs::create_directories(folder.file("logs"));
  {
    std::ofstream y(folder.file("deployment.resolved.yaml"));
    y << "# " << d.name << ": as run by `tether run`, with every --set applied.\n"
      << o.resolved_yaml << "\n";
  }

  // The components' tables live here while they run (dds/table.h); see recover_tables.
  const std::string spool = dds::table_spool_dir(getpid());
  fs::create_directories(spool);
  struct RemoveSpool {
    std::string dir;
    ~RemoveSpool() {
      std::error_code ec;
      fs::remove_all(dir, ec);
    }
  } remove_spool{spool};

  Children cs;
  for (const char* name : kComponents) {
    std::vector<std::string> argv = {o.self_exe,   "component", name, "--deployment",
                                     o.deployment, "--run-dir", dir};
    for (const auto& s : o.overrides) {
      argv.push_back("--set");
      argv.push_back(s);
    }
    cs.push_back(std::make_unique<ChildProcess>(name, argv,
                                                folder.file(std::string("logs/") + name + ".log")));
  }
  const auto wall_start = std::chrono::steady_clock::now();
  for (auto& c : cs) c->start();

  // Discovery, bounded.
  std::string failure;
  {
    std::size_t ready = 0;
    const std::int64_t until =
        now_ns() + static_cast<std::int64_t>((d.dds.discovery_timeout_s + 5) * 1e9);
    while (ready < cs.size() && failure.empty()) {
      for (auto& [c, line] : poll_lines(cs, 50)) {
        if (line == "READY") ++ready;
        if (line.rfind("FAILED", 0) == 0) failure = c->name() + ": " + line;
      }
      for (auto& c : cs) {
        if (c->reap()) failure = c->name() + " exited during discovery (" + c->how_it_ended() + ")";
      }
      if (g_interrupted.load()) failure = "interrupted";
      if (now_ns() > until) failure = "discovery did not complete";
    }
    if (!failure.empty()) {
      stop_all(cs, 2.0);
      std::cerr << "error: " << d.source_path << ": " << failure
                << " (logs in the run folder were discarded)\n";
      return 1;
    }
  }
  // One epoch for all: a little ahead, so every process is sleeping on it when it comes.
  const std::int64_t epoch = now_ns() + 200'000'000;
  for (auto& c : cs) c->send("START " + std::to_string(epoch));
  if (log)
    log->info("{}: {} components running for {} s from epoch {}", d.name, cs.size(), d.duration_s,
              epoch);

  bool diverged = false;
  double diverged_at = 0.0;
  std::vector<std::string> deaths;
  const std::int64_t deadline = epoch + static_cast<std::int64_t>((d.duration_s + 15.0) * 1e9);
  std::size_t done = 0;
  ChildrenControl control(cs);
  while (done < cs.size()) {
    if (o.hooks.on_tick) o.hooks.on_tick(static_cast<double>(now_ns() - epoch) * 1e-9, control);
    for (auto& [c, line] : poll_lines(cs, 5)) {
      if (line == "DONE") ++done;
      if (line.rfind("DIVERGED", 0) == 0 && !diverged) {
        diverged = true;
        diverged_at = std::atof(line.c_str() + 9);
        if (log) log->warn("{} diverged at {:.3f} s: stopping the run", d.name, diverged_at);
        for (auto& x : cs) x->signal(SIGTERM);  // each finishes its tick and writes its files
      }
    }
    bool all_exited = true;
    for (auto& c : cs) {
      if (c->exited()) continue;
      if (!c->reap()) {
        all_exited = false;
        continue;
      }
      if (!c->clean_exit()) {
        const double t = static_cast<double>(now_ns() - epoch) * 1e-9;
        const std::string what = c->name() + " (pid " + std::to_string(c->pid()) +
                                 ") died at t = " + std::to_string(t) + " s: " + c->how_it_ended();
        if (o.restart && !g_interrupted.load() && !diverged) {
          if (log) log->warn("{}; restarting it", what);
          c->start();
          c->send("START " + std::to_string(epoch));
          all_exited = false;
        } else {
          deaths.push_back(what);
          if (log) log->error("{}", what);
          // Give the others a moment to react (that is what safe mode is for), then stop.
          poll_lines(cs, 200);
          for (auto& x : cs) x->signal(SIGTERM);
        }
      }
    }
    if (all_exited) break;
    if (g_interrupted.load()) {
      for (auto& x : cs) x->signal(SIGTERM);
    }
    if (now_ns() > deadline) {
      deaths.push_back("the run did not finish within its duration + 15 s");
      break;
    }
  }
  stop_all(cs, 3.0);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  // A process killed with -9 could not unmap its segments: remove what nobody uses.
  bool killed = false;
  for (auto& c : cs) killed = killed || !c->clean_exit() || c->restarts > 0;
  if (killed) {
    if (std::system("fastdds shm clean >/dev/null 2>&1") != 0 && log) {
      log->warn("fastdds shm clean failed");
    }
    // The dead process still counted as a user of its peers' SHM ports, so their owners could
    // not remove them on exit, and `shm clean` does not see them as zombies. Every process of
    // this run has been reaped and the domain is the run's own: its ports are ours to remove.
    remove_domain_ports(d.dds.domain);
  }

  runtime::SimResult r;
  try {
    recover_tables(dir, spool);  // what killed processes had recorded
    r = merge_run(d, dir);
  } catch (const std::exception& e) {
    if (deaths.empty()) deaths.push_back(e.what());
  }
  r.diverged = diverged;
  if (diverged) r.diverged_at_s = diverged_at;
  std::ostringstream extra;
  extra << ",\n  \"epoch_ns\": " << epoch
        << ",\n  \"failed\": " << (deaths.empty() ? "false" : "true") << ",\n  \"failures\": [";
  for (std::size_t i = 0; i < deaths.size(); ++i)
    extra << (i ? ", " : "") << "\"" << deaths[i] << "\"";
  extra << "],\n  \"components\": {";
  for (std::size_t i = 0; i < cs.size(); ++i) {
    const ChildProcess& c = *cs[i];
    const std::string js = read_file(dir + "/" + c.name() + ".json");
    extra << (i ? "," : "") << "\n    \"" << c.name() << "\": {\"pid\": " << c.pid()
          << ", \"exit\": \"" << c.how_it_ended() << "\", \"restarts\": " << c.restarts
          << ", \"deadline_misses\": " << member(js, "deadline_misses")
          << ", \"loop_missed_periods\": " << member(js, "loop_missed_periods")
          << ", \"ticks\": " << member(js, "ticks")
          << ", \"samples_in\": " << member(js, "samples_in")
          << ", \"samples_out\": " << member(js, "samples_out")
          << ", \"max_input_age_ms\": " << member(js, "max_input_age_ms")
          << ", \"safe_episodes\": " << member(js, "safe_episodes") << ", \"cpu_s\": " << c.cpu_s()
          << ", \"rss_mb\": " << c.rss_mb() << "}";
  }
  extra << "\n  }";
  const std::string summary = runtime::summary_json(d, r, wall, "run", extra.str());
  {
    std::ofstream s(folder.file("summary.json"));
    s << summary;
  }
  folder.commit();
  if (!o.quiet) std::cout << summary;
  std::cout << "run folder: " << folder.final_path() << "\n";
  for (const auto& x : deaths) std::cerr << "error: " << x << "\n";
  return deaths.empty() ? 0 : 1;
}

}  // namespace tether::launch
