#include "runtime/monitor/monitor_store.h"

#include <nlohmann/json.hpp>

#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "runtime/monitor/decimator.h"

namespace tether::monitor {
namespace {

// Rows a frame reads per lock: about 100 µs of work, so a listener waits no longer.
constexpr std::uint64_t kChunk = 4096;

const char* state_name(std::uint8_t s) {
  static const char* names[] = {"starting", "ready", "running", "safe", "stopped"};
  return s < 5 ? names[s] : "unknown";
}

}  // namespace

std::int64_t monotonic_now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

void append_number(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  char buf[32];
  const int n = std::snprintf(buf, sizeof buf, "%.7g", v);
  out.append(buf, static_cast<std::size_t>(n));
}

MonitorStore::MonitorStore(const RunMeta& meta, double history_s)
    : meta_(meta), health_(meta.components.size()) {
  if (meta_.streams.empty()) meta_.streams = curated_streams();
  // 10 % more than the history, so a frame being read is never overwritten under it.
  const auto rows = static_cast<std::size_t>(std::ceil(1.1 * history_s / meta.period_s)) + 16;
  curated_at_.fill(StreamColumn::kNone);
  for (std::size_t i = 0; i < meta_.streams.size(); ++i) {
    const StreamSpec& s = meta_.streams[i];
    std::vector<std::string> names;
    for (const StreamColumn& c : s.columns) names.push_back(c.name);
    streams_.emplace_back(s.name, std::move(names), rows);
    if (s.curated) curated_at_[s.curated_index] = i;
  }
}

void MonitorStore::push(Stream s, double t, const float* v) {
  const std::size_t i = curated_at_[static_cast<std::size_t>(s)];
  if (i != StreamColumn::kNone) push(i, t, v);
}

void MonitorStore::push(std::size_t stream, double t, const float* v) {
  std::lock_guard<std::mutex> lock(mu_);
  streams_[stream].push(t, v);
}

std::size_t MonitorStore::component_index(const std::string& name) const {
  for (std::size_t c = 0; c < meta_.components.size(); ++c) {
    if (meta_.components[c] == name) return c;
  }
  return meta_.components.size();
}

void MonitorStore::heard(std::size_t c, std::int64_t now_ns) {
  if (c >= health_.size()) return;
  std::lock_guard<std::mutex> lock(mu_);
  health_[c].data_seen = true;
  health_[c].last_heard_ns = now_ns;
}

void MonitorStore::set_alive(std::size_t c, int alive, bool lost_now) {
  if (c >= health_.size()) return;
  std::lock_guard<std::mutex> lock(mu_);
  health_[c].alive = alive;
  if (lost_now) ++health_[c].monitor_liveliness_lost;
}

void MonitorStore::set_health(std::size_t c, const ComponentStatus& h) {
  if (c >= health_.size()) return;
  std::lock_guard<std::mutex> lock(mu_);
  ComponentStatus& s = health_[c];
  s.health_seen = true;
  s.state = h.state;
  s.deadline_misses = h.deadline_misses;
  s.liveliness_lost = h.liveliness_lost;
  s.safe_episodes = h.safe_episodes;
  s.max_input_age_ms = h.max_input_age_ms;
  s.stamp = h.stamp;
}

void MonitorStore::set_replay_verdict(std::size_t c, const ComponentStatus& s) {
  if (c >= health_.size()) return;
  std::lock_guard<std::mutex> lock(mu_);
  health_[c] = s;
}

double MonitorStore::latest_time() const {
  std::lock_guard<std::mutex> lock(mu_);
  double t = 0.0;
  for (const auto& s : streams_) t = std::max(t, s.last_time());
  return t;
}

std::uint64_t MonitorStore::pushed(Stream s) const {
  const std::size_t i = curated_at_[static_cast<std::size_t>(s)];
  if (i == StreamColumn::kNone) return 0;
  std::lock_guard<std::mutex> lock(mu_);
  return streams_[i].pushed();
}

MonitorStore::Progress MonitorStore::progress(const Progress& since, double& oldest) const {
  std::lock_guard<std::mutex> lock(mu_);
  Progress now;
  now.pushed.resize(streams_.size());
  oldest = std::numeric_limits<double>::infinity();
  for (std::size_t s = 0; s < streams_.size(); ++s) {
    const StreamRing& ring = streams_[s];
    const std::uint64_t before = s < since.pushed.size() ? since.pushed[s] : 0;
    now.pushed[s] = ring.pushed();
    now.latest = std::max(now.latest, ring.last_time());
    if (now.pushed[s] > before)
      oldest = std::min(oldest, ring.time(std::max(before, ring.first())));
  }
  return now;
}

std::string MonitorStore::frame_json(double b, std::int64_t k0, std::size_t n) const {
  std::string out;
  out.reserve(64 + n * 2 * 10 * 24);
  out += "{\"b\":";
  append_number(out, b);
  out += ",\"k0\":" + std::to_string(k0) + ",\"n\":" + std::to_string(n) + ",\"now\":";
  append_number(out, latest_time());
  out += ",\"streams\":{";
  const double from = static_cast<double>(k0) * b;
  const double to = static_cast<double>(k0 + static_cast<std::int64_t>(n)) * b;
  for (std::size_t si = 0; si < streams_.size(); ++si) {
    const StreamRing& ring = streams_[si];
    Decimator dec(b, k0, n, ring.columns().size());
    std::uint64_t i = 0;
    {
      std::lock_guard<std::mutex> lock(mu_);
      i = ring.lower_bound(from);
    }
    for (bool more = true; more;) {
      std::lock_guard<std::mutex> lock(mu_);
      i = std::max(i, ring.first());  // overwritten under us: skip ahead (never happens in 10 %)
      const std::uint64_t end = std::min(ring.pushed(), i + kChunk);
      for (; i < end; ++i) {
        const double t = ring.time(i);
        if (t >= to) {
          more = false;
          break;
        }
        dec.add(t, ring.row(i));
      }
      if (i >= ring.pushed()) more = false;
    }
    if (si) out += ',';
    out += '"';
    out += ring.name();
    out += "\":{";
    for (std::size_t c = 0; c < ring.columns().size(); ++c) {
      if (c) out += ',';
      out += '"' + ring.columns()[c] + "\":[";
      for (std::size_t k = 0; k < n; ++k) {
        if (k) out += ',';
        append_number(out, dec.first(k, c));
        out += ',';
        append_number(out, dec.second(k, c));
      }
      out += ']';
    }
    out += '}';
  }
  out += "}}";
  return out;
}

std::string MonitorStore::status_of(std::size_t c, std::int64_t now_ns) const {
  if (c >= health_.size()) return "unknown";
  std::lock_guard<std::mutex> lock(mu_);
  const ComponentStatus& s = health_[c];
  if (!s.replay_verdict.empty()) return s.replay_verdict;
  if (!s.health_seen && !s.data_seen) return "waiting";
  if (s.health_seen && s.state == 4) return "stopped";
  // Silence is measured against the newest sample from any component, not against the
  // clock: when the monitor itself is descheduled every stream stalls alike, and that is not
  // a component being lost. Everyone silent for long (the run died) is lost all the same.
  std::int64_t newest = 0;
  for (const auto& h : health_) newest = std::max(newest, h.last_heard_ns);
  const double behind_s = s.data_seen ? static_cast<double>(newest - s.last_heard_ns) * 1e-9 : 0;
  const double silent_s = s.data_seen ? static_cast<double>(now_ns - s.last_heard_ns) * 1e-9 : 0;
  if (s.alive == 0 || behind_s > meta_.lost_after_s || silent_s > meta_.all_silent_s) {
    return "lost";
  }
  if (!s.data_seen) return state_name(s.state);
  if (s.health_seen && s.state == 3) return "safe";
  return "ok";
}

// Health and metadata carry names (instances, deployments, paths): nlohmann-json escapes
// them. The frames, numbers only and 30 times a second, keep their own writer.
namespace {
nlohmann::ordered_json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}
}  // namespace

