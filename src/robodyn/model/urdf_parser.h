// Reading URDF files into a validated `UrdfDocument` (see urdf_document.h for what it holds).
//
// Errors: every problem in the input throws `UrdfError` (a `robodyn::Error`) whose message is
// one line, "FILE:LINE: <element name="…">: what is wrong; expected …". Nothing is returned
// on error. Elements robodyn does not use (<gazebo>, <transmission>, <sensor>, …) are not
// errors: they are listed in UrdfDocument::warnings.
//
// Mesh file names are resolved to absolute paths of existing files (see package_path.h for
// package:// look-up); a mesh that cannot be found is a warning and keeps an empty
// resolved_path, since the dynamics do not need it.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "robodyn/common/error.h"
#include "robodyn/model/urdf_document.h"

namespace robodyn {

/// The error thrown for bad URDF input; what() is "FILE:LINE: <element>: what; expected …"
/// (or "FILE: …" when there is no line, e.g. an unreadable file).
class UrdfError : public Error {
 public:
  UrdfError(const std::string& message, std::string file, int line)
      : Error(message), file_(std::move(file)), line_(line) {}
  const std::string& file() const { return file_; }  ///< the source file or source name
  int line() const { return line_; }                 ///< 1-based line, 0 if none
 private:
  std::string file_;
  int line_;
};

/// How to resolve file names in a URDF.
struct UrdfParseOptions {
  /// Directories searched first for package://NAME/… (see package_path.h for the rule).
  std::vector<std::string> package_dirs;
  /// Also search the directories of the ROBODYN_PACKAGE_PATH environment variable (colon
  /// separated), after `package_dirs`.
  bool use_package_path_environment = true;
  /// For parse_urdf_string only: the folder that relative mesh paths are relative to and whose
  /// ancestors are searched for packages last. Empty: relative meshes stay unresolved.
  /// (parse_urdf_file uses the URDF file's own folder.)
  std::string base_directory;
};

/// Reads and validates the URDF file at `path`. Throws UrdfError on any problem (unreadable
/// file, malformed XML, invalid model).
UrdfDocument parse_urdf_file(const std::string& path, const UrdfParseOptions& options = {});

/// Reads and validates URDF text; `source_name` is what error messages call the file.
UrdfDocument parse_urdf_string(std::string_view xml, const std::string& source_name,
                               const UrdfParseOptions& options = {});

}  // namespace robodyn
