#include "plot/gnuplot_script.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <regex>
#include <sstream>

#include "plot/run_title.h"

namespace tether::plot {

namespace {

// The page in pixels; fractions of the canvas are computed from these, so a larger --size
// gives the data more room and keeps the text its size.
constexpr double kLeftPx = 80, kKeyPx = 215, kTitlePx = 34, kLegendRowPx = 17, kHeadingPx = 30,
                 kBottomPx = 52;
constexpr const char* kRunColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                                       "#ff7f0e", "#8c564b", "#e377c2", "#7f7f7f"};
constexpr const char* kMarkColour = "#555555";      // wall, first contact
constexpr const char* kDivergedColour = "#cc0000";  // a figure of one run
constexpr const char* kContactDash = "(6,4)";

// Where things go, as fractions of the canvas (gnuplot's screen coordinates).
struct Layout {
  double left = 0, right = 0, key_x = 0;
  double legend_top = 0, legend_bottom = 0;       // an overlay's legend of runs
  std::vector<std::pair<double, double>> panels;  // top, bottom of each
};

Layout layout_of(const FigureInput& in) {
  const double w = in.canvas.width_px, h = in.canvas.height_px;
  Layout l;
  l.left = kLeftPx / w;
  l.right = 1.0 - kKeyPx / w;
  l.key_x = l.right + 12.0 / w;
  double top_px = in.title.empty() ? 8.0 : kTitlePx;
  if (in.runs.size() > 1) {
    l.legend_top = 1.0 - top_px / h;
    top_px += kLegendRowPx * static_cast<double>(in.runs.size()) + 6.0;
    l.legend_bottom = 1.0 - top_px / h;
  }
  const std::size_t n = in.def->panels.size();
  const double panel_px =
      (h - top_px - kBottomPx - kHeadingPx * static_cast<double>(n)) / static_cast<double>(n);
  double y_px = top_px;
  for (std::size_t i = 0; i < n; ++i) {
    y_px += kHeadingPx;
    l.panels.emplace_back(1.0 - y_px / h, 1.0 - (y_px + panel_px) / h);
    y_px += panel_px;
  }
  return l;
}

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

// "|x| > 1.000000 m" -> "|x| > 1 m": the program's number format is not the reader's.
std::string tidy(const std::string& reason) {
  static const std::regex zeros("(\\d+)\\.(\\d*?)0+\\b");
  std::string s = std::regex_replace(reason, zeros, "$1.$2");
  static const std::regex bare_point("(\\d)\\.(?!\\d)");
  return std::regex_replace(s, bare_point, "$1");
}

bool single(const FigureInput& in) {
  return in.runs.size() == 1;
}

const char* run_colour(std::size_t i) {
  return kRunColours[i % (sizeof kRunColours / sizeof kRunColours[0])];
}

// When every run diverged, the time after the last one is empty: it is shaded, and said so.
std::optional<double> all_stopped_at(const FigureInput& in) {
  double t = 0.0;
  for (const RunLayer& r : in.runs) {
    if (!r.diverged_at_s) return std::nullopt;
    t = std::max(t, *r.diverged_at_s);
  }
  return t;
}

void header(std::ostream& g, const FigureInput& in) {
  g << "# " << in.def->name << ": written by `tether plot`; run `gnuplot " << in.def->name
    << ".gp` in this folder to draw it again.\n"
    << "set encoding utf8\n"
    << terminal_line(in.canvas) << "\n"
    << "set output " << quoted(in.output) << "\n"
    << "set datafile missing 'nan'\n"
    << "set border 31 lw 0.8\nset grid xtics ytics lc rgb '#e4e4e4' lw 0.8\n"
    << "set samples 2\n";  // only straight lines (the wall, zeros) are functions
  if (!in.title.empty()) {
    g << "set multiplot title " << gnuplot_literal(in.title) << " font ',12'\n";
  } else {
    g << "set multiplot\n";
  }
}

// An overlay's legend of runs: an empty plot whose key is the legend, above the panels.
void run_legend(std::ostream& g, const FigureInput& in, const Layout& l) {
  g << "set lmargin at screen " << num(l.left) << "\nset rmargin at screen " << num(l.right)
    << "\nset tmargin at screen " << num(l.legend_top) << "\nset bmargin at screen "
    << num(l.legend_bottom) << "\n"
    << "unset border\nunset xtics\nunset ytics\nunset grid\nset xrange [0:1]\nset yrange [0:1]\n"
    << "set key at screen " << num(l.left) << ", screen " << num(l.legend_top)
    << " left top Left reverse samplen 3 spacing 1.0 nobox\nplot ";
  for (std::size_t i = 0; i < in.runs.size(); ++i) {
    g << (i ? ", " : "") << "NaN w l lw 2.5 lc rgb '" << run_colour(i) << "' t "
      << gnuplot_literal(in.runs[i].legend);
  }
  g << "\nset border 31 lw 0.8\nset xtics\nset ytics\nset grid xtics ytics lc rgb '#e4e4e4' lw "
       "0.8\n";
}

// Vertical lines at each run's first contact and divergence (in every panel), and the
// shaded time after every run stopped.
void markers(std::ostream& g, const FigureInput& in) {
  int tag = 1;
  for (std::size_t i = 0; i < in.runs.size(); ++i) {
    const RunLayer& r = in.runs[i];
    const std::string colour = single(in) ? kMarkColour : run_colour(i);
    if (r.first_contact_s && in.def->marks_contact) {
      g << "set arrow " << tag++ << " from first " << num(*r.first_contact_s)
        << ", graph 0 to first " << num(*r.first_contact_s) << ", graph 1 nohead back lc rgb '"
        << colour << "' dt " << kContactDash << " lw 1\n";
    }
    if (r.diverged_at_s) {
      g << "set arrow " << tag++ << " from first " << num(*r.diverged_at_s) << ", graph 0 to first "
        << num(*r.diverged_at_s) << ", graph 1 nohead front lc rgb '"
        << (single(in) ? kDivergedColour : colour) << "' lw 2  # diverged\n";
    }
  }
  const std::optional<double> stop = all_stopped_at(in);
  if (stop && *stop < in.t_end_s) {
    g << "set object 1 rect from first " << num(*stop) << ", graph 0 to first " << num(in.t_end_s)
      << ", graph 1 behind fc rgb '#f0f0f0' fs solid 1.0 noborder\n";
  }
}

// The words in the shaded time of panel (a).
void stopped_label(std::ostream& g, const FigureInput& in) {
  const std::optional<double> stop = all_stopped_at(in);
  if (!stop || !(*stop < in.t_end_s)) return;
  const RunLayer& r = in.runs[0];
  std::string text = "every run diverged, and stopped there";
  if (single(in)) {
    text = "diverged at " + seconds_text(*stop) +
           (r.divergence_reason.empty() ? "" : " (" + tidy(r.divergence_reason) + ")") +
           ": the run stopped";
  }
  // Centred in the empty time if it is wide; else to the left of the line.
  const bool wide = (in.t_end_s - *stop) > 0.4 * in.t_end_s;
  g << "set label 2 " << gnuplot_literal(text) << " at first "
    << num(wide ? 0.5 * (*stop + in.t_end_s) : *stop) << ", graph 0.5 "
    << (wide ? "center" : "right offset -1,0") << " tc rgb '"
    << (single(in) ? kDivergedColour : "#333333") << "' front\n";
}

std::string yrange(const FigureInput& in, const Panel& p) {
  const bool clipped = p.clip_when_diverged &&
                       std::any_of(in.runs.begin(), in.runs.end(),
                                   [](const RunLayer& r) { return r.diverged_at_s.has_value(); });
  Extent e;
  for (const RunLayer& r : in.runs) {
    for (const Curve& c : p.curves) e.add(r.extents[static_cast<std::size_t>(c.column)]);
  }
  if (!clipped || e.empty()) return "set yrange [*:*]";
  if (p.wall || p.zero_line) e.add(0.0);
  const auto [lo, hi] = rounded_range(e.lo, e.hi);
  return "set yrange [" + num(lo) + ":" + num(hi) + "]  # clipped: a run diverged";
}

// The entries of panel (a)'s key that mark events rather than draw data.
std::string marker_entries(const FigureInput& in) {
  std::string s;
  const bool one = single(in);
  const std::string ink = one ? kMarkColour : "black";
  const RunLayer& r = in.runs[0];
  const bool contact = in.def->marks_contact &&
                       std::any_of(in.runs.begin(), in.runs.end(),
                                   [](const RunLayer& x) { return x.first_contact_s.has_value(); });
  const bool diverged = std::any_of(in.runs.begin(), in.runs.end(),
                                    [](const RunLayer& x) { return x.diverged_at_s.has_value(); });
  if (contact) {
    const std::string t =
        one ? "first contact, " + seconds_text(*r.first_contact_s) : "first contact";
    s += ", NaN w l lc rgb '" + ink + "' dt " + kContactDash + " lw 1 t " + gnuplot_literal(t);
  }
  if (diverged) {
    const std::string t = one ? "diverged, " + seconds_text(*r.diverged_at_s) : "diverged";
    s += ", NaN w l lc rgb '" + std::string(one ? kDivergedColour : "black") + "' lw 2 t " +
         gnuplot_literal(t);
  }
  return s;
}

// How a curve is drawn; `key`: as its sample in a key (a dot that can be seen).
std::string style(const Curve& c, const std::string& colour, bool key) {
  if (c.dots)
    return std::string("w p pt 7 ps ") + (key ? "0.7" : "0.25") + " lc rgb '" + colour + "'";
  return "w l lw " + num(c.width) + " lc rgb '" + colour + "' dt " + c.dash;
}

void plot_command(std::ostream& g, const FigureInput& in, const Panel& p, bool first) {
  g << "plot ";
  if (p.wall) {
    g << "0 w l lc rgb '" << kMarkColour << "' dt (2,4) lw 1.2 t 'wall, x = 0', ";
  } else if (p.zero_line) {
    g << "0 w l lc rgb '#999999' lw 0.8 notitle, ";
  }
  const bool one = single(in);
  for (std::size_t i = 0; i < in.runs.size(); ++i) {
    for (const Curve& c : p.curves) {
      g << (i || &c != &p.curves.front() ? ", " : "") << quoted(in.runs[i].data_file)
        << " u 1:" << c.column << " " << style(c, one ? c.colour : run_colour(i), false)
        << (one && !c.dots ? " t '" + c.label + "'" : std::string(" notitle"));
    }
  }
  // The key: in an overlay it says which line style is which series (the colours are the
  // runs); a series drawn in dots gets a dot large enough to see.
  for (const Curve& c : p.curves) {
    if (one && !c.dots) continue;
    g << ", keyentry " << style(c, one ? c.colour : "black", true) << " t '" << c.label << "'";
  }
  if (first) g << marker_entries(in);
  g << "\n";
}

void panel(std::ostream& g, const FigureInput& in, const Layout& l, std::size_t i) {
  const Panel& p = in.def->panels[i];
  const bool last = i + 1 == in.def->panels.size();
  const double h = in.canvas.height_px;
  g << "\n# " << p.heading << "\n"
    << "set tmargin at screen " << num(l.panels[i].first) << "\nset bmargin at screen "
    << num(l.panels[i].second) << "\n"
    << "set label 1 " << gnuplot_literal(p.heading) << " at screen " << num(l.left) << ", screen "
    << num(l.panels[i].first + 8.0 / h) << " left font ',10.5'\n"
    << "set ylabel '" << p.ylabel << "'\n"
    << yrange(in, p) << "\n"
    << (last ? "set format x '%g'\nset xlabel 't [s]'\n" : "set format x ''\nunset xlabel\n")
    << "set key at screen " << num(l.key_x) << ", screen " << num(l.panels[i].first)
    << " left top Left reverse samplen 2.5 spacing 1.0 nobox\n";
  plot_command(g, in, p, i == 0);
  if (i == 0) g << "unset label 2\n";
}

}  // namespace

