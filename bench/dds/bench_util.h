// Shared pieces of tether-dds-bench: percentile summaries, Markdown rows, the stop flag,
// child processes (each started and reaped by PID) and `tether run` in a temporary folder.
#pragma once

#include <sys/types.h>

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

namespace tether::bench {

// Set by SIGINT/SIGTERM; every loop of the bench checks it.
extern std::atomic<bool> g_stop;
void install_stop_handlers();

// Percentiles by nearest rank over a sample (values in any unit).
struct Summary {
  std::size_t n = 0;
  double median = 0.0;
  double p99 = 0.0;
  double p999 = 0.0;
  double max = 0.0;
};
Summary summarize(std::vector<double> v);

// Fixed-point text for a table cell ("-" for a NaN).
std::string fmt(double v, int decimals = 1);

// The folder of this executable (from /proc/self/exe), e.g. build/bin.
std::string self_dir();
std::string default_qos_file();    // <source>/qos/tether.xml
std::string default_deployment();  // <source>/deployment/paper.yaml

// Waits for `pid` up to `timeout_s`; then SIGTERM, 2 s more, then SIGKILL. Returns the wait
// status, or -1 if it had to be killed with SIGKILL (the caller then cleans /dev/shm).
int reap_child(pid_t pid, double timeout_s);

// Removes Fast DDS shared-memory leftovers (`fastdds shm clean`), after a SIGKILL only.
void clean_shm();

// Runs `<self_dir>/tether run <deployment> --set duration_s=S --set dds.domain=D [extra sets]
// --out <tmp>/run --quiet` with its stdout sent to our stderr. Returns the run folder (the
// caller removes `tmp` with remove_run); throws if no summary.json was written. A nonzero exit
// with a summary (a failed run) is returned in `exit_status` for the caller to report.
// SIGINT to us stops it cleanly.
struct TetherRun {
  std::string tmp;     // the temporary parent folder
  std::string folder;  // tmp + "/run"
  int exit_status = 0;
};
TetherRun tether_run(const std::string& deployment, double seconds, int domain,
                     const std::vector<std::string>& extra_sets);
void remove_run(const TetherRun& r);

}  // namespace tether::bench
