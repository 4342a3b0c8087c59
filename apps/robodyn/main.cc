// robodyn: one executable, one subcommand per task (docs/design.md#command-line). Errors are one line on
// stderr and a non-zero exit; `--json` output goes to stdout.
#include <algorithm>
#include <exception>
#include <iostream>

#include "apps/robodyn/command_registry.h"
#include "robodyn/common/error.h"

int main(int argc, char** argv) {
  CLI::App app{"robodyn: rigid-body dynamics, simulation, viewing and QP control"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "robodyn 0.1.0");
  auto& commands = robodyn::cli::registered_commands();
  std::sort(commands.begin(), commands.end(),
            [](const auto& a, const auto& b) { return a.name < b.name; });
  for (auto& command : commands) command.setup(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const robodyn::Error& e) {
    std::cerr << "robodyn: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "robodyn: error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
