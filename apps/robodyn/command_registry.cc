#include "apps/robodyn/command_registry.h"

namespace robodyn::cli {

std::vector<Command>& registered_commands() {
  static std::vector<Command> commands;  // function-local: safe across static initializers
  return commands;
}

}  // namespace robodyn::cli
