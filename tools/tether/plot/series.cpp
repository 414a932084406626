#include "plot/series.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "framework/signal.h"
#include "runtime/monitor/replay_loader.h"

namespace tether::plot {

void Extent::add(double v) {
  if (!std::isfinite(v)) return;
  lo = std::min(lo, v);
  hi = std::max(hi, v);
}

void Extent::add(const Extent& e) {
  if (e.empty()) return;
  add(e.lo);
  add(e.hi);
}

int data_column(Series s, std::size_t axis) {
  if (axis == 0 || s < kXm || s > kForceError) return s;
  return kSeriesEnd + static_cast<int>(axis - 1) * kAxisSeries + (s - kXm);
}

int data_columns(std::size_t axes) {
  return kSeriesEnd - 1 + static_cast<int>(axes - 1) * kAxisSeries;
}

namespace {

// One row of the data file, by data column (index 0 unused).
using Row = std::vector<double>;

// One axis' columns of the recording; no x_t on more axes than one (the recording has none).
struct AxisInputs {
  const std::vector<double>*xm, *xs, *xt, *fh, *fe, *fh_star;
};

// The recording's columns, looked up by name once.
struct Inputs {
  Inputs(const Columns& c, std::size_t axes)
      : t(c["t"]),
        d(c["d"]),
        dq_dt(c["dq_dt"]),
        margin(c["delay_margin"]),
        model_error(c["delay_model_error"]),
        tau1(c["tau1"]),
        tau2(c["tau2"]),
        active(c["active"]) {
    for (std::size_t i = 0; i < axes; ++i) {
      const auto at = [&](const char* name) { return &c[fw::axis_name(name, i, axes)]; };
      axis.push_back({at("x_m"), at("x_s"), axes == 1 ? at("x_t") : nullptr, at("f_h"), at("f_e"),
                      at("fh_star")});
    }
  }
  const std::vector<double>&t, &d, &dq_dt, &margin, &model_error, &tau1, &tau2, &active;
  std::vector<AxisInputs> axis;
};

void row_at(const Inputs& in, const RunFacts& f, std::size_t i, Row& r) {
  const double nan = std::nan("");
  const bool active = in.active[i] > 0.5;  // before the first round trip: nothing measured
  const double imposed =
      monitor::imposed_round_trip(in.t.data(), in.tau1.data(), in.tau2.data(), in.t.size(), i);
  r[kTime] = in.t[i];
  for (std::size_t a = 0; a < in.axis.size(); ++a) {
    const AxisInputs& x = in.axis[a];
    const auto at = [&r, a](Series s) -> double& {
      return r[static_cast<std::size_t>(data_column(s, a))];
    };
    const double xm = (*x.xm)[i], xs = (*x.xs)[i], xt = x.xt ? (*x.xt)[i] : nan;
    const double fh = (*x.fh)[i], fe = (*x.fe)[i];
    at(kXm) = xm * 1e3;
    at(kXs) = xs * 1e3;
    at(kXt) = xt * 1e3;
    at(kFh) = fh;
    at(kFe) = fe;
    at(kFhStar) = (*x.fh_star)[i];
    at(kPosError) = (xm - f.alpha_p * xs) * 1e3;
    at(kToolError) = (xm - xt) * 1e3;
    at(kForceError) = fh - f.alpha_f * fe;
  }
  r[kImposed] = imposed * 1e3;
  r[kDelayError] = active ? (in.d[i] - imposed) * 1e3 : nan;
  r[kDqDt] = active ? in.dq_dt[i] : nan;
  r[kMargin] = active ? in.margin[i] : nan;
  r[kModelError] = active ? in.model_error[i] * 1e3 : nan;
}

}  // namespace

Extents write_series(const Run& run, const std::string& path) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "w"), std::fclose);
  if (!f) throw std::runtime_error(path + ": cannot create");
  const double until = run.facts.diverged_at_s ? kUnclippedFraction * *run.facts.diverged_at_s
                                               : std::numeric_limits<double>::infinity();
  const int columns = data_columns(run.facts.axes);
  Extents ext(static_cast<std::size_t>(columns) + 1);
  const Inputs in(run.rec, run.facts.axes);
  Row r(ext.size());
  for (std::size_t i = 0; i < run.rec.rows(); ++i) {
    row_at(in, run.facts, i, r);
    for (int k = kTime; k <= columns; ++k) {
      // gnuplot reads NaN as a gap; inf would be drawn off the axis, so it is a gap too.
      std::fprintf(f.get(), k == kTime ? "%.6f" : " %.6g",
                   std::isfinite(r[k]) ? r[k] : std::nan(""));
      if (r[kTime] <= until) ext[static_cast<std::size_t>(k)].add(r[k]);
    }
    std::fputc('\n', f.get());
  }
  if (std::ferror(f.get()) != 0 || std::fclose(f.release()) != 0) {
    throw std::runtime_error(path + ": write failed");
  }
  return ext;
}

}  // namespace tether::plot
