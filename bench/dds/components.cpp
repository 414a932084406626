// `components`: runs `tether run <deployment> --set duration_s=S --set dds.domain=D --out <tmp>
// --quiet` (the tether binary next to this one) and prints each component's CPU (cpu_s / S,
// in % of one core) and RSS from summary.json, then removes the run folder. cpu_s covers the
// whole process life (discovery and shutdown too), so CPU % slightly overstates the loop's.
#include "components.h"

#include <yaml-cpp/yaml.h>

#include <iostream>
#include <string>

#include "bench_util.h"

namespace tether::bench {

int components(const ComponentsOptions& o) {
  const std::string dep = o.deployment.empty() ? default_deployment() : o.deployment;
  std::cerr << "components: `tether run " << dep << "` for " << o.seconds << " s, domain "
            << o.domain << "\n";
  const TetherRun run = tether_run(dep, o.seconds, o.domain, {});
  YAML::Node summary;
  try {
    summary = YAML::LoadFile(run.folder + "/summary.json");
  } catch (...) {
    remove_run(run);
    throw;
  }
  remove_run(run);

  std::cout << "## tether-dds-bench components: `tether run " << dep << "`, duration_s "
            << fmt(o.seconds, 0) << ", domain " << o.domain << " (wall "
            << fmt(summary["wall_time_s"].as<double>(0.0), 2) << " s, exit " << run.exit_status
            << (summary["failed"].as<bool>(false) ? ", FAILED" : "") << ")\n\n"
            << "| component | CPU % of a core | RSS MB | deadline misses | loop missed periods |\n"
            << "|---|---|---|---|---|\n";
  double total_cpu = 0.0;
  double total_rss = 0.0;
  for (const auto& kv : summary["components"]) {
    const std::string name = kv.first.as<std::string>();
    const YAML::Node& c = kv.second;
    const double cpu = c["cpu_s"].as<double>(0.0);
    const double rss = c["rss_mb"].as<double>(0.0);
    total_cpu += cpu;
    total_rss += rss;
    std::cout << "| " << name << " | " << fmt(100.0 * cpu / o.seconds, 1) << " | " << fmt(rss, 1)
              << " | " << c["deadline_misses"].as<std::string>("-") << " | "
              << c["loop_missed_periods"].as<std::string>("-") << " |\n";
  }
  std::cout << "| **total** | " << fmt(100.0 * total_cpu / o.seconds, 1) << " ("
            << fmt(total_cpu / o.seconds, 2) << " cores) | " << fmt(total_rss, 1) << " | | |\n";
  return 0;
}

}  // namespace tether::bench
