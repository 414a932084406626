#include "plot/run_reader.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "framework/signal.h"
#include "model/device_dynamics.h"
#include "plot/plot_error.h"

namespace tether::plot {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// summary.json's number at `key` (inside `within` if given); nullopt when null or absent.
std::optional<double> optional_number(const json& j, const char* within, const char* key) {
  const json* o = &j;
  if (within != nullptr) {
    if (!j.contains(within) || !j[within].is_object()) return std::nullopt;
    o = &j[within];
  }
  if (!o->contains(key) || !(*o)[key].is_number()) return std::nullopt;
  return (*o)[key].get<double>();
}

void read_summary(const fs::path& path, RunFacts& f) {
  std::ifstream in(path);
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error& e) {
    throw PlotInputError(path.string() + ": not valid JSON, truncated? (byte " +
                         std::to_string(e.byte) + ")");
  }
  if (!j.is_object() || !j.contains("mode")) {
    throw PlotInputError(path.string() + ": no \"mode\": not a run's summary");
  }
  // Absent from the summaries of older runs: then the deployment's controller says it.
  if (j.contains("delay_model") && j["delay_model"].is_string()) {
    f.delay_model = j["delay_model"].get<std::string>();
  }
  const std::optional<double> duration = optional_number(j, nullptr, "duration_s");
  if (!duration || !(*duration > 0.0)) {
    throw PlotInputError(path.string() + ": \"duration_s\" missing or not > 0");
  }
  f.duration_s = *duration;
  f.diverged_at_s = optional_number(j, nullptr, "diverged_at_s");
  if (j.contains("divergence_reason") && j["divergence_reason"].is_string()) {
    f.divergence_reason = j["divergence_reason"].get<std::string>();
  }
  f.first_contact_s = optional_number(j, "metrics", "first_contact_s");
  // Written for a run of more axes than one.
  if (const std::optional<double> axes = optional_number(j, "metrics", "axes")) {
    if (!model::is_axis_count(*axes)) {
      throw PlotInputError(path.string() + ": \"metrics.axes\" is not 1 to " +
                           std::to_string(model::kMaxAxes));
    }
    f.axes = static_cast<std::size_t>(*axes);
  }
}

// A run made with `tether sim --record none` has no recording.csv, and says so here.
bool recorded_none(const fs::path& summary) {
  std::ifstream in(summary);
  const json j = json::parse(in, nullptr, false);
  return j.is_object() && j.contains("recording_every") && j["recording_every"] == 0;
}

// Where a key is, for errors: "FILE:LINE: relay.round_trip".
std::string at(const std::string& file, const YAML::Node& n, const std::string& key) {
  return file + ":" + std::to_string(n.Mark().line + 1) + ": " + key;
}

double number_or(const std::string& file, const YAML::Node& map, const std::string& where,
                 const char* key, double fallback) {
  const YAML::Node n = map[key];
  if (!n) return fallback;
  try {
    return n.as<double>();
  } catch (const YAML::Exception&) {
    throw PlotInputError(at(file, n, where + key) + ": not a number");
  }
}

DelaySpec read_delay(const std::string& file, const YAML::Node& n, const std::string& key) {
  if (!n || !n.IsMap()) throw PlotInputError(file + ": " + key + ": missing or not a mapping");
  DelaySpec s;
  const std::string k = key + ".";
  if (n["constant"]) {
    s.kind = "constant";
    s.constant_s = number_or(file, n, k, "constant", 0.0);
  } else if (n["cosine"]) {
    s.kind = "cosine";
    s.mean_s = number_or(file, n["cosine"], k + "cosine.", "mean", 0.0);
    s.amplitude_s = number_or(file, n["cosine"], k + "cosine.", "amplitude", 0.0);
  } else if (n["expression"]) {
    s.kind = "expression";
    s.text = n["expression"].as<std::string>("");
  } else if (n["trace"] && n["trace"]["file"]) {
    s.kind = "trace";
    s.text = n["trace"]["file"].as<std::string>("");
    s.scale = number_or(file, n["trace"], k + "trace.", "scale", 1.0);
  } else {
    throw PlotInputError(at(file, n, key) + ": needs one of constant, cosine, expression, trace");
  }
  return s;
}

