// `tether plot` as a user runs it: the titles each kind of run gets, the axes of a bounded
// and of a diverged run, the signed error and delay series, an overlay of several runs, each
// --format and --size, and every bad input refused with exit 2 and nothing written.
// Assertions read what gnuplot was given (the script and data kept with --keep-script) and
// what it drew (the SVG's text, the PNG's header), not just that a file exists.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>

#include "support/process.h"
#include "support/summary.h"

namespace tether {
namespace {
namespace fs = std::filesystem;

const std::string kSource = TETHER_SOURCE_DIR;

class PlotCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::path(::testing::TempDir()) /
                        ("tether-plotcli-" + std::to_string(getpid())));
    fs::remove_all(*dir_);
    fs::create_directories(*dir_);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }
  // The lockstep run folder `name`, simulated the first time a test asks for it (ctest runs
  // each test in a process of its own): the paper's scenario whole (it reaches the wall),
  // the three constant-delay controllers of Figs. 4-6 (they diverge within 5 s), and short
  // runs of the other kinds of controller and delay.
  static std::string run(const std::string& name) {
    static const std::map<std::string, std::pair<std::string, std::vector<std::string>>> runs = {
        {"paper", {"paper", {}}},
        {"c20", {"paper-constant-delay-20ms", {}}},
        {"c100", {"paper-constant-delay-100ms", {}}},
        {"c200", {"paper-constant-delay-200ms", {}}},
        {"measured", {"paper", {"duration_s=2", "controller.delay_model=measured"}}},
        {"robust", {"contact-at-max-delay", {"duration_s=2"}}},
        {"trace", {"trace-wifi-city", {"duration_s=2"}}},
        {"constant-relay", {"paper", {"duration_s=2", "relay={round_trip: {constant: 0.05}}"}}},
        {"expression",
         {"paper", {"duration_s=2", "relay={round_trip: {expression: 0.05 + 0.02*sin(t)}}"}}},
        {"box3", {"three-axis-box", {"duration_s=3"}}},
    };
    const fs::path folder = *dir_ / "runs" / name;
    if (!fs::exists(folder)) {
      const auto& [deployment, sets] = runs.at(name);
      std::vector<std::string> args = {"sim", kSource + "/deployment/" + deployment + ".yaml",
                                       "--quiet", "--out", folder.string()};
      for (const std::string& s : sets) {
        args.push_back("--set");
        args.push_back(s);
      }
      test::Tether t(args);
      EXPECT_EQ(t.wait_exit(120), 0) << t.output();
    }
    return folder.string();
  }
  static fs::path out(const std::string& name) { return *dir_ / "figs" / name; }

  // Runs `tether plot ARGS`; returns its exit code, keeping its output in output_.
  int plot(const std::vector<std::string>& args) {
    std::vector<std::string> a = {"plot"};
    a.insert(a.end(), args.begin(), args.end());
    test::Tether t(a);
    const int rc = t.wait_exit(180);
    output_ = t.output();
    return rc;
  }
  void expect_refused(const std::vector<std::string>& args, const std::string& fragment) {
    EXPECT_EQ(plot(args), 2) << output_;
    EXPECT_NE(output_.find(fragment), std::string::npos) << "expected '" << fragment << "' in:\n"
                                                         << output_;
  }
  static double summary(const std::string& name, const std::string& key,
                        const std::string& within = "") {
    return test::json_number(test::read_text(run(name) + "/summary.json"), key, within);
  }

  static fs::path* dir_;
  std::string output_;
};
fs::path* PlotCli::dir_ = nullptr;

// The lines of a script between "# HEADING" and the next panel: one panel's settings.
std::string panel_of(const std::string& script, const std::string& heading) {
  const auto at = script.find("\n# " + heading + "\n");
  if (at == std::string::npos) return "";
  const auto end = script.find("\n# (", at + 1);
  return script.substr(at, end == std::string::npos ? std::string::npos : end - at);
}

