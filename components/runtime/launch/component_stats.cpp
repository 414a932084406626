#include "runtime/launch/component_stats.h"

#include <cstdlib>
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

std::string json_member(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\": ");
  if (at == std::string::npos) return "null";
  const auto from = at + key.size() + 4;
  const auto to = json.find_first_of(",\n}", from);
  return json.substr(from, to - from);
}

bool transit_of(const std::string& json, const std::string& role, double& min_s, double& mean_s,
                double& n) {
  const auto block = json.find("\"transit\": {");
  if (block == std::string::npos) return false;
  const auto at = json.find("\"" + role + "\": {", block);
  if (at == std::string::npos) return false;
  const auto end = json.find('}', at);
  const std::string entry = json.substr(at, end - at + 1);
  const auto num = [&](const std::string& k) { return std::atof(json_member(entry, k).c_str()); };
  n = num("n");
  min_s = num("min_s");
  mean_s = num("mean_s");
  return n > 0;
}

void write_process_file(const ChildProcess& c, const std::string& dir, const std::string& host) {
  std::ofstream out(dir + "/" + c.name() + ".process.json");
  out << "{\n  \"pid\": " << c.pid() << ",\n  \"exit\": \"" << c.how_it_ended()
      << "\",\n  \"restarts\": " << c.restarts << ",\n  \"cpu_s\": " << c.cpu_s()
      << ",\n  \"rss_mb\": " << c.rss_mb() << ",\n  \"host\": \"" << host << "\"\n}\n";
}

std::string components_json(const std::string& dir, const std::vector<std::string>& names) {
  std::ostringstream out;
  out << "{";
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string js = read_text(dir + "/" + names[i] + ".json");
    const std::string ps = read_text(dir + "/" + names[i] + ".process.json");
    out << (i ? "," : "") << "\n    \"" << names[i] << "\": {\"pid\": " << json_member(ps, "pid")
        << ", \"host\": " << json_member(ps, "host") << ", \"exit\": " << json_member(ps, "exit")
        << ", \"restarts\": " << json_member(ps, "restarts")
        << ", \"deadline_misses\": " << json_member(js, "deadline_misses")
        << ", \"loop_missed_periods\": " << json_member(js, "loop_missed_periods")
        << ", \"ticks\": " << json_member(js, "ticks")
        << ", \"samples_in\": " << json_member(js, "samples_in")
        << ", \"samples_out\": " << json_member(js, "samples_out")
        << ", \"max_input_age_ms\": " << json_member(js, "max_input_age_ms")
        << ", \"safe_episodes\": " << json_member(js, "safe_episodes")
        << ", \"netns\": " << json_member(js, "netns")
        << ", \"address\": " << json_member(js, "address")
        << ", \"cpu_s\": " << json_member(ps, "cpu_s")
        << ", \"rss_mb\": " << json_member(ps, "rss_mb") << "}";
  }
  out << "\n  }";
  return out.str();
}

}  // namespace tether::launch
