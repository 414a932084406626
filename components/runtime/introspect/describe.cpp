#include "runtime/introspect/describe.h"

#include <spdlog/sinks/null_sink.h>
#include <spdlog/spdlog.h>

#include <sstream>
#include <stdexcept>

#include "common/param_error.h"
#include "framework/param_find.h"

namespace tether::runtime {
namespace {

// The loader's own formatting of a value, as its errors print it.
std::string num(double v) {
  return to_text(v);
}

std::string list(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + num(v[i]);
  return s + "]";
}

// One line per parameter: dotted key, default, unit, meaning.
class ParamLister final : public fw::WalkVisitor {
 public:
  using WalkVisitor::field;
  fw::Checks& field(const fw::FieldInfo& f, double& v) override { return add(f, num(v)); }
  fw::Checks& field(const fw::FieldInfo& f, bool& v) override {
    return add(f, v ? "true" : "false");
  }
  fw::Checks& field(const fw::FieldInfo& f, std::string& v) override {
    return add(f, v.empty() ? "\"\"" : v);
  }
  fw::Checks& field(const fw::FieldInfo& f, std::vector<double>& v, std::size_t size) override {
    if (size == fw::kPerAxis) return add(f, (v.size() == 1 ? num(v[0]) : list(v)) + " (per axis)");
    return add(f, v.empty() ? "[]" : list(v));
  }
  fw::Checks& field(const fw::FieldInfo& f, std::vector<std::array<double, 2>>& v) override {
    return add(f, v.empty() ? "[]" : std::to_string(v.size()) + " pairs");
  }
  fw::Checks& field(const fw::FieldInfo& f, fw::DelaySpec& v) override {
    return add(f, v.profile ? v.description : "(required)");
  }
  fw::Checks& field(const fw::FieldInfo& f, fw::DelaySplit& v) override {
    return add(f, v.relay ? "relay" : (v.tau1 ? v.description : "(required)"));
  }
  fw::Checks& group(const fw::FieldInfo& f,
                    const std::function<void(fw::ParamVisitor&)>& inner) override {
    const std::string outer = prefix_;
    prefix_ += f.key + ".";
    inner(*this);
    prefix_ = outer;
    return ignore_;
  }
  std::ostringstream out;