// The y range a panel was given: {lo, hi}, or NaNs for autoscale.
std::pair<double, double> yrange_of(const std::string& panel) {
  std::smatch m;
  static const std::regex r("set yrange \\[([-0-9.e+]+):([-0-9.e+]+)\\]");
  if (!std::regex_search(panel, m, r)) return {std::nan(""), std::nan("")};
  return {std::stod(m[1].str()), std::stod(m[2].str())};
}

// A column (1-based) of a whitespace-separated data file.
std::vector<double> data_column(const fs::path& file, int column) {
  std::ifstream in(file);
  std::vector<double> v;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ss(line);
    std::string cell;
    for (int i = 1; ss >> cell; ++i) {
      if (i == column) v.push_back(std::strtod(cell.c_str(), nullptr));
    }
  }
  return v;
}

std::string seconds(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f s", s);
  return b;
}

TEST_F(PlotCli, EachKindOfRunIsTitledInWords) {
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"paper", "Adaptive MPC, round trip 0–200 ms (cosine)"},
      {"c100", "Constant-delay controller [1], d₀ = 100 ms; round trip 0–200 ms (cosine)"},
      {"c20", "Constant-delay controller [1], d₀ = 20 ms; round trip 0–200 ms (cosine)"},
      {"measured", "Adaptive MPC, measured delay; round trip 0–200 ms (cosine)"},
      {"robust", "Adaptive MPC (robust profile), measured delay; round trip 0–200 ms (cosine)"},
      {"constant-relay", "Adaptive MPC, round trip 50 ms (constant)"},
  };
  for (const auto& [name, title] : expected) {
    const fs::path o = out("title-" + name);
    ASSERT_EQ(plot({run(name), "--out", o.string(), "--keep-script"}), 0) << output_;
    EXPECT_NE(output_.find(run(name) + ": " + title + "\n"), std::string::npos) << name << ":\n"
                                                                                << output_;
    const std::string script = test::read_text((o / "tracking.gp").string());
    EXPECT_NE(script.find("set multiplot title '" + title + "'"), std::string::npos)
        << name << ":\n"
        << script.substr(0, 600);
  }
}

TEST_F(PlotCli, TraceAndFormulaTitlesSayTheRangeTheRelayImposed) {
  const fs::path o = out("title-trace");
  ASSERT_EQ(plot({run("trace"), "--out", o.string(), "--keep-script"}), 0) << output_;
  // The range is the recording's: tau1 + tau2 over its rows.
  const auto t1 = test::csv_column(run("trace") + "/recording.csv", "tau1");
  const auto t2 = test::csv_column(run("trace") + "/recording.csv", "tau2");
  double lo = 1e9, hi = -1e9;
  for (std::size_t i = 0; i < t1.size(); ++i) {
    lo = std::min(lo, t1[i] + t2[i]);
    hi = std::max(hi, t1[i] + t2[i]);
  }
  char range[64];
  std::snprintf(range, sizeof range, "%.0f–%.0f ms", lo * 1e3, hi * 1e3);
  const std::string title =
      std::string("Adaptive MPC (robust profile), measured delay; round trip ") + range +
      " (trace tyrell_roundtrip024_1-333)";
  EXPECT_NE(output_.find(title), std::string::npos) << output_;
  // Enhanced text would subscript after each '_': the script escapes them.
  EXPECT_NE(test::read_text((o / "tracking.gp").string()).find("tyrell\\_roundtrip024\\_1-333"),
            std::string::npos);

  ASSERT_EQ(plot({run("expression"), "--out", out("title-expr").string()}), 0) << output_;
  EXPECT_NE(output_.find("ms (expression 0.05 + 0.02*sin(t))"), std::string::npos) << output_;
}

