#include "runtime/record/run_folder.h"

#include <unistd.h>

#include <cmath>
#include <ctime>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace tether::runtime {
namespace fs = std::filesystem;

RunFolder::RunFolder(std::string final_path) : final_(std::move(final_path)) {
  const fs::path f(final_);
  if (fs::exists(f)) throw std::runtime_error(final_ + ": run folder exists; will not overwrite");
  const fs::path parent = f.has_parent_path() ? f.parent_path() : fs::path(".");
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw std::runtime_error(parent.string() + ": cannot create (" + ec.message() + ")");
  staging_ =
      (parent / ("." + f.filename().string() + ".partial-" + std::to_string(getpid()))).string();
  fs::remove_all(staging_, ec);
  if (!fs::create_directory(staging_, ec)) {
    throw std::runtime_error(staging_ + ": cannot create (" + ec.message() + ")");
  }
}

RunFolder::~RunFolder() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
}

std::string RunFolder::file(const std::string& name) const {
  return (fs::path(staging_) / name).string();
}

void RunFolder::commit() {
  std::error_code ec;
  fs::rename(staging_, final_, ec);
  if (ec)
    throw std::runtime_error(final_ + ": cannot move run folder into place (" + ec.message() + ")");
  committed_ = true;
}

std::string RunFolder::default_path(const std::string& deployment_name) {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y%m%dT%H%M%SZ", &utc);
  return (fs::path("runs") / (deployment_name + "-" + buf)).string();
}

namespace {

nlohmann::ordered_json num(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json rms_or_null(const RmsMax& x) {
  return x.count() ? num(x.rms()) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json max_or_null(const RmsMax& x) {
  return x.count() ? num(x.max()) : nlohmann::ordered_json(nullptr);
}

// More axes than one: each metric per axis (`..._axes`, a list) and as the norm of the vector
// (`..._norm`); the single-axis keys above then hold the norms too.
void add_axis_metrics(nlohmann::ordered_json& mt, const TrackingMetrics& m) {
  using J = nlohmann::ordered_json;
  const auto list = [&m](auto metric) {
    J l = J::array();
    for (const AxisMetrics& a : m.axes) l.push_back(metric(a));
    return l;
  };
  mt["axes"] = m.axes.size();
  mt["rms_xm_minus_xs_m_axes"] =
      list([](const AxisMetrics& a) { return rms_or_null(a.xm_minus_xs); });
  mt["max_xm_minus_xs_m_axes"] =
      list([](const AxisMetrics& a) { return max_or_null(a.xm_minus_xs); });
  mt["rms_fh_minus_fe_contact_n_axes"] =
      list([](const AxisMetrics& a) { return rms_or_null(a.fh_minus_fe); });
  mt["rms_fh_minus_fe_steady_n_axes"] =
      list([](const AxisMetrics& a) { return rms_or_null(a.fh_minus_fe_steady); });
  mt["rms_xm_minus_xs_m_norm"] = rms_or_null(m.xm_minus_xs);
  mt["max_xm_minus_xs_m_norm"] = max_or_null(m.xm_minus_xs);
  mt["rms_fh_minus_fe_contact_n_norm"] = rms_or_null(m.fh_minus_fe);
  mt["rms_fh_minus_fe_steady_n_norm"] = rms_or_null(m.fh_minus_fe_steady);
  mt["rms_contact_force_n_norm"] = rms_or_null(m.contact_force);
}

}  // namespace

nlohmann::ordered_json summary(const Deployment& d, const SimResult& r, double wall_time_s,
                               const std::string& mode) {
  using J = nlohmann::ordered_json;
  const TrackingMetrics& m = r.metrics;
  J s;
  s["deployment"] = d.name;
  s["source"] = d.source_path;
  s["mode"] = mode;
  s["duration_s"] = num(d.duration_s);
  s["simulated_s"] = num(r.simulated_s);
  s["wall_time_s"] = num(wall_time_s);
  s["realtime_factor"] = num(wall_time_s > 0 ? r.simulated_s / wall_time_s : 0.0);
  s["diverged"] = r.diverged;
  s["diverged_at_s"] = r.diverged_at_s ? num(*r.diverged_at_s) : J(nullptr);
  s["divergence_reason"] = r.diverged ? J(r.divergence_reason) : J(nullptr);
  s["delay_model"] = d.delay_model.empty() ? J(nullptr) : J(d.delay_model);
  s["relay"] = d.relay_description;
  J& mt = s["metrics"];
  mt["from_s"] = num(d.metrics_from_s);
  mt["rms_xm_minus_xs_m"] = rms_or_null(m.xm_minus_xs);
  mt["max_xm_minus_xs_m"] = max_or_null(m.xm_minus_xs);
  mt["rms_xm_minus_xt_m"] = rms_or_null(m.xm_minus_xt);
  mt["max_xm_minus_xt_m"] = max_or_null(m.xm_minus_xt);
  mt["rms_fh_minus_fe_contact_n"] = rms_or_null(m.fh_minus_fe);
  mt["max_fh_minus_fe_contact_n"] = max_or_null(m.fh_minus_fe);
  mt["rms_fh_minus_fe_steady_n"] = rms_or_null(m.fh_minus_fe_steady);
  mt["contact_samples"] = m.fh_minus_fe.count();
  mt["first_contact_s"] = m.first_contact_s >= 0 ? num(m.first_contact_s) : J(nullptr);
  mt["rms_delay_model_error_s"] = rms_or_null(m.delay_model_error);
  mt["max_delay_model_error_s"] = max_or_null(m.delay_model_error);
  mt["max_contact_force_n"] = max_or_null(m.contact_force);
  if (!m.axes.empty()) add_axis_metrics(mt, m);
  J& c = s["counters"];
  c["ticks"] = r.ticks;
  c["measurement_held"] = r.controller_held;
  c["stamp_non_monotonic"] = r.stamp_non_monotonic;
  c["stamp_from_future"] = r.stamp_from_future;
  c["commands_rejected_out_of_order"] = r.rejected_out_of_order;
  c["singular_input_holds"] = r.singular_input_holds;
  c["relay_overflows"] = r.relay_overflows;
  c["ticks_missing"] = r.ticks_missing;
  c["safe_episodes"] = r.safe_episodes;
  return s;
}

std::string summary_json(const Deployment& d, const SimResult& r, double wall_time_s,
                         const std::string& mode, const std::string& extra) {
  nlohmann::ordered_json s = summary(d, r, wall_time_s, mode);
  if (!extra.empty()) {
    const auto more = nlohmann::ordered_json::parse("{" + extra.substr(extra.find('"')) + "}");
    for (const auto& [k, v] : more.items()) s[k] = v;
  }
  return s.dump(2) + "\n";
}

}  // namespace tether::runtime
