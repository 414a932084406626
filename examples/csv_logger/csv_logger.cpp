// logger/csv: writes one value of a device's state, every tick, to a CSV file of its own
// (t and the value). A second consumer of a topic that already has one, wired in YAML:
//   components: {log: {kind: logger/csv, path: /tmp/x_s.csv, field: x}}
//   connections: [{from: slave.state, to: log.in}]
//
// Every process of a distributed run builds every instance to check the wiring, so the file
// is opened (open(2), no stdio: nothing allocates) on the first tick of the instance that
// runs, not in the constructor. Lines go to a fixed buffer written out (write(2)) when nearly
// full and on the last tick: no allocation, no exception, and one system call per few hundred
// ticks on the loop. A relative path is relative to the working directory of the process.
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "common/samples.h"
#include "framework/registry.h"

namespace tether::examples {

struct CsvLoggerParams {
  std::string path;
  std::string field = "x";

  void visit(fw::Visit& v) {
    v.field("path", path, "the CSV file to write (truncated at the first tick)").required();
    v.field("field", field, "which value of the device's state: x, v or force")
        .one_of({"x", "v", "force"});
  }
};

class CsvLogger final : public fw::Component {
 public:
  using Params = CsvLoggerParams;
  CsvLogger(const CsvLoggerParams& p, fw::Setup& s)
      : p_(p),
        in_(s.input<DeviceSample>("in", fw::InputPolicy::hold(), "the device state to log")),
        which_(p.field == "x" ? 0 : (p.field == "v" ? 1 : 2)) {
    // After the devices' samples of the tick (phase 0), with half a period either side: at
    // 0.9, a process that woke 0.1 ms late in real time already had the slave's next sample
    // and logged that (0.2-0.8 % of rows on a quiet 2-core machine).
    s.phase(0.5);
    s.signal("rows", "", "rows written so far", &rows_);
  }
  ~CsvLogger() override { close(); }

  void step(const fw::Tick& tick) override {
    if (fd_ < 0 && !failed_) open();
    const DeviceSample* d = in_.newest();
    if (fd_ >= 0 && d) {
      // The first axis (a sketch: a logger of every axis would write a column per axis).
      const double v = which_ == 0 ? d->x[0] : (which_ == 1 ? d->v[0] : d->force[0]);
      append("%.6f,%.10g\n", tick.t, v);
      rows_ += 1.0;
      if (used_ > sizeof buf_ - 128) flush();
    }
    if (tick.last) close();
  }

 private:
  template <class... A>
  void append(const char* format, A... args) {
    const int n = std::snprintf(buf_ + used_, sizeof buf_ - used_, format, args...);
    if (n > 0) used_ = std::min(sizeof buf_ - 1, used_ + static_cast<std::size_t>(n));
  }
  void open() {
    fd_ = ::open(p_.path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    failed_ = fd_ < 0;
    if (fd_ >= 0) append("t,%s\n", p_.field.c_str());
  }
  void flush() {
    std::size_t done = 0;
    while (fd_ >= 0 && done < used_) {
      const ssize_t n = ::write(fd_, buf_ + done, used_ - done);
      if (n <= 0) break;
      done += static_cast<std::size_t>(n);
    }
    used_ = 0;
  }
  void close() {
    flush();
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }
  CsvLoggerParams p_;
  fw::In<DeviceSample>& in_;
  int which_;  // 0 x, 1 v, 2 force
  int fd_ = -1;
  bool failed_ = false;
  char buf_[16384] = {};
  std::size_t used_ = 0;
  double rows_ = 0.0;
};

TETHER_COMPONENT(CsvLogger, "logger/csv", "Writes one value of a device's state to a CSV file");

}  // namespace tether::examples
