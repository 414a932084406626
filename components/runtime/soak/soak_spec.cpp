#include "runtime/soak/soak_spec.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "common/param_error.h"
#include "runtime/config/deployment_loader.h"
#include "runtime/config/relay_fault_loader.h"
#include "runtime/graph/graph.h"

namespace tether::soak {
namespace fs = std::filesystem;
using runtime::DeploymentError;
using runtime::MapReader;

namespace {

// The words a relay fault's `channels:` may use in this deployment.
runtime::ChannelNames relay_channels(const runtime::Deployment& d, const std::string& relay) {
  // The six-section form's relay has its section at the top level, and the channel groups
  // (commands, measurements) that form has always had.
  const runtime::InstanceSpec* r = d.find(relay);
  if (r && r->key == "relay") return runtime::shorthand_channel_names();
  runtime::ChannelNames names;
  std::uint64_t all = 0, bit = 1;
  for (const runtime::ConnectionSpec& c : d.connections) {
    if (c.via != relay) continue;
    names.emplace_back(c.channel, bit);
    all |= bit;
    bit <<= 1;
  }
  names.emplace_back("all", all);
  return names;
}

std::string seconds(double s) {
  std::ostringstream os;
  os << s << " s";
  return os.str();
}

// Default bound on recovery after a fault's end: a restart includes a new participant's
// discovery on a loaded 2-core machine; everything else is a matter of the next samples.
double default_bound(FaultSite site) {
  return site == FaultSite::kKill ? 15.0 : 2.0;
}

// Whether some consumer guards its input from `instance`: a stale one puts it in safe mode.
// A component whose output is a held law (the operator's, the environment's) leaves its
// consumer with the last law, which is not unsafe.
bool guarded(const runtime::Deployment& d, const std::string& instance) {
  const runtime::Graph g(d);
  for (const runtime::GraphEdge& e : g.edges()) {
    if (g.nodes()[e.from].name() == instance && e.in->policy().safe_when_stale) return true;
  }
  const std::size_t i = g.index(instance);
  return i != runtime::GraphEdge::kNone && g.nodes()[i].channels != nullptr;
}

// The delay of the channels a fault acts on, at time t (the smallest).
double channel_delay(const runtime::Deployment& d, const RelayFault& r, const std::string& relay) {
  double least = 1e9;
  std::size_t i = 0;
  for (const runtime::ConnectionSpec& c : d.connections) {
    if (c.via != relay) continue;
    if (r.on(i++)) least = std::min(least, c.delay.profile->value(r.at_s));
  }
  return least;
}

// The staleness bound of the inputs a relay fault's channels feed (the smallest): what a gap
// on them must exceed to put their consumer in safe mode (framework/port.h, kDeployment).
double channel_bound(const runtime::Deployment& d, const RelayFault& r, const std::string& relay) {
  const runtime::Graph g(d);
  double least = 1e9;
  for (const runtime::GraphEdge& e : g.edges()) {
    if (e.relay == runtime::GraphEdge::kNone || g.nodes()[e.relay].name() != relay) continue;
    if (!r.on(e.channel) || !e.in->policy().safe_when_stale) continue;
    least = std::min(least, d.dds.max_input_age_s + g.channel_spread(e));
  }
  return least;
}

// Whether the fault must put some component into safe mode: it does when it leaves an input
// older than its bound (dds.max_input_age_s on a direct connection, or up to
// dds.max_input_age_cap_s on a watch that follows the round trip; plus the channel's own delay
// spread through a relay).
bool default_expect_safe(const SoakFault& f, const runtime::Deployment& d,
                         const std::string& relay) {
  const bool guarded = soak::guarded(d, f.component);
  const double direct = std::max(d.dds.max_input_age_s, d.dds.max_input_age_cap_s);
  const double max_age = f.site == FaultSite::kRelay ? channel_bound(d, f.relay, relay) : direct;
  switch (f.site) {
    case FaultSite::kKill:
      return guarded;
    case FaultSite::kMute:
      return guarded && f.duration_s > max_age;
    case FaultSite::kRelay:
      break;
  }
  const RelayFault& r = f.relay;
  switch (r.kind) {
    case FaultKind::kBlackout:
      return r.duration_s > max_age;
    case FaultKind::kBurstLoss:
      return r.burst_s > max_age;
    case FaultKind::kSpike: {
      // At its onset a spike leaves a gap of (factor - 1) tau on each path it affects.
      const double gap = (r.factor - 1.0) * channel_delay(d, r, relay);
      return gap > 2.0 * max_age;
    }
    default:
      return false;
  }
}

void parse_constraints(const MapReader& m, Constraints& c) {
  const auto opt = [&m](const MapReader& r, const std::string& key, std::optional<double>& v) {
    if (!r.has(key)) return;
    v = r.number(key);
    if (!(*v >= 0.0)) r.fail(key, "must be >= 0 (got " + to_text(*v) + ")");
  };
  if (m.has("deadline_misses")) {
    const MapReader dm = m.map("deadline_misses");
    opt(dm, "max_per_topic", c.deadline_misses_max);
    opt(dm, "max_percent", c.deadline_misses_max_percent);
    if (!c.deadline_misses_max && !c.deadline_misses_max_percent) {
      dm.fail("", "needs max_per_topic or max_percent");
    }
    dm.finish();
  }
  opt(m, "input_age_p99_ms", c.input_age_p99_ms);
  opt(m, "delay_model_error_p99_ms", c.delay_model_error_p99_ms);
  if (m.has("tracking")) {
    const MapReader t = m.map("tracking");
    opt(t, "rms_xm_minus_xs_m", c.rms_xm_minus_xs_m);
    opt(t, "max_xm_minus_xs_m", c.max_xm_minus_xs_m);
    opt(t, "rms_xm_minus_xt_m", c.rms_xm_minus_xt_m);
    opt(t, "max_xm_minus_xt_m", c.max_xm_minus_xt_m);
    t.finish();
  }
  c.no_unscheduled_restarts = m.boolean_or("no_unscheduled_restarts", false);
  opt(m, "rss_growth_mb", c.rss_growth_mb);
  opt(m, "cpu_cores", c.cpu_cores);
  m.finish();  // an unknown constraint is an error here
}

std::string list(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

SoakFault parse_fault(const MapReader& m, const runtime::Deployment& d, double duration,
                      const SoakSpec& s) {
  SoakFault f;
  f.kind = m.text("kind");
  if (f.kind == "kill" || f.kind == "mute") {
    f.site = f.kind == "kill" ? FaultSite::kKill : FaultSite::kMute;
    f.component = m.text("component");
    if (std::find(s.components.begin(), s.components.end(), f.component) == s.components.end()) {
      m.fail("component",
             "unknown component '" + f.component + "' (one of " + list(s.components) + ")");
    }
    f.at_s = m.number("at");
    if (!(f.at_s > 0.0)) m.fail("at", "must be > 0 (got " + to_text(f.at_s) + ")");
    if (f.site == FaultSite::kMute) {
      f.duration_s = m.number("duration");
      if (!(f.duration_s > 0.0)) {
        m.fail("duration", "must be > 0 (got " + to_text(f.duration_s) + ")");
      }
    }
  } else {
    FaultKind k;
    if (!fw::relay_fault_kind(f.kind, k)) {
      std::string kinds;
      for (const std::string& c : fw::relay_fault_kind_names()) kinds += c + ", ";
      m.fail("kind", "must be one of " + kinds + "kill, mute (got '" + f.kind + "')");
    }
    if (s.relay.empty()) m.fail("kind", "a " + f.kind + " fault needs a relay in the deployment");
    if (m.has("component")) {
      const std::string c = m.text("component");
      if (c != s.relay) {
        m.fail("component", "a " + f.kind + " fault is the relay's (got '" + c + "')");
      }
    }
    f.component = s.relay;
    f.relay = runtime::parse_relay_fault(m, relay_channels(d, s.relay));
    f.at_s = f.relay.at_s;
    f.duration_s = f.relay.duration_s;
  }
  runtime::check_fault_in_run(m, f.at_s, f.end_s(), duration);
  f.recover_within_s = m.number_or("recover_within_s", default_bound(f.site));
  if (!(f.recover_within_s > 0.0)) {
    m.fail("recover_within_s", "must be > 0 (got " + to_text(f.recover_within_s) + ")");
  }
  f.expect_safe = m.boolean_or("expect_safe", default_expect_safe(f, d, s.relay));
  m.finish();
  return f;
}

}  // namespace

std::string SoakFault::describe() const {
  std::ostringstream os;
  switch (site) {
    case FaultSite::kKill:
      return "kill -9 " + component + ", then restart";
    case FaultSite::kMute:
      return component + " stops publishing for " + seconds(duration_s);
    case FaultSite::kRelay:
      break;
  }
  const RelayFault& r = relay;
  switch (r.kind) {
    case FaultKind::kLoss:
      os << "loss " << r.probability * 100 << " %";
      break;
    case FaultKind::kBurstLoss:
      os << "burst loss " << r.burst_s * 1e3 << " ms every " << r.every_s * 1e3 << " ms";
      break;
    case FaultKind::kDuplicate:
      os << "duplicates " << r.probability * 100 << " %";
      break;
    case FaultKind::kReorder:
      os << "reordering " << r.probability * 100 << " % by " << r.by_s * 1e3 << " ms";
      break;
    case FaultKind::kSpike:
      os << "delay spike x" << r.factor;
      break;
    case FaultKind::kFastFall:
      os << "delay +" << r.peak_s * 1e3 << " ms falling at " << r.rate << " s/s";
      break;
    case FaultKind::kBlackout:
      os << "blackout";
      break;
  }
  if (r.channels != 0x0f && r.channels != ~0ULL) {
    os << " (channels 0x" << std::hex << r.channels << std::dec << ")";
  }
  os << " for " << seconds(duration_s);
  return os.str();
}

SoakSpec load_soak_spec(const std::string& path, const std::vector<std::string>& overrides,
                        std::optional<double> duration) {
  runtime::Source src;
  if (!fs::is_regular_file(path)) throw DeploymentError(path + ": cannot open soak spec");
  const YAML::Node root = runtime::load_tree(path, overrides, src);
  const MapReader top(src, root, "");
  SoakSpec s;
  s.source_path = path;
  s.name = top.text_or("name", fs::path(path).stem().string());
  const std::string dep = top.text("deployment");
  const fs::path dp =
      fs::path(dep).is_absolute() ? fs::path(dep) : fs::path(path).parent_path() / dep;
  if (!fs::exists(dp)) top.fail("deployment", "no such file: " + dp.string());
  s.deployment = dp.lexically_normal().string();
  s.duration_s = top.number("duration_s");
  if (duration) s.duration_s = *duration;
  if (!(s.duration_s > 0.0)) {
    top.fail("duration_s", "must be > 0 (got " + to_text(s.duration_s) + ")");
  }
  if (top.has("set")) {
    const YAML::Node n = top.node("set");
    if (!n.IsSequence()) src.fail(n, "set", "must be a list of KEY=VALUE strings");
    for (std::size_t i = 0; i < n.size(); ++i) {
      if (!n[i].IsScalar() || n[i].Scalar().find('=') == std::string::npos) {
        src.fail(n[i], "set[" + std::to_string(i) + "]", "must be a KEY=VALUE string");
      }
      s.overrides.push_back(n[i].Scalar());
    }
  }
  const double seed = top.number_or("seed", 1.0);
  if (!(seed >= 0.0 && seed == std::floor(seed) && seed < 9e15)) {
    top.fail("seed", "must be a whole number >= 0 (got " + to_text(seed) + ")");
  }
  s.seed = static_cast<std::uint64_t>(seed);
  s.progress_s = top.number_or("progress_s", s.progress_s);
  if (!(s.progress_s > 0.0)) top.fail("progress_s", "must be > 0");
  s.rss_warmup_s = top.number_or("rss_warmup_s", s.rss_warmup_s);
  if (!(s.rss_warmup_s >= 0.0)) top.fail("rss_warmup_s", "must be >= 0");
  parse_constraints(top.map("constraints"), s.constraints);

  // The deployment as the components will load it, without faults: errors in it surface now.
  runtime::Deployment d;
  std::vector<std::string> dep_over = s.overrides;
  dep_over.push_back("duration_s=" + to_text(s.duration_s));
  try {
    d = runtime::load_deployment(s.deployment, dep_over);
  } catch (const DeploymentError& e) {
    throw DeploymentError(path + ": deployment: " + e.what());
  }
  s.period_s = d.period_s;
  s.axes = d.axes;
  s.components = d.instance_names();
  for (const runtime::InstanceSpec& i : d.components) {
    if (s.relay.empty() && i.params->clone()->channel_settings()) {
      s.relay = i.name;
      s.relay_key = i.key;
    }
  }
  YAML::Node relay_faults(YAML::NodeType::Sequence);
  if (top.has("faults")) {
    const YAML::Node list = top.node("faults");
    if (!list.IsSequence()) src.fail(list, "faults", "must be a list of faults");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const MapReader m(src, list[i], "faults[" + std::to_string(i) + "]");
      SoakFault f = parse_fault(m, d, s.duration_s, s);
      if (f.site == FaultSite::kRelay) {
        YAML::Node copy = YAML::Clone(list[i]);
        copy.remove("recover_within_s");
        copy.remove("expect_safe");
        copy.remove("component");
        relay_faults.push_back(copy);
      }
      s.faults.push_back(f);
    }
  }
  std::stable_sort(s.faults.begin(), s.faults.end(),
                   [](const SoakFault& a, const SoakFault& b) { return a.at_s < b.at_s; });
  top.finish();
  YAML::Emitter e;
  e << YAML::Flow << relay_faults;
  s.relay_faults_yaml = e.c_str();
  // The components will parse exactly this: make sure they accept it.
  try {
    runtime::load_deployment(s.deployment, deployment_overrides(s));
  } catch (const DeploymentError& err) {
    throw DeploymentError(path + ": faults: " + err.what());
  }
  return s;
}

std::vector<std::string> deployment_overrides(const SoakSpec& s) {
  std::vector<std::string> o = s.overrides;
  o.push_back("duration_s=" + to_text(s.duration_s));
  if (!s.relay.empty()) {
    o.push_back(s.relay_key + ".faults=" + s.relay_faults_yaml);
    o.push_back(s.relay_key + ".fault_seed=" + std::to_string(s.seed));
  }
  return o;
}

}  // namespace tether::soak
