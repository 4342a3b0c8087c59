// Shared option validation (option_validators.h).
#include "apps/robodyn/option_validators.h"

#include <iostream>

#include "apps/robodyn/exit_codes.h"

namespace robodyn::cli {

void forbid_non_finite_numbers(CLI::App& app) {
  const CLI::Validator finite(
      [](std::string& text) { return check_finite_number(text); }, "", "finite number");
  for (CLI::Option* option : app.get_options())
    if (option->get_expected_max() > 0) option->check(finite);
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) forbid_non_finite_numbers(*sub);
}

void require_step_budget(const std::string& step_option, double step_s, double duration_s) {
  const std::string error = check_step_count(step_option, step_s, duration_s);
  if (!error.empty()) throw CLI::ValidationError(error);
}

void fail_after_output(const std::string& message) {
  std::cerr << "robodyn: error: " << message << "\n";
  throw ExitWith(kExitError);
}

}  // namespace robodyn::cli
