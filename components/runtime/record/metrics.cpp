#include "runtime/record/metrics.h"

#include "framework/signal.h"

namespace tether::runtime {

MetricsAccumulator::MetricsAccumulator(const RecordingLayout& layout, const Deployment& d)
    : d_(d),
      t_(layout.index("t")),
      xm_(layout.index("x_m")),
      xs_(layout.index("x_s")),
      xt_(layout.index("x_t")),
      fh_(layout.index("f_h")),
      fe_(layout.index("f_e")),
      active_(layout.index("active")),
      dme_(layout.index("delay_model_error")) {
  if (d.axes == 1) return;
  for (std::size_t i = 0; i < d.axes; ++i) {
    const auto col = [&](const char* name) { return layout.index(fw::axis_name(name, i, d.axes)); };
    const AxisColumns c{col("x_m"), col("x_s"), col("f_h"), col("f_e")};
    if (c.xm == kNone || c.xs == kNone || c.fh == kNone || c.fe == kNone) {
      axis_columns_.clear();  // a graph that does not record every axis: no per-axis metrics
      return;
    }
    axis_columns_.push_back(c);
  }
  m_.axes.resize(d.axes);
}

void MetricsAccumulator::add_steady(RmsMax& steady, double t, double e) const {
  for (const auto& w : d_.steady_windows) {
    if (t >= w.first && t <= w.second) {
      steady.add(e);
      return;
    }
  }
}

void MetricsAccumulator::add(const double* r) {
  const double t = r[t_];
  const bool counted = t >= d_.metrics_from_s - 1e-12;
  const bool contact =
      axis_columns_.empty() ? add_one_axis(r, t, counted) : add_axes(r, t, counted);
  if (counted && dme_ != kNone && active_ != kNone && r[active_] != 0.0) {
    m_.delay_model_error.add(r[dme_]);
  }
  if (contact && m_.first_contact_s < 0.0) m_.first_contact_s = t;
}

bool MetricsAccumulator::add_one_axis(const double* r, double t, bool counted) {
  const RecordingSpec& rs = d_.recording;
  const bool contact = fe_ != kNone && r[fe_] > 0.0;
  if (!counted) return contact;
  if (xm_ != kNone && xs_ != kNone) m_.xm_minus_xs.add(r[xm_] - rs.alpha_p * r[xs_]);
  if (xm_ != kNone && xt_ != kNone) m_.xm_minus_xt.add(r[xm_] - r[xt_]);
  if (contact && fh_ != kNone) {
    const double e = r[fh_] - rs.alpha_f * r[fe_];
    m_.fh_minus_fe.add(e);
    add_steady(m_.fh_minus_fe_steady, t, e);
  }
  if (contact) m_.contact_force.add(r[fe_]);
  return contact;
}

// Each axis on its own (its force error while a wall pushes along it), and the vectors' norms:
// ‖x_m - α x_s‖, and in contact (f_e ≠ 0: some wall pushes) ‖f_h - α f_e‖ and ‖f_e‖.
bool MetricsAccumulator::add_axes(const double* r, double t, bool counted) {
  const RecordingSpec& rs = d_.recording;
  double fe_sq = 0.0;
  for (const AxisColumns& c : axis_columns_) fe_sq += r[c.fe] * r[c.fe];
  const bool contact = fe_sq > 0.0;
  if (!counted) return contact;
  double x_sq = 0.0, f_sq = 0.0;
  for (std::size_t i = 0; i < axis_columns_.size(); ++i) {
    const AxisColumns& c = axis_columns_[i];
    AxisMetrics& a = m_.axes[i];
    const double ex = r[c.xm] - rs.alpha_p * r[c.xs];
    a.xm_minus_xs.add(ex);
    x_sq += ex * ex;
    if (!contact) continue;
    const double ef = r[c.fh] - rs.alpha_f * r[c.fe];
    f_sq += ef * ef;
    // An axis is in contact while a wall pushes along it: a box's other faces do not.
    if (r[c.fe] == 0.0) continue;
    a.fh_minus_fe.add(ef);
    add_steady(a.fh_minus_fe_steady, t, ef);
  }
  m_.xm_minus_xs.add(std::sqrt(x_sq));
  if (contact) {
    const double ef_norm = std::sqrt(f_sq);
    m_.fh_minus_fe.add(ef_norm);
    add_steady(m_.fh_minus_fe_steady, t, ef_norm);
    m_.contact_force.add(std::sqrt(fe_sq));
  }
  return contact;
}

}  // namespace tether::runtime
