#include "pingpong_run.h"

#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "bench_util.h"

namespace tether::bench {

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  return out;
}

}  // namespace

RunResult run_zero_delay(const std::string& deployment, double seconds, int domain) {
  std::cerr << "pingpong tether: `tether run` with a zero-delay relay, " << seconds << " s, domain "
            << domain << "\n";
  const TetherRun run =
      tether_run(deployment, seconds, domain, {"relay={round_trip: {constant: 0}}"});
  RunResult r;
  r.exit_status = run.exit_status;
  try {
    std::ifstream csv(run.folder + "/controller.csv");
    std::string line;
    std::getline(csv, line);
    const std::vector<std::string> head = split(line);
    auto col = [&](const char* name) {
      for (std::size_t i = 0; i < head.size(); ++i) {
        if (head[i] == name) return i;
      }
      throw std::runtime_error(std::string("controller.csv has no column ") + name);
    };
    const std::size_t ct = col("t"), cd = col("d"), ca = col("active"), cs = col("safe");
    const YAML::Node summary = YAML::LoadFile(run.folder + "/summary.json");
    const double from = summary["metrics"]["from_s"].as<double>(1.0);
    r.failed = summary["failed"].as<bool>(false);
    r.safe_episodes = summary["components"]["controller"]["safe_episodes"].as<std::string>("-");
    const YAML::Node relay = YAML::LoadFile(run.folder + "/relay.json");
    r.relay_late = relay["late"].as<std::string>("-");
    while (std::getline(csv, line)) {
      const std::vector<std::string> v = split(line);
      if (v.size() < head.size() || std::stod(v[ct]) < from) continue;
      ++r.rows;
      const bool safe = std::stod(v[cs]) != 0.0;
      if (safe) ++r.safe;
      if (std::stod(v[ca]) == 0.0 || safe) continue;
      ++r.active;
      r.d_us.push_back(std::stod(v[cd]) * 1e6);
    }
  } catch (...) {
    remove_run(run);
    throw;
  }
  remove_run(run);
  return r;
}

}  // namespace tether::bench
