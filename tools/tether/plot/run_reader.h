// A run folder as `tether plot` needs it: what summary.json says of the run, what
// deployment.resolved.yaml says of the controller and the delay (for the titles), and the
// recording's columns the figures draw. Read whole and checked before anything is drawn.
#pragma once

#include <optional>
#include <string>

#include "plot/recording_columns.h"

namespace tether::plot {

// One delay profile as the deployment gave it (relay.round_trip, relay.tau1, ...).
struct DelaySpec {
  std::string kind;         // constant, cosine, expression or trace
  double constant_s = 0.0;  // constant
  double mean_s = 0.0;      // cosine
  double amplitude_s = 0.0;
  std::string text;    // expression: its formula; trace: its file
  double scale = 1.0;  // trace
};

struct RelaySpec {
  bool round_trip = true;  // round_trip + split, or tau1 and tau2 each
  DelaySpec d;             // round_trip
  double split = 0.5;
  DelaySpec tau1, tau2;
};

struct RunFacts {
  // summary.json
  std::string delay_model;  // known, measured or constant
  double duration_s = 0.0;
  std::optional<double> diverged_at_s;
  std::string divergence_reason;
  std::optional<double> first_contact_s;
  std::size_t axes = 1;  // metrics.axes: a run of several has a column per axis
  // deployment.resolved.yaml
  std::string controller_profile;  // paper or robust
  double constant_delay_s = 0.0;
  std::optional<RelaySpec> assumed;  // delay_model known with a known_profile of its own
  double alpha_p = 1.0;
  double alpha_f = 1.0;
  RelaySpec relay;
};

struct Run {
  std::string dir;
  RunFacts facts;
  Columns rec;  // the columns in recorded_columns()
};

// The recording.csv columns the figures use, read by name: on more axes than one, those of
// a quantity per axis are fw::axis_name's `name.0`, `name.1`, ... and there is no x_t.
std::vector<std::string> recorded_columns(std::size_t axes);

// Reads and checks a run folder. Throws PlotInputError naming the folder, file, line or key.
Run read_run(const std::string& dir);

}  // namespace tether::plot
