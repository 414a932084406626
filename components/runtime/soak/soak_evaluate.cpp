// Computes a soak's result from its folder. Per tick (the control period), the tables give
// each component's safe flag and input age; a component with no row at a tick was down.
#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>

#include "framework/faults.h"
#include "framework/signal.h"
#include "runtime/soak/fault_attribution.h"
#include "runtime/soak/soak_csv.h"
#include "runtime/soak/soak_result.h"
#include "runtime/soak/tracking_norm.h"

namespace tether::soak {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Per-tick arrays of one table, NaN where the component recorded nothing.
struct PerTick {
  std::vector<std::vector<double>> cols;
  std::vector<char> present;
  std::size_t first = 0;  // its first row: before it, nothing is known
  std::size_t end = 0;    // one past its last row
  // Down at k: no row although it had started (a killed component until its restart).
  bool down(std::size_t k) const { return k >= first && !present[k]; }
};

PerTick per_tick(const std::string& path, const std::vector<std::string>& cols, std::size_t n) {
  std::vector<std::string> all = {"k"};
  all.insert(all.end(), cols.begin(), cols.end());
  const Columns c = read_columns(path, all);
  PerTick p;
  p.cols.assign(cols.size(), std::vector<double>(n, kNaN));
  p.present.assign(n, 0);
  const auto& k = c["k"];
  p.first = c.rows ? static_cast<std::size_t>(std::max(0L, std::lround(k[0]))) : n;
  p.end = c.rows
              ? std::min(n, static_cast<std::size_t>(std::max(0L, std::lround(k[c.rows - 1]))) + 1)
              : 0;
  for (std::size_t r = 0; r < c.rows; ++r) {
    const long kk = std::lround(k[r]);
    if (kk < 0 || static_cast<std::size_t>(kk) >= n) continue;
    p.present[static_cast<std::size_t>(kk)] = 1;
    for (std::size_t i = 0; i < cols.size(); ++i)
      p.cols[i][static_cast<std::size_t>(kk)] = c[cols[i]][r];
  }
  return p;
}

// The relay's fault counters (its signals "fault.<counter>"), per tick; `present` false when
// its table has none (a run of an older Tether).
struct RelayCounters {
  bool present = false;
  PerTick t;
};

RelayCounters relay_counters(const std::string& path, std::size_t n) {
  std::vector<std::string> cols;
  for (fw::FaultKind k : fw::kAllFaultKinds) {
    cols.push_back(std::string("fault.") + fw::fault_counter_name(k));
  }
  RelayCounters r;
  try {
    r.t = per_tick(path, cols, n);
    r.present = true;
  } catch (const std::runtime_error&) {
    r.present = false;
  }
  return r;
}

// The samples a relay fault touched: the increase of its kind's counter from a second before
// the fault to a second after it (a sample is touched at ingress, up to a delay before it
// falls due); a restarted relay counts from zero again, so only increases add up.
double relay_evidence(const RelayCounters& rc, const SoakFault& f, double period, std::size_t n) {
  if (!rc.present) return 0.0;
  std::size_t col = 0;
  while (col < std::size(fw::kAllFaultKinds) && fw::kAllFaultKinds[col] != f.relay.kind) ++col;
  if (col == std::size(fw::kAllFaultKinds)) return 0.0;
  const auto from = static_cast<std::size_t>(std::max(0.0, (f.at_s - 1.0) / period));
  const double end = std::max(f.end_s(), f.relay.end_s());  // a fast fall derives its own
  const auto to = std::min(n, static_cast<std::size_t>((end + 1.0) / period) + 1);
  double sum = 0.0, last = kNaN;
  for (std::size_t k = from; k < to; ++k) {
    if (!rc.t.present[k]) continue;
    const double v = rc.t.cols[col][k];
    if (std::isfinite(last) && v > last) sum += v - last;
    last = v;
  }
  return sum;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const auto at = static_cast<std::size_t>(std::min<double>(
      static_cast<double>(v.size() - 1), std::floor(q * static_cast<double>(v.size() - 1) + 0.5)));
  std::nth_element(v.begin(), v.begin() + static_cast<long>(at), v.end());
  return v[at];
}

Histogram histogram(const std::string& name, const std::string& unit, const std::vector<double>& v,
                    std::vector<double> edges) {
  Histogram h;
  h.name = name;
  h.unit = unit;
  h.edges = std::move(edges);
  h.counts.assign(h.edges.size(), 0);
  for (double x : v) {
    const auto it = std::upper_bound(h.edges.begin(), h.edges.end(), x);
    const std::size_t i =
        it == h.edges.begin() ? 0 : static_cast<std::size_t>(it - h.edges.begin()) - 1;
    ++h.counts[i];
    h.max = std::max(h.max, x);
  }
  h.n = v.size();
  h.p50 = quantile(v, 0.5);
  h.p99 = quantile(v, 0.99);
  h.p999 = quantile(v, 0.999);
  return h;
}

// At most `points` points: each the largest value of its bucket (a peak is never lost).
Series decimate(const std::string& name, const std::string& unit, double period,
                const std::vector<double>& v, std::size_t points = 1500) {
  Series s;
  s.name = name;
  s.unit = unit;
  const std::size_t per = std::max<std::size_t>(1, v.size() / points);
  for (std::size_t i = 0; i < v.size(); i += per) {
    double m = kNaN;
    for (std::size_t j = i; j < std::min(v.size(), i + per); ++j) {
      if (std::isfinite(v[j]) && !(m >= v[j])) m = v[j];
    }
    s.t.push_back(static_cast<double>(i) * period);
    s.v.push_back(m);
  }
  return s;
}

// What each fault of the spec did: applied (the launcher's stamp, or the relay's counters),
// its safe episodes, and whether it recovered within its bound. Marks in `in_fault` the ticks
// from its firing to its recovery (and 0.1 s more), which the constraints leave out.
std::vector<FaultOutcome> fault_outcomes(const SoakSpec& spec, const FiredFaults& fired,
                                         const std::vector<SafeEpisode>& episodes,
                                         const RelayCounters& counters, std::size_t ran,
                                         std::vector<char>& in_fault) {
  const double period = spec.period_s;
  const std::size_t n = in_fault.size();
  std::vector<FaultOutcome> out;
  for (std::size_t i = 0; i < spec.faults.size(); ++i) {
    FaultOutcome o;
    o.fault = spec.faults[i];
    const SoakFault& f = o.fault;
    if (f.site != FaultSite::kRelay) {
      const auto it = fired.find(i);
      o.applied = it != fired.end() && it->second.applied;
    } else {
      // Applied only if the relay's own counters show it acted on samples.
      o.evidence = relay_evidence(counters, f, period, n);
      o.applied = o.evidence > 0.0;
    }
    const Attribution at = attribute(spec.faults, i, fired, episodes, period);
    o.fired_at_s = at.fired_at_s;
    o.engaged = at.engaged;
    o.engaged_at_s = at.engaged_at_s;
    o.recovered_at_s = at.recovered_at_s;
    o.recovery_s = at.recovery_s;
    const bool ongoing = at.ongoing;
    const double end = at.end_s;
    const bool reached = o.fired_at_s < static_cast<double>(ran) * period;
    o.pass = reached && o.applied && !ongoing && o.recovery_s <= f.recover_within_s &&
             (o.engaged || !f.expect_safe);
    if (!reached) {
      o.applied = false;
      o.recovery_s = 0.0;
      o.note = "not reached: the run stopped at " +
               std::to_string(static_cast<double>(ran) * period) + " s";
    } else if (!o.applied && f.site == FaultSite::kRelay)
      o.note = counters.present ? "not applied: the relay's counters show no sample touched"
                                : "not shown: the relay's table has no fault counters";
    else if (!o.applied)
      o.note = "not applied: the component was not running";
    else if (f.expect_safe && !o.engaged)
      o.note = "safe mode expected, not engaged";
    else if (ongoing || o.recovery_s > f.recover_within_s)
      o.note = "did not recover within the bound";
    else if (!o.engaged)
      o.note = "no input grew older than its bound: no safe mode needed";
    const auto from = static_cast<std::size_t>(std::max(0.0, o.fired_at_s / period));
    const auto to =
        std::min(n, static_cast<std::size_t>((std::max(end, o.recovered_at_s) + 0.1) / period));
    for (std::size_t k = from; k < to; ++k) in_fault[k] = 1;
    out.push_back(o);
  }
  return out;
}

}  // namespace

