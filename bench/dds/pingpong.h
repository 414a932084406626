// `pingpong`: two-process round trips at 1 kHz on tether_msgs::Command, every participant
// from the project's loopback profile and the `periodic` data writer/reader profiles.
#pragma once

#include <string>

namespace tether::bench {

struct PingPongOptions {
  bool raw = false;
  bool tether = false;
  double seconds = 10.0;          // the main measurement of the chosen path
  double baseline_seconds = 5.0;  // --tether: the in-run raw and class baselines, each
  double run_seconds = 10.0;      // --tether: the `tether run` with a zero-delay relay
  double phase = 0.25;            // --tether: the echo loop's phase, fraction of a period
  int domain = 161;               // the run uses domain + 1
  std::string qos_file;
  std::string deployment;
};
int pingpong(const PingPongOptions& o);

// The echo side, run in the child process (`tether-dds-bench _echo`); reads the parent's
// messages on fd 3 and writes to it on fd 4.
struct EchoOptions {
  std::string mode;  // raw, classes or loop
  int domain = 161;
  double phase = 0.25;
  std::string qos_file;
};
int echo_child(const EchoOptions& o);

}  // namespace tether::bench
