#pragma once

#include "environment/environment.h"
#include "operator/operator.h"
#include "runtime/dds/component_app.h"
#include "runtime/dds/table.h"

namespace tether::dds {

class OperatorApp final : public ComponentApp {
 public:
  OperatorApp(const runtime::Deployment& d, const std::string& run_dir);

 private:
  bool matched() const override { return out_.matched() > 0; }
  void tick(long k, double t) override;
  std::string finish(const std::string& csv) override;

  Operator op_;
  Writer<tether_msgs::OperatorForce, tether_msgs::OperatorForcePubSubType> out_;
  tether_msgs::OperatorForce msg_;
  Table table_;
};

class EnvironmentApp final : public ComponentApp {
 public:
  EnvironmentApp(const runtime::Deployment& d, const std::string& run_dir);

 private:
  bool matched() const override { return out_.matched() > 0; }
  void tick(long k, double t) override;
  std::string finish(const std::string& csv) override;

  Environment env_;
  Writer<tether_msgs::EnvironmentForce, tether_msgs::EnvironmentForcePubSubType> out_;
  tether_msgs::EnvironmentForce msg_;
};

}  // namespace tether::dds