TEST_F(PlotCli, BoundedRunMarksTheWallAndFirstContact) {
  const fs::path o = out("paper");
  ASSERT_EQ(plot({run("paper"), "--out", o.string(), "--keep-script", "--format", "svg"}), 0)
      << output_;
  const std::string script = test::read_text((o / "tracking.gp").string());
  EXPECT_NE(script.find("set xrange [0:40]"), std::string::npos);
  EXPECT_EQ(script.find("logscale"), std::string::npos) << "errors are linear";
  // The wall in the positions panel, first contact where summary.json says, in every panel.
  const std::string positions = panel_of(script, "(a) position tracking");
  EXPECT_NE(positions.find("t 'wall, x = 0'"), std::string::npos) << positions;
  const double contact = summary("paper", "first_contact_s", "metrics");
  ASSERT_GT(contact, 20.0);
  char arrow[64];
  std::snprintf(arrow, sizeof arrow, "from first %.6g, graph 0", contact);
  EXPECT_NE(script.find(arrow), std::string::npos) << script.substr(0, 2000);
  EXPECT_NE(positions.find("first contact, " + seconds(contact)), std::string::npos);
  // Bounded: autoscaled, no divergence marked.
  EXPECT_NE(positions.find("set yrange [*:*]"), std::string::npos);
  EXPECT_EQ(script.find("diverged"), std::string::npos);
  // Legends outside the data: every key sits right of the panels' right edge.
  std::smatch m;
  ASSERT_TRUE(std::regex_search(script, m, std::regex("set rmargin at screen ([0-9.]+)")));
  const double right = std::stod(m[1].str());
  const std::regex key("set key at screen ([0-9.]+),");
  int keys = 0;
  for (auto it = std::sregex_iterator(script.begin(), script.end(), key);
       it != std::sregex_iterator(); ++it, ++keys) {
    EXPECT_GT(std::stod((*it)[1].str()), right);
  }
  EXPECT_EQ(keys, 4);
  // gnuplot drew the subscripts as such: x_m is an x and a smaller m, not "x_m".
  const std::string svg = test::read_text((o / "tracking.svg").string());
  EXPECT_EQ(svg.find("x_m"), std::string::npos);
  EXPECT_NE(svg.find("wall, x = 0"), std::string::npos);
  EXPECT_NE(svg.find("Adaptive MPC, round trip 0–200 ms (cosine)"), std::string::npos);
}

TEST_F(PlotCli, ErrorsAreSignedPositionAndForceApart) {
  const fs::path o = out("errors");
  ASSERT_EQ(plot({run("paper"), "--out", o.string(), "--keep-script"}), 0) << output_;
  const std::string script = test::read_text((o / "tracking.gp").string());
  const std::string pos = panel_of(script, "(c) position errors");
  const std::string force = panel_of(script, "(d) force error");
  EXPECT_NE(pos.find("u 1:8 "), std::string::npos) << pos;
  EXPECT_NE(pos.find("u 1:9 "), std::string::npos) << pos;
  EXPECT_EQ(pos.find("u 1:10 "), std::string::npos) << "force error apart from positions";
  EXPECT_NE(force.find("u 1:10 "), std::string::npos) << force;
  // Column 8 is x_m - alpha_p x_s in mm, with its sign (alpha_p = 1 in paper.yaml).
  const auto e = data_column(o / "plot-data-1.tsv", 8);
  const auto xm = test::csv_column(run("paper") + "/recording.csv", "x_m");
  const auto xs = test::csv_column(run("paper") + "/recording.csv", "x_s");
  ASSERT_EQ(e.size(), xm.size());
  int negative = 0, positive = 0;
  for (std::size_t i = 0; i < e.size(); ++i) {
    EXPECT_NEAR(e[i], (xm[i] - xs[i]) * 1e3, 1e-4 + 1e-5 * std::abs(e[i])) << "row " << i;
    negative += e[i] < 0;
    positive += e[i] > 0;
  }
  EXPECT_GT(negative, 1000);
  EXPECT_GT(positive, 1000);
}

