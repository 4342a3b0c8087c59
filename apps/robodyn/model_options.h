// The options of every command that reads a model: --strict and --package-path (docs/cli.md,
// docs/models.md), so that every command reads a file the same way.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "robodyn/model/urdf_mechanism.h"

namespace robodyn::cli {

struct ModelReadOptions {
  bool strict = false;
  std::vector<std::string> package_paths;

  /// The reader's options for this command line.
  UrdfMechanismOptions urdf(bool floating, bool merge_fixed_joints = true) const {
    UrdfMechanismOptions o;
    o.floating = floating;
    o.merge_fixed_joints = merge_fixed_joints;
    o.strict = strict;
    o.parse.package_dirs = package_paths;
    return o;
  }
};

/// Adds --strict and --package-path DIR (repeatable) to `cmd`.
inline void add_model_read_options(CLI::App* cmd, ModelReadOptions& o) {
  cmd->add_flag("--strict", o.strict,
                "Physics warnings are errors (defaulted or ignored inertias, singular joints, lower > upper "
                "limits, negative damping, triangle-inequality violations)");
  cmd->add_option("--package-path", o.package_paths,
                  "Directory searched first for package://NAME/... (repeatable; then ROBODYN_PACKAGE_PATH, then "
                  "the URDF's folder and its ancestors)")
      ->check(CLI::ExistingDirectory)
      ->allow_extra_args(false);
}

}  // namespace robodyn::cli
