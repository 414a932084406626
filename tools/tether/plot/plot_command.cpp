#include "plot/plot_command.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "plot/figure_format.h"
#include "plot/gnuplot_runner.h"
#include "plot/gnuplot_script.h"
#include "plot/plot_error.h"
#include "plot/run_reader.h"
#include "plot/run_title.h"
#include "plot/series.h"

namespace tether::cli {
namespace {
namespace fs = std::filesystem;
using namespace tether::plot;

struct Plan {
  Canvas canvas;
  std::vector<Run> runs;
  fs::path out;
};

// Everything checked before anything is written (exit 2 on the first problem).
Plan plan(const PlotOptions& o) {
  Plan p;
  p.canvas.format = parse_format(o.format);
  if (!o.size.empty()) parse_size(o.size, p.canvas);
  if (o.run_dirs.size() > 1 && o.out.empty()) {
    throw PlotInputError(std::to_string(o.run_dirs.size()) +
                         " run folders: give --out DIR for the figures that overlay them");
  }
  for (const std::string& d : o.run_dirs) p.runs.push_back(read_run(d));
  // An overlay's colours are its runs, so the axes of a run of several would be told apart
  // only by the key's order.
  for (const Run& r : p.runs) {
    if (p.runs.size() > 1 && r.facts.axes > 1) {
      throw PlotInputError(r.dir + ": " + std::to_string(r.facts.axes) +
                           " axes: an overlay draws runs of one axis; plot this run alone");
    }
  }
  p.out = o.out.empty() ? fs::path(o.run_dirs[0]) / "figures" : fs::path(o.out);
  std::error_code ec;
  fs::create_directories(p.out, ec);
  if (ec || !fs::is_directory(p.out)) {
    throw PlotInputError("--out " + p.out.string() + ": cannot create (" + ec.message() + ")");
  }
  return p;
}

double end_of_axis(const std::vector<Run>& runs) {
  double t = 0.0;
  for (const Run& r : runs) t = std::max({t, r.facts.duration_s, r.rec["t"].back()});
  return t;
}

// Draws one figure; returns its path, or empty after saying why gnuplot failed.
fs::path draw(const Plan& p, const FigureDef& def, const std::vector<RunLayer>& layers,
              const std::string& title, bool keep, std::vector<fs::path>& scratch) {
  FigureInput in;
  in.def = &def;
  in.title = title;
  in.runs = layers;
  in.t_end_s = end_of_axis(p.runs);
  in.canvas = p.canvas;
  in.output = def.name + "." + extension(p.canvas.format);
  const std::string script = (keep ? "" : ".") + def.name + ".gp";
  scratch.push_back(p.out / script);
  std::ofstream f(p.out / script);
  f << figure_script(in);
  if (!f.flush()) throw std::runtime_error((p.out / script).string() + ": write failed");
  const GnuplotResult r = run_gnuplot(p.out.string(), script);
  fs::path figure = p.out / in.output;
  if (r.exit_code == 127) {
    std::cerr << "error: plot: cannot run gnuplot (" << r.errors
              << "; Debian: apt-get install gnuplot-nox, which tools/setup.sh installs)\n";
    return {};
  }
  if (r.exit_code != 0 || !fs::exists(figure)) {
    std::cerr << "error: plot: gnuplot failed on " << (p.out / script).string() << " (exit "
              << r.exit_code << "):\n"
              << r.errors;
    return {};
  }
  return figure;
}

// Each run's data file, written once for both figures.
std::vector<RunLayer> layers_of(const Plan& p, const FigureTitles& titles, bool keep,
                                std::vector<fs::path>& scratch) {
  std::vector<RunLayer> layers;
  for (std::size_t i = 0; i < p.runs.size(); ++i) {
    const RunFacts& f = p.runs[i].facts;
    RunLayer l;
    l.data_file = (keep ? "" : ".") + std::string("plot-data-") + std::to_string(i + 1) + ".tsv";
    scratch.push_back(p.out / l.data_file);
    l.extents = write_series(p.runs[i], (p.out / l.data_file).string());
    l.legend = titles.legend.empty() ? "" : titles.legend[i];
    l.diverged_at_s = f.diverged_at_s;
    l.divergence_reason = f.divergence_reason;
    l.first_contact_s = f.first_contact_s;
    layers.push_back(l);
  }
  return layers;
}

int draw_all(const Plan& p, const PlotOptions& o) {
  const FigureTitles titles = figure_titles(p.runs);
  std::vector<fs::path> scratch, written;
  bool failed = false, gnuplot_failed = false;
  try {
    const std::vector<RunLayer> layers = layers_of(p, titles, o.keep_script, scratch);
    const FigureDef tracking = tracking_figure(p.runs[0].facts.axes);
    for (const FigureDef* def : {&tracking, &delay_figure()}) {
      const fs::path fig = draw(p, *def, layers, titles.figure, o.keep_script, scratch);
      if (fig.empty()) {
        failed = gnuplot_failed = true;
        break;
      }
      written.push_back(fig);
    }
  } catch (const std::exception& e) {
    std::cerr << "error: plot: " << e.what() << "\n";
    failed = true;
  }
  // The script gnuplot failed on stays, with its data, to be read; else only --keep-script
  // keeps them.
  std::error_code ec;
  if (!o.keep_script && !gnuplot_failed) {
    for (const fs::path& s : scratch) fs::remove(s, ec);
  }
  if (failed) return 1;
  if (!o.quiet) {
    for (const Run& r : p.runs) std::cout << r.dir << ": " << run_title(r).full() << "\n";
  }
  for (const fs::path& f : written) std::cout << f.string() << "\n";
  return 0;
}

}  // namespace

int run_plot(const PlotOptions& o) {
  Plan p;
  try {
    p = plan(o);
  } catch (const PlotInputError& e) {
    std::cerr << "error: plot: " << e.what() << "\n";
    return 2;
  }
  return draw_all(p, o);
}

}  // namespace tether::cli
