// robodyn: one executable, one subcommand per task (docs/cli.md). Errors are one line on
// stderr — and, with --json, also a JSON document on stdout — with the exit codes of
// docs/cli.md: 0 success, 1 error, 2 usage, 3 solved but not optimal (qp-solve), 130/143 when
// interrupted by SIGINT/SIGTERM after finishing the output.
#include <algorithm>
#include <cstring>
#include <exception>
#include <iostream>
#include <nlohmann/json.hpp>
#include <vector>

#include "apps/robodyn/command_registry.h"
#include "apps/robodyn/exit_codes.h"
#include "apps/robodyn/option_validators.h"
#include "robodyn/version.h"
#include "robodyn/common/error.h"
#include "robodyn/common/interrupt.h"

namespace {

bool wants_json(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--json") == 0) return true;
  return false;
}

// The command named on the command line, or nullptr (help, version, a typo): only that command's
// options are built, so a run touches neither the other commands' code nor their CLI11 state
// (start-up is part of the footprint that `cli.footprint` checks).
const robodyn::cli::Command* named_command(int argc, char** argv,
                                           const std::vector<robodyn::cli::Command>& commands) {
  if (argc < 2 || argv[1][0] == '-') return nullptr;
  for (const auto& command : commands)
    if (command.name == argv[1]) return &command;
  return nullptr;
}

int report_error(const std::string& what, int code, bool json) {
  std::cerr << "robodyn: " << (code == robodyn::cli::kExitUsage ? "usage error: " : "error: ") << what << "\n";
  if (json)
    std::cout << nlohmann::json{{"status", "error"}, {"error", what}, {"exit_code", code}}.dump(2) << "\n";
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace robodyn::cli;
  CLI::App app{"robodyn: rigid-body dynamics, simulation, viewing and QP control"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "robodyn " ROBODYN_VERSION_STRING);
  auto& commands = registered_commands();
  std::sort(commands.begin(), commands.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  if (const auto* only = named_command(argc, argv, commands))
    only->setup(app);
  else
    for (auto& command : commands) command.setup(app);
  forbid_non_finite_numbers(app);
  robodyn::install_interrupt_handlers();
  const bool json = wants_json(argc, argv);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::RuntimeError& e) {  // a command that printed its output and chose its exit code
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    return report_error(e.what(), kExitUsage, json);
  } catch (const ExitWith& e) {
    return e.code();
  } catch (const robodyn::Error& e) {
    return report_error(e.what(), kExitError, json);
  } catch (const std::exception& e) {
    return report_error(e.what(), kExitError, json);
  }
  if (robodyn::interrupt_requested()) return interrupted_exit_code();
  return kExitSuccess;
}
