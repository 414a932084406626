#include "runtime/run_folder.h"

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

std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) continue;
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string summary_json(const Deployment& d, const SimResult& r, double wall_time_s,
                         const std::string& mode, const std::string& extra) {
  const TrackingMetrics& m = r.metrics;
  const auto rms_or_null = [](const RmsMax& x) { return x.count() ? num(x.rms()) : "null"; };
  const auto max_or_null = [](const RmsMax& x) { return x.count() ? num(x.max()) : "null"; };
  const char* model = d.controller.delay_model == DelayModelKind::kKnown      ? "known"
                      : d.controller.delay_model == DelayModelKind::kMeasured ? "measured"
                                                                              : "constant";
  std::ostringstream os;
  os << "{\n"
     << "  \"deployment\": " << quoted(d.name) << ",\n"
     << "  \"source\": " << quoted(d.source_path) << ",\n"
     << "  \"mode\": " << quoted(mode) << ",\n"
     << "  \"duration_s\": " << num(d.duration_s) << ",\n"
     << "  \"simulated_s\": " << num(r.simulated_s) << ",\n"
     << "  \"wall_time_s\": " << num(wall_time_s) << ",\n"
     << "  \"realtime_factor\": " << num(wall_time_s > 0 ? r.simulated_s / wall_time_s : 0.0)
     << ",\n"
     << "  \"diverged\": " << (r.diverged ? "true" : "false") << ",\n"
     << "  \"diverged_at_s\": " << (r.diverged_at_s ? num(*r.diverged_at_s) : "null") << ",\n"
     << "  \"divergence_reason\": "
     << (r.diverged ? quoted(r.divergence_reason) : std::string("null")) << ",\n"
     << "  \"delay_model\": \"" << model << "\",\n"
     << "  \"relay\": " << quoted(d.relay_description) << ",\n"
     << "  \"metrics\": {\n"
     << "    \"from_s\": " << num(d.metrics_from_s) << ",\n"
     << "    \"rms_xm_minus_xs_m\": " << rms_or_null(m.xm_minus_xs) << ",\n"
     << "    \"max_xm_minus_xs_m\": " << max_or_null(m.xm_minus_xs) << ",\n"
     << "    \"rms_xm_minus_xt_m\": " << rms_or_null(m.xm_minus_xt) << ",\n"
     << "    \"max_xm_minus_xt_m\": " << max_or_null(m.xm_minus_xt) << ",\n"
     << "    \"rms_fh_minus_fe_contact_n\": " << rms_or_null(m.fh_minus_fe) << ",\n"
     << "    \"max_fh_minus_fe_contact_n\": " << max_or_null(m.fh_minus_fe) << ",\n"
     << "    \"rms_fh_minus_fe_steady_n\": " << rms_or_null(m.fh_minus_fe_steady) << ",\n"
     << "    \"contact_samples\": " << m.fh_minus_fe.count() << ",\n"
     << "    \"first_contact_s\": " << (m.first_contact_s >= 0 ? num(m.first_contact_s) : "null")
     << ",\n"
     << "    \"rms_delay_model_error_s\": " << rms_or_null(m.delay_model_error) << ",\n"
     << "    \"max_delay_model_error_s\": " << max_or_null(m.delay_model_error) << "\n"
     << "  },\n"
     << "  \"counters\": {\n"
     << "    \"ticks\": " << r.ticks << ",\n"
     << "    \"measurement_held\": " << r.controller_held << ",\n"
     << "    \"stamp_non_monotonic\": " << r.stamp_non_monotonic << ",\n"
     << "    \"stamp_from_future\": " << r.stamp_from_future << ",\n"
     << "    \"commands_rejected_out_of_order\": " << r.rejected_out_of_order << ",\n"
     << "    \"singular_input_holds\": " << r.singular_input_holds << ",\n"
     << "    \"relay_overflows\": " << r.relay_overflows << ",\n"
     << "    \"ticks_missing\": " << r.ticks_missing << "\n"
     << "  }" << extra << "\n"
     << "}\n";
  return os.str();
}

}  // namespace tether::runtime
