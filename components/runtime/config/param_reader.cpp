#include "runtime/config/param_reader.h"

#include <cstdlib>

#include "runtime/config/delay_specs.h"

namespace tether::runtime {
namespace {

// The rules of the field just read, failing at its key.
class FieldChecks final : public fw::Checks {
 public:
  void reset(const MapReader* m, std::string key, bool given, std::string got,
             const model::DelayProfile* a = nullptr, const model::DelayProfile* b = nullptr) {
    m_ = m;
    key_ = std::move(key);
    given_ = given;
    got_ = std::move(got);
    profiles_[0] = a;
    profiles_[1] = b;
    look_at(nullptr, nullptr, nullptr);
  }
  fw::Checks& rule(bool holds, const std::string& what) override {
    if (m_ && given_ && !holds) m_->fail(key_, "must be " + what + " (got " + got_ + ")");
    return *this;
  }
  fw::Checks& required(bool when, const std::string& why) override {
    if (m_ && when && !given_) m_->missing(key_, why);
    return *this;
  }
  fw::Checks& only_if(bool allowed, const std::string& why) override {
    if (m_ && given_ && !allowed) m_->fail(key_, why);
    return *this;
  }
  fw::Checks& causal() override {
    for (const model::DelayProfile* p : profiles_) {
      if (m_ && given_ && p) check_profile(*m_, key_, *p, horizon_ + 1.0, period_, true);
    }
    return *this;
  }
  double horizon_ = 0.0;
  double period_ = 1e-3;

