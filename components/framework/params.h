// A component's parameters: a plain struct with defaults and one `visit` function that lists
// every field once (key, unit, description, constraints). That one list drives reading the
// YAML section (runtime/config), the resolved YAML, `tether components` and the docs, so a
// parameter cannot be read in one place and documented differently in another.
//
//   struct PdParams {
//     double kp = 400.0;
//     void visit(fw::Visit& v) { v.field("kp", kp, "N/m", "position gain").positive(); }
//   };
//
// Visitors are type-erased (ParamVisitor), so components compile against this header alone:
// they know no YAML and no DDS. Cross-field rules go in an optional `void validate() const`
// that throws ParamError with the dotted key.
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "common/param_error.h"
#include "model/delay_profile.h"
#include "model/raised_cosine.h"

namespace tether::fw {

// What the documentation and the error messages say about one field.
struct FieldInfo {
  std::string key;
  std::string unit;
  std::string doc;
};

// Constraints on the field just visited. A reading visitor checks them against the value it
// read (failing at the field's file:line); a describing visitor writes them down. The value
// rules (positive(), ...) apply to a number, or to every element of a list of numbers.
class Checks {
 public:
  virtual ~Checks() = default;
  // `holds` is evaluated by the caller on the field's value; `what` says the rule ("> 0").
  virtual Checks& rule(bool holds, const std::string& what) = 0;
  // No default: the field must be given (when `when` is true; `why` says when it must).
  virtual Checks& required(bool when = true, const std::string& why = "") = 0;

  Checks& positive() {
    return numbers([](double x) { return x > 0.0; }, "> 0");
  }
  Checks& negative() {
    return numbers([](double x) { return x < 0.0; }, "< 0");
  }
  Checks& non_negative() {
    return numbers([](double x) { return x >= 0.0; }, ">= 0");
  }
  Checks& range(double lo, double hi) {
    return numbers([lo, hi](double x) { return x >= lo && x <= hi; },
                   "in [" + to_text(lo) + ", " + to_text(hi) + "]");
  }
  Checks& whole() {
    return numbers([](double x) { return x == static_cast<double>(static_cast<long long>(x)); },
                   "a whole number");
  }
  Checks& one_of(const std::vector<std::string>& choices);
  // A delay field the controller relies on: dd/dt < 1 over the run (the paper's (16)).
  virtual Checks& causal() { return rule(true, "dd/dt < 1 over the run"); }
  // The field may be given only when `allowed`; otherwise giving it is an error saying `why`.
  virtual Checks& only_if(bool allowed, const std::string& why) {
    (void)allowed;
    (void)why;
    return *this;
  }

  // Set by the visitor: what the value rules look at.
  void look_at(const double* num, const std::vector<double>* list, const std::string* text) {
    num_ = num;
    list_ = list;
    text_ = text;
  }

