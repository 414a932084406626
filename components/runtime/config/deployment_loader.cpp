#include "runtime/config/deployment_loader.h"

#include "model/device_dynamics.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/param_error.h"
#include "runtime/config/deployment_dds.h"
#include "runtime/config/deployment_topology.h"
#include "runtime/config/graph_form.h"
#include "runtime/config/param_reader.h"
#include "runtime/config/shorthand.h"
#include "runtime/graph/graph.h"

namespace tether::runtime {
namespace fs = std::filesystem;
namespace {

// The name becomes a folder under runs/ and a line of deployment.resolved.yaml: one file
// name, nothing that could climb out of runs/ or end a comment line.
void check_name(const MapReader& top, const std::string& name) {
  bool control = false;
  for (const char c : name) control = control || static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
  if (name.empty() || name == "." || name == ".." ||
      name.find_first_of("/\\") != std::string::npos || control) {
    top.fail("name",
             "must be a file name: no path separator or control character (got '" + name + "')");
  }
}

// Everything a run sizes from duration / period (the profile checks' sampling, each
// component's table, the recording) is refused here past this many ticks, before anything
// is allocated: 1e9 ticks is 11.6 days at 1 kHz, and a recording of about 400 GB (about 400
// bytes a row in the paper's 30-odd columns). `tether sim` refuses much less than that when
// it would record every tick (tools/tether/record_option.h).
constexpr double kMaxTicks = 1e9;

void parse_timing(const MapReader& top, Deployment& d) {
  const Source& src = top.source();
  d.period_s = top.number_or("period_s", 1e-3);
  if (!(d.period_s > 0.0)) top.fail("period_s", "must be > 0 (got " + to_text(d.period_s) + ")");
  d.duration_s = top.number("duration_s");
  if (!(d.duration_s > 0.0)) {
    top.fail("duration_s", "must be > 0 (got " + to_text(d.duration_s) + ")");
  }
  const double ticks = d.duration_s / d.period_s;
  if (!(ticks <= kMaxTicks)) {
    top.fail("duration_s", "too long: " + to_text(d.duration_s) + " s at period_s " +
                               to_text(d.period_s) + " s is " + to_text(ticks) +
                               " ticks (a recording.csv of as many rows, some " +
                               to_text(ticks * 4e-10) +
                               " TB in the paper's columns); a run has at most 1e+09 ticks");
  }
  const double axes = top.number_or("axes", 1.0);
  if (!model::is_axis_count(axes)) {
    top.fail("axes", "must be a whole number in [1, " + std::to_string(model::kMaxAxes) +
                         "] (got " + to_text(axes) + ")");
  }
  d.axes = static_cast<std::size_t>(axes);
  d.metrics_from_s = top.number_or("metrics_from_s", 1.0);
  if (top.has("steady_windows")) {
    const YAML::Node w = top.node("steady_windows");
    if (!w.IsSequence()) src.fail(w, "steady_windows", "must be a list of [from, to]");
    for (std::size_t i = 0; i < w.size(); ++i) {
      const std::string k = "steady_windows[" + std::to_string(i) + "]";
      if (!w[i].IsSequence() || w[i].size() != 2) src.fail(w[i], k, "must be [from, to]");
      const double a = as_number(src, w[i][0], k);
      const double b = as_number(src, w[i][1], k);
      if (!(b > a))
        src.fail(w[i], k, "needs from < to (got [" + to_text(a) + ", " + to_text(b) + "])");
      d.steady_windows.emplace_back(a, b);
    }
  }
  if (top.has("divergence")) {
    const MapReader m = top.map("divergence");
    d.divergence.max_position_m = m.number_or("max_position_m", d.divergence.max_position_m);
    d.divergence.max_command_n = m.number_or("max_command_n", d.divergence.max_command_n);
    m.finish();
  }
  d.lockstep = top.boolean_or("lockstep", false);
}

// Each instance's section, where its `host:` is (taken out by parse_topology).
std::vector<PlacedSection> sections(const MapReader& top, YAML::Node root, bool graph_form) {
  std::vector<PlacedSection> out;
  if (graph_form) {
    YAML::Node comps = root["components"];
    if (!comps.IsMap()) return out;
    for (auto kv : comps) {
      const std::string name = kv.first.as<std::string>();
      out.push_back({name, comps[name], "components." + name});
    }
    return out;
  }
  (void)top;
  for (const std::string& s : shorthand_sections()) out.push_back({s, root[s], s});
  return out;
}

// "name[3]" -> ("name", 3); a part without an index gives -1.
std::pair<std::string, long> split_index(const std::string& key, const std::string& part) {
  const auto open = part.find('[');
  if (open == std::string::npos) return {part, -1};
  const std::string digits = part.substr(open + 1, part.size() - open - 2);
  if (part.back() != ']' || open == 0 || digits.empty() || digits.size() > 9 ||
      digits.find_first_not_of("0123456789") != std::string::npos) {
    throw DeploymentError("--set " + key + ": '" + part + "' is neither a key nor KEY[INDEX]");
  }
  return {part.substr(0, open), std::stol(digits)};
}

// One --set: walks the dotted path (a part may index a list: connections[2].delay), creating
// mappings that are missing, and puts the value at its end.
void set_path(YAML::Node root, const std::string& key, const YAML::Node& value) {
  YAML::Node cur = root;
  std::size_t start = 0;
  while (true) {
    const auto dot = key.find('.', start);
    const auto [part, index] = split_index(key, key.substr(start, dot - start));
    if (part.empty()) throw DeploymentError("--set " + key + ": empty key component");
    if (index >= 0) {
      const YAML::Node list = cur[part];
      if (!list.IsSequence() || static_cast<std::size_t>(index) >= list.size()) {
        throw DeploymentError("--set " + key + ": '" + part + "' has no element " +
                              std::to_string(index) +
                              (list.IsSequence() ? " (it has " + std::to_string(list.size()) + ")"
                                                 : " (it is not a list)"));
      }
    }
    if (dot == std::string::npos) {
      if (index >= 0) {
        YAML::Node list = cur[part];
        list[static_cast<std::size_t>(index)] = value;
      } else {
        cur[part] = value;
      }
      return;
    }
    YAML::Node next = index >= 0 ? cur[part][static_cast<std::size_t>(index)] : cur[part];
    if (next.IsDefined() && !next.IsMap()) {
      throw DeploymentError("--set " + key + ": '" + key.substr(start, dot - start) +
                            "' is not a mapping");
    }
    cur.reset(next);
    start = dot + 1;
  }
}

}  // namespace

YAML::Node load_tree(const std::string& path, const std::vector<std::string>& overrides,
                     Source& source) {
  source.file = path;
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    const fs::path inside = fs::path(path) / "deployment.resolved.yaml";
    throw DeploymentError(path + ": is a directory, not a deployment file" +
                          (fs::is_regular_file(inside, ec)
                               ? " (a run folder? its deployment is " + inside.string() + ")"
                               : std::string()));
  }
  std::ifstream in(path);
  if (!in) throw DeploymentError(path + ": cannot open deployment file");
  YAML::Node root;
  try {
    root = YAML::Load(in);
  } catch (const YAML::ParserException& e) {
    throw DeploymentError(path + ":" + std::to_string(e.mark.line + 1) +
                          ": YAML syntax error: " + e.msg);
  } catch (const std::exception& e) {  // a stream that opened but cannot be read
    throw DeploymentError(path + ": cannot read deployment file (" + e.what() + ")");
  }
  if (!root.IsMap()) throw DeploymentError(path + ": the top level must be a mapping");
  check_unique_keys(source, root);
  for (const std::string& o : overrides) {
    const auto eq = o.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw DeploymentError("--set " + o + ": expected KEY=VALUE");
    }
    const std::string key = o.substr(0, eq);
    YAML::Node value;
    try {
      value = YAML::Load(o.substr(eq + 1));
    } catch (const YAML::ParserException& e) {
      throw DeploymentError("--set " + key + ": value is not valid YAML: " + e.msg);
    }
    set_path(root, key, value);
    source.overridden.insert(key);
  }
  return root;
}

