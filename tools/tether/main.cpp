// tether: the command line of the framework. Subcommands live in their own files.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>
#include <cstdio>

#include "sim_command.h"

namespace {

int run(int argc, char** argv) {
  auto sim_log = spdlog::stderr_color_mt("sim");
  sim_log->set_pattern("[%n] %l: %v");

  CLI::App app{"Tether: bilateral teleoperation over networks whose delay varies"};
  app.require_subcommand(1);

  tether::cli::SimOptions sim;
  CLI::App* sim_cmd = app.add_subcommand(
      "sim",
      "Run a deployment in the lockstep simulator (all components in one process, "
      "simulated time) and write a run folder");
  sim_cmd->add_option("FILE", sim.deployment, "Deployment YAML file")->required();
  sim_cmd->add_option("--out", sim.out, "Run folder to write (default runs/<deployment>-<UTC>)");
  sim_cmd
      ->add_option("--set", sim.overrides,
                   "Override a deployment key by its dotted path, e.g. "
                   "--set controller.lambda=20 (validated like the file)")
      ->type_name("KEY=VALUE");
  sim_cmd->add_flag("--quiet", sim.quiet, "Print only the run folder's path");

  CLI11_PARSE(app, argc, argv);
  if (sim_cmd->parsed()) return tether::cli::run_sim(sim);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    // Subcommands report their own errors; this is the last line of defence, not a path.
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
