#include "runtime/monitor/replay_loader.h"

#include "runtime/monitor/live_source.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "runtime/config/deployment_loader.h"

namespace tether::monitor {
namespace fs = std::filesystem;

namespace {

std::string read_all(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The text after "key": in the object that follows "within": { (summary.json's layout).
std::string json_member(const std::string& text, const std::string& within,
                        const std::string& key) {
  const auto from = text.find("\"" + within + "\": {");
  if (from == std::string::npos) return "";
  const auto end = text.find('}', from);
  const auto at = text.find("\"" + key + "\": ", from);
  if (at == std::string::npos || at > end) return "";
  std::size_t v = at + key.size() + 4;
  if (text[v] == '"') return text.substr(v + 1, text.find('"', v + 1) - v - 1);
  std::size_t e = v;
  while (e < end && text[e] != ',' && text[e] != '}') ++e;
  return text.substr(v, e - v);
}

// The columns to read: `t`, then every recording column the plan draws, and what the monitor
// derives from (active, tau1, tau2), each once, in the plan's order.
std::vector<std::string> columns_to_read(const runtime::RecordingLayout& layout,
                                         const std::vector<StreamSpec>& plan) {
  std::vector<std::string> need = {"t"};
  auto add = [&need](const std::string& c) {
    if (std::find(need.begin(), need.end(), c) == need.end()) need.push_back(c);
  };
  for (const StreamSpec& s : plan) {
    for (const StreamColumn& c : s.columns) {
      if (c.layout != runtime::RecordingLayout::kNone) add(layout.columns()[c.layout].name);
    }
  }
  for (const char* c : {"active", "tau1", "tau2"}) {
    if (layout.index(c) != runtime::RecordingLayout::kNone) add(c);
  }
  return need;
}

// recording.csv's header, checked against the deployment: every column its layout records
// must be there (a file that lacks one is not this run's recording). Sets the plan and the
// columns to read.
std::map<std::string, std::size_t> recording_header(std::istream& in, const std::string& path,
                                                    RunRecording& out) {
  std::string line;
  if (!std::getline(in, line) || line.empty())
    throw ReplayError(path + ":1: empty (no header row)");
  std::map<std::string, std::size_t> col;
  std::stringstream hs(line);
  std::string cell;
  for (std::size_t i = 0; std::getline(hs, cell, ','); ++i) col[cell] = i;
  try {
    const runtime::Graph g(out.deployment);
    const runtime::RecordingLayout layout(out.deployment, g);
    for (const runtime::Column& c : layout.columns()) {
      if (!col.count(c.name)) throw ReplayError(path + ":1: no column '" + c.name + "'");
    }
    out.streams = plan_streams(layout, g);
    out.names = columns_to_read(layout, out.streams);
  } catch (const ReplayError&) {
    throw;
  } catch (const std::exception& e) {
    throw ReplayError(std::string(e.what()));
  }
  return col;
}

}  // namespace

double imposed_round_trip(const double* t, const double* tau1, const double* tau2, std::size_t n,
                          std::size_t i) {
  const double p = t[i] - tau2[i];
  // Rows are at the control period; find the row pair around p.
  const double* at = std::upper_bound(t, t + n, p);
  std::size_t j = static_cast<std::size_t>(at - t);
  if (j == 0) return tau2[i] + tau1[0];
  if (j >= n) return tau2[i] + tau1[n - 1];
  const double w = (p - t[j - 1]) / (t[j] - t[j - 1]);
  return tau2[i] + tau1[j - 1] + w * (tau1[j] - tau1[j - 1]);
}

RunRecording load_run_folder(const std::string& run_dir) {
  RunRecording out;
  const fs::path dir(run_dir);
  if (!fs::is_directory(dir)) throw ReplayError(run_dir + ": no such run folder");
  const fs::path summary_path = dir / "summary.json", rec_path = dir / "recording.csv",
                 dep_path = dir / "deployment.resolved.yaml";
  // `tether sim --record none` writes no recording.csv and says so in summary.json.
  if (!fs::exists(rec_path) && fs::is_regular_file(summary_path) &&
      read_all(summary_path).find("\"recording_every\": 0\n") != std::string::npos) {
    throw ReplayError(rec_path.string() +
                      ": not written: the run was made with --record none, nothing to replay");
  }
  for (const fs::path& p : {summary_path, rec_path, dep_path}) {
    if (!fs::is_regular_file(p)) {
      throw ReplayError(p.string() + ": missing: not a complete run folder (a run writes it last)");
    }
  }
  out.summary = read_all(summary_path);
  const std::string& summary = out.summary;
  if (summary.find("\"mode\"") == std::string::npos || summary.rfind('}') == std::string::npos) {
    throw ReplayError(summary_path.string() + ": truncated or not a summary (no \"mode\")");
  }
  try {
    out.deployment = runtime::load_deployment(dep_path.string(), {});
  } catch (const std::exception& e) {
    throw ReplayError(std::string(e.what()));
  }

  std::ifstream in(rec_path);
  const std::map<std::string, std::size_t> col = recording_header(in, rec_path.string(), out);
  const std::vector<std::string>& need = out.names;
  std::vector<std::size_t> idx;
  idx.reserve(need.size());
  for (const auto& c : need) idx.push_back(col.at(c));
  std::string line;
  std::vector<std::vector<double>>& v = out.columns;
  v.assign(need.size(), {});
  std::vector<double> cells;
  bool ends_with_newline = true;
  for (long ln = 2; std::getline(in, line); ++ln) {
    ends_with_newline = !in.eof();
    cells.clear();
    const char* p = line.c_str();
    while (true) {
      char* e = nullptr;
      const double x = std::strtod(p, &e);
      if (e == p) break;
      cells.push_back(x);
      p = e;
      if (*p != ',') break;
      ++p;
    }
    if (cells.size() != col.size() || *p != '\0') {
      throw ReplayError(rec_path.string() + ":" + std::to_string(ln) + ": truncated row (" +
                        std::to_string(cells.size()) + " of " + std::to_string(col.size()) +
                        " values)");
    }
    for (std::size_t k = 0; k < need.size(); ++k) v[k].push_back(cells[idx[k]]);
  }
  if (!ends_with_newline) {
    throw ReplayError(rec_path.string() + ": truncated (the last row has no end of line)");
  }
  if (v[0].empty()) throw ReplayError(rec_path.string() + ": no rows");
  return out;
}

const std::vector<double>* RunRecording::find(const std::string& name) const {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? nullptr : &columns[static_cast<std::size_t>(it - names.begin())];
}

namespace {

// Every stream of the plan, row by row: the recording's columns, and what the monitor
// derives (the controller's mode from `active`, the imposed round trip from tau1 and tau2).
void fill_streams(const RunRecording& rec, MonitorStore& store) {
  const std::size_t n = rec.rows();
  const double* t = rec.columns[0].data();
  const std::vector<double>* tau1 = rec.find("tau1");
  const std::vector<double>* tau2 = rec.find("tau2");
  const std::vector<double>* active = rec.find("active");
  const auto& plan = store.plan();
  std::vector<std::vector<const std::vector<double>*>> src(plan.size());
  std::size_t widest = 0;
  for (std::size_t s = 0; s < plan.size(); ++s) {
    for (const StreamColumn& c : plan[s].columns) src[s].push_back(rec.find(c.name));
    widest = std::max(widest, plan[s].columns.size());
  }
  const std::size_t imposed = store.index_of(Stream::kImposed);
  const std::size_t telemetry = store.index_of(Stream::kTelemetry);
  std::vector<float> row(widest);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t s = 0; s < plan.size(); ++s) {
      for (std::size_t c = 0; c < src[s].size(); ++c) {
        row[c] = src[s][c] ? static_cast<float>((*src[s][c])[i]) : std::nanf("");
      }
      if (s == telemetry && active) row[src[s].size() - 1] = static_cast<float>((*active)[i]);
      if (s == imposed && tau1 && tau2) {
        row[0] = static_cast<float>(imposed_round_trip(t, tau1->data(), tau2->data(), n, i));
      }
      store.push(s, t[i], row.data());
    }
  }
}

}  // namespace

const std::vector<double>& RunRecording::col(const std::string& name) const {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) throw std::out_of_range("no column " + name);
  return columns[static_cast<std::size_t>(it - names.begin())];
}

double summary_number(const std::string& summary, const std::string& within,
                      const std::string& key) {
  std::size_t from = 0;
  if (!within.empty()) {
    from = summary.find("\"" + within + "\": {");
    if (from == std::string::npos) return std::nan("");
  }
  const auto at = summary.find("\"" + key + "\": ", from);
  if (at == std::string::npos) return std::nan("");
  const char* p = summary.c_str() + at + key.size() + 4;
  char* e = nullptr;
  const double v = std::strtod(p, &e);
  return e == p ? std::nan("") : v;
}

std::unique_ptr<MonitorStore> load_replay(const std::string& run_dir) {
  const RunRecording rec = load_run_folder(run_dir);
  const fs::path dir(run_dir);
  const runtime::Deployment& d = rec.deployment;
  const std::string& summary = rec.summary;
  const std::vector<std::vector<double>>& v = rec.columns;

  RunMeta meta;
  meta.mode = "replay";
  meta.deployment = d.name;
  meta.source = fs::weakly_canonical(dir).string();
  meta.period_s = d.period_s;
  meta.duration_s = d.duration_s;
  meta.end_s = v[0].back();
  meta.domain = d.dds.domain;
  for (const runtime::InstanceSpec& c : d.components) meta.components.push_back(c.name);
  set_theta_bounds(d, meta);
  meta.streams = rec.streams;
  auto store = std::make_unique<MonitorStore>(meta, std::max(meta.end_s, d.duration_s) + 1.0);
  fill_streams(rec, *store);

  // Health: what summary.json says of each process (a sim run has none).
  for (std::size_t c = 0; c < meta.components.size(); ++c) {
    const std::string& name = meta.components[c];
    ComponentStatus s;
    const std::string exit = json_member(summary, name, "exit");
    s.replay_verdict = exit.empty() ? "sim" : (exit == "exit 0" ? "stopped" : "lost");
    s.health_seen = !exit.empty();
    s.state = 4;
    s.deadline_misses = static_cast<std::uint64_t>(
        std::atof(json_member(summary, name, "deadline_misses").c_str()));
    s.safe_episodes =
        static_cast<std::uint64_t>(std::atof(json_member(summary, name, "safe_episodes").c_str()));
    s.max_input_age_ms = std::atof(json_member(summary, name, "max_input_age_ms").c_str());
    store->set_replay_verdict(c, s);
  }
  return store;
}

}  // namespace tether::monitor
