#include "framework/safety.h"

#include <cstdio>

namespace tether::fw {

namespace {

// The age is a sum of periods: 30 of 1 ms add up to a little over 0.03. Far below a period.
constexpr double kRounding_s = 1e-9;

std::string ms(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", s * 1e3);
  return b;
}

// Written once at configuration time: the loop only points at it.
std::string stale_reason(const std::string& port, const AgeBound& b) {
  std::string r = port + " stale (nothing new for " + ms(b.base_s) + " ms";
  if (b.follow_cap_s > b.base_s) {
    r += ", or for the link's round trip up to " + ms(b.follow_cap_s) + " ms";
  }
  return r + ")";
}

}  // namespace

Safety::Safety(const std::vector<std::unique_ptr<InputPort>>& inputs,
               const std::vector<AgeBound>& bounds, double period_s,
               std::shared_ptr<spdlog::logger> log)
    : period_s_(period_s), log_(std::move(log)) {
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const auto& p = inputs[i];
    Guard g;
    g.port = p.get();
    g.bound = bounds[i];
    g.stale = stale_reason(p->name(), g.bound);
    g.producer = "the producer of " + p->name() + " is in safe mode";
    g.lost = p->name() + ": its writer lost liveliness";
    g.late = p->name() + " missed its deadline";
    inputs_.push_back(std::move(g));
  }
}

const char* Safety::check(const Guard& g, const InputCondition& c, double round_trip_s) const {
  const InputPolicy& pol = g.port->policy();
  if (pol.safe_when_stale && g.seen && g.listened_s > g.bound.at(round_trip_s) + kRounding_s) {
    return g.stale.c_str();
  }
  if (pol.safe_with_producer && c.producer_safe) return g.producer.c_str();
  if (pol.safe_when_stale && c.lost) return g.lost.c_str();
  if (pol.safe_when_stale && c.late) return g.late.c_str();
  return nullptr;
}

bool Safety::update(double t, const InputCondition* conditions, const char* own, bool final_tick,
                    double round_trip_s, bool on_time) {
  const char* why = nullptr;
  for (std::size_t i = 0; i < inputs_.size(); ++i) {
    Guard& g = inputs_[i];
    if (g.port->fresh()) {
      g.seen = true;
      g.age_s = 0.0;
      g.listened_s = 0.0;
    } else if (g.seen) {
      g.age_s += period_s_;
      if (on_time) g.listened_s += period_s_;
    }
    if (g.seen && g.age_s > g.max_seen_s) g.max_seen_s = g.age_s;
    if (!why) why = check(g, conditions ? conditions[i] : InputCondition{}, round_trip_s);
  }
  if (!why) why = own;
  if (final_tick && !safe_) why = nullptr;
  const bool unsafe = why != nullptr;
  if (unsafe && !safe_) {
    ++episodes_;
    since_ = t;
    reason_ = why;
    log_->warn("safe mode at t = {:.3f} s: {}", t, why);
  } else if (!unsafe && safe_) {
    log_->info("recovered at t = {:.3f} s after {:.1f} ms", t, (t - since_) * 1e3);
  }
  safe_ = unsafe;
  return safe_;
}

}  // namespace tether::fw
