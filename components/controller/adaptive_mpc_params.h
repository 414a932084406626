// The parameters of controller/adaptive-mpc (and its constant-delay variant) as a deployment
// gives them: one field list for reading, defaults, units, checks and docs. The profile
// chooses the defaults: `paper` states every gain explicitly (Table I is the experiment,
// nothing hidden); `robust`, the default, fills in Table I plus the delay schedule and the
// sample clock (docs/design/robust-profile.md).
#pragma once

#include <string>
#include <vector>

#include "controller/controller.h"
#include "framework/impedance.h"
#include "framework/params.h"

namespace tether {

struct AdaptiveMpcParams {
  std::string profile = "robust";
  std::string delay_model = "measured";
  std::string stamps = "subsample";
  std::string predictor = "two_stack";
  model::Impedance tool{1.0, 1.0, 1.0};
  double alpha_p = 1.0;
  double alpha_f = 1.0;
  model::ControllerGains gains = table_one();
  double constant_delay_s = 0.0;
  fw::DelaySplit known_profile = relay_profile();
  // The plant the controller is told about (the six-section form takes them from master:
  // and slave:), the command assumed in force before the first step [f_cs, f_cm], and the
  // longest round trip it must hold commands in flight for.
  // Each per axis; initial_command [f_cs, f_cm] for every axis, or the pairs of each in turn.
  fw::AxisImpedance master_model{model::Impedance{1.0, 1.0, 0.0}};
  fw::AxisImpedance slave_model{model::Impedance{1.0, 1.0, 0.0}};
  std::vector<double> initial_command{0.0, 0.0};
  std::vector<double> contact_normal;  // empty: the cores run on the device axes
  double max_round_trip_s = 0.5;
  // Record what each step took in (both device samples, the refusal, freezing) and its
  // command and θ̂ exactly, so a test can replay a real-time run through Controller::step.
  bool record_inputs = false;

  void visit(fw::Visit& v);
  void validate() const;  // throws ParamError
  // What the Controller class takes; `period_s` and `axes` are the deployment's.
  ControllerParams controller(double period_s, std::size_t axes = 1) const;

  // Table I with the Γ, bounds and initial estimate of the paper's scenario.
  static model::ControllerGains table_one();
  static fw::DelaySplit relay_profile() {
    fw::DelaySplit s;
    s.relay = true;
    return s;
  }

 protected:
  // controller/constant-delay: the delay model is fixed; the field is not offered.
  bool constant_only_ = false;

 private:
  void apply_profile();
  void visit_gains(fw::Visit& v, bool paper);
  void visit_schedule(fw::Visit& v);
};

}  // namespace tether
