// recording.csv: every signal at the control period, a header row, SI units (s, m, m/s, N).
// One row per tick, written through a buffered stream; the executor calls it off the
// controller's step, so formatting cost never sits inside a component.
#pragma once

#include <cstdio>
#include <string>

#include "common/samples.h"
#include "controller/controller.h"

namespace tether::runtime {

struct RecordRow {
  double t = 0.0;
  DeviceSample master;
  DeviceSample slave;
  double xt = 0.0;
  double vt = 0.0;
  double fh_star = 0.0;
  CommandSample command;
  ControllerTelemetry telemetry;
  double tau1 = 0.0;  // imposed now on the command path
  double tau2 = 0.0;  // imposed now on the measurement path
};

class Recorder {
 public:
  explicit Recorder(const std::string& path);  // throws std::runtime_error
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;
  void write(const RecordRow& r);
  void close();  // throws when the data did not reach the file

  static const char* header();

 private:
  std::FILE* f_ = nullptr;
  std::string path_;
};

}  // namespace tether::runtime
