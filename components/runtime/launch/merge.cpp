#include "runtime/launch/merge.h"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "model/virtual_tool.h"
#include "runtime/recorder.h"

namespace tether::launch {
namespace {

// A component's table, indexed by tick (a restarted component has a gap before it joined).
struct Csv {
  std::map<std::string, std::size_t> col;
  std::map<long, std::vector<double>> rows;
  bool has(long k) const { return rows.count(k) > 0; }
  double at(long k, const std::string& c) const {
    const auto it = col.find(c);
    const auto r = rows.find(k);
    return it == col.end() || r == rows.end() ? std::nan("") : r->second[it->second];
  }
};

Csv read_csv(const std::string& path, bool required) {
  Csv c;
  std::ifstream in(path);
  if (!in) {
    if (required) throw std::runtime_error(path + ": missing (the component did not finish)");
    return c;
  }
  std::string line;
  if (!std::getline(in, line)) return c;
  std::stringstream hs(line);
  std::string cell;
  for (std::size_t i = 0; std::getline(hs, cell, ','); ++i) c.col[cell] = i;
  while (std::getline(in, line)) {
    std::vector<double> r;
    std::stringstream ss(line);
    while (std::getline(ss, cell, ',')) r.push_back(std::strtod(cell.c_str(), nullptr));
    if (r.size() == c.col.size() && !r.empty()) {
      const long k = std::lround(r[0]);
      c.rows[k] = std::move(r);
    }
  }
  return c;
}

}  // namespace

runtime::SimResult merge_run(const runtime::Deployment& d, const std::string& dir) {
  const Csv master = read_csv(dir + "/master.csv", true);
  const Csv slave = read_csv(dir + "/slave.csv", true);
  const Csv ctl = read_csv(dir + "/controller.csv", true);
  const Csv op = read_csv(dir + "/operator.csv", false);
  const Csv relay = read_csv(dir + "/relay.csv", false);
  const long n = std::max({master.rows.empty() ? 0 : master.rows.rbegin()->first + 1,
                           slave.rows.empty() ? 0 : slave.rows.rbegin()->first + 1,
                           ctl.rows.empty() ? 0 : ctl.rows.rbegin()->first + 1});
  bool started = false;

  runtime::SimResult res;
  runtime::Recorder rec(dir + "/recording.csv");
  const model::KnownDynamics& kd = d.controller.known;
  model::VirtualTool truth(kd.tool, kd.alpha_f, d.period_s);
  for (long k = 0; k < n; ++k) {
    // Ticks a component missed (it was dead) are left out of the recording and the metrics.
    if (!master.has(k) || !slave.has(k) || !ctl.has(k)) {
      ++res.ticks_missing;
      continue;
    }
    runtime::RecordRow row;
    row.t = master.at(k, "t");
    row.master.x = master.at(k, "x");
    row.master.v = master.at(k, "v");
    row.master.force = master.at(k, "force");
    row.slave.x = slave.at(k, "x");
    row.slave.v = slave.at(k, "v");
    row.slave.force = slave.at(k, "force");
    if (!started) {
      started = true;
      truth.reset(row.master.x, row.master.v, row.master.force, row.slave.force);
    } else {
      truth.step(row.master.force, row.slave.force);
    }
    row.xt = truth.x();
    row.vt = truth.v();
    row.fh_star = op.at(k, "fh_star");
    row.command.f_cm = ctl.at(k, "f_cm");
    row.command.f_cs = ctl.at(k, "f_cs");
    ControllerTelemetry& tm = row.telemetry;
    tm.active = ctl.at(k, "active") > 0.5;
    tm.d = ctl.at(k, "d");
    tm.m = ctl.at(k, "m");
    tm.q = ctl.at(k, "q");
    tm.qdot = ctl.at(k, "dq_dt");
    tm.dd_dt = ctl.at(k, "dd_dt");
    tm.margin = ctl.at(k, "delay_margin");
    tm.model_error = ctl.at(k, "delay_model_error");
    for (int i = 0; i < 7; ++i) tm.theta(i) = ctl.at(k, "theta" + std::to_string(i + 1));
    tm.y(0) = ctl.at(k, "y1");
    tm.y(1) = ctl.at(k, "y2");
    tm.sample_stamp = ctl.at(k, "sample_stamp");
    row.tau1 = relay.at(k, "tau1");
    row.tau2 = relay.at(k, "tau2");
    rec.write(row);

    accumulate(res.metrics, d, row);
    res.simulated_s = row.t;
    res.ticks = static_cast<std::uint64_t>(k + 1);
  }
  rec.close();
  return res;
}

}  // namespace tether::launch