TEST_F(PlotCli, DelayFigureShowsMeasuredMinusImposed) {
  const fs::path o = out("delay");
  ASSERT_EQ(plot({run("c100"), "--out", o.string(), "--keep-script"}), 0) << output_;
  const std::string script = test::read_text((o / "delay.gp").string());
  const std::string imposed = panel_of(script, "(a) round trip the relay imposed");
  EXPECT_NE(imposed.find("u 1:11 "), std::string::npos);
  EXPECT_EQ(imposed.find("u 1:12 "), std::string::npos) << "one line, not two overlapping";
  EXPECT_NE(script.find("u 1:12 "), std::string::npos);
  // Column 12 = d measured - d imposed [ms]; imposed = tau2(t) + tau1(t - tau2(t)).
  const std::string rec = run("c100") + "/recording.csv";
  const auto t = test::csv_column(rec, "t"), d = test::csv_column(rec, "d");
  const auto tau1 = test::csv_column(rec, "tau1"), tau2 = test::csv_column(rec, "tau2");
  const auto active = test::csv_column(rec, "active");
  const auto err = data_column(o / "plot-data-1.tsv", 12);
  ASSERT_EQ(err.size(), t.size());
  int checked = 0;
  for (std::size_t i = 1; i < t.size(); i += 97) {
    if (active[i] < 0.5) {
      EXPECT_TRUE(std::isnan(err[i])) << "row " << i << ": nothing measured yet";
      continue;
    }
    const double p = t[i] - tau2[i];
    std::size_t j = 0;
    while (j + 1 < t.size() && t[j + 1] <= p) ++j;
    const double w = j + 1 < t.size() ? (p - t[j]) / (t[j + 1] - t[j]) : 0.0;
    const double imposed_s = tau2[i] + tau1[j] + w * (tau1[j + 1] - tau1[j]);
    EXPECT_NEAR(err[i], (d[i] - imposed_s) * 1e3, 1e-3) << "row " << i;
    ++checked;
  }
  EXPECT_GT(checked, 20);
}

TEST_F(PlotCli, DivergedRunKeepsTheScenarioAxisClippedAndMarked) {
  const fs::path o = out("c200");
  ASSERT_EQ(plot({run("c200"), "--out", o.string(), "--keep-script", "--format", "svg"}), 0)
      << output_;
  const double at = summary("c200", "diverged_at_s");
  const double duration = summary("c200", "duration_s");
  ASSERT_LT(at, 5.0);
  ASSERT_EQ(duration, 40.0);
  const std::string script = test::read_text((o / "tracking.gp").string());
  EXPECT_NE(script.find("set xrange [0:40]"), std::string::npos);
  char arrow[64];
  std::snprintf(arrow, sizeof arrow, "from first %.6g, graph 0 to first %.6g", at, at);
  EXPECT_NE(script.find(arrow), std::string::npos);
  EXPECT_NE(script.find("# diverged"), std::string::npos);
  // The y axis covers what the run did before the blow-up, not the blow-up (|x| > 1 m).
  const std::string positions = panel_of(script, "(a) position tracking");
  const auto [lo, hi] = yrange_of(positions);
  ASSERT_FALSE(std::isnan(lo)) << positions;
  const std::string rec = run("c200") + "/recording.csv";
  const auto t = test::csv_column(rec, "t"), xm = test::csv_column(rec, "x_m"),
             xs = test::csv_column(rec, "x_s");
  double peak = 0.0, before = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    peak = std::max({peak, std::abs(xm[i]), std::abs(xs[i])});
    if (t[i] <= 0.9 * at) before = std::max({before, std::abs(xm[i]), std::abs(xs[i])});
  }
  EXPECT_GT(peak * 1e3, 900.0);
  EXPECT_LT(hi - lo, 0.5 * peak * 1e3) << "clipped well inside the blow-up";
  EXPECT_LE(lo, -before * 1e3);
  EXPECT_LE(lo, 0.0);
  EXPECT_GE(hi, 0.0) << "the wall stays in view";
  // The delay the relay imposed cannot blow up: its axis is not clipped.
  const std::string delay = test::read_text((o / "delay.gp").string());
  EXPECT_NE(delay.find("set xrange [0:40]"), std::string::npos);
  EXPECT_NE(panel_of(delay, "(a) round trip the relay imposed").find("set yrange [*:*]"),
            std::string::npos);
  EXPECT_NE(
      panel_of(delay, "(d) the delay model's error: m measured − m predicted").find("# clipped"),
      std::string::npos);
  // What gnuplot drew: the divergence said in words, the time axis to 40 s.
  const std::string svg = test::read_text((o / "tracking.svg").string());
  EXPECT_NE(svg.find("diverged at " + seconds(at)), std::string::npos);
  EXPECT_NE(svg.find(">40</tspan>"), std::string::npos) << "no tick at 40 s";
  EXPECT_EQ(svg.find(">45</tspan>"), std::string::npos);
}

