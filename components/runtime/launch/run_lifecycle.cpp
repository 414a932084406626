#include "runtime/launch/run_lifecycle.h"

#include <poll.h>

#include <stdexcept>

namespace tether::launch {
namespace {

std::int64_t ns(double s) {
  return static_cast<std::int64_t>(s * 1e9);
}

}  // namespace

// What a hook may do to the members while the run is on (a soak's faults).
class Lifecycle::Control final : public RunControl {
 public:
  explicit Control(Lifecycle& l) : l_(l) {}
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
    for (const Member& m : l_.members_) {
      if (m.name() == name) return m.process;
    }
    return nullptr;
  }
  Lifecycle& l_;
};

Lifecycle::Lifecycle(MemberKind& kind, LifecyclePolicy policy, LogTail& tail, Upstream* upstream,
                     std::shared_ptr<spdlog::logger> log)
    : kind_(kind),
      policy_(std::move(policy)),
      tail_(tail),
      upstream_(upstream),
      log_(std::move(log)) {}

void Lifecycle::add(std::unique_ptr<ChildProcess> p) {
  procs_.push_back(std::move(p));
  members_.push_back(Member{procs_.back().get()});
}

std::vector<Lifecycle::Line> Lifecycle::poll(int ms) {
  std::vector<std::string> up_lines;
  const auto lines = poll_lines(procs_, ms, upstream_ ? upstream_->input() : nullptr, &up_lines);
  from_upstream_ = Upstream::messages(up_lines);
  std::vector<Line> out;
  for (const auto& [p, text] : lines) {
    std::string why;
    auto m = protocol::parse(text, &why);
    if (!m) {
      // Not the protocol (a library's stray output on stdout): said, never acted on.
      if (log_) log_->debug("{}: {}", p->name(), why);
      continue;
    }
    for (Member& member : members_) {
      if (member.process == p) out.push_back({&member, std::move(*m)});
    }
  }
  tail_.pump(stderr);
  return out;
}

bool Lifecycle::upstream_stops() const {
  if (!upstream_) return false;
  for (const auto& m : from_upstream_) {
    if (m.word == protocol::Word::kStop) return true;
  }
  return upstream_->gone();
}

void Lifecycle::fail(std::string what) {
  if (!what.empty()) failures_.push_back(std::move(what));
}

bool Lifecycle::all(bool Member::*flag) const {
  for (const Member& m : members_) {
    if (!(m.*flag)) return false;
  }
  return true;
}

double Lifecycle::since_epoch_s() const {
  return static_cast<double>(monotonic_now_ns() - epoch_ns_) * 1e-9;
}

// ---- Starting, Discovering, AwaitingStart ----

bool Lifecycle::start() {
  phase_ = Phase::kStarting;
  fail(kind_.before_start());
  for (int attempt = 1; failures_.empty(); ++attempt) {
    start_members(!policy_.first.empty());
    if (failures_.empty()) discover();
    if (failures_.empty() || !again_after_discovery(attempt)) break;
  }
  if (failures_.empty() && upstream_) await_start();
  if (!failures_.empty()) {
    refuse();
    return false;
  }
  begin();
  return true;
}

// A discovery that did not complete, as the first failure, with attempts left: every member
// is stopped and started afresh (new participants, new handshakes), and the attempt's
// failures are said as warnings. Nothing has run yet, so nothing is lost.
bool Lifecycle::again_after_discovery(int attempt) {
  // The first failure: a member never answering goes before it (report_silent_members).
  const bool discovery = !failures_.empty() && failures_.front() == discovery_failure_;
  if (!discovery || attempt >= policy_.discovery_attempts) return false;
  if (interrupted() || upstream_stops()) return false;
  for (Member& m : members_) kind_.stop(m);
  stop_all(procs_, policy_.refused_grace_s);
  tail_.pump(stderr);
  if (log_) {
    for (const std::string& f : failures_) log_->warn("{}", f);
    log_->warn(
        "{}: discovery did not complete; starting every one of its {} again (attempt {} of {})",
        policy_.run_name, kind_.members(), attempt + 1, policy_.discovery_attempts);
  }
  failures_.clear();
  discovery_failure_.clear();
  for (Member& m : members_) {
    m.process->forget_exit();  // a new attempt at the start, not a restart
    m = Member{m.process};
  }
  return true;
}

