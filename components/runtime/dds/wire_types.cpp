// The sample types of the paper's components on the wire, field by field: a change to either
// side fails to compile here rather than silently on the wire.
#include <algorithm>
#include <type_traits>
#include <vector>

#include "common/samples.h"
#include "runtime/dds/wire_impl.h"
#include "tetherPubSubTypes.h"

namespace tether::dds {
namespace {

std::vector<WireType>& types() {
  static std::vector<WireType> t;
  return t;
}

}  // namespace

void register_wire_type(WireType t) {
  types().push_back(std::move(t));
}

const WireType& wire_type(const std::string& name) {
  for (const WireType& t : types()) {
    if (t.name == name) return t;
  }
  throw DdsError("no DDS mapping for the sample type '" + name +
                 "' (register one with TETHER_WIRE_TYPE)");
}

}  // namespace tether::dds

// Beside the sample types (namespace tether), where the typed wire templates find them.
namespace tether {

// The IDL's array sizes are literals (fastddsgen): they must be the model's.
static_assert(std::tuple_size_v<std::decay_t<decltype(tether_msgs::DeviceState{}.x())>> ==
              kMaxAxes);
static_assert(std::tuple_size_v<std::decay_t<decltype(tether_msgs::EnvironmentForce{}.walls())>> ==
              model::kMaxWalls);

void to_wire(const DeviceSample& s, tether_msgs::DeviceState& w) {
  w.stamp(s.stamp);
  w.x(s.x);
  w.v(s.v);
  w.force(s.force);
  w.has_command(s.has_command);
  w.command_seq(s.command_seq);
  w.command_sent_at(s.command_sent_at);
  w.command_applied_at(s.command_applied_at);
}

void from_wire(const tether_msgs::DeviceState& w, DeviceSample& s) {
  s.stamp = w.stamp();
  s.x = w.x();
  s.v = w.v();
  s.force = w.force();
  s.has_command = w.has_command();
  s.command_seq = w.command_seq();
  s.command_sent_at = w.command_sent_at();
  s.command_applied_at = w.command_applied_at();
}

void to_wire(const CommandSample& c, tether_msgs::Command& w) {
  w.seq(c.seq);
  w.sent_at(c.sent_at);
  w.f_cs(c.f_cs);
  w.f_cm(c.f_cm);
  w.round_trip(c.round_trip);
}

void from_wire(const tether_msgs::Command& w, CommandSample& c) {
  c.seq = w.seq();
  c.sent_at = w.sent_at();
  c.f_cs = w.f_cs();
  c.f_cm = w.f_cm();
  c.round_trip = w.round_trip();
}

void to_wire(const OperatorSample& s, tether_msgs::OperatorForce& w) {
  w.stamp(s.stamp);
  w.fh_star(s.fh_star);
  w.fh_star_rate(s.fh_star_rate);
  for (std::size_t i = 0; i < kMaxAxes; ++i) {
    w.arm_mass()[i] = s.arm[i].mass;
    w.arm_damping()[i] = s.arm[i].damping;
    w.arm_stiffness()[i] = s.arm[i].stiffness;
  }
}

void from_wire(const tether_msgs::OperatorForce& w, OperatorSample& s) {
  s.stamp = w.stamp();
  s.fh_star = w.fh_star();
  s.fh_star_rate = w.fh_star_rate();
  for (std::size_t i = 0; i < kMaxAxes; ++i) {
    s.arm[i] = {w.arm_mass()[i], w.arm_damping()[i], w.arm_stiffness()[i]};
  }
}

void to_wire(const EnvironmentSample& s, tether_msgs::EnvironmentForce& w) {
  w.stamp(s.stamp);
  w.wall_count(static_cast<std::uint8_t>(s.walls.count));
  for (std::size_t i = 0; i < s.walls.count; ++i) {
    const model::Wall& a = s.walls.wall[i];
    tether_msgs::Wall& b = w.walls()[i];
    b.normal(a.normal);
    b.offset(a.offset);
    b.stiffness(a.stiffness);
    b.damping(a.damping);
  }
}

void from_wire(const tether_msgs::EnvironmentForce& w, EnvironmentSample& s) {
  s.stamp = w.stamp();
  // A count beyond the array is a malformed sample: keep the walls that fit.
  s.walls.count = std::min<std::size_t>(w.wall_count(), model::kMaxWalls);
  for (std::size_t i = 0; i < s.walls.count; ++i) {
    const tether_msgs::Wall& b = w.walls()[i];
    s.walls.wall[i] = {b.normal(), b.offset(), b.stiffness(), b.damping()};
  }
}

}  // namespace tether

TETHER_WIRE_TYPE(tether::DeviceSample, tether_msgs::DeviceState, tether_msgs::DeviceStatePubSubType,
                 DeviceState);
TETHER_WIRE_TYPE(tether::CommandSample, tether_msgs::Command, tether_msgs::CommandPubSubType,
                 Command);
TETHER_WIRE_TYPE(tether::OperatorSample, tether_msgs::OperatorForce,
                 tether_msgs::OperatorForcePubSubType, OperatorForce);
TETHER_WIRE_TYPE(tether::EnvironmentSample, tether_msgs::EnvironmentForce,
                 tether_msgs::EnvironmentForcePubSubType, EnvironmentForce);
