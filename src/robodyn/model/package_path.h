// Resolving the file names written in URDFs (package://, file://, relative, absolute) to files.
//
// package://NAME/REST is looked up in a list of search directories, in order. A directory D
// serves package NAME if
//   (a) D/NAME is a directory (ROS style: D is a folder of packages), giving D/NAME/REST, or
//   (b) D's own folder name is NAME (D is the package itself), giving D/REST.
// The first candidate that is an existing regular file wins. When no directory gives a file
// with an exact match of NAME, the search is repeated matching NAME case-insensitively (ASCII)
// against folder names, because models are often copied into folders whose case differs from
// the package name: models/atlas/ serves package://Atlas/… .
//
// The search list used for a URDF file (see `urdf_package_search_dirs`): the caller's extra
// directories, then ROBODYN_PACKAGE_PATH (colon separated, empty entries skipped), then the
// URDF's own folder and each of its ancestors up to the filesystem root.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace robodyn {

/// Splits a colon-separated search path ("a:b::c" → a, b, c); empty entries are dropped.
std::vector<std::filesystem::path> split_search_path(std::string_view colon_separated);

/// The directories ROBODYN_PACKAGE_PATH names, in order; empty if the variable is unset.
std::vector<std::filesystem::path> package_path_from_environment();

/// The search list for a URDF whose folder is `urdf_dir` (may be empty: no folder):
/// `extra_dirs`, then `environment_dirs`, then urdf_dir and its ancestors.
std::vector<std::filesystem::path> urdf_package_search_dirs(
    const std::vector<std::filesystem::path>& extra_dirs,
    const std::vector<std::filesystem::path>& environment_dirs,
    const std::filesystem::path& urdf_dir);

/// Resolves package:// URIs through a fixed list of search directories (rule above). It
/// remembers, per package NAME, which folders can serve it, so resolving the many meshes of one
/// package (Atlas has 60) costs one file check each instead of a search of every directory.
/// Not thread-safe; meant to live as long as the reading of one file.
class PackageResolver {
 public:
  explicit PackageResolver(std::vector<std::filesystem::path> search_dirs);

  /// "package://NAME/REST" → the absolute, lexically normal path of an existing regular file,
  /// or none. `uri` must start with "package://"; a URI without a NAME or a REST, or with
  /// NAME "." or "..", resolves to none.
  std::optional<std::filesystem::path> resolve(std::string_view uri);

  const std::vector<std::filesystem::path>& search_dirs() const { return search_dirs_; }

 private:
  struct PackageRoots {
    std::vector<std::filesystem::path> exact;  // folders serving NAME with an exact name match
    std::optional<std::vector<std::filesystem::path>> ignoring_case;  // computed when needed
  };
  std::vector<std::filesystem::path> search_dirs_;
  std::vector<std::string> folder_names_;  // own folder name of each search directory
  std::map<std::string, PackageRoots, std::less<>> roots_;
};

/// Resolves "package://NAME/REST" through `search_dirs`: PackageResolver(search_dirs).resolve(uri).
std::optional<std::filesystem::path> resolve_package_uri(
    std::string_view uri, const std::vector<std::filesystem::path>& search_dirs);

/// Resolves any URDF file name: package:// through `packages`; file://PATH and plain paths as
/// paths, a relative one relative to `base_dir` (none if `base_dir` is empty); other schemes
/// (http://, …) resolve to none. Returns the absolute, lexically normal path of an existing
/// regular file, or none.
std::optional<std::filesystem::path> resolve_urdf_filename(std::string_view filename,
                                                           const std::filesystem::path& base_dir,
                                                           PackageResolver& packages);

}  // namespace robodyn