TEST_F(PlotCli, OverlayOfFigs4To6NamesEachRun) {
  const fs::path o = out("figs4-6");
  ASSERT_EQ(plot({run("c20"), run("c100"), run("c200"), "--out", o.string(), "--keep-script",
                  "--format", "svg"}),
            0)
      << output_;
  const std::string script = test::read_text((o / "tracking.gp").string());
  // What they share is the figure's title; each legend entry is a run's own.
  EXPECT_NE(script.find("set multiplot title 'Round trip 0–200 ms (cosine)'"), std::string::npos);
  const std::string svg = test::read_text((o / "tracking.svg").string());
  for (const char* ms : {"20", "100", "200"}) {
    const std::string name = std::string("c") + ms;
    const std::string legend = std::string("Constant-delay controller [1], d₀ = ") + ms +
                               " ms, diverged at " + seconds(summary(name, "diverged_at_s"));
    EXPECT_NE(script.find("t '" + legend + "'"), std::string::npos) << legend;
    EXPECT_NE(svg.find(legend), std::string::npos) << legend;
  }
  for (int i = 1; i <= 3; ++i) {
    const std::string data = "plot-data-" + std::to_string(i) + ".tsv";
    EXPECT_TRUE(fs::exists(o / data));
    EXPECT_NE(script.find("'" + data + "' u 1:2 "), std::string::npos) << data;
  }
  EXPECT_NE(script.find("set xrange [0:40]"), std::string::npos);
  EXPECT_NE(script.find("every run diverged"), std::string::npos);
}

TEST_F(PlotCli, OverlayOfABoundedAndADivergedRunCoversBoth) {
  const fs::path o = out("paper-c100");
  ASSERT_EQ(plot({run("paper"), run("c100"), "--out", o.string(), "--keep-script"}), 0) << output_;
  const std::string script = test::read_text((o / "tracking.gp").string());
  EXPECT_NE(script.find("t 'Adaptive MPC'"), std::string::npos);
  EXPECT_NE(script.find("t 'Constant-delay controller [1], d₀ = 100 ms, diverged at"),
            std::string::npos);
  EXPECT_EQ(script.find("every run diverged"), std::string::npos) << "one run went on";
  // The force axis holds the bounded run's 4 N pushes although the other run diverged.
  const auto [lo, hi] = yrange_of(panel_of(script, "(b) force tracking"));
  EXPECT_GE(hi, 4.0);
  EXPECT_LT(hi, 200.0);
  EXPECT_LE(lo, -0.3);
  for (const char* f : {"tracking.png", "delay.png"}) EXPECT_TRUE(fs::exists(o / f)) << f;
}

