#include "model/adaptive_controller.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "model/matrix_exp.h"
#include "model/projection.h"

namespace tether::model {
namespace {

// Tolerance of the grid index: m_k computed from stamps lands on grid points up to rounding,
// and the reference floors with the same 1e-9. Quoted titles in this file are sections of
// docs/design/controller-math.md; this one is "Grid indices".
constexpr double kGridTolerance = 1e-9;

// φ1(h) = (e^{υh} - 1)/υ and φ2(h) = (e^{υh} - 1 - υh)/υ², component by component, with a
// series where the closed form would cancel. Υ is usually a multiple of the identity (Table
// I: -50 I), so a component equal to the previous one copies it instead of calling exp and
// expm1 again: the same arguments give the same values.
void phi(const Vec6& upsilon, double h, Vec6& decay, Vec6& phi1, Vec6& phi2) {
  for (int i = 0; i < 6; ++i) {
    const double u = upsilon(i);
    if (i > 0 && u == upsilon(i - 1)) {
      decay(i) = decay(i - 1);
      phi1(i) = phi1(i - 1);
      phi2(i) = phi2(i - 1);
      continue;
    }
    const double x = u * h;
    decay(i) = std::exp(x);
    if (std::abs(x) < 1e-3) {
      phi1(i) = h * (1.0 + x / 2.0 + x * x / 6.0 + x * x * x / 24.0);
      phi2(i) = h * h * (0.5 + x / 6.0 + x * x / 24.0 + x * x * x / 120.0);
    } else {
      const double em1 = std::expm1(x);
      phi1(i) = em1 / u;
      phi2(i) = (em1 - x) / (u * u);
    }
  }
}

}  // namespace

AdaptivePredictiveController::AdaptivePredictiveController(const ControllerCoreConfig& config)
    : cfg_(config), model_(config.known) {
  // Live range of pieces: floor(m_{k-1}/Ts) .. k+1, plus margin ("The ring of pieces").
  const auto n = static_cast<std::size_t>(std::ceil(cfg_.max_round_trip_s / cfg_.period_s)) + 4;
  ring_.resize(n);
  if (cfg_.predictor == PredictorKind::kTwoStack) {
    window_ = std::make_unique<TwoStackWindowProduct>(n);
  } else {
    window_ = std::make_unique<DirectWindowProduct>(n);
  }
  const DelaySchedule& sc = cfg_.gains.schedule;
  release_gain_ = sc.enabled ? -std::expm1(-cfg_.period_s / sc.release_s) : 0.0;
  rate_gain_ = sc.enabled ? -std::expm1(-cfg_.period_s / sc.rate_filter_s) : 0.0;
}

long AdaptivePredictiveController::grid_index(double s) const {
  return static_cast<long>(std::floor(s / cfg_.period_s + kGridTolerance));
}

double AdaptivePredictiveController::piece_start(long j) const {
  if (cfg_.known_delay && j >= 0) return cfg_.known_delay->q(t(j));
  return t(j);
}

void AdaptivePredictiveController::start(long k0, const Theta* theta) {
  theta_ = theta ? *theta : cfg_.gains.theta_init;
  Piece init;
  model_.build(theta_, init.A, init.B, init.b);
  init.u = cfg_.u_init;
  init.c = init.B * init.u + init.b;
  const Mat7 F = piece_transition(init.A, init.c, cfg_.period_s);
  window_->clear();
  const long first = k0 - static_cast<long>(ring_.size()) + 3;
  for (long j = first; j < k0; ++j) {
    Piece& p = piece(j);
    p = init;
    p.Q = piece_start(j);
    window_->push(j, F);
  }
  piece(k0).Q = piece_start(k0);
  started_ = true;
  lambda_ = cfg_.gains.lambda;
  omega_ = cfg_.gains.omega;
  dbar_ = 0.0;
  d_prev_ = -1.0;  // no previous round trip yet
  rate_f_ = 0.0;
  rbar_ = 0.0;
  clock_scale_ = 1.0;
  k_first_ = k0;
  k_prev_ = k0 - 1;
  horizon_clamps_ = 0;
  held_count_ = 0;
  out_ = ControllerStep{};
  out_.u = cfg_.u_init;
}

void AdaptivePredictiveController::integrate_interval(double a, double b, long j, long k,
                                                      const Vec6& V) {
  if (!(b - a > 0.0)) return;  // keeps slot k untouched at zero delay ("Observer sub-intervals")
  // On the sample clock the same sub-interval spans Δp/Ts as much model time, and the
  // first-order hold on X ramps over it correspondingly slower. A stalled sample (scale 0)
  // leaves X̄ and w where they are: the plant they model did not advance either.
  const double scale = clock_scale_;
  if (!(scale > 0.0)) return;
  const double h = (b - a) * scale;
  const Vec6 Vs = V / scale;
  const Piece& pj = piece(j);
  const Piece& cur = piece(k - 1);  // θ̂_{k-1}, for w ("Which estimate where")
  Vec6 decay, phi1, phi2;
  phi(cfg_.gains.upsilon, h, decay, phi1, phi2);
  const Vec6 xa = x_prev_ + (a - t(k - 1)) * V;
  // Observer ("One step", 2): X̄' = Υ X̄ + (Â_j - Υ) X(σ) + c_j with first-order-hold X.
  Mat6 G = pj.A;
  G.diagonal() -= cfg_.gains.upsilon;
  const Vec6 gx = G * xa + pj.c;
  const Vec6 gv = G * Vs;
  xbar_ = decay.cwiseProduct(xbar_) + phi1.cwiseProduct(gx) + phi2.cwiseProduct(gv);
  // w (39): w' = Υ w - [(Â_{k-1} - Â_j) X + (B̂_{k-1} - B̂_j) u_j + b̂_{k-1} - b̂_j].
  const Mat6 Gw = pj.A - cur.A;
  const Vec6 cw = pj.c - (cur.B * pj.u + cur.b);
  const Vec6 wx = Gw * xa + cw;
  const Vec6 wv = Gw * Vs;
  w_ = decay.cwiseProduct(w_) + phi1.cwiseProduct(wx) + phi2.cwiseProduct(wv);
}

void AdaptivePredictiveController::observe(long k, const Vec6& X, double m_k) {
  const double Ts = cfg_.period_s;
  const Vec6 V = (X - x_prev_) / Ts;
  const double t0 = t(k - 1);
  const double t1 = t(k);
  const long ja = grid_index(m_prev_);
  // Pieces newer than k-1 do not exist yet; m_k <= t_k keeps j below k up to rounding.
  auto clamp_piece = [k](long j) { return std::min(j, k - 1); };
  if (!(m_k > m_prev_)) {
    integrate_interval(t0, t1, clamp_piece(ja), k, V);
    return;
  }
  const long jb = grid_index(m_k);
  double a = t0;
  for (long j = ja + 1; j <= jb; ++j) {
    double s = t0 + Ts * (t(j) - m_prev_) / (m_k - m_prev_);
    s = std::clamp(s, a, t1);
    integrate_interval(a, s, clamp_piece(j - 1), k, V);
    a = s;
  }
  integrate_interval(a, t1, clamp_piece(jb), k, V);
}

void AdaptivePredictiveController::predict(long k, long j0, long jm, double m_k, const Vec6& e) {
  Mat6 L = piece(jm).A;
  L.diagonal() -= cfg_.gains.upsilon;
  Mat72 Z = Mat72::Zero();
  Z.col(0).head<6>() = xbar_;
  Z(6, 0) = 1.0;
  Z.col(1).head<6>() = L * e;
  window_->drop_before(j0 + 1);
  if (j0 < k) {
    // The partial first piece: what is left of command j0 beyond t_k ("One step", 5).
    double delta = cfg_.known_delay ? piece(j0 + 1).Q - t(k) : t(j0 + 1) - m_k;
    delta = std::max(delta, 0.0);
    const Piece& p0 = piece(j0);
    if (delta > 0.0) {
      const Mat7 Fp = piece_transition(p0.A, p0.c, delta);
      const Mat72 z = Fp * Z;
      Z = z;
    }
    window_->apply(Z);
  }
  out_.xhat = Z.col(0).head<6>();
  out_.psi = Z.col(1).head<6>();
}

void AdaptivePredictiveController::control(long k) {
  Piece& pk = piece(k);
  const Vec6& xh = out_.xhat;
  const Vec6& psi = out_.psi;
  const double lam = lambda_;
  out_.lambda = lam;
  out_.omega = omega_;
  out_.y << xh(3) + lam * xh(2), xh(5) + lam * xh(4);
  const double inv_qdot = 1.0 / out_.qdot;
  Vec2 v;
  for (int i = 0; i < 2; ++i) {
    const int row = i == 0 ? 3 : 5;
    const double psi_term = psi(row) + lam * psi(row - 1);
    v(i) = inv_qdot * omega_(i) * out_.y(i) - pk.A.row(row).dot(xh) - lam * xh(row) - pk.b(row) -
           inv_qdot * psi_term;
  }
  const Mat2 BR = TeleopModel::controlled_rows(pk.B);
  const double det = TeleopModel::det2(BR);
  if (std::abs(det) > cfg_.det_epsilon && std::isfinite(det)) {
    Mat2 inv;
    inv << BR(1, 1), -BR(0, 1), -BR(1, 0), BR(0, 0);
    out_.u = inv * v / det;
    out_.held = false;
  } else {
    // Keep the previous command and store it with its c_k so the window stays consistent.
    out_.u = piece(k - 1).u;
    out_.held = true;
    ++held_count_;
  }
  pk.u = out_.u;
  pk.c = pk.B * pk.u + pk.b;
}

void AdaptivePredictiveController::schedule(long k, double m_k) {
  const DelaySchedule& sc = cfg_.gains.schedule;
  if (!sc.enabled) return;
  // Envelope: a rise is taken at once (the safe direction), a fall is forgotten slowly.
  const double d = t(k) - m_k;
  dbar_ = d >= dbar_ ? d : dbar_ + release_gain_ * (d - dbar_);
  const double rate = d_prev_ >= 0.0 ? std::min(std::abs(d - d_prev_) / cfg_.period_s, 1.0) : 0.0;
  d_prev_ = d;
  rate_f_ += rate_gain_ * (rate - rate_f_);
  rbar_ = rate_f_ >= rbar_ ? rate_f_ : rbar_ + release_gain_ * (rate_f_ - rbar_);
  const double d_eff = dbar_ * (1.0 + sc.rate_weight * rbar_);
  out_.d_eff = d_eff;
  const double hi = cfg_.gains.lambda;
  const double target =
      d_eff > 0.0 ? std::clamp(sc.lambda_delay_product / d_eff, sc.lambda_min, hi) : hi;
  // A start (the run's first step, or a restart after safe mode or a process restart) takes
  // the target at once: the rate limit bounds the λ' X3 term of an output already running,
  // and there is none yet. Walking down from λ_max instead left a restart at a long round
  // trip with λ d far above c for the first few hundred milliseconds, the loop excited and
  // identification fed by the oscillation (the one-hour soak's restarts at d = 0.2 s).
  const double dmax = sc.lambda_rate * cfg_.period_s;
  lambda_ = k == k_first_ ? target : lambda_ + std::clamp(target - lambda_, -dmax, dmax);
  if (sc.scale_omega) {
    omega_ = cfg_.gains.omega * std::max(lambda_ / hi, sc.omega_min_ratio);
  }
}

const ControllerStep& AdaptivePredictiveController::step(long k, const Vec6& X, double m_k,
                                                         double sample_advance_s, bool identify) {
  if (!started_ || k != k_prev_ + 1) std::abort();  // the host owns the tick; never skip one
  const ControllerGains& g = cfg_.gains;
  clock_scale_ = 1.0;
  if (g.sample_clock && sample_advance_s >= 0.0) {
    clock_scale_ = std::isfinite(sample_advance_s) ? sample_advance_s / cfg_.period_s : 0.0;
  }
  // The ring only covers max_round_trip_s: an older m would read pieces already overwritten.
  if (m_k < t(k) - cfg_.max_round_trip_s) {
    m_k = t(k) - cfg_.max_round_trip_s;
    ++horizon_clamps_;
  }
  const long j0 = grid_index(m_k);
  const long jm = std::min(j0, k - 1);

  if (k == k_first_) {
    xbar_ = X;
    w_.setZero();
  } else {
    observe(k, X, m_k);
  }
  if (!identify) {
    // The history's commands did not drive the plant: the observer follows the measurement,
    // so identification resumes from e = 0 instead of the error the wrong forcing built up.
    xbar_ = X;
    w_.setZero();
  }
  const Vec6 e = X - xbar_;
  const Vec6 r = e + w_;

  // Projected adaptation ("Adaptation law"): clipping the Euler step is the directional
  // projection.
  if (identify) {
    const Mat67 Y = model_.regressor(X, piece(jm).u);
    const Theta step = g.gamma.cwiseProduct(Y.transpose() * g.p.cwiseProduct(r));
    theta_ = project_step(theta_, cfg_.period_s * clock_scale_ * step, g.theta_min, g.theta_max);
  }
  Piece& pk = piece(k);
  model_.build(theta_, pk.A, pk.B, pk.b);

  out_.k = k;
  out_.m = m_k;
  out_.X = X;
  out_.xbar = xbar_;
  out_.r = r;
  out_.theta = theta_;
  out_.j0 = j0;
  predict(k, j0, jm, m_k, e);

  if (cfg_.known_delay) {
    out_.q_end = pk.Q;
    out_.qdot = 1.0 / cfg_.known_delay->mdot(pk.Q);
  } else {
    out_.q_end = t(k) + (t(k) - m_k);
    out_.qdot = 1.0;
  }
  schedule(k, m_k);
  control(k);

  // Piece k: its σ-frame length is fixed now ("Hold assumptions").
  Piece& next = piece(k + 1);
  next.Q = piece_start(k + 1);
  const double length = cfg_.known_delay ? next.Q - pk.Q : cfg_.period_s;
  window_->push(k, piece_transition(pk.A, pk.c, length));

  x_prev_ = X;
  m_prev_ = m_k;
  k_prev_ = k;
  return out_;
}

}  // namespace tether::model

namespace tether::model {

double AdaptivePredictiveController::theta_bound_excess() const {
  const Theta below = (cfg_.gains.theta_min - theta_).cwiseMax(0.0);
  const Theta above = (theta_ - cfg_.gains.theta_max).cwiseMax(0.0);
  return std::max(below.maxCoeff(), above.maxCoeff());
}

}  // namespace tether::model
