// What a component's constructor declares through: its ports, its signals and its phase in
// the period. The host builds the component with one Setup and keeps it: ports and signals
// live here (stable addresses), the component keeps references to them.
#pragma once

#include <spdlog/spdlog.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "framework/port.h"
#include "framework/signal.h"

namespace tether::fw {

class Setup {
 public:
  Setup(std::string instance, double period_s, std::shared_ptr<spdlog::logger> log,
        std::size_t axes = 1)
      : instance_(std::move(instance)), period_s_(period_s), log_(std::move(log)), axes_(axes) {}
  Setup(const Setup&) = delete;
  Setup& operator=(const Setup&) = delete;

  template <class T>
  In<T>& input(const std::string& name, InputPolicy policy, const std::string& doc) {
    if (rebinding_) return rebound<In<T>>(find_input(name), name, SampleTraits<T>::name);
    check_unique(name);
    auto p = std::make_unique<In<T>>(name, policy, doc);
    In<T>& ref = *p;
    inputs_.push_back(std::move(p));
    return ref;
  }
  template <class T>
  Out<T>& output(const std::string& name, const std::string& doc) {
    if (rebinding_) return rebound<Out<T>>(find_output(name), name, SampleTraits<T>::name);
    check_unique(name);
    auto p = std::make_unique<Out<T>>(name, doc);
    Out<T>& ref = *p;
    outputs_.push_back(std::move(p));
    return ref;
  }
  void signal(const std::string& name, const std::string& unit, const std::string& doc,
              const double* value, SignalFormat format = SignalFormat::kReal,
              SignalLimit limit = SignalLimit::kNone);
  // Fraction of the period after the tick at which this component steps: the lockstep
  // schedule's order and the DDS loop's wake-up. Devices 0, the controller 0.5 by default.
  void phase(double fraction) { phase_ = fraction; }
  // A driver for real hardware: `tether sim` refuses a graph that holds it.
  void realtime_only() { realtime_only_ = true; }

  const std::string& instance() const { return instance_; }
  double period_s() const { return period_s_; }
  // The deployment's degrees of freedom (`axes:`, 1 to kMaxAxes): every device sample carries
  // this many. A component that handles only one throws here when there are more.
  std::size_t axes() const { return axes_; }
  void single_axis_only() const {
    if (axes_ != 1) {
      throw std::invalid_argument(
          "handles one axis only (the deployment has axes: " + std::to_string(axes_) + ")");
    }
  }
  spdlog::logger& log() const { return *log_; }
  std::shared_ptr<spdlog::logger> logger() const { return log_; }

  // Host side.
  const std::vector<std::unique_ptr<InputPort>>& inputs() const { return inputs_; }
  const std::vector<std::unique_ptr<OutputPort>>& outputs() const { return outputs_; }
  const std::vector<SignalInfo>& signals() const { return signals_; }
  double phase() const { return phase_; }
  bool is_realtime_only() const { return realtime_only_; }
  InputPort* find_input(const std::string& name) const;
  OutputPort* find_output(const std::string& name) const;
  // Before a replacement of the component is built with this Setup (a restart in the lockstep
  // simulator): its ports stay, wired as they are; it declares its signals anew.
  void begin_rebind() {
    rebinding_ = true;
    signals_.clear();
  }
  void end_rebind() { rebinding_ = false; }

 private:
  void check_unique(const std::string& port) const;
  template <class P, class Base>
  P& rebound(Base* existing, const std::string& name, const char* type) {
    if (!existing || std::string(existing->type()) != type) {
      throw std::logic_error(instance_ + ": a restart declared port '" + name + "' anew");
    }
    return static_cast<P&>(*existing);
  }
  bool rebinding_ = false;

  std::string instance_;
  double period_s_;
  std::shared_ptr<spdlog::logger> log_;
  std::size_t axes_ = 1;
  std::vector<std::unique_ptr<InputPort>> inputs_;
  std::vector<std::unique_ptr<OutputPort>> outputs_;
  std::vector<SignalInfo> signals_;
  double phase_ = 0.0;
  bool realtime_only_ = false;
};

}  // namespace tether::fw
