// State files: one robot state as JSON, the input of `robodyn dynamics --state`:
//   {"q": [...], "v": [...], "vdot": [...], "tau": [...]}
// in robodyn's conventions (docs/notation.md). Missing v, vdot, tau are zeros; a missing q is
// the zero configuration. Every key must be one of these four (a misspelt "Q" is an error,
// not a silent zero configuration), every vector has its exact size, every entry is a finite
// JSON number, and quaternions are unit (to 1e-9).
#pragma once

#include <string>

#include "robodyn/dynamics/mechanism_state.h"

namespace robodyn {

struct StateFileContents {
  VecX<double> q, v, vdot, tau;
};

/// Parses `text` for `mechanism`; robodyn::Error "SOURCE: what; expected …" on bad input.
StateFileContents parse_state_file(const std::string& text, const Mechanism& mechanism, const std::string& source);

/// Reads the file (bounded to 64 MiB, a regular file) and parses it.
StateFileContents read_state_file(const std::string& path, const Mechanism& mechanism);

}  // namespace robodyn
