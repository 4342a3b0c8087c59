// Self-registering subcommands of the `robodyn` executable.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace robodyn::cli {

/// A subcommand: `setup` adds it (options and callback) to the top-level app.
struct Command {
  std::string name;
  std::function<void(CLI::App&)> setup;
};

std::vector<Command>& registered_commands();

/// Declare one at namespace scope in a commands/*.cc file:
///   static const robodyn::cli::RegisterCommand reg{"info", &setup_info};
struct RegisterCommand {
  RegisterCommand(std::string name, std::function<void(CLI::App&)> setup) {
    registered_commands().push_back({std::move(name), std::move(setup)});
  }
};

}  // namespace robodyn::cli
