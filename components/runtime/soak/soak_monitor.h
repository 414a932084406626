// The soak's hook in the launcher's loop: fires the launcher's faults on time (kill -9, mute),
// samples each component's RSS and CPU from /proc, and prints the progress line. Everything
// it observes goes to files in the soak folder (soak-events.csv, soak-samples.csv), so the
// report can be computed again later from the folder alone (`tether soak --check`).
#pragma once

#include <cstdio>
#include <memory>
#include <string>

#include "runtime/launch/launcher.h"
#include "runtime/soak/live_view.h"
#include "runtime/soak/soak_spec.h"

namespace tether::soak {

class SoakMonitor {
 public:
  // Throws std::runtime_error when the files cannot be created.
  SoakMonitor(const SoakSpec& spec, const std::string& dir, LiveView* live);
  ~SoakMonitor();
  void on_tick(double t, launch::RunControl& control);
  void close();  // flushes; throws when the data did not reach the files

 private:
  void sample(double t, launch::RunControl& control);
  void progress(double t, bool final_line);

  const SoakSpec& spec_;
  LiveView* live_;
  std::FILE* events_ = nullptr;
  std::FILE* samples_ = nullptr;
  std::string events_path_;
  std::string samples_path_;
  std::size_t next_fault_ = 0;
  double next_sample_ = 0.0;
  double next_progress_ = 0.0;
  double next_line_ = 0.0;
  bool tty_ = false;
  LiveFigures last_;
};

}  // namespace tether::soak