 private:
  template <class F>
  Checks& numbers(F ok, const std::string& what) {
    bool holds = true;
    if (num_) holds = ok(*num_);
    if (list_) {
      for (double x : *list_) holds = holds && ok(x);
    }
    return rule(holds, what);
  }
  const double* num_ = nullptr;
  const std::vector<double>* list_ = nullptr;
  const std::string* text_ = nullptr;
};

// A delay profile given in a deployment (constant, cosine, expression, trace). The reading
// visitor parses it (relative trace paths against the deployment's folder).
struct DelaySpec {
  std::shared_ptr<const model::DelayProfile> profile;
  std::string description;  // as the summary states it
};

// A pair of one-way delays, tau1 (commands) and tau2 (measurements): given as
// {round_trip: SPEC, split: s} (tau1 = s d, tau2 = (1 - s) d) or {tau1: SPEC, tau2: SPEC}, or
// the word `relay` where a field allows it (the delays the relay imposes).
struct DelaySplit {
  std::shared_ptr<const model::DelayProfile> tau1;
  std::shared_ptr<const model::DelayProfile> tau2;
  std::string description;
  bool relay = false;
};

class ParamVisitor {
 public:
  virtual ~ParamVisitor() = default;
  virtual Checks& field(const FieldInfo& f, double& v) = 0;
  virtual Checks& field(const FieldInfo& f, bool& v) = 0;
  virtual Checks& field(const FieldInfo& f, std::string& v) = 0;
  // A list of numbers; `size` 0: any length.
  // size: the list's length; 0: any length; kPerAxis: a number or a list (one per axis).
  virtual Checks& field(const FieldInfo& f, std::vector<double>& v, std::size_t size) = 0;
  // A list of [a, b] pairs (knots, windows).
  virtual Checks& field(const FieldInfo& f, std::vector<std::array<double, 2>>& v) = 0;
  virtual Checks& field(const FieldInfo& f, DelaySpec& v) = 0;
  virtual Checks& field(const FieldInfo& f, DelaySplit& v) = 0;
  // A nested mapping whose fields `inner` visits.
  virtual Checks& group(const FieldInfo& f, const std::function<void(ParamVisitor&)>& inner) = 0;
  // True while reading a deployment (profiles may set defaults between fields).
  virtual bool reading() const { return false; }
  // Reading: whether the mapping being visited is in the file (a group may be absent).
  virtual bool present() const { return false; }
};

// The size of a per-axis field: one number (the same on every axis) or a list of one per
// axis. The axis count is the deployment's (Setup::axes()); a component checks the length
// against it when it is built (require_per_axis), since parameters are read before it.
inline constexpr std::size_t kPerAxis = static_cast<std::size_t>(-1);

// Axis i of a per-axis field: its only value, or its i-th.
inline double per_axis(const std::vector<double>& v, std::size_t i) {
  return v.size() == 1 ? v[0] : v[i];
}

// What a Params struct's visit() calls: the visitor plus typed conveniences.
class Visit {
 public:
  explicit Visit(ParamVisitor& v) : v_(v) {}
  Checks& field(const std::string& key, double& v, const std::string& unit,
                const std::string& doc) {
    return v_.field({key, unit, doc}, v);
  }
  Checks& field(const std::string& key, bool& v, const std::string& doc) {
    return v_.field({key, "", doc}, v);
  }
  Checks& field(const std::string& key, std::string& v, const std::string& doc) {
    return v_.field({key, "", doc}, v);
  }
  Checks& field(const std::string& key, std::vector<double>& v, std::size_t size,
                const std::string& unit, const std::string& doc) {
    return v_.field({key, unit, doc}, v, size);
  }
  Checks& field(const std::string& key, std::vector<std::array<double, 2>>& v,
                const std::string& unit, const std::string& doc) {
    return v_.field({key, unit, doc}, v);
  }
  Checks& field(const std::string& key, DelaySpec& v, const std::string& doc) {
    return v_.field({key, "s", doc}, v);
  }
  Checks& field(const std::string& key, DelaySplit& v, const std::string& doc) {
    return v_.field({key, "s", doc}, v);
  }
  // A fixed-size Eigen-like vector (size(), operator()(i)), read as a list of numbers.
  template <class Vec>
  Checks& vector(const std::string& key, Vec& v, const std::string& unit, const std::string& doc);
  // A nested struct with its own visit(Visit&).
  template <class P>
  Checks& group(const std::string& key, P& p, const std::string& doc) {
    return v_.group({key, "", doc}, [&p](ParamVisitor& inner) {
      Visit vi(inner);
      p.visit(vi);
    });
  }
  bool reading() const { return v_.reading(); }
  bool present() const { return v_.present(); }
  ParamVisitor& raw() { return v_; }

 private:
  ParamVisitor& v_;
};

// A fixed-size vector is read through a std::vector of its size and copied back before the
// caller's rules run, so they see the values read.
template <class Vec>
Checks& Visit::vector(const std::string& key, Vec& v, const std::string& unit,
                      const std::string& doc) {
  // Lives until the next call on this thread: the caller's rules read it right after.
  thread_local std::vector<double> tmp;
  const auto n = static_cast<std::size_t>(v.size());
  tmp.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) tmp[i] = v(static_cast<long>(i));
  Checks& c = v_.field({key, unit, doc}, tmp, n);
  for (std::size_t i = 0; i < n; ++i) v(static_cast<long>(i)) = tmp[i];
  return c;
}

struct ChannelSettings;  // framework/channel_host.h

// Type erasure for the registry and the hosts: a component's parameters of any type.
class ParamsBase {
 public:
  virtual ~ParamsBase() = default;
  virtual void visit(ParamVisitor& v) = 0;
  virtual void validate() const = 0;
  virtual std::unique_ptr<ParamsBase> clone() const = 0;
  // A relay's parameters: the channels the graph routes through it (else nullptr).
  virtual ChannelSettings* channel_settings() { return nullptr; }
};

namespace detail {
template <class P, class = void>
struct HasValidate : std::false_type {};
template <class P>
struct HasValidate<P, std::void_t<decltype(std::declval<const P&>().validate())>> : std::true_type {
};
}  // namespace detail

template <class P>
class ParamsOf final : public ParamsBase {
 public:
  ParamsOf() = default;
  explicit ParamsOf(P p) : value(std::move(p)) {}
  void visit(ParamVisitor& v) override {
    Visit vi(v);
    value.visit(vi);
  }
  void validate() const override {
    if constexpr (detail::HasValidate<P>::value) value.validate();
  }
  std::unique_ptr<ParamsBase> clone() const override {
    return std::make_unique<ParamsOf<P>>(value);
  }
  ChannelSettings* channel_settings() override {
    if constexpr (std::is_base_of_v<ChannelSettings, P>) {
      return &value;
    } else {
      return nullptr;
    }
  }
  P value;
};

// Knots as the visitor reads them ([t, value] pairs) and as the model wants them.
std::vector<model::Knot> to_knots(const std::vector<std::array<double, 2>>& pairs);

}  // namespace tether::fw