 private:
  fw::Checks& add(const fw::FieldInfo& f, const std::string& value) {
    out << "    " << prefix_ << f.key << " = " << value;
    if (!f.unit.empty()) out << " [" << f.unit << "]";
    if (!f.doc.empty()) out << "  " << f.doc;
    out << "\n";
    return ignore_;
  }
  std::string prefix_;
};

std::string policy_text(const fw::InputPolicy& p) {
  if (!p.safe_when_stale) return "hold";
  const std::string age = p.max_age_s == fw::InputPolicy::kDeployment
                              ? "dds.max_input_age_s"
                              : num(p.max_age_s * 1e3) + " ms";
  const char* kind = p.safe_with_producer ? "guard" : p.value_used ? "measurement" : "watch";
  if (p.is_watch() && p.max_age_s == fw::InputPolicy::kDeployment) {
    return std::string(kind) +
           ", stale after the link's round trip within [dds.max_input_age_s, "
           "dds.max_input_age_cap_s]";
  }
  return std::string(kind) + ", stale after " + age;
}

void describe_ports(const fw::Setup& s, std::ostringstream& out) {
  out << "  phase " << num(s.phase()) << " of the period"
      << (s.is_realtime_only() ? ", real time only (tether sim refuses it)" : "") << "\n";
  out << "  inputs:\n";
  if (s.inputs().empty()) out << "    (none)\n";
  for (const auto& in : s.inputs()) {
    out << "    " << in->name() << " : " << in->type() << "  (" << policy_text(in->policy())
        << (in->is_optional() ? ", optional" : "") << ")  " << in->doc() << "\n";
  }
  out << "  outputs:\n";
  if (s.outputs().empty()) out << "    (none)\n";
  for (const auto& o : s.outputs()) {
    out << "    " << o->name() << " : " << o->type() << "  " << o->doc() << "\n";
  }
  out << "  signals:\n";
  if (s.signals().empty()) out << "    (none)\n";
  for (const auto& sig : s.signals()) {
    out << "    " << sig.name << (sig.unit.empty() ? "" : " [" + sig.unit + "]") << "  " << sig.doc
        << "\n";
  }
}

void describe_kind(const fw::KindInfo& k, std::ostringstream& out) {
  out << k.kind << ": " << k.summary << "\n";
  const std::unique_ptr<fw::ParamsBase> params = k.params();
  ParamLister lister;
  params->visit(lister);
  const std::string p = lister.out.str();
  out << "  parameters:\n" << (p.empty() ? "    (none)\n" : p);
  // Ports and signals as the component declares them, built once on its defaults.
  auto log =
      std::make_shared<spdlog::logger>(k.kind, std::make_shared<spdlog::sinks::null_sink_mt>());
  fw::Setup setup(k.kind, 0.001, log);
  try {
    params->validate();
    const std::unique_ptr<fw::Component> c = k.create(*params, setup);
    describe_ports(setup, out);
  } catch (const std::exception& e) {
    out << "  ports and signals: declared once its parameters are given (" << e.what() << ")\n";
  }
}

std::string host_of(const GraphNode& n) {
  return n.spec->host.empty() ? "" : "  on " + n.spec->host;
}

}  // namespace

std::string describe_kinds(const std::string& kind) {
  std::ostringstream out;
  const auto& reg = fw::Registry::instance();
  if (!kind.empty()) {
    const fw::KindInfo* k = reg.find(kind);
    if (!k) {
      const std::string near = reg.nearest(kind);
      throw std::invalid_argument("no component kind '" + kind + "'" +
                                  (near.empty() ? "" : " (did you mean '" + near + "'?)"));
    }
    describe_kind(*k, out);
    return out.str();
  }
  bool first = true;
  for (const fw::KindInfo* k : reg.all()) {
    if (!first) out << "\n";
    first = false;
    describe_kind(*k, out);
  }
  return out.str();
}

std::string graph_text(const Graph& g) {
  std::ostringstream out;
  out << g.deployment().name << ": " << g.nodes().size() << " components, " << g.edges().size()
      << " connections\n";
  out << "components, in schedule order:\n";
  for (std::size_t n : g.order()) {
    const GraphNode& node = g.nodes()[n];
    out << "  " << node.name() << "  (" << node.kind->kind << ", phase " << num(node.phase) << ")"
        << host_of(node) << "\n";
  }
  out << "connections:\n";
  for (const GraphEdge& e : g.edges()) {
    out << "  " << g.nodes()[e.from].name() << "." << e.out->name() << " -> "
        << g.nodes()[e.to].name() << "." << e.in->name() << "  [" << e.in->type() << ", topic "
        << e.topic;
    if (e.relay != GraphEdge::kNone) {
      out << ", through " << g.nodes()[e.relay].name() << " channel " << e.channel;
    }
    out << (e.same_tick ? ", same tick" : ", next tick") << "]\n";
  }
  return out.str();
}

std::string graph_dot(const Graph& g) {
  std::ostringstream out;
  out << "digraph \"" << g.deployment().name << "\" {\n"
      << "  rankdir=LR;\n  node [shape=box, fontname=\"Helvetica\"];\n"
      << "  edge [fontname=\"Helvetica\", fontsize=10];\n";
  for (const GraphNode& node : g.nodes()) {
    out << "  \"" << node.name() << "\" [label=\"" << node.name() << "\\n"
        << node.kind->kind << "\"];\n";
  }
  for (const GraphEdge& e : g.edges()) {
    out << "  \"" << g.nodes()[e.from].name() << "\" -> \"" << g.nodes()[e.to].name()
        << "\" [label=\"" << e.out->name() << " -> " << e.in->name();
    if (e.relay != GraphEdge::kNone) {
      out << "\\nvia " << g.nodes()[e.relay].name() << "\", style=dashed";
    } else {
      out << "\"";
    }
    out << "];\n";
  }
  out << "}\n";
  return out.str();
}

}  // namespace tether::runtime
