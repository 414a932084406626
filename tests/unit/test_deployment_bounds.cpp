// The deployment loader's bounds on what a file can make it do: YAML aliases are walked once
// (a "billion laughs" document costs its size, not its expansion), and a document of more
// than a million nodes is refused before anything reads it. Before, nine levels of nested
// aliases kept the duplicate-key check busy for good (over a minute, then killed).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "runtime/config/deployment_loader.h"
#include "runtime/config/yaml_reader.h"

namespace tether::runtime {
namespace {
namespace fs = std::filesystem;

std::string paper_text() {
  std::ifstream in(std::string(TETHER_SOURCE_DIR) + "/deployment/paper.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The error load_deployment gives for `text`, or "" when it loads.
std::string error_of(const std::string& text, const std::string& name) {
  const fs::path p =
      fs::path(::testing::TempDir()) / ("bounds-" + std::to_string(getpid()) + "-" + name);
  std::ofstream(p) << text;
  std::string what;
  try {
    load_deployment(p.string(), {});
  } catch (const DeploymentError& e) {
    what = e.what();
  }
  fs::remove(p);
  return what;
}

TEST(DeploymentBounds, NestedAliasesAreWalkedOnceNotExpanded) {
  // x8 expands to 10^9 scalars; as aliases it is 90 nodes.
  std::string bomb = "x0: &x0 [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\n";
  for (int i = 1; i <= 8; ++i) {
    const std::string prev = "*x" + std::to_string(i - 1);
    bomb += "x" + std::to_string(i) + ": &x" + std::to_string(i) + " [" + prev;
    for (int j = 1; j < 10; ++j) bomb += ", " + prev;
    bomb += "]\n";
  }
  const std::string e = error_of(paper_text() + bomb, "bomb.yaml");
  EXPECT_NE(e.find(": x0: unknown key"), std::string::npos) << e;
  // The same aliases where the loader reads: refused as what they are, at once.
  const std::string e2 = error_of(paper_text() + bomb + "steady_windows: *x8\n", "bomb2.yaml");
  EXPECT_NE(e2.find("steady_windows"), std::string::npos) << e2;
}

TEST(DeploymentBounds, ADocumentOfMoreThanAMillionNodesIsRefused) {
  std::string big = "big: [0";
  big.reserve(2'100'000);
  for (int i = 0; i < 1'000'000; ++i) big += ",0";
  big += "]\n";
  const std::string e = error_of(paper_text() + big, "big.yaml");
  EXPECT_NE(e.find("more than 1000000 nodes: not a deployment"), std::string::npos) << e;
}

}  // namespace
}  // namespace tether::runtime