std::string MonitorStore::health_json(std::int64_t now_ns) const {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (std::size_t c = 0; c < health_.size(); ++c) {
    const std::string status = status_of(c, now_ns);
    std::lock_guard<std::mutex> lock(mu_);
    const ComponentStatus& s = health_[c];
    out.push_back(
        {{"name", meta_.components[c]},
         {"status", status},
         {"state", s.health_seen ? state_name(s.state) : ""},
         {"liveliness", s.alive < 0 ? "unknown" : (s.alive > 0 ? "alive" : "lost")},
         {"deadline_misses", s.deadline_misses},
         {"liveliness_lost", s.liveliness_lost + s.monitor_liveliness_lost},
         {"safe_episodes", s.safe_episodes},
         {"max_input_age_ms", number_or_null(s.max_input_age_ms)},
         {"last_heard_ms",
          s.data_seen ? number_or_null(static_cast<double>(now_ns - s.last_heard_ns) * 1e-6)
                      : nlohmann::ordered_json(nullptr)}});
  }
  return out.dump();
}

std::string MonitorStore::meta_json() const {
  nlohmann::ordered_json j;
  j["mode"] = meta_.mode;
  j["deployment"] = meta_.deployment;
  j["source"] = meta_.source;
  j["period_s"] = number_or_null(meta_.period_s);
  j["duration_s"] = number_or_null(meta_.duration_s);
  j["end_s"] = number_or_null(meta_.end_s);
  j["domain"] = meta_.domain;
  nlohmann::ordered_json lo = nlohmann::ordered_json::array(), hi = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < 7; ++i) {
    lo.push_back(number_or_null(meta_.theta_min[i]));
    hi.push_back(number_or_null(meta_.theta_max[i]));
  }
  j["theta_min"] = lo;
  j["theta_max"] = hi;
  j["components"] = meta_.components;
  nlohmann::ordered_json streams = nlohmann::ordered_json::array();
  for (const StreamSpec& s : meta_.streams) {
    nlohmann::ordered_json cols = nlohmann::ordered_json::array();
    for (const StreamColumn& c : s.columns) {
      cols.push_back({{"name", c.name}, {"unit", c.unit}, {"drawn", c.drawn}});
    }
    streams.push_back({{"name", s.name}, {"curated", s.curated}, {"columns", cols}});
  }
  j["streams"] = streams;
  return j.dump();
}

}  // namespace tether::monitor
