// Test support for a component folder: one controller instance built through the registry on a
// Setup of its own, its inputs fed by hand and its command read back, as a host would.
#pragma once

#include <spdlog/logger.h>

#include <memory>
#include <string>

#include "common/samples.h"
#include "framework/registry.h"

namespace tether::test {

template <class P>
class Harness {
 public:
  Harness(const std::string& kind, const P& params)
      : setup_("ctl", 0.001, std::make_shared<spdlog::logger>("test")) {
    const fw::KindInfo* k = fw::Registry::instance().find(kind);
    if (!k) throw std::logic_error("kind not registered: " + kind);
    fw::ParamsOf<P> p(params);
    component_ = k->create(p, setup_);
  }
  // A sample reaching input `port` during the tick at t.
  void give(const std::string& port, const DeviceSample& d, double t) {
    auto* in = static_cast<fw::In<DeviceSample>*>(setup_.find_input(port));
    fw::SampleHeader h;
    h.arrival = t;
    in->deliver(d, h);
  }
  void begin_tick(double t) {
    for (const auto& in : setup_.inputs()) in->begin_tick(t);
  }
  const CommandSample& step(long k, bool safe = false) {
    fw::Tick tick;
    tick.k = k;
    tick.t = 0.001 * static_cast<double>(k);
    tick.safe = safe;
    component_->step(tick);
    return static_cast<fw::Out<CommandSample>*>(setup_.find_output("command"))->value();
  }
  double signal(const std::string& name) const {
    for (const auto& s : setup_.signals()) {
      if (s.name == name) return *s.value;
    }
    throw std::logic_error("no signal " + name);
  }
  const fw::Setup& setup() const { return setup_; }

 private:
  fw::Setup setup_;
  std::unique_ptr<fw::Component> component_;
};

inline DeviceSample device(double x, double v, double force, double stamp = 0.0) {
  DeviceSample d;
  d.stamp = stamp;
  d.x[0] = x;  // one axis
  d.v[0] = v;
  d.force[0] = force;
  return d;
}

}  // namespace tether::test
