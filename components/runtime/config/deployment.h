// A deployment: everything one run needs, parsed and validated once from YAML before
// anything starts. It is a graph: component instances (kind, parameters, host, phase) and the
// connections between their ports, some routed through a relay's delay channels; plus what
// to record, the run's timing and how the DDS host runs it. The six sections of the paper's
// files (operator, master, slave, environment, relay, controller) are a shorthand for one
// such graph (config/shorthand.h).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "framework/params.h"
#include "model/teleop_model.h"
#include "runtime/config/dds_settings.h"
#include "runtime/config/file_read.h"
#include "runtime/config/topology.h"

namespace tether::runtime {

struct DivergenceLimits {
  double max_position_m = 1.0;
  double max_command_n = 1e4;
};

struct InstanceSpec {
  std::string name;
  std::string kind;
  std::shared_ptr<fw::ParamsBase> params;
  std::string host;     // empty: this machine
  double phase = -1.0;  // < 0: the kind's own
  std::string key;      // its section's dotted key, for messages ("controller", "components.pd")
  int line = 0;         // of its section
  std::map<std::string, std::string> topics;  // output port -> DDS topic name
};

struct PortRef {
  std::string instance;
  std::string port;
  std::string text() const { return instance + "." + port; }
};

struct ConnectionSpec {
  PortRef from;
  PortRef to;
  std::string via;      // a relay instance, or empty for a direct connection
  std::string channel;  // its channel's name within that relay
  fw::DelaySpec delay;  // the channel's delay profile
  std::string topic;    // via a relay: the DDS topic of the channel's output
  std::string key;      // "connections[3]", for messages
  int line = 0;
};

// What recording.csv holds: each column a signal of an instance (or t, or the delay-free
// reference tool's x_t, v_t), and the scaling the tracking metrics use.
struct RecordingSpec {
  // column -> "instance.signal"; empty: t, then every signal of every instance.
  std::vector<std::pair<std::string, std::string>> columns;
  bool reference_tool = false;  // x_t, v_t: the tool driven by the true f_h, f_e (eq 7)
  // x_t under the divergence bound, as the adaptive controller's own tool (its design
  // target: a run whose x_t leaves has left the controller's model). Another controller's
  // x_t is only a yardstick: its f_h and f_e may disagree for long with both devices put.
  bool bound_reference = true;
  model::Impedance tool{1.0, 1.0, 1.0};
  double alpha_f = 1.0;
  double alpha_p = 1.0;  // metrics: x_m - alpha_p x_s
};

struct Deployment {
  std::string name;         // the file's stem unless `name:` says otherwise
  std::string source_path;  // the file it came from
  double period_s = 1e-3;
  double duration_s = 0.0;
  // Degrees of freedom of the haptic pair (`axes:`, 1 to model::kMaxAxes): every device sample
  // carries this many, and every component is built for them (fw::Setup::axes()).
  std::size_t axes = 1;
  double metrics_from_s = 1.0;
  // Windows [from, to] of steady contact, for the steady-contact force metric.
  std::vector<std::pair<double, double>> steady_windows;
  DivergenceLimits divergence;
  std::vector<InstanceSpec> components;
  std::vector<ConnectionSpec> connections;
  RecordingSpec recording;
  std::string relay_description;  // how the delays were given, for the summary
  std::string delay_model;        // the controller's, for the summary ("" if none)
  bool lockstep = false;          // `run`: every component steps tick k once its inputs came
  DdsSettings dds;
  Topology topology;  // hosts and placement; empty: this machine only
  // Every file the deployment named and the loader read (traces; dds.qos_file when given),
  // by the dotted key that named it: a run folder keeps copies of them.
  std::vector<FileRead> files_read;

  const InstanceSpec* find(const std::string& instance) const;
  std::vector<std::string> instance_names() const;
  long ticks() const;  // the run's last tick index: duration / period
};

// A component instance's parameters as their own type (tests, benchmarks, tools).
template <class P>
const P& params_of(const Deployment& d, const std::string& instance) {
  const InstanceSpec* i = d.find(instance);
  if (!i) throw std::invalid_argument("no component instance '" + instance + "'");
  auto* p = dynamic_cast<const fw::ParamsOf<P>*>(i->params.get());
  if (!p) throw std::invalid_argument("instance '" + instance + "' has other parameters");
  return p->value;
}

}  // namespace tether::runtime
