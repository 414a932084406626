#include "runtime/recorder.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace tether::runtime {

const char* Recorder::header() {
  return "t,x_m,v_m,x_s,v_s,x_t,v_t,f_h,f_e,fh_star,f_cm,f_cs,d,m,q,dq_dt,dd_dt,delay_margin,"
         "delay_model_error,tau1,tau2,theta1,theta2,theta3,theta4,theta5,theta6,theta7,y1,y2,"
         "active,sample_stamp";
}

Recorder::Recorder(const std::string& path) : path_(path) {
  f_ = std::fopen(path.c_str(), "w");
  if (!f_) throw std::runtime_error(path + ": cannot create (" + std::strerror(errno) + ")");
  std::setvbuf(f_, nullptr, _IOFBF, 1 << 20);
  std::fprintf(f_, "%s\n", header());
}

Recorder::~Recorder() {
  if (f_) std::fclose(f_);
}

void Recorder::write(const RecordRow& r) {
  const ControllerTelemetry& tm = r.telemetry;
  std::fprintf(f_,
               "%.6f,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,"
               "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,"
               "%.10g,%.10g,%.10g,%d,%.10g\n",
               r.t, r.master.x, r.master.v, r.slave.x, r.slave.v, r.xt, r.vt, r.master.force,
               r.slave.force, r.fh_star, r.command.f_cm, r.command.f_cs, tm.d, tm.m, tm.q, tm.qdot,
               tm.dd_dt, tm.margin, tm.model_error, r.tau1, r.tau2, tm.theta(0), tm.theta(1),
               tm.theta(2), tm.theta(3), tm.theta(4), tm.theta(5), tm.theta(6), tm.y(0), tm.y(1),
               tm.active ? 1 : 0, tm.sample_stamp);
}

void Recorder::close() {
  if (!f_) return;
  const bool bad = std::ferror(f_) != 0;
  const int rc = std::fclose(f_);
  f_ = nullptr;
  if (bad || rc != 0) throw std::runtime_error(path_ + ": write failed");
}

}  // namespace tether::runtime
