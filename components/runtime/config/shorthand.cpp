#include "runtime/config/shorthand.h"

#include <algorithm>
#include <cmath>

#include "common/device_params.h"
#include "common/param_error.h"
#include "controller/adaptive_mpc_params.h"
#include "environment/environment.h"
#include "framework/impedance.h"
#include "framework/signal.h"
#include "model/raised_cosine.h"
#include "operator/operator.h"
#include "relay/relay_params.h"
#include "runtime/config/delay_specs.h"
#include "runtime/config/graph_controller.h"
#include "runtime/config/relay_fault_loader.h"

namespace tether::runtime {
namespace {

template <class P>
std::shared_ptr<fw::ParamsOf<P>> read_section(const MapReader& m, const ReadContext& ctx,
                                              std::set<std::string>* given = nullptr) {
  auto p = std::make_shared<fw::ParamsOf<P>>();
  const std::set<std::string> g = read_params(m, *p, ctx);
  validate_params(m, *p);
  if (given) *given = g;
  return p;
}

int line_of(const YAML::Node& n) {
  return n.IsDefined() && n.Mark().line >= 0 ? n.Mark().line + 1 : 0;
}

InstanceSpec instance(const MapReader& m, const std::string& name, const std::string& kind,
                      std::shared_ptr<fw::ParamsBase> params) {
  InstanceSpec i;
  i.name = name;
  i.kind = kind;
  i.params = std::move(params);
  i.key = name;
  i.line = line_of(m.yaml());
  return i;
}

ConnectionSpec connect(const std::string& from, const std::string& to, const std::string& via = "",
                       const std::string& channel = "", const fw::DelaySpec& delay = {},
                       const std::string& topic = "") {
  ConnectionSpec c;
  const auto split = [](const std::string& s) {
    const auto dot = s.find('.');
    return PortRef{s.substr(0, dot), s.substr(dot + 1)};
  };
  c.from = split(from);
  c.to = split(to);
  c.via = via;
  c.channel = channel;
  c.delay = delay;
  c.topic = topic;
  c.key = via.empty() ? c.to.instance : via + "." + channel;
  return c;
}

// The relay: the split of the round trip, its faults, and the queues' size.
struct RelayPart {
  fw::DelaySplit split;
  double max_round_trip = 0.0;
};

// With a graph controller the faults name the graph's channels: read after its connections.
RelayPart read_relay(const MapReader& r, const ReadContext& ctx, const Deployment& d,
                     std::shared_ptr<fw::ParamsOf<RelayParams>>& params, bool graph_controller) {
  RelayPart part;
  part.split = parse_split(r, ctx.base);
  std::vector<RelayFault> faults;
  if (!graph_controller)
    faults = parse_relay_faults(r, "faults", d.duration_s, shorthand_channel_names());
  for (const char* k : {"round_trip", "split", "tau1", "tau2", "faults"}) r.mark_used(k);
  std::set<std::string> given;
  params = read_section<RelayParams>(r, ctx, &given);
  const std::string key = r.has("round_trip") ? "round_trip" : "tau1";
  check_profile(r, key, *part.split.tau1, d.duration_s, d.period_s, false);
  check_profile(r, r.has("round_trip") ? "round_trip" : "tau2", *part.split.tau2, d.duration_s,
                d.period_s, false);
  double max_rt =
      model::sample_extremes(*part.split.tau1, 0.0, d.duration_s, d.period_s).max_value +
      model::sample_extremes(*part.split.tau2, 0.0, d.duration_s, d.period_s).max_value;
  // Faults hold samples longer: the queues and the controller's ring must cover that too.
  double factor = 1.0, extra = 0.0;
  for (const RelayFault& f : faults) {
    if (f.kind == FaultKind::kSpike) factor = std::max(factor, f.factor);
    extra = std::max({extra, f.peak_s, f.by_s, f.after_s});
  }
  part.max_round_trip = max_rt * factor + 2.0 * extra;
  RelayParams& p = params->value;
  p.faults = std::move(faults);
  p.capacity = std::max<std::size_t>(
      64, static_cast<std::size_t>(std::ceil(part.max_round_trip / d.period_s)) * 2 + 64);
  if (!given.count("rate_hz")) p.rate_hz = d.dds.relay_rate_hz;
  validate_params(r, *params);
  return part;
}

// The controller's model of a device: the device's own values, per axis.
fw::AxisImpedance device_model(const DeviceParams& p) {
  return p;
}

// [f_cs, f_cm] per axis holding each axis at rest where it starts: the walls' force there, the
// springs and the intent. The plant's sections are already checked against `axes` (Plant).
std::vector<double> rest_command(const OperatorParams& op, const DeviceParams& master,
                                 const DeviceParams& slave, const EnvironmentParams& env,
                                 const Deployment& d) {
  const std::size_t n = d.axes;
  const model::AxisValues xs0 = slave.initial_positions(), xm0 = master.initial_positions();
  model::AxesState at{};
  for (std::size_t i = 0; i < n; ++i) at[i].x = xs0[i];
  model::AxisValues fe0{};
  model::contact_forces(env.walls(n), n, at.data(), fe0.data());
  std::vector<double> u;
  for (std::size_t i = 0; i < n; ++i) {
    const double fh0 = model::RaisedCosineProfile(op.intent[i]).at(0.0).value;
    u.push_back(slave.axis(i).stiffness * xs0[i] + fe0[i]);
    u.push_back((master.axis(i).stiffness + op.arm(i).stiffness) * xm0[i] - fh0);
  }
  return u;
}

// What the controller is told in this form: the plant of the other sections, the relay's
// profile as its known one, and a plant equilibrium to start from (both devices at rest).
void derive_controller(AdaptiveMpcParams& c, const std::set<std::string>& given,
                       const MapReader& relay, const RelayPart& rp, const OperatorParams& op,
                       const DeviceParams& master, const DeviceParams& slave,
                       const EnvironmentParams& env, const Deployment& d) {
  if (c.delay_model == "known" && !given.count("known_profile")) {
    const std::string key = relay.has("round_trip") ? "round_trip" : "tau1";
    check_profile(relay, key, *rp.split.tau1, d.duration_s + 1.0, d.period_s, true);
    check_profile(relay, key, *rp.split.tau2, d.duration_s + 1.0, d.period_s, true);
    c.known_profile = rp.split;
  }
  if (!given.count("master_model")) c.master_model = device_model(master);
  if (!given.count("slave_model")) c.slave_model = device_model(slave);
  if (!given.count("max_round_trip_s")) {
    c.max_round_trip_s = std::max(rp.max_round_trip, c.constant_delay_s) + 0.05;
  }
  if (!given.count("initial_command")) c.initial_command = rest_command(op, master, slave, env, d);
}

void add_plant_connections(Deployment& d) {
  d.connections.push_back(connect("operator.force", "master.operator"));
  d.connections.push_back(connect("environment.law", "slave.environment"));
}

void add_connections(Deployment& d, const fw::DelaySplit& split) {
  const fw::DelaySpec tau1{split.tau1, split.tau1->describe()};
  const fw::DelaySpec tau2{split.tau2, split.tau2->describe()};
  const auto& t = d.dds;
  auto& c = d.connections;
  add_plant_connections(d);
  // In this order: the relay's channels 0-3, as its four fixed channels were.
  c.push_back(connect("controller.command", "slave.command", "relay", "command_to_slave", tau1,
                      t.topic("command_to_slave")));
  c.push_back(connect("controller.command", "master.command", "relay", "command_to_master", tau1,
                      t.topic("command_to_master")));
  c.push_back(connect("slave.state", "controller.slave", "relay", "slave_to_controller", tau2,
                      t.topic("slave_state_delayed")));
  c.push_back(connect("master.state", "controller.master", "relay", "master_to_controller", tau2,
                      t.topic("master_state_delayed")));
  // Liveness on direct paths, where a pause means a dead producer and not the network.
  c.push_back(connect("slave.state", "controller.slave_alive"));
  c.push_back(connect("master.state", "controller.master_alive"));
  c.push_back(connect("controller.command", "slave.controller_alive"));
  c.push_back(connect("controller.command", "master.controller_alive"));
}

// The paper's columns; on more axes than one each per-axis quantity has a column per axis
// (x_m.0, x_m.1, ...), and the delay-free reference tool x_t, v_t (one axis) is left out.
void set_recording(Deployment& d, const AdaptiveMpcParams& c) {
  auto& cols = d.recording.columns;
  const std::size_t n = d.axes;
  const auto col = [&cols](const std::string& name, const std::string& source) {
    cols.emplace_back(name, source);
  };
  const auto axis_col = [&](const std::string& name, const std::string& source) {
    for (std::size_t i = 0; i < n; ++i) col(fw::axis_name(name, i, n), fw::axis_name(source, i, n));
  };
  axis_col("x_m", "master.x");
  axis_col("v_m", "master.v");
  axis_col("x_s", "slave.x");
  axis_col("v_s", "slave.v");
  if (n == 1) {
    col("x_t", "");
    col("v_t", "");
  }
  axis_col("f_h", "master.force");
  axis_col("f_e", "slave.force");
  axis_col("fh_star", "master.fh_star");
  for (const char* s : {"f_cm", "f_cs"}) axis_col(s, std::string("controller.") + s);
  for (const char* s : {"d", "m", "q", "dq_dt", "dd_dt", "delay_margin", "delay_model_error"}) {
    col(s, std::string("controller.") + s);
  }
  col("tau1", "relay.command_to_slave.delay");
  col("tau2", "relay.slave_to_controller.delay");
  for (const char* s :
       {"theta1", "theta2", "theta3", "theta4", "theta5", "theta6", "theta7", "y1", "y2"}) {
    axis_col(s, std::string("controller.") + s);
  }
  for (const char* s : {"active", "sample_stamp"}) col(s, std::string("controller.") + s);
  d.recording.reference_tool = n == 1;
  d.recording.tool = c.tool;
  d.recording.alpha_f = c.alpha_f;
  d.recording.alpha_p = c.alpha_p;
}

}  // namespace

const std::vector<std::string>& shorthand_sections() {
  static const std::vector<std::string> s = {"relay",  "environment", "slave",
                                             "master", "operator",    "controller"};
  return s;
}

const std::vector<std::string>& shorthand_channels() {
  static const std::vector<std::string> c = {"command_to_slave", "command_to_master",
                                             "slave_to_controller", "master_to_controller"};
  return c;
}

namespace {

// The five plant sections, read in the order the form has always read them (so the first
// error a file has is the one reported), whichever controller joins them.
struct Plant {
  Plant(const MapReader& top, const ReadContext& ctx, const Deployment& d, bool graph_controller)
      : om(top.map("operator")),
        op(read_section<OperatorParams>(om, ctx)),
        mm(top.map("master")),
        master(read_section<DeviceParams>(mm, ctx, &master_given)),
        sm(top.map("slave")),
        slave(read_section<DeviceParams>(sm, ctx, &slave_given)),
        em(top.map("environment")),
        env(read_section<EnvironmentParams>(em, ctx)),
        rm(top.map("relay")),
        rp(read_relay(rm, ctx, d, relay, graph_controller)) {
    // Against the deployment's axes, in the sections that give them, before the controller
    // takes its model from them.
    const std::size_t n = d.axes;
    validate_with(om, [&] { op->value.validate(n); });
    validate_with(mm, [&] { master->value.validate(n); });
    validate_with(sm, [&] { slave->value.validate(n); });
    validate_with(em, [&] { env->value.validate(n); });
  }

