// `robodyn modules`: which library modules this build contains.
#include <iostream>
#include <nlohmann/json.hpp>

#include "apps/robodyn/command_registry.h"

namespace {

void setup_modules(CLI::App& app) {
  auto* cmd = app.add_subcommand("modules", "List the library modules built into this executable");
  static bool json = false;
  cmd->add_flag("--json", json, "Print one JSON document");
  cmd->callback([] {
    std::vector<std::string> names;
    for (const auto& c : robodyn::cli::registered_commands()) names.push_back(c.name);
    if (json) {
      std::cout << nlohmann::json{{"version", "0.1.0"}, {"commands", names}}.dump(2) << "\n";
    } else {
      std::cout << "robodyn 0.1.0; commands:";
      for (const auto& n : names) std::cout << " " << n;
      std::cout << "\n";
    }
  });
}

const robodyn::cli::RegisterCommand reg{"modules", &setup_modules};

}  // namespace
