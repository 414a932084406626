#include "model/known_delay.h"

#include <cmath>
#include <utility>

namespace tether::model {

KnownDelay::KnownDelay(std::shared_ptr<const DelayProfile> tau1,
                       std::shared_ptr<const DelayProfile> tau2)
    : tau1_(std::move(tau1)), tau2_(std::move(tau2)) {}

double KnownDelay::mdot(double t) const {
  return (1.0 - tau1_->rate(p(t))) * (1.0 - tau2_->rate(t));
}

double KnownDelay::q(double s) const {
  // m(x) and m'(x) as m() and mdot() compute them, each profile evaluated once per iterate.
  double x = s + tau1_->value(s) + tau2_->value(s);
  for (int i = 0; i < 30; ++i) {
    double tau2 = 0.0, rate2 = 0.0, tau1 = 0.0, rate1 = 0.0;
    tau2_->value_rate(x, tau2, rate2);
    const double px = x - tau2;
    tau1_->value_rate(px, tau1, rate1);
    const double f = (px - tau1) - s;
    if (std::abs(f) < 1e-14) break;
    const double df = (1.0 - rate1) * (1.0 - rate2);
    if (!(df > 0.0)) break;  // validation rules this out (d' < 1); never divide by it
    x -= f / df;
  }
  return x;
}

double KnownDelay::arrival(const DelayProfile& tau, double s) {
  // g(a) = a - tau(a) - s is increasing while tau' < 1. Newton from a = s + tau(s), kept
  // inside a bracket so that a trace with tau' >= 1 in places still gives a root.
  double lo = s;
  double a = s + tau.value(s);
  double hi = a;
  double tau_a = 0.0, rate_a = 0.0;
  tau.value_rate(a, tau_a, rate_a);
  // Widen hi until g(hi) >= 0 (tau may grow after s).
  double tau_hi = tau_a;
  for (int i = 0; i < 60 && hi - tau_hi - s < 0.0; ++i) {
    hi = s + tau_hi + 1e-3;
    tau_hi = tau.value(hi);
  }
  for (int i = 0; i < 50; ++i) {
    if (i > 0) tau.value_rate(a, tau_a, rate_a);
    const double g = a - tau_a - s;
    if (std::abs(g) < 1e-13) return a;
    if (g < 0.0)
      lo = a;
    else
      hi = a;
    const double dg = 1.0 - rate_a;
    double next = dg > 1e-6 ? a - g / dg : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    a = next;
  }
  return a;
}

}  // namespace tether::model