  // The five instances, with the topics the six-section form has always used.
  void add_to(Deployment& d) const {
    const auto& t = d.dds;
    d.components.push_back(instance(rm, "relay", "relay/delay-shaping", relay));
    d.components.back().topics["stamps"] = t.topic("relay_stamps");
    d.components.push_back(instance(em, "environment", "environment/wall", env));
    d.components.back().topics["law"] = t.topic("environment_force");
    d.components.push_back(instance(sm, "slave", "device/slave", slave));
    d.components.back().topics["state"] = t.topic("slave_state");
    d.components.push_back(instance(mm, "master", "device/master", master));
    d.components.back().topics["state"] = t.topic("master_state");
    d.components.push_back(instance(om, "operator", "operator/intent", op));
    d.components.back().topics["force"] = t.topic("operator_force");
  }

  std::set<std::string> master_given, slave_given;  // keys the file gave (before the readers)
  MapReader om;
  std::shared_ptr<fw::ParamsOf<OperatorParams>> op;
  MapReader mm;
  std::shared_ptr<fw::ParamsOf<DeviceParams>> master;
  MapReader sm;
  std::shared_ptr<fw::ParamsOf<DeviceParams>> slave;
  MapReader em;
  std::shared_ptr<fw::ParamsOf<EnvironmentParams>> env;
  MapReader rm;
  std::shared_ptr<fw::ParamsOf<RelayParams>> relay;
  RelayPart rp;
};

// The plant with a controller given as a graph (runtime/config/graph_controller.h).
void expand_with_graph(const MapReader& top, const ReadContext& ctx, Deployment& d) {
  if (top.has("hosts")) {
    top.fail("hosts",
             "a controller given as a graph runs on one host in the six-section form; "
             "write the deployment in the graph form (components:) to place its parts");
  }
  const Plant plant(top, ctx, d, true);
  plant.add_to(d);
  add_plant_connections(d);
  expand_graph_controller(top.map("controller"), plant.rm, ctx, plant.rp.split, d);
  d.relay_description = plant.rp.split.description;
}

}  // namespace

void expand_shorthand(const MapReader& top, const ReadContext& ctx, Deployment& d) {
  if (is_graph_controller(top.map("controller"))) {
    expand_with_graph(top, ctx, d);
    return;
  }
  Plant plant(top, ctx, d, false);
  const MapReader cm = top.map("controller");
  auto controller = std::make_shared<fw::ParamsOf<AdaptiveMpcParams>>();
  const std::set<std::string> given = read_params(cm, *controller, ctx);
  derive_controller(controller->value, given, plant.rm, plant.rp, plant.op->value,
                    plant.master->value, plant.slave->value, plant.env->value, d);
  validate_params(cm, *controller);
  // [f_cs, f_cm] per axis in turn: the devices start with the forces the controller assumes.
  const std::vector<double>& u = controller->value.initial_command;
  std::vector<double> fs, fm;
  for (std::size_t i = 0; i + 1 < u.size(); i += 2) {
    fs.push_back(u[i]);
    fm.push_back(u[i + 1]);
  }
  if (!plant.master_given.count("initial_command")) plant.master->value.initial_command = fm;
  if (!plant.slave_given.count("initial_command")) plant.slave->value.initial_command = fs;

  plant.add_to(d);
  d.components.push_back(instance(cm, "controller", "controller/adaptive-mpc", controller));
  d.components.back().phase = d.dds.controller_phase;
  d.components.back().topics["command"] = d.dds.topic("command");
  d.components.back().topics["signals"] = d.dds.topic("telemetry");
  add_connections(d, plant.rp.split);
  set_recording(d, controller->value);
  d.relay_description = plant.rp.split.description;
  d.delay_model = controller->value.delay_model;
}

}  // namespace tether::runtime
