// `tether monitor --replay RUN_DIR`: a finished run folder loaded into a MonitorStore, so the
// dashboard shows it exactly as it showed the live run. The folder is checked whole before
// anything is served: a missing folder, a missing or unreadable summary.json or
// deployment.resolved.yaml, a recording.csv without a column its deployment records, or a
// truncated row is an error naming the file (and line).
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "runtime/config/deployment.h"

#include "runtime/monitor/monitor_store.h"

namespace tether::monitor {

class ReplayError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A run folder read and checked: its deployment, summary.json, the dashboard's plan of it
// (stream_plan.h) and the recording's columns that plan draws, whole.
struct RunRecording {
  runtime::Deployment deployment;
  std::string summary;
  std::vector<StreamSpec> streams;
  std::vector<std::string> names;            // the columns read, in this order
  std::vector<std::vector<double>> columns;  // one per name, one value per row
  const std::vector<double>& col(const std::string& name) const;
  const std::vector<double>* find(const std::string& name) const;  // nullptr: not read
  std::size_t rows() const { return columns.empty() ? 0 : columns[0].size(); }
};

RunRecording load_run_folder(const std::string& run_dir);  // throws ReplayError
std::unique_ptr<MonitorStore> load_replay(const std::string& run_dir);

// A number from summary.json: "key" inside the object "within" (empty: anywhere). NaN if absent.
double summary_number(const std::string& summary, const std::string& within,
                      const std::string& key);

// tau2(t) + tau1(t - tau2(t)): the round trip the relay's profile imposes on the sample that
// reaches the controller at t, from the tau1/tau2 columns (linear between rows). Shared by
// replay and `tether plot`.
double imposed_round_trip(const double* t, const double* tau1, const double* tau2, std::size_t n,
                          std::size_t i);

}  // namespace tether::monitor
