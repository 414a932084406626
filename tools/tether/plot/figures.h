// The two figures `tether plot` draws, as data: their panels, and in each the series, the
// labels (gnuplot enhanced text: x_m is x with a subscript m) and the line styles.
//   tracking: the paper's Figs. 3-6 — positions, forces, and the tracking errors signed and
//             linear, positions and force apart;
//   delay:    the delay model — the round trip the relay imposed, what the controller
//             measured minus that, dq/dt and the margin 1 - dd/dt, the model's own error.
// A run of several axes has the tracking figure's panels with a line per axis of each
// quantity, in the axis' colour and the quantity's dash.
#pragma once

#include <string>
#include <vector>

#include "plot/series.h"

namespace tether::plot {

struct Curve {
  int column;          // of the data file (data_column)
  std::string label;   // enhanced text
  std::string colour;  // of a figure of one run; an overlay colours by run
  std::string dash;    // gnuplot dash type: "1" solid, "(8,4)" dashed, ...
  double width;
  // Dots rather than lines for a series that steps by one control period from sample to
  // sample: lines between its two levels would fill the band between them solid.
  bool dots = false;
};

struct Panel {
  std::string heading;  // "(a) position tracking"
  std::string ylabel;   // enhanced text, with the unit
  std::vector<Curve> curves;
  bool wall = false;       // draw the wall x = 0 (positions)
  bool zero_line = false;  // a signed quantity: draw its zero
  // A diverged run's axis is clipped for what the loop blew up, not for what the relay
  // imposed (it cannot blow up, and is drawn whole).
  bool clip_when_diverged = true;
};

struct FigureDef {
  std::string name;  // the file's stem
  std::vector<Panel> panels;
  bool marks_contact = true;  // the first contact, as a line across every panel
};

// The tracking figure of a run of `axes` axes (1: the paper's figure).
FigureDef tracking_figure(std::size_t axes = 1);
const FigureDef& delay_figure();

}  // namespace tether::plot