TEST_F(PlotCli, ARunOfThreeAxesDrawsALinePerAxisOfEachQuantity) {
  const fs::path o = out("box3");
  ASSERT_EQ(plot({run("box3"), "--out", o.string(), "--keep-script", "--format", "svg"}), 0)
      << output_;
  for (const char* f : {"tracking.svg", "delay.svg"}) EXPECT_TRUE(fs::exists(o / f)) << f;
  const std::string script = test::read_text((o / "tracking.gp").string());
  // Axis 0 in the one-axis columns; axes 1 and 2 in blocks of 9 after column 15 (x_m, x_s,
  // x_t, f_h, f_e, f_h*, x_m - x_s, x_m - x_t, f_h - f_e).
  const auto column = [](int one_axis, int axis) {
    return axis == 0 ? one_axis : 16 + (axis - 1) * 9 + (one_axis - 2);
  };
  const std::vector<std::pair<std::string, std::vector<std::pair<int, std::string>>>> panels = {
      {"(a) position tracking", {{2, "x_m master"}, {3, "x_s slave"}}},
      {"(b) force tracking", {{5, "f_h hand"}, {6, "f_e environment"}, {7, "f@_h^* intent"}}},
      {"(c) position errors", {{8, "x_m − α_p x_s"}}},
      {"(d) force error", {{10, "f_h − α_f f_e"}}},
  };
  for (const auto& [heading, curves] : panels) {
    const std::string p = panel_of(script, heading);
    ASSERT_FALSE(p.empty()) << heading;
    for (const auto& [one_axis, label] : curves) {
      for (int axis = 0; axis < 3; ++axis) {
        // The curve of that column, up to the next curve: keyed with its axis.
        const std::string curve =
            "'plot-data-1.tsv' u 1:" + std::to_string(column(one_axis, axis)) + " ";
        const auto at = p.find(curve);
        ASSERT_NE(at, std::string::npos) << heading << ": " << curve << "\n" << p;
        const std::string drawn = p.substr(at, p.find("'plot-data", at + 1) - at);
        const std::string key = "t '" + label + ", axis " + std::to_string(axis) + "'";
        EXPECT_NE(drawn.find(key), std::string::npos) << heading << ": " << drawn;
      }
    }
  }
  // No delay-free tool (one axis'), no wall at x = 0 (the box's faces are the environment's).
  EXPECT_EQ(script.find("x_t"), std::string::npos);
  EXPECT_EQ(script.find("wall, x = 0"), std::string::npos);
  // The data: each axis' own columns of recording.csv (alpha_p = 1 in the scenario).
  const std::string rec = run("box3") + "/recording.csv";
  const fs::path data = o / "plot-data-1.tsv";
  const auto xs2 = data_column(data, column(3, 2));
  const auto e1 = data_column(data, column(8, 1));
  const auto rec_xs2 = test::csv_column(rec, "x_s.2");
  const auto xm1 = test::csv_column(rec, "x_m.1"), xs1 = test::csv_column(rec, "x_s.1");
  ASSERT_EQ(xs2.size(), rec_xs2.size());
  ASSERT_EQ(e1.size(), xm1.size());
  ASSERT_EQ(data_column(data, 33).size(), xm1.size()) << "33 columns: 15 and 9 per further axis";
  EXPECT_TRUE(data_column(data, 34).empty());
  double moved = 0.0;
  for (std::size_t i = 0; i < xs2.size(); ++i) {
    EXPECT_NEAR(xs2[i], rec_xs2[i] * 1e3, 1e-4 + 1e-5 * std::abs(xs2[i])) << "row " << i;
    EXPECT_NEAR(e1[i], (xm1[i] - xs1[i]) * 1e3, 1e-4 + 1e-5 * std::abs(e1[i])) << "row " << i;
    moved = std::max(moved, std::abs(rec_xs2[i] - rec_xs2[0]));
  }
  EXPECT_GT(moved, 1e-4) << "a column that moves, so another axis' would differ";
  // What gnuplot drew: the keys name the axes.
  const std::string svg = test::read_text((o / "tracking.svg").string());
  EXPECT_NE(svg.find("axis 2"), std::string::npos);
}

TEST_F(PlotCli, AnOverlayOfARunOfSeveralAxesIsRefused) {
  const fs::path o = out("box3-overlay");
  expect_refused({run("box3"), run("measured"), "--out", o.string()},
                 run("box3") + ": 3 axes: an overlay draws runs of one axis");
  EXPECT_FALSE(fs::exists(o));
}

TEST_F(PlotCli, EachFormatWritesItsKindOfFile) {
  const std::vector<std::pair<std::string, std::string>> magic = {
      {"png", "\x89PNG"}, {"pdf", "%PDF"}, {"svg", "<?xml"}};
  for (const auto& [format, head] : magic) {
    const fs::path o = out("format-" + format);
    ASSERT_EQ(plot({run("measured"), "--out", o.string(), "--format", format, "--quiet"}), 0)
        << output_;
    for (const std::string& f : {"tracking." + format, "delay." + format}) {
      EXPECT_EQ(test::read_text((o / f).string()).substr(0, head.size()), head) << f;
      EXPECT_NE(output_.find((o / f).string() + "\n"), std::string::npos) << output_;
    }
    // Nothing else left behind: the scripts and data files are gone without --keep-script.
    EXPECT_EQ(std::distance(fs::directory_iterator(o), fs::directory_iterator()), 2) << format;
  }
  EXPECT_NE(test::read_text((out("format-svg") / "tracking.svg").string()).find("<svg"),
            std::string::npos);
}

