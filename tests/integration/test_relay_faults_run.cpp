// Relay faults when distributed: with a fixed seed, the relay process drops, duplicates and
// reorders the same samples as the lockstep simulator's relay. Each random decision is a hash
// of the seed, the channel, the fault and the sample's producer tick (framework/faults.h), so
// a distributed relay can differ from lockstep only on a sample it never received (the
// network lost it, or the relay was descheduled past the producer's next sample): per channel
// and per kind, the counts are equal when the relay took in every sample the producer sent,
// and differ by at most the samples it missed otherwise. With one random stream per channel,
// as the relay first had, a single missed sample would shift every later decision.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "runtime/sim/lockstep_executor.h"
#include "support/paper.h"
#include "support/process.h"

namespace tether {
namespace {
namespace fs = std::filesystem;

constexpr int kDomainRelayFaults = 51;

// Every random fault kind, on every channel, in the first half of a 6 s run of the soak
// deployment (the robust controller on measured stamps, made for faults).
const std::vector<std::string> kSets = {
    "duration_s=6", "relay.fault_seed=7",
    "relay.faults=[{at: 1.5, kind: loss, duration: 2, probability: 0.3},"
    " {at: 2, kind: duplicate, duration: 2, probability: 0.5},"
    " {at: 3, kind: reorder, duration: 1.5, probability: 0.3, by_s: 0.004}]"};

constexpr fw::FaultKind kRandomKinds[] = {fw::FaultKind::kLoss, fw::FaultKind::kDuplicate,
                                          fw::FaultKind::kReorder};

TEST(RelayFaultsRun, DropDuplicateAndReorderTheSameSamplesAsLockstep) {
  const std::string deployment = test::source_path("deployment/soak.yaml");
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("tether-it-" + std::to_string(getpid()) + "-relay-faults");
  fs::remove_all(dir);
  std::vector<std::string> args = {"run",
                                   deployment,
                                   "--quiet",
                                   "--out",
                                   (dir / "run").string(),
                                   "--set",
                                   "dds.domain=" + std::to_string(kDomainRelayFaults)};
  for (const std::string& s : kSets) {
    args.push_back("--set");
    args.push_back(s);
  }
  test::Tether run(args);
  ASSERT_EQ(run.wait_exit(120), 0) << run.output();
  const nlohmann::json relay =
      nlohmann::json::parse(test::read_text((dir / "run/relay.json").string()));
  ASSERT_TRUE(relay.contains("channels")) << relay.dump();

  const runtime::Deployment d = runtime::load_deployment(deployment, kSets);
  runtime::LockstepExecutor exec(d);
  const runtime::SimResult sim = exec.run();
  ASSERT_FALSE(sim.diverged) << sim.divergence_reason;

  const runtime::Graph& g = exec.graph();
  std::size_t channels = 0;
  for (const runtime::GraphEdge& e : g.edges()) {
    if (e.relay == runtime::GraphEdge::kNone) continue;
    ++channels;
    fw::ChannelHost& host = *g.nodes()[e.relay].channels;
    const std::string name = host.channel(e.channel).name();
    ASSERT_TRUE(relay["channels"].contains(name)) << name << " not in " << relay.dump();
    const nlohmann::json& ch = relay["channels"][name];
    // The producer's ticks between the first and the last sample the relay took in that never
    // reached it (a sample before the relay's readers matched, or after it stopped, is
    // outside every fault).
    const double missed = ch["missed"].get<double>();
    for (const fw::FaultKind k : kRandomKinds) {
      const char* counter = fw::fault_counter_name(k);
      const double lockstep = static_cast<double>(host.fault_counters(e.channel).of(k));
      const double distributed = ch["faults"][counter].get<double>();
      EXPECT_GT(lockstep, 50.0) << name << " " << counter << ": the fault acted in lockstep";
      EXPECT_LE(std::abs(distributed - lockstep), missed)
          << name << " " << counter << ": " << distributed << " distributed, " << lockstep
          << " in lockstep; the relay took in " << ch["entered"] << " samples and missed "
          << missed;
    }
  }
  EXPECT_EQ(channels, 4u);  // the shorthand's four connections through the relay
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tether
