// Two-process round trips at 1 kHz on tether_msgs::Command (topics bench/ping, bench/pong).
// Process A (this one) publishes seq and its send time (CLOCK_MONOTONIC ns in `sent_at`) once
// a period; process B (a child: this executable re-executed as `_echo`, so it starts with no
// Fast DDS state) writes its pick-up time into `header.delivered_at` and echoes the sample back.
// All processes on one host share CLOCK_MONOTONIC, so both one-way hops are measured directly as
// well as the round trip. Three echo paths:
//   raw      Fast DDS API only; B echoes from DataReaderListener::on_data_available, A takes
//            the echo in its own on_data_available: no thread wake-up beyond the transport's.
//   classes  the same, through tether::dds::DdsContext / Writer / Reader (the listener is
//            swapped onto Reader::raw() after matching, so the wake-up path is the raw one and
//            the difference is the classes' own cost).
//   loop     what the Tether host does: both sides in PeriodicLoop at 1 kHz on a common epoch,
//            A publishing at phase 0 and taking echoes at its ticks, B taking at phase
//            `--phase` (default 0.25 T: the relay's offset from the devices, the shortest hop
//            of the deployment) and echoing at once. B's wake-up lateness rides in `f_cs`.
// Every participant uses the `loopback` profile of the QoS file and a bench domain id.
#include "pingpong.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <yaml-cpp/yaml.h>

#include "bench_util.h"
#include "pingpong_run.h"
#include "raw_side.h"
#include "runtime/dds/dds_context.h"
#include "runtime/dds/endpoints.h"
#include "runtime/dds/periodic_loop.h"
#include "runtime/security/keystore.h"
#include "tetherPubSubTypes.h"