TEST_F(PlotCli, SizeSetsTheCanvas) {
  const fs::path o = out("size");
  ASSERT_EQ(plot({run("measured"), "--out", o.string(), "--size", "1280x720"}), 0) << output_;
  // PNG: width and height are big-endian at bytes 16 and 20 of the IHDR chunk.
  const std::string png = test::read_text((o / "tracking.png").string());
  ASSERT_GT(png.size(), 24u);
  const auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(png[at]) << 24) |
           (static_cast<unsigned char>(png[at + 1]) << 16) |
           (static_cast<unsigned char>(png[at + 2]) << 8) | static_cast<unsigned char>(png[at + 3]);
  };
  EXPECT_EQ(be32(16), 1280);
  EXPECT_EQ(be32(20), 720);
  ASSERT_EQ(plot({run("measured"), "--out", o.string(), "--size", "800x600", "--format", "svg"}), 0)
      << output_;
  const std::string svg = test::read_text((o / "delay.svg").string());
  EXPECT_NE(svg.find("width=\"800\" height=\"600\""), std::string::npos) << svg.substr(0, 400);
}

TEST_F(PlotCli, BadOptionsAreRefusedBeforeAnythingIsWritten) {
  const fs::path o = out("refused");
  expect_refused({run("measured"), "--out", o.string(), "--format", "gif"},
                 "--format gif: unknown format (png, pdf or svg)");
  for (const char* bad : {"1000", "1000x", "x800", "1000*800", "-1000x800", "1000x800px"}) {
    expect_refused({run("measured"), "--out", o.string(), "--size", bad},
                   std::string("--size ") + bad + ": expected WIDTHxHEIGHT in pixels");
  }
  for (const char* small : {"100x100", "599x800", "1000x499", "20000x1000"}) {
    expect_refused({run("measured"), "--out", o.string(), "--size", small},
                   std::string("--size ") + small + ": the width must be 600-10000 px");
  }
  expect_refused({run("c20"), run("c100")}, "2 run folders: give --out DIR");
  EXPECT_FALSE(fs::exists(o));
  EXPECT_FALSE(fs::exists(fs::path(run("c20")) / "figures"));
}

TEST_F(PlotCli, MissingOrDamagedRunFoldersAreNamed) {
  const fs::path o = out("damaged");
  expect_refused({(*dir_ / "nope").string(), "--out", o.string()},
                 (*dir_ / "nope").string() + ": no such run folder");
  // A damaged folder among good ones refuses the whole overlay.
  const auto damaged = [&](const std::string& name) {
    fs::path p = *dir_ / "damaged" / name;
    fs::remove_all(p);
    fs::create_directories(p.parent_path());
    fs::copy(run("measured"), p, fs::copy_options::recursive);
    return p;
  };
  fs::path p = damaged("no-deployment");
  fs::remove(p / "deployment.resolved.yaml");
  expect_refused({run("measured"), p.string(), "--out", o.string()},
                 (p / "deployment.resolved.yaml").string() + ": missing");

  p = damaged("cut-row");
  std::string text = test::read_text((p / "recording.csv").string());
  std::size_t at = 0;
  for (int i = 0; i < 501; ++i) at = text.find('\n', at) + 1;
  std::ofstream(p / "recording.csv", std::ios::trunc) << text.substr(0, at + 15);
  expect_refused({p.string(), "--out", o.string()},
                 (p / "recording.csv").string() + ":502: truncated row");
  std::ofstream(p / "recording.csv", std::ios::trunc) << text.substr(0, at - 1);
  expect_refused({p.string(), "--out", o.string()},
                 (p / "recording.csv").string() + ": truncated (the last row has no end of line)");

  p = damaged("no-column");
  text = test::read_text((p / "recording.csv").string());
  text.replace(text.find(",f_e,"), 5, ",f_q,");
  std::ofstream(p / "recording.csv", std::ios::trunc) << text;
  expect_refused({p.string(), "--out", o.string()},
                 (p / "recording.csv").string() + ":1: no column 'f_e'");

  p = damaged("cut-summary");
  text = test::read_text((p / "summary.json").string());
  std::ofstream(p / "summary.json", std::ios::trunc) << text.substr(0, text.size() / 2);
  expect_refused({p.string(), "--out", o.string()},
                 (p / "summary.json").string() + ": not valid JSON");
  EXPECT_FALSE(fs::exists(o));
}

