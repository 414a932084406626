#include "plot/figures.h"

namespace tether::plot {

namespace {
const char* const kSolid = "1";
const char* const kDashed = "(8,4)";
const char* const kDotted = "(2,3)";

// The axes' colours on more axes than one: as an overlay's runs.
constexpr const char* kAxisColours[] = {"#1f77b4", "#d62728", "#2ca02c",
                                        "#9467bd", "#ff7f0e", "#8c564b"};

const FigureDef& single_axis_tracking() {
  static const FigureDef def{"tracking",
                             {
                                 {"(a) position tracking",
                                  "position [mm]",
                                  {{kXm, "x_m master", "#1f77b4", kSolid, 1.6},
                                   {kXs, "x_s slave", "#d62728", kDashed, 1.6},
                                   {kXt, "x_t tool (delay-free)", "#2ca02c", kDotted, 1.4}},
                                  true,
                                  false},
                                 {"(b) force tracking",
                                  "force [N]",
                                  {{kFh, "f_h hand", "#1f77b4", kSolid, 1.6},
                                   {kFe, "f_e environment", "#d62728", kDashed, 1.6},
                                   {kFhStar, "f@_h^* intent", "#2ca02c", kDotted, 1.4}},
                                  false,
                                  false},
                                 {"(c) position errors",
                                  "error [mm]",
                                  {{kPosError, "x_m − α_p x_s", "#1f77b4", kSolid, 1.2},
                                   {kToolError, "x_m − x_t", "#2ca02c", kDashed, 1.2}},
                                  false,
                                  true},
                                 {"(d) force error",
                                  "error [N]",
                                  {{kForceError, "f_h − α_f f_e", "#9467bd", kSolid, 1.2}},
                                  false,
                                  true},
                             }};
  return def;
}

// A panel's curves once per axis: grouped by quantity, each axis in its colour, each
// quantity in its dash, and the key naming the axis. The delay-free tool is of one axis.
Panel per_axis(const Panel& one, std::size_t axes) {
  Panel p = one;
  p.curves.clear();
  for (const Curve& c : one.curves) {
    if (c.column == kXt || c.column == kToolError) continue;
    for (std::size_t i = 0; i < axes; ++i) {
      Curve a = c;
      a.column = data_column(static_cast<Series>(c.column), i);
      a.label = c.label + ", axis " + std::to_string(i);
      a.colour = kAxisColours[i % (sizeof kAxisColours / sizeof kAxisColours[0])];
      p.curves.push_back(a);
    }
  }
  return p;
}

}  // namespace

FigureDef tracking_figure(std::size_t axes) {
  if (axes == 1) return single_axis_tracking();
  FigureDef def = single_axis_tracking();
  for (Panel& p : def.panels) p = per_axis(p, axes);
  // The walls of several axes are the environment's (a box's faces, an oblique plane), not
  // x = 0 on every axis.
  def.panels[0].wall = false;
  return def;
}

const FigureDef& delay_figure() {
  static const FigureDef def{
      "delay",
      {
          {"(a) round trip the relay imposed",
           "d [ms]",
           {{kImposed, "d imposed", "#ff7f0e", kSolid, 1.6}},
           false,
           false,
           false},
          {"(b) the round trip the controller measured, minus the one imposed",
           "error [ms]",
           {{kDelayError, "measured − imposed", "#1f77b4", kSolid, 1.0, true}},
           false,
           true},
          {"(c) the delay model's rates (both must stay > 0)",
           "rate",
           {{kDqDt, "dq/dt", "#17becf", kSolid, 1.2},
            {kMargin, "1 − dd/dt", "#2ca02c", kSolid, 1.0, true}},
           false,
           false},
          {"(d) the delay model's error: m measured − m predicted",
           "error [ms]",
           {{kModelError, "measured − predicted", "#d62728", kSolid, 1.0, true}},
           false,
           true},
      },
      false};
  return def;
}

}  // namespace tether::plot