std::string gnuplot_literal(const std::string& text) {
  std::string s;
  for (char c : text) {
    // Enhanced text's markup characters, escaped (a single backslash in single quotes).
    if (c == '_' || c == '^' || c == '@' || c == '&' || c == '~' || c == '{' || c == '}' ||
        c == '\\') {
      s += '\\';
    }
    s += c;
  }
  return quoted(s);
}

std::pair<double, double> rounded_range(double lo, double hi) {
  if (!(hi > lo)) {
    const double pad = lo == 0.0 ? 1.0 : std::abs(lo) * 0.1;
    return {lo - pad, hi + pad};
  }
  const double raw = (hi - lo) / 6.0;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double step = raw / mag <= 1.0   ? mag
                      : raw / mag <= 2.0 ? 2 * mag
                      : raw / mag <= 5.0 ? 5 * mag
                                         : 10 * mag;
  // A little air, but never across zero: a range that starts at 0 (a delay) starts there.
  const double pad = 0.02 * (hi - lo);
  const double below = lo >= 0.0 ? std::max(0.0, lo - pad) : lo - pad;
  const double above = hi <= 0.0 ? std::min(0.0, hi + pad) : hi + pad;
  return {std::floor(below / step) * step, std::ceil(above / step) * step};
}

std::string figure_script(const FigureInput& in) {
  std::ostringstream g;
  const Layout l = layout_of(in);
  header(g, in);
  if (in.runs.size() > 1) run_legend(g, in, l);
  g << "set lmargin at screen " << num(l.left) << "\nset rmargin at screen " << num(l.right)
    << "\nset xrange [0:" << num(in.t_end_s) << "]\n";
  markers(g, in);
  stopped_label(g, in);
  for (std::size_t i = 0; i < in.def->panels.size(); ++i) panel(g, in, l, i);
  g << "unset multiplot\n";
  return g.str();
}

}  // namespace tether::plot
