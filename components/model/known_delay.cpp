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
  double x = s + tau1_->value(s) + tau2_->value(s);
  for (int i = 0; i < 30; ++i) {
    const double f = m(x) - s;
    if (std::abs(f) < 1e-14) break;
    const double df = mdot(x);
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
  // Widen hi until g(hi) >= 0 (tau may grow after s).
  for (int i = 0; i < 60 && hi - tau.value(hi) - s < 0.0; ++i) hi = s + tau.value(hi) + 1e-3;
  for (int i = 0; i < 50; ++i) {
    const double g = a - tau.value(a) - s;
    if (std::abs(g) < 1e-13) return a;
    if (g < 0.0)
      lo = a;
    else
      hi = a;
    const double dg = 1.0 - tau.rate(a);
    double next = dg > 1e-6 ? a - g / dg : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    a = next;
  }
  return a;
}

}  // namespace tether::model
