// `tether monitor`: the live delay-model dashboard of a running deployment, or the replay of
// a finished run folder. `tether plot`: a run folder's figures as PNG files (gnuplot).
#pragma once

#include <string>
#include <vector>

namespace tether::cli {

struct MonitorOptions {
  std::string deployment;
  std::vector<std::string> overrides;
  std::string replay;
  int port = 8765;
  bool quiet = false;
};

struct PlotOptions {
  std::string run_dir;
  std::string out;  // default RUN_DIR/figures
  bool quiet = false;
};

int run_monitor(const MonitorOptions& o);
int run_plot(const PlotOptions& o);

}  // namespace tether::cli
