// `pingpong --tether`, last part: the controller's measured round trip in a real
// `tether run` with a zero-delay relay (the whole chain, loops and relay included).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace tether::bench {

struct RunResult {
  std::size_t rows = 0;
  std::size_t active = 0;
  std::size_t safe = 0;
  std::vector<double> d_us;
  int exit_status = 0;
  bool failed = false;
  std::string safe_episodes = "-";
  std::string relay_late = "-";
};

// Runs the deployment for `seconds` on `domain` and reads d from controller.csv (t >= the
// deployment's metrics_from_s, active and not safe); the run folder is removed after.
RunResult run_zero_delay(const std::string& deployment, double seconds, int domain);

}  // namespace tether::bench
