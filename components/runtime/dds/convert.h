// Between the components' plain samples and the IDL types on the wire. Field by field, so a
// change to either side fails to compile here rather than silently on the wire.
#pragma once

#include "common/samples.h"
#include "controller/controller.h"
#include "tetherPubSubTypes.h"

namespace tether::dds {

inline void to_wire(const DeviceSample& s, std::uint8_t mode, tether_msgs::DeviceState& w) {
  w.stamp(s.stamp);
  w.x(s.x);
  w.v(s.v);
  w.force(s.force);
  w.has_command(s.has_command);
  w.command_seq(s.command_seq);
  w.command_sent_at(s.command_sent_at);
  w.command_applied_at(s.command_applied_at);
  w.mode(mode);
}

inline DeviceSample from_wire(const tether_msgs::DeviceState& w) {
  DeviceSample s;
  s.stamp = w.stamp();
  s.x = w.x();
  s.v = w.v();
  s.force = w.force();
  s.has_command = w.has_command();
  s.command_seq = w.command_seq();
  s.command_sent_at = w.command_sent_at();
  s.command_applied_at = w.command_applied_at();
  return s;
}

inline void to_wire(const CommandSample& c, std::uint8_t mode, tether_msgs::Command& w) {
  w.seq(c.seq);
  w.sent_at(c.sent_at);
  w.f_cs(c.f_cs);
  w.f_cm(c.f_cm);
  w.mode(mode);
}

inline CommandSample from_wire(const tether_msgs::Command& w) {
  CommandSample c;
  c.seq = w.seq();
  c.sent_at = w.sent_at();
  c.f_cs = w.f_cs();
  c.f_cm = w.f_cm();
  return c;
}

inline void to_wire(const OperatorSample& s, tether_msgs::OperatorForce& w) {
  w.stamp(s.stamp);
  w.fh_star(s.fh_star);
  w.fh_star_rate(s.fh_star_rate);
  w.arm_mass(s.arm.mass);
  w.arm_damping(s.arm.damping);
  w.arm_stiffness(s.arm.stiffness);
}

inline OperatorSample from_wire(const tether_msgs::OperatorForce& w) {
  OperatorSample s;
  s.stamp = w.stamp();
  s.fh_star = w.fh_star();
  s.fh_star_rate = w.fh_star_rate();
  s.arm = {w.arm_mass(), w.arm_damping(), w.arm_stiffness()};
  return s;
}

inline void to_wire(const EnvironmentSample& s, tether_msgs::EnvironmentForce& w) {
  w.stamp(s.stamp);
  w.stiffness(s.stiffness);
  w.damping(s.damping);
}

inline EnvironmentSample from_wire(const tether_msgs::EnvironmentForce& w) {
  return {w.stamp(), w.stiffness(), w.damping()};
}

inline void to_wire(double stamp, const ControllerTelemetry& t, std::uint8_t mode,
                    tether_msgs::ControllerTelemetry& w) {
  w.stamp(stamp);
  w.d(t.d);
  w.m(t.m);
  w.q(t.q);
  w.qdot(t.qdot);
  w.dd_dt(t.dd_dt);
  w.margin(t.margin);
  w.model_error(t.model_error);
  for (int i = 0; i < 7; ++i) w.theta()[static_cast<std::size_t>(i)] = t.theta(i);
  for (int i = 0; i < 2; ++i) w.y()[static_cast<std::size_t>(i)] = t.y(i);
  for (int i = 0; i < 6; ++i) w.xhat()[static_cast<std::size_t>(i)] = t.xhat(i);
  w.mode(mode);
}

}  // namespace tether::dds