 private:
  const MapReader* m_ = nullptr;
  std::string key_;
  bool given_ = false;
  std::string got_;
  const model::DelayProfile* profiles_[2] = {nullptr, nullptr};
};

std::string scalar_text(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

class ParamReader final : public fw::ParamVisitor {
 public:
  // `m` null: the group is absent; fields keep their defaults and nothing is required.
  ParamReader(const MapReader* m, const ReadContext& ctx, std::set<std::string>& given,
              std::string prefix)
      : m_(m), ctx_(ctx), given_(given), prefix_(std::move(prefix)) {
    checks_.horizon_ = ctx.horizon_s;
    checks_.period_ = ctx.period_s;
  }
  bool reading() const override { return true; }
  bool present() const override { return m_ != nullptr; }

  fw::Checks& field(const fw::FieldInfo& f, double& v) override {
    if (begin(f)) v = m_->number(f.key);
    checks_.look_at(&v, nullptr, nullptr);
    return checks_;
  }
  fw::Checks& field(const fw::FieldInfo& f, bool& v) override {
    if (begin(f)) v = m_->boolean_or(f.key, v);
    return checks_;
  }
  fw::Checks& field(const fw::FieldInfo& f, std::string& v) override {
    if (begin(f)) v = m_->text(f.key);
    checks_.look_at(nullptr, nullptr, &v);
    return checks_;
  }
  fw::Checks& field(const fw::FieldInfo& f, std::vector<double>& v, std::size_t size) override {
    if (begin(f)) {
      if (size == fw::kPerAxis) {  // a number (every axis) or a non-empty list
        v = m_->node(f.key).IsScalar() ? std::vector<double>{m_->number(f.key)}
                                       : any_numbers(f.key);
        if (v.empty()) m_->fail(f.key, "needs a number, or one per axis");
      } else {
        v = size > 0 ? m_->numbers(f.key, size) : any_numbers(f.key);
      }
    }
    checks_.look_at(nullptr, &v, nullptr);
    return checks_;
  }
  fw::Checks& field(const fw::FieldInfo& f, std::vector<std::array<double, 2>>& v) override {
    if (begin(f)) v = pairs(f);
    return checks_;
  }
  fw::Checks& field(const fw::FieldInfo& f, fw::DelaySpec& v) override {
    if (begin(f)) {
      v.profile = parse_delay(*m_, f.key, ctx_.base);
      v.description = v.profile->describe();
      check_profile(*m_, f.key, *v.profile, ctx_.horizon_s, ctx_.period_s, false);
      reset_checks(f, v.profile.get(), nullptr);
    }
    return checks_;
  }
  fw::Checks& field(const fw::FieldInfo& f, fw::DelaySplit& v) override {
    if (begin(f)) {
      const YAML::Node n = m_->node(f.key);
      if (n.IsScalar() && n.Scalar() == "relay") {
        v = fw::DelaySplit{};
        v.relay = true;
      } else {
        const MapReader sm = m_->map(f.key);
        v = parse_split(sm, ctx_.base);
        sm.finish();
        reset_checks(f, v.tau1.get(), v.tau2.get());
      }
    }
    return checks_;
  }
  fw::Checks& group(const fw::FieldInfo& f,
                    const std::function<void(ParamVisitor&)>& inner) override {
    const bool given = begin(f);
    if (given) {
      const MapReader sub = m_->map(f.key);
      ParamReader r(&sub, ctx_, given_, prefix_ + f.key + ".");
      inner(r);
      sub.finish();
    } else {
      ParamReader r(nullptr, ctx_, given_, prefix_ + f.key + ".");
      inner(r);
    }
    reset_checks(f, nullptr, nullptr, given);
    return checks_;
  }

 private:
  // Marks the key used; true when the section gives it (and it is not null).
  bool begin(const fw::FieldInfo& f) {
    const bool given = m_ && m_->has(f.key) && !m_->yaml()[f.key].IsNull();
    if (m_) m_->mark_used(f.key);
    if (given) given_.insert(prefix_ + f.key);
    reset_checks(f, nullptr, nullptr, given);
    return given;
  }
  void reset_checks(const fw::FieldInfo& f, const model::DelayProfile* a,
                    const model::DelayProfile* b, bool given = true) {
    const std::string got = m_ && m_->has(f.key) ? scalar_text(m_->yaml()[f.key]) : "";
    checks_.reset(m_, f.key, m_ ? given : false, got, a, b);
  }
  std::vector<double> any_numbers(const std::string& key) const {
    const YAML::Node n = m_->node(key);
    if (!n.IsSequence()) m_->source().fail(n, m_->key_path(key), "must be a list of numbers");
    std::vector<double> out;
    for (std::size_t i = 0; i < n.size(); ++i) {
      out.push_back(
          as_number(m_->source(), n[i], m_->key_path(key) + "[" + std::to_string(i) + "]"));
    }
    return out;
  }
  std::vector<std::array<double, 2>> pairs(const fw::FieldInfo& f) const {
    const YAML::Node n = m_->node(f.key);
    const std::string what = "[" + (f.unit.empty() ? std::string("a, b") : f.unit) + "]";
    if (!n.IsSequence()) m_->source().fail(n, m_->key_path(f.key), "must be a list of " + what);
    std::vector<std::array<double, 2>> out;
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string k = m_->key_path(f.key) + "[" + std::to_string(i) + "]";
      if (!n[i].IsSequence() || n[i].size() != 2) m_->source().fail(n[i], k, "must be " + what);
      out.push_back({as_number(m_->source(), n[i][0], k), as_number(m_->source(), n[i][1], k)});
    }
    return out;
  }

  const MapReader* m_;
  const ReadContext& ctx_;
  std::set<std::string>& given_;
  std::string prefix_;
  FieldChecks checks_;
};

// The node a dotted key with list indices ("intent[3]", "schedule.lambda_min") points at,
// as deep as the section has it.
YAML::Node node_at(const YAML::Node& section, const std::string& key) {
  YAML::Node n = section;
  std::size_t i = 0;
  while (i < key.size()) {
    const std::size_t end = key.find_first_of(".[", i);
    const std::string part = key.substr(i, end == std::string::npos ? std::string::npos : end - i);
    if (!part.empty()) {
      if (!n.IsMap() || !n[part].IsDefined()) return n;
      n.reset(n[part]);
    }
    if (end == std::string::npos) break;
    if (key[end] == '[') {
      const std::size_t close = key.find(']', end);
      const long idx = std::strtol(key.c_str() + end + 1, nullptr, 10);
      if (!n.IsSequence() || idx < 0 || static_cast<std::size_t>(idx) >= n.size()) return n;
      n.reset(n[static_cast<std::size_t>(idx)]);
      i = close == std::string::npos ? key.size() : close + 1;
      if (i < key.size() && key[i] == '.') ++i;
    } else {
      i = end + 1;
    }
  }
  return n;
}

}  // namespace

std::set<std::string> read_params(const MapReader& section, fw::ParamsBase& params,
                                  const ReadContext& ctx) {
  std::set<std::string> given;
  ParamReader r(&section, ctx, given, "");
  params.visit(r);
  section.finish();
  return given;
}

void validate_params(const MapReader& section, const fw::ParamsBase& params) {
  validate_with(section, [&params] { params.validate(); });
}

void validate_with(const MapReader& section, const std::function<void()>& check) {
  try {
    check();
  } catch (const ParamError& e) {
    section.source().fail(node_at(section.yaml(), e.key()), section.key_path(e.key()), e.what());
  }
}

}  // namespace tether::runtime
