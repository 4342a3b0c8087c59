// `robodyn convert <in.urdf> <out.urdf> [--merge-fixed-joints] [--floating]`: read a URDF into
// a Mechanism and write it back: a normalized copy, optionally with fixed joints merged
// (their links become frames, written back as massless links) and with the floating base
// written out explicitly (a "world" link and a floating joint).
#include <iostream>
#include <nlohmann/json.hpp>

#include "apps/robodyn/command_registry.h"
#include "apps/robodyn/model_options.h"
#include "robodyn/model/urdf_mechanism.h"
#include "robodyn/model/urdf_writer.h"

namespace {

struct ConvertOptions {
  std::string input, output;
  bool merge_fixed = false, floating = false, json = false;
  robodyn::cli::ModelReadOptions model;
};

void setup_convert(CLI::App& app) {
  static ConvertOptions o;
  auto* cmd = app.add_subcommand("convert", "Read a URDF and write it back (optionally with fixed joints merged)");
  cmd->add_option("input", o.input, "URDF file to read")->required();
  cmd->add_option("output", o.output, "URDF file to write")->required();
  cmd->add_flag("--merge-fixed-joints", o.merge_fixed, "Merge fixed joints into their parents");
  cmd->add_flag("--floating", o.floating, "Write the root's floating joint from a 'world' link");
  cmd->add_flag("--json", o.json, "Print one JSON document");
  robodyn::cli::add_model_read_options(cmd, o.model);
  cmd->callback([] {
    // Read with a floating root so the root link stays a body (never merged into the
    // world); unless --floating, the writer leaves that reader-made root joint out, as the
    // original file had it.
    const robodyn::Mechanism m =
        robodyn::mechanism_from_urdf(o.input, o.model.urdf(/*floating=*/true, o.merge_fixed));
    robodyn::write_urdf(m, o.output, {.include_root_joint = o.floating});
    if (o.json) {
      std::cout << nlohmann::json{{"input", o.input}, {"output", o.output}, {"bodies", m.num_bodies()},
                                  {"joints", m.num_joints()}, {"loop_joints", m.loop_joints().size()},
                                  {"nq", m.nq()}, {"nv", m.nv()}}.dump(2) << "\n";
    } else {
      std::cout << "wrote " << o.output << ": " << m.num_bodies() - 1 << " links, " << m.num_joints() - 1
                << " joints, " << m.loop_joints().size() << " loop joints\n";
    }
  });
}

const robodyn::cli::RegisterCommand reg{"convert", &setup_convert};

}  // namespace