void Lifecycle::start_members(bool first_only) {
  for (Member& m : members_) {
    if (!policy_.first.empty() && (m.name() == policy_.first) != first_only) continue;
    try {
      m.process->start();
    } catch (const std::exception& e) {
      fail(kind_.start_error(m, e.what()));
    }
  }
  rest_started_ = !first_only;
}

void Lifecycle::discover() {
  phase_ = Phase::kDiscovering;
  const std::int64_t now = monotonic_now_ns();
  const std::int64_t until = now + ns(policy_.ready_bound_s);
  const std::int64_t up_until = now + ns(policy_.up_bound_s);
  while (!all(&Member::ready) && failures_.empty()) {
    for (const Line& l : poll(50)) on_discovery_message(*l.member, l.message);
    check_early_exits();
    fail(kind_.check());
    if (upstream_stops()) fail("stopped by deploy");
    if (interrupted()) fail("interrupted");
    // A member that never answered is the cause when the others then fail their discovery.
    if (policy_.up_bound_s > 0 && (!failures_.empty() || monotonic_now_ns() > up_until)) {
      report_silent_members();
    }
    if (failures_.empty() && monotonic_now_ns() > until) {
      std::vector<const Member*> missing;
      for (const Member& m : members_) {
        if (!m.ready) missing.push_back(&m);
      }
      fail(kind_.not_ready(missing));
    }
  }
}

void Lifecycle::on_discovery_message(Member& m, const protocol::Message& msg) {
  switch (msg.word) {
    case protocol::Word::kUp:
      m.up = true;
      break;
    case protocol::Word::kReady:
      m.ready = true;
      break;
    case protocol::Word::kServerUp:
      if (!rest_started_) start_members(false);
      break;
    case protocol::Word::kFailed: {
      std::string what = kind_.failed(m, msg.text);
      if (failures_.empty() && kind_.discovery_failure(msg.text)) discovery_failure_ = what;
      fail(std::move(what));
      break;
    }
    default:
      break;
  }
}

// A member that exits before the start: the first such exit is the failure.
void Lifecycle::check_early_exits() {
  for (Member& m : members_) {
    if (m.ended || m.process->pid() <= 0 || !m.process->reap()) continue;
    m.ended = true;
    // What it said before it exited may still be in its pipe: a FAILED it gave is the cause.
    // Its own lines only: another member's, or deploy's, wait for the next poll.
    std::vector<std::string> left;
    m.process->read_lines(left);
    for (const std::string& text : left) {
      if (const auto msg = protocol::parse(text)) on_discovery_message(m, *msg);
    }
    tail_.pump(stderr);
    if (failures_.empty()) fail(kind_.ended_early(m, phase_));
  }
}

void Lifecycle::report_silent_members() {
  for (Member& m : members_) {
    if (m.up || m.silent || m.process->pid() <= 0 || m.process->exited()) continue;
    failures_.insert(failures_.begin(), kind_.never_answered(m));
    m.silent = true;  // reported once
  }
}

void Lifecycle::await_start() {
  phase_ = Phase::kAwaitingStart;
  upstream_->tell(protocol::ready());
  const std::int64_t until = monotonic_now_ns() + ns(policy_.start_bound_s);
  bool started = false;
  while (!started && failures_.empty()) {
    poll(50);  // nothing is expected of the members until the start
    for (const auto& m : from_upstream_) {
      if (m.word != protocol::Word::kStart) continue;
      // Deploy's epoch is wall-clock time, the one clock hosts share: on this host's
      // monotonic clock it is as far ahead of now as it is of the wall clock's now.
      epoch_ns_ = monotonic_now_ns() + (m.epoch_ns - realtime_now_ns());
      started = true;
    }
    check_early_exits();
    fail(kind_.check());
    if (!started && upstream_stops()) fail("stopped by deploy");
    if (interrupted()) fail("interrupted");
    if (!started && monotonic_now_ns() > until) fail("no START from deploy");
  }
}

void Lifecycle::refuse() {
  phase_ = Phase::kRefused;
  for (Member& m : members_) kind_.stop(m);
  stop_all(procs_, policy_.refused_grace_s);
  tail_.pump(stderr);
}

// ---- Running, Stopping ----