SoakResult evaluate(const SoakSpec& spec, const std::string& dir) {
  SoakResult r;
  r.dir = dir;
  r.run_dir = dir + "/run";
  r.duration_s = spec.duration_s;
  const std::string summary_text = read_text(r.run_dir + "/summary.json");
  if (summary_text.empty()) throw std::runtime_error(r.run_dir + "/summary.json: missing");
  const auto num = json_numbers(summary_text);
  const auto str = json_strings(summary_text);
  const auto get = [&num](const std::string& k) {
    const auto it = num.find(k);
    return it == num.end() ? kNaN : it->second;
  };
  r.wall_time_s = get("wall_time_s");
  const double period = spec.period_s;
  const auto n = static_cast<std::size_t>(std::llround(spec.duration_s / period)) + 1;
  r.ticks = n;

  // More axes than one: the tables have a column per axis (x.0, f_cs.0, ...), after these.
  const std::size_t axes = spec.axes;
  const auto per_axis = [axes](std::vector<std::string> cols, const std::string& name) {
    for (std::size_t i = 0; i < axes; ++i) {
      cols.push_back(fw::axis_name(name, i, axes));
    }
    return cols;
  };
  const PerTick ctl = per_tick(r.run_dir + "/controller.csv",
                               per_axis(per_axis({"safe", "d", "delay_model_error", "active",
                                                  "age_master_ms", "age_slave_ms"},
                                                 "f_cs"),
                                        "f_cm"),
                               n);
  const PerTick mas = per_tick(r.run_dir + "/master.csv",
                               per_axis({"safe", "command_seq", "age_command_ms"}, "x"), n);
  const PerTick sla = per_tick(r.run_dir + "/slave.csv",
                               per_axis({"safe", "command_seq", "age_command_ms"}, "x"), n);
  // The controller's columns by what they are: safe, d, delay_model_error, active, the two
  // ages, then f_cs and f_cm per axis; the devices': safe, command_seq, age, then x per axis.
  enum { kSafe = 0, kD = 1, kDme = 2, kActive = 3, kAgeMaster = 4, kAgeSlave = 5, kForces = 6 };
  enum { kDevSafe = 0, kDevSeq = 1, kDevAge = 2, kDevX = 3 };
  const auto tracking = [&](std::size_t k) {
    return tracking_norm(
        axes, [&](std::size_t i) { return mas.cols[kDevX + i][k] - sla.cols[kDevX + i][k]; });
  };
  const PerTick rel = per_tick(r.run_dir + "/relay.csv", {"t"}, n);
  const RelayCounters counters = relay_counters(r.run_dir + "/relay.csv", n);
  const PerTick opr = per_tick(r.run_dir + "/operator.csv", per_axis({}, "fh_star"), n);

  // A run that stopped early (it diverged): what comes after its last tick was never run.
  const std::size_t ran = std::max({ctl.end, mas.end, sla.end});
  // unsafe[k]: some component in safe mode or down at tick k.
  std::vector<char> unsafe(n, 0);
  std::vector<double> worst_age(n, kNaN), track(n, kNaN), rtt(n, kNaN), dme(n, kNaN);
  for (std::size_t k = 0; k < ran; ++k) {
    const bool down = ctl.down(k) || mas.down(k) || sla.down(k) || rel.down(k) || opr.down(k);
    unsafe[k] = down || ctl.cols[kSafe][k] > 0.5 || mas.cols[kDevSafe][k] > 0.5 ||
                sla.cols[kDevSafe][k] > 0.5;
    double a = kNaN;
    for (double x : {ctl.cols[kAgeMaster][k], ctl.cols[kAgeSlave][k], mas.cols[kDevAge][k],
                     sla.cols[kDevAge][k]}) {
      if (std::isfinite(x) && !(a >= x)) a = x;
    }
    worst_age[k] = a;
    if (mas.present[k] && sla.present[k]) track[k] = tracking(k);
    if (ctl.cols[kActive][k] > 0.5) {
      rtt[k] = ctl.cols[kD][k] * 1e3;
      dme[k] = std::abs(ctl.cols[kDme][k]) * 1e3;
    }
  }
  // The final tick: the devices have finished half a period before the controller.
  if (ran > 0) unsafe[ran - 1] = unsafe[ran > 1 ? ran - 2 : 0];

  // Events: when each launcher fault fired, and whether it was applied.
  const Columns ev = read_columns(dir + "/soak-events.csv", {"t_s", "index"}, {"what"});
  FiredFaults fired;
  for (std::size_t i = 0; i < ev.rows; ++i) {
    fired[static_cast<std::size_t>(ev["index"][i])] = {
        ev["t_s"][i], ev.str("what")[i].rfind("NOT APPLIED", 0) != 0};
  }
  // Ticks at the start before every stream is fresh (the first round trip) are not a fault.
  std::vector<char> in_fault(n, 0);
  std::size_t settle = 0;
  while (settle < n && (unsafe[settle] || !(ctl.cols[kActive][settle] > 0.5))) ++settle;
  for (std::size_t k = 0; k < settle; ++k) in_fault[k] = 1;
  r.faults = fault_outcomes(spec, fired, safe_episodes(unsafe, period), counters, ran, in_fault);

  // Distributions: outside faults (and their recovery) for the constraints, all ticks for the
  // histograms.
  std::vector<double> age_ok, dme_ok, age_all, rtt_all;
  for (std::size_t k = 0; k < n; ++k) {
    if (std::isfinite(worst_age[k])) {
      age_all.push_back(worst_age[k]);
      if (!in_fault[k]) age_ok.push_back(worst_age[k]);
    }
    if (std::isfinite(dme[k]) && !in_fault[k]) dme_ok.push_back(dme[k]);
    if (std::isfinite(rtt[k])) rtt_all.push_back(rtt[k]);
  }
  std::vector<double> age_edges = {0,  0.5, 1,  1.5, 2,   3,   4,   5,    6,    8,
                                   10, 15,  20, 50,  100, 200, 500, 1000, 2000, 5000};
  std::vector<double> rtt_edges;
  for (int i = 0; i <= 60; ++i) rtt_edges.push_back(i * 10.0);
  r.histograms.push_back(
      histogram("input age (worst input per tick, all ticks)", "ms", age_all, age_edges));
  r.histograms.push_back(histogram("input age outside faults", "ms", age_ok, age_edges));
  r.histograms.push_back(histogram("measured round-trip latency d", "ms", rtt_all, rtt_edges));
  r.series.push_back(decimate("|x_m - x_s|", "mm", period, [&] {
    std::vector<double> v(track);
    for (double& x : v) x *= 1e3;
    return v;
  }()));
  r.series.push_back(decimate("worst input age", "ms", period, worst_age));
  r.series.push_back(decimate("measured round trip d", "ms", period, rtt));

  const Constraints& c = spec.constraints;
  const std::string out_note = "over " + std::to_string(age_ok.size()) + " ticks outside faults";
  // Built in: what every soak must show.
  {
    const bool diverged = get("diverged") > 0.5;
    r.checks.push_back({"bounded", !diverged, diverged ? 1.0 : 0.0, 0.0, "",
                        diverged ? "diverged at " + std::to_string(get("diverged_at_s")) + " s"
                                 : "never diverged"});
    std::size_t nan = 0, out_of_order = 0;
    for (std::size_t k = 0; k < n; ++k) {
      bool finite = true;
      for (std::size_t c = kForces; c < ctl.cols.size(); ++c) {
        finite = finite && std::isfinite(ctl.cols[c][k]);
      }
      if (ctl.present[k] && !finite) ++nan;
      for (const PerTick* dev : {&mas, &sla}) {
        if (k > 0 && dev->present[k] && dev->present[k - 1] &&
            dev->cols[kDevSeq][k] < dev->cols[kDevSeq][k - 1])
          ++out_of_order;
      }
    }
    r.checks.push_back({"no_nan_command", nan == 0, static_cast<double>(nan), 0.0, "ticks",
                        "controller commands f_cs, f_cm finite at every tick"});
    r.checks.push_back({"in_order", out_of_order == 0, static_cast<double>(out_of_order), 0.0,
                        "ticks",
                        "the command in force at each device never went back in sequence"});
    std::string crashed;
    for (const std::string& name : spec.components) {
      const std::string e = str.count(std::string("components.") + name + ".exit")
                                ? str.at(std::string("components.") + name + ".exit")
                                : "?";
      if (e != "exit 0")
        crashed += std::string(crashed.empty() ? "" : ", ") + name + " (" + e + ")";
    }
    const bool failed = get("failed") > 0.5;
    r.checks.push_back(
        {"no_crash", crashed.empty() && !failed, crashed.empty() && !failed ? 0.0 : 1.0, 0.0, "",
         crashed.empty() ? "every component ended with exit 0" : "ended badly: " + crashed});
    std::size_t bad = 0;
    for (const auto& o : r.faults) bad += o.pass ? 0 : 1;
    r.checks.push_back({"fault_recovery", bad == 0, static_cast<double>(bad), 0.0, "faults",
                        "each fault recovered within its bound (see the fault table)"});
  }
  // Per-topic deadline misses, from every component's stats.
  std::map<std::string, std::uint64_t> topics;
  std::map<std::string, std::string> exits;
  for (const std::string& name : spec.components) {
    ComponentFigures cf;
    cf.name = name;
    const std::string p = std::string("components.") + name + ".";
    cf.restarts = static_cast<int>(get(p + "restarts"));
    cf.cpu_s = get(p + "cpu_s");
    cf.max_input_age_ms = get(p + "max_input_age_ms");
    cf.deadline_misses = static_cast<std::uint64_t>(std::max(0.0, get(p + "deadline_misses")));
    cf.exit = str.count(p + "exit") ? str.at(p + "exit") : "?";
    for (const auto& o : r.faults) {
      if (o.fault.site == FaultSite::kKill && o.fault.component == name && o.applied)
        ++cf.scheduled_restarts;
    }
    // A topic's misses as its worst reader saw them: every reader of one writer sees the same
    // silence, so summing them would count one stall once per reader.
    for (const auto& [k, v] : json_numbers(read_text(r.run_dir + "/" + name + ".json"))) {
      if (k.rfind("topic_deadline_misses.", 0) == 0) {
        std::uint64_t& t = topics[k.substr(22)];
        t = std::max(t, static_cast<std::uint64_t>(v));
      }
    }
    r.components.push_back(cf);
  }
  r.topic_misses.assign(topics.begin(), topics.end());
  // RSS per incarnation (pid): growth from the end of its warm-up to its last sample.
  {
    const Columns s =
        read_columns(dir + "/soak-samples.csv", {"t_s", "pid", "rss_mb", "cpu_s"}, {"component"});
    std::map<std::pair<std::string, int>, std::vector<std::pair<double, double>>> inc;
    for (std::size_t i = 0; i < s.rows; ++i) {
      inc[{s.str("component")[i], static_cast<int>(s["pid"][i])}].emplace_back(s["t_s"][i],
                                                                               s["rss_mb"][i]);
    }
    for (auto& cf : r.components) {
      Series rs;
      rs.name = "RSS " + cf.name;
      rs.unit = "MB";
      bool any = false;
      for (const auto& [key, pts] : inc) {
        if (key.first != cf.name || pts.empty()) continue;
        for (const auto& [t, v] : pts) {
          rs.t.push_back(t);
          rs.v.push_back(v);
        }
        const double from = pts.front().first + spec.rss_warmup_s;
        const auto w =
            std::find_if(pts.begin(), pts.end(), [from](const auto& p) { return p.first >= from; });
        if (w == pts.end()) continue;  // shorter than its warm-up
        const double g = pts.back().second - w->second;
        if (!any || g > cf.rss_growth_mb) {
          cf.rss_growth_mb = g;
          cf.rss_start_mb = w->second;
          cf.rss_end_mb = pts.back().second;
        }
        any = true;
      }
      r.series.push_back(rs);
    }
  }
  if (c.deadline_misses_max || c.deadline_misses_max_percent) {
    std::string worst = "none";
    std::uint64_t wm = 0;
    for (const auto& [t, m] : r.topic_misses) {
      if (m >= wm) {
        wm = m;
        worst = t;
      }
    }
    if (c.deadline_misses_max)
      r.checks.push_back(check("deadline_misses.max_per_topic", static_cast<double>(wm),
                               *c.deadline_misses_max, "misses", "worst topic " + worst));
    if (c.deadline_misses_max_percent) {
      const double pct = 100.0 * static_cast<double>(wm) / static_cast<double>(n);
      r.checks.push_back(
          check("deadline_misses.max_percent", pct, *c.deadline_misses_max_percent, "%",
                "worst topic " + worst + ", of its " + std::to_string(n) + " samples"));
    }
  }
  if (c.input_age_p99_ms)
    r.checks.push_back(check("input_age_p99_ms", quantile(age_ok, 0.99), *c.input_age_p99_ms, "ms",
                             "worst input per tick, " + out_note));
  if (c.delay_model_error_p99_ms)
    r.checks.push_back(check("delay_model_error_p99_ms", quantile(dme_ok, 0.99),
                             *c.delay_model_error_p99_ms, "ms",
                             "|measured m - model|, " + out_note));
  const auto track_check = [&](const char* name, const char* key,
                               const std::optional<double>& lim) {
    if (lim)
      r.checks.push_back(check(std::string("tracking.") + name, get(std::string("metrics.") + key),
                               *lim, "m",
                               "summary.json metrics, every recorded tick from metrics_from_s"));
  };
  track_check("rms_xm_minus_xs_m", "rms_xm_minus_xs_m", c.rms_xm_minus_xs_m);
  track_check("max_xm_minus_xs_m", "max_xm_minus_xs_m", c.max_xm_minus_xs_m);
  track_check("rms_xm_minus_xt_m", "rms_xm_minus_xt_m", c.rms_xm_minus_xt_m);
  track_check("max_xm_minus_xt_m", "max_xm_minus_xt_m", c.max_xm_minus_xt_m);
  if (c.no_unscheduled_restarts) {
    int extra = 0;
    std::string who;
    for (const auto& cf : r.components) {
      const int u = cf.restarts - cf.scheduled_restarts;
      if (u != 0) who += (who.empty() ? "" : ", ") + cf.name + " " + std::to_string(u);
      extra += std::abs(u);
    }
    r.checks.push_back({"no_unscheduled_restarts", extra == 0, static_cast<double>(extra), 0.0,
                        "restarts", who.empty() ? "every restart was a scheduled kill" : who});
  }
  if (c.rss_growth_mb) {
    double worst = 0.0;
    std::string who = "none";
    for (const auto& cf : r.components) {
      if (cf.rss_growth_mb >= worst) {
        worst = cf.rss_growth_mb;
        who = cf.name;
      }
    }
    r.checks.push_back(check("rss_growth_mb", worst, *c.rss_growth_mb, "MB",
                             "worst component " + who + ", from " +
                                 std::to_string(spec.rss_warmup_s) + " s after its start"));
  }
  if (c.cpu_cores) {
    double cpu = 0.0;
    for (const auto& cf : r.components) cpu += std::isfinite(cf.cpu_s) ? cf.cpu_s : 0.0;
    r.checks.push_back(
        check("cpu_cores", cpu / r.wall_time_s, *c.cpu_cores, "cores",
              std::to_string(cpu) + " CPU s over " + std::to_string(r.wall_time_s) + " s wall"));
  }
  r.pass = true;
  for (const auto& ch : r.checks) {
    if (!ch.pass) {
      r.pass = false;
      r.failed.push_back(ch.name);
    }
  }
  return r;
}

}  // namespace tether::soak
