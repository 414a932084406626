// What the figures draw, computed from a run's recording: positions in mm, forces in N, the
// signed tracking errors, the round trip the relay imposed and the controller's error on it.
// Written as one whitespace-separated data file per run for gnuplot, with the extent of each
// series (which the y axes of a diverged run are clipped to). A run of several axes has the
// per-axis series once per axis.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "plot/run_reader.h"

namespace tether::plot {

// The data file's columns (gnuplot counts from 1).
enum Series : int {
  kTime = 1,
  kXm,          // x_m [mm]
  kXs,          // x_s [mm]
  kXt,          // x_t, the delay-free tool [mm]
  kFh,          // f_h [N]
  kFe,          // f_e [N]
  kFhStar,      // f_h*, the operator's intent [N]
  kPosError,    // x_m - alpha_p x_s [mm]
  kToolError,   // x_m - x_t [mm]
  kForceError,  // f_h - alpha_f f_e [N]
  kImposed,     // the round trip the relay imposed [ms]
  kDelayError,  // measured - imposed round trip [ms] (controller active)
  kDqDt,        // dq/dt (controller active)
  kMargin,      // 1 - dd/dt (controller active)
  kModelError,  // measured m - predicted m [ms] (controller active)
  kSeriesEnd
};

struct Extent {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v);
  void add(const Extent& e);
  bool empty() const { return !(lo <= hi); }
};

// A diverged run's y axes show what it did up to this fraction of its time to divergence:
// the growth stays readable over its last oscillations and the blow-up runs off the axes,
// instead of squashing everything before it flat.
constexpr double kUnclippedFraction = 0.9;

// The per-axis series, kXm to kForceError. Axis 0's are in the columns above, so the data
// file of a run of one axis is what it always was; axis i > 0 has a block of its own after
// kSeriesEnd, in the same order.
constexpr int kAxisSeries = kForceError - kXm + 1;
// The data file's column of `s` on `axis` (a series that is not per axis: its own).
int data_column(Series s, std::size_t axis);
// The data file's columns, t included, for a run of `axes` axes.
int data_columns(std::size_t axes);

using Extents = std::vector<Extent>;  // indexed by data column (0 unused)

// Writes the run's data file; returns each series' extent, over the whole run if it stayed
// bounded, else up to kUnclippedFraction of its divergence time. Throws std::runtime_error
// if the file cannot be written.
Extents write_series(const Run& run, const std::string& path);

}  // namespace tether::plot