void Lifecycle::begin() {
  phase_ = Phase::kRunning;
  // One epoch for all, a little ahead, so every member is waiting on it when it comes.
  if (!upstream_) epoch_ns_ = monotonic_now_ns() + ns(policy_.epoch_lead_s);
  sent_epoch_ns_ =
      policy_.wall_clock_epoch ? realtime_now_ns() + ns(policy_.epoch_lead_s) : epoch_ns_;
  for (Member& m : members_) m.process->send(protocol::format(protocol::start(sent_epoch_ns_)));
}

void Lifecycle::run(const LaunchHooks& hooks) {
  const double allowance = policy_.end_allowance_s;
  const std::int64_t deadline = epoch_ns_ + ns(policy_.duration_s + allowance);
  Control control(*this);
  while (!all(&Member::ended) && !all(&Member::done)) {
    if (hooks.on_tick) hooks.on_tick(since_epoch_s(), control);
    for (const Line& l : poll(policy_.run_poll_ms)) on_running_message(*l.member, l.message);
    if (upstream_stops()) stop_members();
    check_exits();
    const std::string trouble = kind_.check();
    if (!trouble.empty()) record(trouble, false);
    if (stop_at_ns_ > 0 && monotonic_now_ns() >= stop_at_ns_) stop_members();
    if (interrupted()) {
      if (policy_.interrupt_fails && phase_ == Phase::kRunning) fail("interrupted");
      stop_members();
    }
    if (monotonic_now_ns() > deadline) {
      fail(kind_.overran(static_cast<int>(allowance)));
      break;
    }
  }
  finish();
}

void Lifecycle::on_running_message(Member& m, const protocol::Message& msg) {
  if (msg.word == protocol::Word::kDone) m.done = true;
  if (msg.word == protocol::Word::kFailed) record(kind_.failed(m, msg.text), false);
  if (msg.word == protocol::Word::kDiverged && !diverged_) {
    diverged_ = true;
    diverged_at_s_ = msg.seconds;
    if (log_) {
      log_->warn("{} diverged at {:.3f} s{}: stopping the run", policy_.run_name, diverged_at_s_,
                 kind_.where(m));
    }
    if (upstream_) upstream_->tell(msg);
    stop_members();
  }
}

void Lifecycle::check_exits() {
  for (Member& m : members_) {
    if (m.ended || !m.process->reap()) continue;
    m.ended = true;
    const std::string what = kind_.ended(m, phase_, since_epoch_s());
    if (what.empty() || restart(m, what)) continue;
    record(what, true);
  }
}

// A member that died is started again when the policy says so and the run is still on.
bool Lifecycle::restart(Member& m, const std::string& what) {
  if (!policy_.restart || interrupted() || diverged_ || phase_ != Phase::kRunning) return false;
  if (log_) log_->warn("{}; restarting it", what);
  try {
    m.process->start();
  } catch (const std::exception& e) {
    record(what + "; restarting it failed: " + e.what(), true);
    return true;
  }
  m.process->send(protocol::format(protocol::start(sent_epoch_ns_)));
  m.ended = false;
  m.done = false;
  return true;
}

// A failure of the running run: said at once (upstream too), then every member is stopped;
// after a death, only once the others had a moment to react (that is what safe mode is for).
void Lifecycle::record(const std::string& what, bool grace) {
  failures_.push_back(what);
  if (log_ && policy_.log_failures) log_->error("{}", what);
  if (upstream_) upstream_->tell(protocol::failed(what));
  if (grace && policy_.death_grace_ms > 0) {
    if (stop_at_ns_ == 0) stop_at_ns_ = monotonic_now_ns() + ns(policy_.death_grace_ms * 1e-3);
  } else {
    stop_members();
  }
}

void Lifecycle::stop_members() {
  if (phase_ != Phase::kRunning) return;
  phase_ = Phase::kStopping;
  if (log_ && !policy_.stop_note.empty()) log_->warn("{}", policy_.stop_note);
  for (Member& m : members_) kind_.stop(m);
}

// Every process reaped: those that said DONE get the grace to exit on their own first.
void Lifecycle::finish() {
  if (all(&Member::done)) {
    const std::int64_t until = monotonic_now_ns() + ns(policy_.final_grace_s);
    while (!all(&Member::ended) && monotonic_now_ns() < until) {
      poll(20);
      for (Member& m : members_) m.ended = m.ended || m.process->reap();
    }
  }
  stop_all(procs_, policy_.final_grace_s);
  tail_.pump(stderr);
  phase_ = Phase::kStopped;
}

}  // namespace tether::launch
