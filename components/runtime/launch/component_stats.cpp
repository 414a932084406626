#include "runtime/launch/component_stats.h"

#include <fstream>
#include <sstream>

namespace tether::launch {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The last lines of a log, for an error that says why a host failed.
std::string tail_of(const std::string& path, std::size_t lines) {
  const std::string text = read_text(path);
  std::size_t at = text.size();
  for (std::size_t n = 0; n <= lines && at > 0; ++n) {
    const auto p = text.rfind('\n', at - 1);
    if (p == std::string::npos) {
      at = 0;
      break;
    }
    at = p;
    if (n == lines) ++at;
  }
  std::string t = text.substr(at);
  while (!t.empty() && (t.back() == '\n' || t.front() == '\n')) {
    if (t.back() == '\n') t.pop_back();
    if (!t.empty() && t.front() == '\n') t.erase(0, 1);
  }
  return t;
}

bool transit_of(const Json& stats, const std::string& role, double& min_s, double& mean_s,
                double& n) {
  if (!stats.is_object() || !stats.contains("transit")) return false;
  const Json& t = stats["transit"];
  if (!t.is_object() || !t.contains(role) || !t[role].is_object()) return false;
  const Json& entry = t[role];
  const auto num = [&entry](const char* k) {
    return entry.contains(k) && entry[k].is_number() ? entry[k].get<double>() : 0.0;
  };
  n = num("n");
  min_s = num("min_s");
  mean_s = num("mean_s");
  return n > 0;
}

void write_process_file(const ChildProcess& c, const std::string& dir, const std::string& host) {
  Json j;
  j["pid"] = c.pid();
  j["exit"] = c.how_it_ended();
  j["restarts"] = c.restarts;
  j["cpu_s"] = sig6(c.cpu_s());
  j["rss_mb"] = sig6(c.rss_mb());
  j["host"] = host;
  write_json(dir + "/" + c.name() + ".process.json", j);
}

namespace {
Json member(const Json& file, const char* key) {
  return file.is_object() && file.contains(key) ? file[key] : Json(nullptr);
}
}  // namespace

Json components_json(const std::string& dir, const std::vector<std::string>& names) {
  Json out = Json::object();
  for (const std::string& name : names) {
    const Json js = read_json(dir + "/" + name + ".json");
    const Json ps = read_json(dir + "/" + name + ".process.json");
    Json c;
    for (const char* k : {"pid", "host", "exit", "restarts"}) c[k] = member(ps, k);
    for (const char* k :
         {"deadline_misses", "loop_missed_periods", "ticks", "samples_in", "samples_out",
          "max_input_age_ms", "safe_episodes", "sched_fifo", "netns", "address"}) {
      c[k] = member(js, k);
    }
    for (const char* k : {"cpu_s", "rss_mb"}) c[k] = member(ps, k);
    out[name] = c;
  }
  return out;
}

Json overload_json(const Json& components) {
  double worst = 0.0;
  std::string who;
  for (const auto& [name, c] : components.items()) {
    const Json& missed = c["loop_missed_periods"];
    const Json& ticks = c["ticks"];
    if (!missed.is_number() || !ticks.is_number() || ticks.get<double>() <= 0.0) continue;
    const double f = missed.get<double>() / ticks.get<double>();
    if (f > worst) {
      worst = f;
      who = name;
    }
  }
  Json j;
  j["overloaded"] = worst > kOverloadFraction;
  j["late_periods_max_fraction"] = sig6(worst);
  j["late_periods_worst"] = who.empty() ? Json(nullptr) : Json(who);
  return j;
}

}  // namespace tether::launch
