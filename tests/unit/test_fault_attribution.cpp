// How a soak assigns safe episodes to faults (runtime/soak/fault_attribution.h): an episode
// counts for a fault when it overlaps the fault's firing up to its recovery bound and did not
// begin after the next fault fired (less two periods of slack for the launcher's stamp);
// recovery is measured from the fault's end.
#include <gtest/gtest.h>

#include "runtime/soak/fault_attribution.h"

namespace tether::soak {
namespace {

constexpr double kPeriod = 1e-3;

SoakFault fault(FaultSite site, double at, double duration, double recover_within) {
  SoakFault f;
  f.site = site;
  f.kind = site == FaultSite::kKill ? "kill" : (site == FaultSite::kMute ? "mute" : "loss");
  f.at_s = at;
  f.duration_s = duration;
  f.recover_within_s = recover_within;
  return f;
}

TEST(FaultAttribution, EpisodesAreTheRunsOfUnsafeTicks) {
  const std::vector<SafeEpisode> e = safe_episodes({0, 1, 1, 0, 1}, 0.5);
  ASSERT_EQ(e.size(), 2u);
  EXPECT_DOUBLE_EQ(e[0].from_s, 0.5);
  EXPECT_DOUBLE_EQ(e[0].to_s, 1.5);
  EXPECT_DOUBLE_EQ(e[1].from_s, 2.0);
  EXPECT_DOUBLE_EQ(e[1].to_s, 2.5);  // open at the end: up to the last tick's end
  EXPECT_TRUE(safe_episodes({0, 0, 0}, 0.5).empty());
}

TEST(FaultAttribution, AKillOwnsTheEpisodeThatBeganJustBeforeTheLaunchersStamp) {
  // The killed component's last row is at 10.000 s; the launcher stamped 10.002 s.
  const std::vector<SoakFault> faults = {fault(FaultSite::kKill, 10.0, 0.0, 1.5)};
  const FiredFaults fired = {{0, {10.002, true}}};
  const Attribution a = attribute(faults, 0, fired, {{10.0, 10.6}}, kPeriod);
  EXPECT_DOUBLE_EQ(a.fired_at_s, 10.002);
  EXPECT_TRUE(a.engaged);
  EXPECT_DOUBLE_EQ(a.engaged_at_s, 10.002);  // not before the fault fired
  EXPECT_DOUBLE_EQ(a.recovered_at_s, 10.6);
  EXPECT_NEAR(a.recovery_s, 0.598, 1e-12);
  EXPECT_FALSE(a.ongoing);
}

TEST(FaultAttribution, AnEpisodeAfterTheNextFaultFiredIsTheNextFaults) {
  const std::vector<SoakFault> faults = {fault(FaultSite::kMute, 10.0, 0.5, 5.0),
                                         fault(FaultSite::kKill, 12.0, 0.0, 1.5)};
  const FiredFaults fired = {{0, {10.001, true}}, {1, {12.001, true}}};
  const std::vector<SafeEpisode> episodes = {{10.05, 10.7}, {12.1, 12.5}};
  const Attribution first = attribute(faults, 0, fired, episodes, kPeriod);
  EXPECT_DOUBLE_EQ(first.recovered_at_s, 10.7);  // the second episode is not the mute's
  EXPECT_NEAR(first.recovery_s, 10.7 - 10.501, 1e-12);
  const Attribution second = attribute(faults, 1, fired, episodes, kPeriod);
  EXPECT_TRUE(second.engaged);
  EXPECT_DOUBLE_EQ(second.engaged_at_s, 12.1);
  EXPECT_DOUBLE_EQ(second.recovered_at_s, 12.5);
}

TEST(FaultAttribution, TheNextFaultOwnsFromTwoPeriodsBeforeItsStamp) {
  const std::vector<SoakFault> faults = {fault(FaultSite::kMute, 10.0, 0.5, 5.0),
                                         fault(FaultSite::kKill, 12.0, 0.0, 1.5)};
  const FiredFaults fired = {{0, {10.0, true}}, {1, {12.0, true}}};
  // 1 ms before the kill's stamp: inside the slack, the kill's.
  const Attribution within = attribute(faults, 0, fired, {{11.999, 12.3}}, kPeriod);
  EXPECT_FALSE(within.engaged);
  EXPECT_DOUBLE_EQ(within.recovered_at_s, 10.5);
  EXPECT_TRUE(attribute(faults, 1, fired, {{11.999, 12.3}}, kPeriod).engaged);
  // 3 ms before: outside it, still the mute's, and so the mute's recovery.
  const Attribution before = attribute(faults, 0, fired, {{11.997, 12.3}}, kPeriod);
  EXPECT_TRUE(before.engaged);
  EXPECT_DOUBLE_EQ(before.recovered_at_s, 12.3);
}

TEST(FaultAttribution, AnEpisodeLastingPastTheBoundIsOngoing) {
  const std::vector<SoakFault> faults = {fault(FaultSite::kKill, 10.0, 0.0, 1.5)};
  const FiredFaults fired = {{0, {10.0, true}}};
  EXPECT_TRUE(attribute(faults, 0, fired, {{10.0, 11.6}}, kPeriod).ongoing);
  EXPECT_FALSE(attribute(faults, 0, fired, {{10.0, 11.5}}, kPeriod).ongoing);
  // One that begins after the bound is nobody's: not this fault's.
  const Attribution late = attribute(faults, 0, fired, {{11.6, 11.7}}, kPeriod);
  EXPECT_FALSE(late.engaged);
  EXPECT_DOUBLE_EQ(late.recovery_s, 0.0);
}

TEST(FaultAttribution, AnEpisodeOverBeforeTheFaultFiredIsNotIts) {
  const std::vector<SoakFault> faults = {fault(FaultSite::kKill, 10.0, 0.0, 1.5)};
  const FiredFaults fired = {{0, {10.0, true}}};
  const Attribution a = attribute(faults, 0, fired, {{9.0, 9.999}}, kPeriod);
  EXPECT_FALSE(a.engaged);
  EXPECT_DOUBLE_EQ(a.recovered_at_s, 10.0);
}

TEST(FaultAttribution, ARelayFaultFiresOnTheSchedule) {
  // Only the launcher stamps its faults; a relay fault's time is the spec's.
  const std::vector<SoakFault> faults = {fault(FaultSite::kRelay, 5.0, 2.0, 1.0),
                                         fault(FaultSite::kKill, 9.0, 0.0, 1.5)};
  const FiredFaults fired = {{0, {8.0, true}}, {1, {9.004, true}}};
  const Attribution a = attribute(faults, 0, fired, {{6.0, 7.5}}, kPeriod);
  EXPECT_DOUBLE_EQ(a.fired_at_s, 5.0);
  EXPECT_DOUBLE_EQ(a.recovered_at_s, 7.5);
  EXPECT_DOUBLE_EQ(a.recovery_s, 0.5);  // from the fault's end at 7 s
  // The kill's stamp (9.004 s), not its schedule (9 s), bounds the relay fault's episodes:
  // one at 9.001 s is still the relay fault's when its bound reaches that far.
  const std::vector<SoakFault> longer = {fault(FaultSite::kRelay, 5.0, 2.0, 5.0),
                                         fault(FaultSite::kKill, 9.0, 0.0, 1.5)};
  EXPECT_TRUE(attribute(longer, 0, fired, {{9.001, 9.2}}, kPeriod).engaged);
  // It straddles the kill's stamp, so it is the kill's too: a killed component can leave its
  // last row before the launcher stamps the kill.
  EXPECT_TRUE(attribute(longer, 1, fired, {{9.001, 9.2}}, kPeriod).engaged);
}

}  // namespace
}  // namespace tether::soak