namespace tether::bench {
namespace {

using tether_msgs::Command;
using tether_msgs::CommandPubSubType;
using CmdWriter = dds::Writer<Command, CommandPubSubType>;
using CmdReader = dds::Reader<Command, CommandPubSubType>;
using security::Properties;

constexpr std::int64_t kPeriodNs = 1'000'000;
constexpr long kWarmup = 200;  // the first 200 samples (0.2 s) are not counted
constexpr const char* kPing = "bench/ping";
constexpr const char* kPong = "bench/pong";
constexpr int kToParent = 4;  // fds of the child
constexpr int kFromParent = 3;
constexpr std::int64_t kReady = 1;
constexpr double kDiscoveryTimeoutS = 15.0;
// With a keystore (`security`), the two sides are these participants of it.
constexpr const char* kSideA = "bench_a";
constexpr const char* kSideB = "bench_b";

// The child's first message: ready (or not), and when its participant was being created and
// when its writer and reader had matched (CLOCK_MONOTONIC ns, shared by both processes).
struct Ready {
  std::int64_t ready = 0;
  std::int64_t create_start_ns = 0;
  std::int64_t created_ns = 0;
  std::int64_t matched_ns = 0;
};

Properties security_properties(const std::string& keystore, const char* side) {
  return keystore.empty() ? Properties{} : security::participant_properties(keystore, side);
}

enum class Mode { kRaw, kClasses, kLoop };

const char* mode_name(Mode m) {
  switch (m) {
    case Mode::kRaw:
      return "raw";
    case Mode::kClasses:
      return "classes";
    case Mode::kLoop:
    default:
      return "loop";
  }
}

struct Start {
  std::int64_t epoch_ns = 0;
  std::int64_t ticks = 0;
};

bool write_all(int fd, const void* p, std::size_t n) {
  const char* c = static_cast<const char*>(p);
  while (n > 0) {
    const ssize_t w = write(fd, c, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    c += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

// Reads exactly n bytes; false on EOF, error, g_stop or timeout (timeout_ms < 0: none).
bool read_all(int fd, void* p, std::size_t n, int timeout_ms) {
  char* c = static_cast<char*>(p);
  const std::int64_t until = dds::monotonic_ns() + std::int64_t{timeout_ms} * 1'000'000;
  while (n > 0) {
    if (g_stop.load()) return false;
    pollfd pfd{fd, POLLIN, 0};
    const int r = poll(&pfd, 1, 50);
    if (r < 0 && errno != EINTR) return false;
    if (r <= 0) {
      if (timeout_ms >= 0 && dds::monotonic_ns() > until) return false;
      continue;
    }
    const ssize_t got = read(fd, c, n);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return false;
    c += got;
    n -= static_cast<std::size_t>(got);
  }
  return true;
}

// Runs f when it goes out of scope.
class Finally {
 public:
  explicit Finally(std::function<void()> f) : f_(std::move(f)) {}
  ~Finally() { f_(); }
  Finally(const Finally&) = delete;
  Finally& operator=(const Finally&) = delete;

 private:
  std::function<void()> f_;
};

dds::DdsProfiles profiles(const std::string& qos_file, int domain, const Properties& props) {
  dds::DdsProfiles p;
  p.properties = props;
  p.qos_file = qos_file;
  p.participant_profile = kParticipantProfile;
  p.periodic_profile = kPeriodicProfile;
  p.delayed_profile = "delayed";
  p.event_profile = "event";
  p.domain = domain;
  return p;
}

// ---- the parent's records ----------------------------------------------------------------

struct Recorder {
  std::mutex mu;
  std::vector<double> rtt_us, fwd_us, back_us, late_b_us;
  std::uint64_t received = 0;
  bool loop = false;

  void reserve(std::size_t n) {
    for (auto* v : {&rtt_us, &fwd_us, &back_us, &late_b_us}) v->reserve(n);
  }
  void add(const Command& c, std::int64_t now) {
    if (c.seq() < static_cast<std::uint64_t>(kWarmup)) return;
    const auto sent = static_cast<std::int64_t>(c.sent_at());
    const auto picked = static_cast<std::int64_t>(c.header().delivered_at());
    std::lock_guard<std::mutex> lock(mu);
    ++received;
    rtt_us.push_back(static_cast<double>(now - sent) * 1e-3);
    fwd_us.push_back(static_cast<double>(picked - sent) * 1e-3);
    back_us.push_back(static_cast<double>(now - picked) * 1e-3);
    if (loop) late_b_us.push_back(c.f_cs()[0] * 1e-3);
  }
};

struct PairResult {
  Mode mode = Mode::kRaw;
  double seconds = 0.0;
  std::uint64_t sent = 0;
  std::uint64_t received = 0;
  std::vector<double> rtt_us, fwd_us, back_us, late_a_us, late_b_us;
  Ready a, b;  // both sides' creation and match times
  double lost_pct() const {
    return sent ? 100.0 * static_cast<double>(sent - std::min(sent, received)) /
                      static_cast<double>(sent)
                : std::nan("");
  }
};

// Starts `<self> _echo --mode M ...` with a pipe each way on its fds 3 and 4.
pid_t spawn_echo(Mode mode, int domain, double phase, const std::string& qos_file,
                 const std::string& keystore, int& to_child, int& from_child) {
  int down[2];
  int up[2];
  if (pipe2(down, O_CLOEXEC) != 0 || pipe2(up, O_CLOEXEC) != 0) {
    throw std::runtime_error("pipe2 failed");
  }
  const std::string exe = self_dir() + "/tether-dds-bench";
  std::vector<std::string> args = {
      exe,       "_echo",       "--mode", mode_name(mode), "--domain", std::to_string(domain),
      "--phase", fmt(phase, 6), "--qos",  qos_file};
  if (!keystore.empty()) args.insert(args.end(), {"--keystore", keystore});
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    // Move both ends above 3 and 4 first, so the dup2s below cannot clobber each other.
    const int r = fcntl(down[0], F_DUPFD_CLOEXEC, 10);
    const int w = fcntl(up[1], F_DUPFD_CLOEXEC, 10);
    if (r < 0 || w < 0 || dup2(r, kFromParent) < 0 || dup2(w, kToParent) < 0) _exit(126);
    execv(exe.c_str(), argv.data());
    std::perror("execv tether-dds-bench _echo");
    _exit(127);
  }
  close(down[0]);
  close(up[1]);
  to_child = down[1];
  from_child = up[0];
  return pid;
}

// One measurement: the echo child, our side, discovery, `seconds` of pings at 1 kHz.
PairResult run_pair(Mode mode, double seconds, double phase, const std::string& qos_file,
                    int domain, const std::string& keystore = "") {
  PairResult res;
  res.mode = mode;
  res.seconds = seconds;
  const long ticks = kWarmup + std::lround(seconds * 1e3);
  Recorder rec;
  rec.loop = mode == Mode::kLoop;
  rec.reserve(static_cast<std::size_t>(ticks));
  res.late_a_us.reserve(static_cast<std::size_t>(ticks));

  int to_child = -1;
  int from_child = -1;
  const pid_t child = spawn_echo(mode, domain, phase, qos_file, keystore, to_child, from_child);
  std::cerr << "pingpong " << mode_name(mode) << ": echo child pid " << child << ", domain "
            << domain << ", " << seconds << " s\n";
  bool child_ok = true;
  try {
    // Our side. The raw listener and the classes' swapped listener feed the recorder.
    OnData raw_pong([&](fdds::DataReader* r) {
      take_all(r, [&](const Command& c) { rec.add(c, dds::monotonic_ns()); });
    });
    std::unique_ptr<RawSide> raw;
    std::unique_ptr<dds::DdsContext> ctx;
    std::unique_ptr<CmdWriter> writer;
    std::unique_ptr<CmdReader> reader;
    const Properties props = security_properties(keystore, kSideA);
    res.a.create_start_ns = dds::monotonic_ns();
    if (mode == Mode::kRaw) {
      raw = std::make_unique<RawSide>(qos_file, domain, "bench/a", kPing, kPong, &raw_pong, props);
    } else {
      ctx = std::make_unique<dds::DdsContext>(profiles(qos_file, domain, props), "bench/a");
      writer = std::make_unique<CmdWriter>(*ctx, kPing, kPeriodicProfile);
      reader = std::make_unique<CmdReader>(*ctx, kPong, kPeriodicProfile);
    }
    OnData classes_pong([&](fdds::DataReader*) {
      reader->take_each([&](const Command& c) { rec.add(c, dds::monotonic_ns()); });
    });
    // Deletes the participants first on every way out, while the listeners still exist.
    const Finally shut([&] {
      if (ctx) ctx->shutdown();
      if (raw) raw->shutdown();
    });
    auto matched = [&] {
      return raw ? raw->matched() : writer->matched() > 0 && reader->status().matched > 0;
    };
    res.a.created_ns = dds::monotonic_ns();
    const std::int64_t give_up =
        dds::monotonic_ns() + static_cast<std::int64_t>(kDiscoveryTimeoutS * 1e9);
    // Polled at 0.5 ms: discovery times are quoted in ms.
    while (!matched()) {
      if (g_stop.load() || dds::monotonic_ns() > give_up) {
        throw std::runtime_error("discovery incomplete");
      }
      usleep(500);
    }
    res.a.matched_ns = dds::monotonic_ns();
    if (!read_all(from_child, &res.b, sizeof res.b, static_cast<int>(kDiscoveryTimeoutS * 1e3)) ||
        res.b.ready != kReady) {
      throw std::runtime_error("the echo child did not get ready");
    }
    if (mode == Mode::kClasses) {
      // Replaces the Reader's status listener: matching is done, only the data path matters.
      reader->raw()->set_listener(&classes_pong, fdds::StatusMask::data_available());
    }
    dds::set_minimal_timer_slack();
    Start start;
    start.epoch_ns = (dds::monotonic_ns() / kPeriodNs + 200) * kPeriodNs;  // 0.2 s from now
    start.ticks = ticks;
    if (!write_all(to_child, &start, sizeof start)) throw std::runtime_error("child gone");

    dds::PeriodicLoop loop(start.epoch_ns, kPeriodNs);
    Command msg;
    for (long k = 0; k <= ticks && !g_stop.load(); ++k) {
      const std::int64_t late = loop.wait(k);
      if (k >= kWarmup && k < ticks) res.late_a_us.push_back(static_cast<double>(late) * 1e-3);
      if (mode == Mode::kLoop) {
        reader->take_each([&](const Command& c) { rec.add(c, dds::monotonic_ns()); });
      }
      if (k == ticks) break;
      msg.seq(static_cast<std::uint64_t>(k));
      msg.sent_at(static_cast<double>(dds::monotonic_ns()));
      if (raw) {
        raw->writer()->write(&msg);
      } else {
        writer->write(msg);
      }
      if (k >= kWarmup) ++res.sent;
    }
    usleep(20'000);  // the last echoes of the listener paths
    {
      std::lock_guard<std::mutex> lock(rec.mu);
      res.received = rec.received;
      res.rtt_us = rec.rtt_us;
      res.fwd_us = rec.fwd_us;
      res.back_us = rec.back_us;
      res.late_b_us = rec.late_b_us;
    }
    close(to_child);  // EOF: the child deletes its participant and exits
    to_child = -1;
    if (ctx) ctx->shutdown();  // while the listeners still exist
    if (raw) raw->shutdown();
  } catch (...) {
    if (to_child >= 0) close(to_child);
    close(from_child);
    if (reap_child(child, 5.0) == -1) clean_shm();
    throw;
  }
  close(from_child);
  const int status = reap_child(child, 10.0);
  if (status == -1) {
    clean_shm();
    child_ok = false;
  } else if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    child_ok = false;
  }
  if (!child_ok) std::cerr << "warning: the echo child did not exit cleanly\n";
  if (g_stop.load()) throw std::runtime_error("interrupted");
  return res;
}

// ---- tables -----------------------------------------------------------------------------

std::string row(const std::string& name, const Summary& s, double scale = 1.0, int dec = 1) {
  return "| " + name + " | " + std::to_string(s.n) + " | " + fmt(s.median * scale, dec) + " | " +
         fmt(s.p99 * scale, dec) + " | " + fmt(s.p999 * scale, dec) + " | " +
         fmt(s.max * scale, dec) + " |";
}

std::vector<double> halves(const std::vector<double>& rtt) {
  std::vector<double> h(rtt);
  for (double& x : h) x *= 0.5;
  return h;
}

void print_pair_table(const PairResult& r, const char* title) {
  std::cout << "\n### " << title << "\n\n"
            << "| measure | samples | median µs | p99 µs | p99.9 µs | max µs |\n"
            << "|---|---|---|---|---|---|\n"
            << row("round trip A→B→A", summarize(r.rtt_us)) << "\n"
            << row("**per hop = RTT/2**", summarize(halves(r.rtt_us))) << "\n"
            << row("one way A→B (measured)", summarize(r.fwd_us)) << "\n"
            << row("one way B→A (measured)", summarize(r.back_us)) << "\n"
            << row("A's pacing loop wake-up lateness", summarize(r.late_a_us)) << "\n\n"
            << r.sent << " pings counted, " << r.received << " echoes back ("
            << fmt(r.lost_pct(), 2) << " % lost).\n";
}

std::string ratio_row(const std::string& name, const Summary& s, const Summary& raw) {
  const double rm = s.median / raw.median;
  const double rp = s.p99 / raw.p99;
  const bool met = rm <= 1.2 && rp <= 1.2;
  return "| " + name + " | " + fmt(s.median, 1) + " | " + fmt(s.p99, 1) + " | " + fmt(rm, 2) +
         " | " + fmt(rp, 2) + " | " + fmt(s.median - raw.median, 1) + " | " +
         (met ? "met" : "**not met**") + " |";
}

}  // namespace

RawPair raw_pair(double seconds, const std::string& qos_file, int domain,
                 const std::string& keystore) {
  const PairResult r = run_pair(Mode::kRaw, seconds, 0.25, qos_file, domain, keystore);
  RawPair out;
  out.hop_us = halves(r.rtt_us);
  out.fwd_us = r.fwd_us;
  out.back_us = r.back_us;
  out.sent = r.sent;
  out.received = r.received;
  out.create_ms_a = static_cast<double>(r.a.created_ns - r.a.create_start_ns) * 1e-6;
  out.create_ms_b = static_cast<double>(r.b.created_ns - r.b.create_start_ns) * 1e-6;
  // From the moment both participants exist to the moment both sides have matched.
  out.discovery_ms = static_cast<double>(std::max(r.a.matched_ns, r.b.matched_ns) -
                                         std::max(r.a.created_ns, r.b.created_ns)) *
                     1e-6;
  return out;
}

int pingpong(const PingPongOptions& o) {
  const std::string qos = o.qos_file.empty() ? default_qos_file() : o.qos_file;
  const std::string dep = o.deployment.empty() ? default_deployment() : o.deployment;
  std::cout << "## tether-dds-bench pingpong (1 kHz, tether_msgs::Command, profile `"
            << kParticipantProfile << "` + `" << kPeriodicProfile << "`, " << qos << ")\n";
  if (o.raw) {
    const PairResult raw = run_pair(Mode::kRaw, o.seconds, o.phase, qos, o.domain);
    print_pair_table(raw, ("--raw: Fast DDS API, echo and receipt in on_data_available, " +
                           fmt(o.seconds, 0) + " s, domain " + std::to_string(o.domain))
                              .c_str());
  }
  if (!o.tether) return 0;

  const PairResult raw = run_pair(Mode::kRaw, o.baseline_seconds, o.phase, qos, o.domain);
  const PairResult cls = run_pair(Mode::kClasses, o.baseline_seconds, o.phase, qos, o.domain);
  const PairResult lp = run_pair(Mode::kLoop, o.seconds, o.phase, qos, o.domain);
  const RunResult run = run_zero_delay(dep, o.run_seconds, o.domain + 1);

  const Summary raw_hop = summarize(halves(raw.rtt_us));
  const Summary cls_hop = summarize(halves(cls.rtt_us));
  const Summary loop_hop = summarize(lp.fwd_us);
  const Summary loop_back = summarize(lp.back_us);
  std::vector<double> d4(run.d_us);
  for (double& x : d4) x *= 0.25;
  const Summary run_hop = summarize(d4);
  const std::string ph = fmt(o.phase, 2);
  const std::string php = fmt(1.0 - o.phase, 2);

  std::cout << "\n### --tether: per hop (domain " << o.domain << "; raw and classes "
            << fmt(o.baseline_seconds, 0) << " s each, loop " << fmt(o.seconds, 0) << " s, run "
            << fmt(o.run_seconds, 0) << " s on domain " << o.domain + 1 << ")\n\n"
            << "| path | samples | median µs | p99 µs | p99.9 µs | max µs | lost % |\n"
            << "|---|---|---|---|---|---|---|\n"
            << row("raw Fast DDS, listener echo: RTT/2", raw_hop) << " " << fmt(raw.lost_pct(), 2)
            << " |\n"
            << row("Tether DdsContext/Writer/Reader, listener echo, no loop: RTT/2", cls_hop) << " "
            << fmt(cls.lost_pct(), 2) << " |\n"
            << row("**Tether host hop: loop write → peer loop take at +" + ph + " T**", loop_hop)
            << " " << fmt(lp.lost_pct(), 2) << " |\n"
            << row("Tether host return hop: take at +" + php + " T", loop_back) << " - |\n"
            << row("Tether host loop round trip (2 hops)", summarize(lp.rtt_us)) << " - |\n"
            << row("`tether run` zero-delay relay: controller d / 4", run_hop) << " - |\n";

  std::cout << "\n### --tether: ratio to the raw per hop (RTT/2, median " << fmt(raw_hop.median, 1)
            << " µs, p99 " << fmt(raw_hop.p99, 1) << " µs); target ≤ 1.20\n\n"
            << "| path | median µs | p99 µs | median ratio | p99 ratio | added median µs | "
               "target |\n"
            << "|---|---|---|---|---|---|---|\n"
            << ratio_row("Tether classes, no loop", cls_hop, raw_hop) << "\n"
            << ratio_row("Tether host hop (+" + ph + " T)", loop_hop, raw_hop) << "\n"
            << ratio_row("`tether run` d / 4", run_hop, raw_hop) << "\n";

  const Summary la = summarize(lp.late_a_us);
  const Summary lb = summarize(lp.late_b_us);
  std::vector<double> beyond(lp.fwd_us);
  for (double& x : beyond) x -= o.phase * 1e3;
  const Summary bs = summarize(beyond);
  // Taken at the tick it was meant for: within half a period after the phase.
  std::size_t on_time = 0;
  for (double x : beyond) on_time += x < 500.0 ? 1 : 0;
  std::cout << "\n### --tether: where the Tether host hop goes (µs)\n\n"
            << "| part | median | p99 | p99.9 | max |\n|---|---|---|---|---|\n"
            << "| pick-up phase (design: the peer takes at its next tick, +" << ph << " T) | "
            << fmt(o.phase * 1e3, 1) << " | " << fmt(o.phase * 1e3, 1) << " | "
            << fmt(o.phase * 1e3, 1) << " | " << fmt(o.phase * 1e3, 1) << " |\n"
            << "| hop − phase (= B's wake lateness − A's wake lateness − A's write) | "
            << fmt(bs.median) << " | " << fmt(bs.p99) << " | " << fmt(bs.p999) << " | "
            << fmt(bs.max) << " |\n"
            << "| B (taking loop) wake-up lateness | " << fmt(lb.median) << " | " << fmt(lb.p99)
            << " | " << fmt(lb.p999) << " | " << fmt(lb.max) << " |\n"
            << "| A (publishing loop) wake-up lateness | " << fmt(la.median) << " | " << fmt(la.p99)
            << " | " << fmt(la.p999) << " | " << fmt(la.max) << " |\n\n"
            << on_time << " of " << beyond.size() << " echoed pings ("
            << fmt(beyond.empty()
                       ? std::nan("")
                       : 100.0 * static_cast<double>(on_time) / static_cast<double>(beyond.size()),
                   2)
            << " %) were taken at the peer tick they were meant for; a ping that misses it is "
               "taken a period later or overwritten by the next (keep-last 1: counted lost).\n";

  const Summary d = summarize(run.d_us);
  std::cout << "\n### --tether: `tether run " << dep
            << "` with relay round_trip constant 0: the controller's d (controller.csv, "
               "t ≥ metrics_from_s)\n\n"
            << "| rows | active, not safe | safe rows | d median µs | d p99 µs | d p99.9 µs | "
               "d max µs | controller safe episodes | relay late | exit |\n"
            << "|---|---|---|---|---|---|---|---|---|---|\n"
            << "| " << run.rows << " | " << run.active << " | " << run.safe << " | "
            << fmt(d.median) << " | " << fmt(d.p99) << " | " << fmt(d.p999) << " | " << fmt(d.max)
            << " | " << run.safe_episodes << " | " << run.relay_late << " | " << run.exit_status
            << (run.failed ? " (failed)" : "") << " |\n";
  return 0;
}

int echo_child(const EchoOptions& o) {
  install_stop_handlers();
  prctl(PR_SET_PDEATHSIG, SIGTERM);  // the parent's death stops us cleanly too
  Mode mode = Mode::kLoop;
  if (o.mode == "raw") {
    mode = Mode::kRaw;
  } else if (o.mode == "classes") {
    mode = Mode::kClasses;
  } else if (o.mode != "loop") {
    std::cerr << "_echo: unknown mode " << o.mode << "\n";
    return 2;
  }
  Ready ready;
  try {
    std::unique_ptr<RawSide> raw;
    OnData raw_echo([&](fdds::DataReader* r) {
      take_all(r, [&](Command& c) {
        c.header().delivered_at(static_cast<double>(dds::monotonic_ns()));
        raw->writer()->write(&c);
      });
    });
    std::unique_ptr<dds::DdsContext> ctx;
    std::unique_ptr<CmdWriter> writer;
    std::unique_ptr<CmdReader> reader;
    Command echo;
    const Properties props = security_properties(o.keystore, kSideB);
    ready.create_start_ns = dds::monotonic_ns();
    if (mode == Mode::kRaw) {
      raw = std::make_unique<RawSide>(o.qos_file, o.domain, "bench/b", kPong, kPing, &raw_echo,
                                      props);
    } else {
      ctx = std::make_unique<dds::DdsContext>(profiles(o.qos_file, o.domain, props), "bench/b");
      writer = std::make_unique<CmdWriter>(*ctx, kPong, kPeriodicProfile);
      reader = std::make_unique<CmdReader>(*ctx, kPing, kPeriodicProfile);
    }
    OnData classes_echo([&](fdds::DataReader*) {
      reader->take_each([&](const Command& c) {
        echo = c;
        echo.header().delivered_at(static_cast<double>(dds::monotonic_ns()));
        writer->write(echo);
      });
    });
    const Finally shut([&] {
      if (ctx) ctx->shutdown();
      if (raw) raw->shutdown();
    });
    auto matched = [&] {
      return raw ? raw->matched() : writer->matched() > 0 && reader->status().matched > 0;
    };
    ready.created_ns = dds::monotonic_ns();
    const std::int64_t give_up =
        dds::monotonic_ns() + static_cast<std::int64_t>(kDiscoveryTimeoutS * 1e9);
    while (!matched()) {
      if (g_stop.load() || dds::monotonic_ns() > give_up) {
        write_all(kToParent, &ready, sizeof ready);
        return 4;
      }
      usleep(500);
    }
    ready.matched_ns = dds::monotonic_ns();
    if (mode == Mode::kClasses) {
      reader->raw()->set_listener(&classes_echo, fdds::StatusMask::data_available());
    }
    ready.ready = kReady;
    write_all(kToParent, &ready, sizeof ready);
    Start start;
    if (read_all(kFromParent, &start, sizeof start, -1)) {
      if (mode == Mode::kLoop) {
        dds::set_minimal_timer_slack();
        dds::PeriodicLoop loop(start.epoch_ns + std::llround(o.phase * kPeriodNs), kPeriodNs);
        for (long k = 0; k <= start.ticks + 1 && !g_stop.load(); ++k) {
          const std::int64_t late = loop.wait(k);
          reader->take_each([&](const Command& c) {
            echo = c;
            echo.header().delivered_at(static_cast<double>(dds::monotonic_ns()));
            echo.f_cs()[0] = static_cast<double>(late);
            writer->write(echo);
          });
        }
      } else {
        char byte = 0;
        read_all(kFromParent, &byte, 1, -1);  // until EOF: the parent is done
      }
    }
    if (ctx) ctx->shutdown();  // while the listeners still exist
    if (raw) raw->shutdown();
  } catch (const std::exception& e) {
    std::cerr << "_echo: " << e.what() << "\n";
    if (ready.ready != kReady) write_all(kToParent, &ready, sizeof ready);
    return 1;
  }
  return 0;
}

}  // namespace tether::bench