RelaySpec read_relay(const std::string& file, const YAML::Node& relay, const std::string& key) {
  if (!relay || !relay.IsMap())
    throw PlotInputError(file + ": " + key + ": missing or not a mapping");
  RelaySpec r;
  if (relay["round_trip"]) {
    r.d = read_delay(file, relay["round_trip"], key + ".round_trip");
    r.split = number_or(file, relay, key + ".", "split", 0.5);
  } else {
    r.round_trip = false;
    r.tau1 = read_delay(file, relay["tau1"], key + ".tau1");
    r.tau2 = read_delay(file, relay["tau2"], key + ".tau2");
  }
  return r;
}

void read_deployment(const fs::path& path, RunFacts& f) {
  const std::string file = path.string();
  YAML::Node loaded;
  try {
    loaded = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    throw PlotInputError(file + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  const YAML::Node& top = loaded;  // const: looking a key up must not add it
  const YAML::Node c = top["controller"];
  // A graph of its own (components:) names its controller by kind: the title says less.
  if (!c || !c.IsMap()) {
    if (top["components"]) return;
    throw PlotInputError(file + ": controller: missing");
  }
  // The loader's defaults (runtime/deployment_loader.cpp): robust, measured under robust
  // and known under paper, alpha 1.
  f.controller_profile = c["profile"] ? c["profile"].as<std::string>("?") : "robust";
  if (f.delay_model.empty()) {
    f.delay_model = c["delay_model"] ? c["delay_model"].as<std::string>("?")
                                     : (f.controller_profile == "robust" ? "measured" : "known");
  }
  f.alpha_p = number_or(file, c, "controller.", "alpha_p", 1.0);
  f.alpha_f = number_or(file, c, "controller.", "alpha_f", 1.0);
  if (f.delay_model == "constant") {
    if (!c["constant_delay_s"])
      throw PlotInputError(file + ": controller.constant_delay_s: missing");
    f.constant_delay_s = number_or(file, c, "controller.", "constant_delay_s", 0.0);
  }
  const YAML::Node known = c["known_profile"];
  if (f.delay_model == "known" && known && known.IsMap()) {
    f.assumed = read_relay(file, known, "controller.known_profile");
  }
  f.relay = read_relay(file, top["relay"], "relay");
}

}  // namespace

std::vector<std::string> recorded_columns(std::size_t axes) {
  std::vector<std::string> names = {"t"};
  for (const char* q : {"x_m", "x_s"}) {
    for (std::size_t i = 0; i < axes; ++i) names.push_back(fw::axis_name(q, i, axes));
  }
  if (axes == 1) names.push_back("x_t");
  for (const char* q : {"f_h", "f_e", "fh_star"}) {
    for (std::size_t i = 0; i < axes; ++i) names.push_back(fw::axis_name(q, i, axes));
  }
  for (const char* q :
       {"d", "dq_dt", "delay_margin", "delay_model_error", "tau1", "tau2", "active"}) {
    names.push_back(q);
  }
  return names;
}

Run read_run(const std::string& dir) {
  const fs::path d(dir);
  if (!fs::is_directory(d)) throw PlotInputError(dir + ": no such run folder");
  const fs::path summary = d / "summary.json", rec = d / "recording.csv",
                 dep = d / "deployment.resolved.yaml";
  if (!fs::exists(rec) && fs::is_regular_file(summary) && recorded_none(summary)) {
    throw PlotInputError(rec.string() +
                         ": not written: the run was made with --record none, nothing to plot");
  }
  for (const fs::path& p : {summary, rec, dep}) {
    if (!fs::is_regular_file(p)) {
      throw PlotInputError(p.string() +
                           ": missing: not a complete run folder (a run writes it last)");
    }
  }
  Run run;
  run.dir = dir;
  read_summary(summary, run.facts);
  read_deployment(dep, run.facts);
  run.rec = read_columns(rec.string(), recorded_columns(run.facts.axes));
  return run;
}

}  // namespace tether::plot
