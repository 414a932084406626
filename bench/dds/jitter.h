// `jitter`: wake-up lateness of PeriodicLoop at 1 kHz against std::this_thread::sleep_until.
#pragma once

namespace tether::bench {

struct JitterOptions {
  double seconds = 10.0;  // per loop kind
};
int jitter(const JitterOptions& o);

}  // namespace tether::bench