Deployment load_deployment(const std::string& path, const std::vector<std::string>& overrides) {
  Source src;
  const YAML::Node root = load_tree(path, overrides, src);
  const fs::path base = fs::path(path).parent_path();
  const MapReader top(src, root, "");
  Deployment d;
  d.source_path = path;
  const bool graph_form = top.has("components");
  if (graph_form) {
    for (const std::string& s : shorthand_sections()) {
      if (top.has(s)) {
        top.fail(s,
                 "a deployment with components: declares every component there (this "
                 "section belongs to the six-section form)");
      }
    }
  }
  // First: it takes each component's `host:` out of its section.
  d.topology = parse_topology(top, sections(top, root, graph_form));
  d.name = top.text_or("name", fs::path(path).stem().string());
  check_name(top, d.name);
  parse_timing(top, d);
  d.dds = parse_dds(top, base.string(), d.topology.distributed(), graph_form);
  const ReadContext ctx{base, d.duration_s, d.period_s};
  if (graph_form) {
    parse_components(top, ctx, d);
    parse_connections(top, ctx, d);
    read_graph_relay_faults(top.map("components"), ctx, d);
    parse_recording(top, d);
  } else {
    expand_shorthand(top, ctx, d);
  }
  for (InstanceSpec& i : d.components) {
    if (const Host* h = d.topology.host_of(i.name)) i.host = h->name;
  }
  top.finish();
  const Graph check(d);  // the wiring, before anything starts
  d.files_read = src.files_read;
  return d;
}

const InstanceSpec* Deployment::find(const std::string& instance) const {
  for (const auto& c : components) {
    if (c.name == instance) return &c;
  }
  return nullptr;
}

std::vector<std::string> Deployment::instance_names() const {
  std::vector<std::string> out;
  for (const auto& c : components) out.push_back(c.name);
  return out;
}

long Deployment::ticks() const {
  return static_cast<long>(std::llround(duration_s / period_s));
}

}  // namespace tether::runtime