TEST_F(PlotCli, ColumnsAreReadByNameNotPosition) {
  // The same recording with its columns in another order (and one more) plots the same.
  const fs::path p = *dir_ / "reordered";
  fs::remove_all(p);
  fs::copy(run("measured"), p, fs::copy_options::recursive);
  std::ifstream in(p / "recording.csv");
  std::ostringstream moved;
  std::string line;
  for (bool header = true; std::getline(in, line); header = false) {
    const auto comma = line.find(',');  // t first: move it last, then add a column
    moved << line.substr(comma + 1) << ',' << line.substr(0, comma)
          << (header ? ",extra\n" : ",0\n");
  }
  in.close();
  std::ofstream(p / "recording.csv", std::ios::trunc) << moved.str();
  ASSERT_EQ(plot({p.string(), "--out", out("reordered").string(), "--keep-script"}), 0) << output_;
  ASSERT_EQ(plot({run("measured"), "--out", out("ordered").string(), "--keep-script"}), 0)
      << output_;
  EXPECT_EQ(test::read_text((out("reordered") / "plot-data-1.tsv").string()),
            test::read_text((out("ordered") / "plot-data-1.tsv").string()));
}

TEST_F(PlotCli, AnOlderSummaryWithoutDelayModelIsTitledFromTheDeployment) {
  const fs::path p = *dir_ / "older";
  fs::remove_all(p);
  fs::copy(run("c100"), p, fs::copy_options::recursive);
  std::string text = test::read_text((p / "summary.json").string());
  const auto at = text.find("  \"delay_model\"");
  ASSERT_NE(at, std::string::npos);
  text.erase(at, text.find('\n', at) + 1 - at);
  std::ofstream(p / "summary.json", std::ios::trunc) << text;
  ASSERT_EQ(plot({p.string(), "--out", out("older").string()}), 0) << output_;
  EXPECT_NE(output_.find(": Constant-delay controller [1], d₀ = 100 ms;"), std::string::npos)
      << output_;
}

TEST_F(PlotCli, ATraceRunPlotsFromItsFolderAlone) {
  // The relay's trace file is not needed to plot: the folder moved elsewhere still plots.
  const fs::path moved = *dir_ / "elsewhere" / "trace";
  fs::create_directories(moved.parent_path());
  fs::copy(run("trace"), moved, fs::copy_options::recursive);
  ASSERT_EQ(plot({moved.string(), "--quiet"}), 0) << output_;
  EXPECT_TRUE(fs::exists(moved / "figures" / "tracking.png"));
  EXPECT_TRUE(fs::exists(moved / "figures" / "delay.png"));
}

TEST_F(PlotCli, WithoutGnuplotItSaysWhatToInstall) {
  const std::string folder = run("measured");  // simulated before PATH loses gnuplot
  const char* path = std::getenv("PATH");
  const std::string saved = path ? path : "";
  setenv("PATH", (*dir_ / "empty-path").c_str(), 1);
  const int rc = plot({folder, "--out", out("no-gnuplot").string()});
  setenv("PATH", saved.c_str(), 1);
  EXPECT_EQ(rc, 1) << output_;
  EXPECT_NE(output_.find("cannot run gnuplot"), std::string::npos) << output_;
  EXPECT_NE(output_.find("apt-get install gnuplot-nox"), std::string::npos) << output_;
}

}  // namespace
}  // namespace tether
