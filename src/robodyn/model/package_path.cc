// Resolution of package://, file:// and plain file names written in URDFs (rule in the header).
#include "robodyn/model/package_path.h"

#include <cstdlib>
#include <system_error>

namespace robodyn {
namespace {

namespace fs = std::filesystem;

bool existing_file(const fs::path& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

bool existing_dir(const fs::path& path) {
  std::error_code ec;
  return fs::is_directory(path, ec);
}

fs::path absolute_normal(const fs::path& path) {
  std::error_code ec;
  fs::path absolute = fs::absolute(path, ec);
  if (ec) absolute = path;
  return absolute.lexically_normal();
}

bool equals_ignoring_ascii_case(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    auto lower = [](char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; };
    if (lower(a[i]) != lower(b[i])) return false;
  }
  return true;
}

// The last component of a directory path, ignoring a trailing separator ("a/b/" → "b").
std::string folder_name(const fs::path& dir) {
  fs::path normal = absolute_normal(dir);
  if (normal.filename().empty()) normal = normal.parent_path();
  return normal.filename().string();
}

// Candidate files for package `name` served by directory `dir`, tried in order.
std::optional<fs::path> find_in_dir(const fs::path& dir, const std::string& name,
                                    const fs::path& rest, bool ignore_case) {
  if (!ignore_case) {
    if (existing_dir(dir / name) && existing_file(dir / name / rest)) return dir / name / rest;
    if (folder_name(dir) == name && existing_file(dir / rest)) return dir / rest;
    return std::nullopt;
  }
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string entry = it->path().filename().string();
    if (equals_ignoring_ascii_case(entry, name) && existing_dir(it->path()) &&
        existing_file(it->path() / rest)) {
      return it->path() / rest;
    }
  }
  if (equals_ignoring_ascii_case(folder_name(dir), name) && existing_file(dir / rest)) {
    return dir / rest;
  }
  return std::nullopt;
}

constexpr std::string_view kPackageScheme = "package://";
constexpr std::string_view kFileScheme = "file://";

}  // namespace

std::vector<fs::path> split_search_path(std::string_view colon_separated) {
  std::vector<fs::path> dirs;
  std::size_t start = 0;
  while (start <= colon_separated.size()) {
    std::size_t end = colon_separated.find(':', start);
    if (end == std::string_view::npos) end = colon_separated.size();
    if (end > start) dirs.emplace_back(std::string(colon_separated.substr(start, end - start)));
    start = end + 1;
  }
  return dirs;
}

std::vector<fs::path> package_path_from_environment() {
  const char* value = std::getenv("ROBODYN_PACKAGE_PATH");
  if (value == nullptr) return {};
  return split_search_path(value);
}

std::vector<fs::path> urdf_package_search_dirs(const std::vector<fs::path>& extra_dirs,
                                               const std::vector<fs::path>& environment_dirs,
                                               const fs::path& urdf_dir) {
  std::vector<fs::path> dirs = extra_dirs;
  dirs.insert(dirs.end(), environment_dirs.begin(), environment_dirs.end());
  if (!urdf_dir.empty()) {
    fs::path dir = absolute_normal(urdf_dir);
    if (dir.filename().empty() && dir.has_parent_path()) dir = dir.parent_path();
    while (true) {
      dirs.push_back(dir);
      fs::path parent = dir.parent_path();
      if (parent.empty() || parent == dir) break;
      dir = parent;
    }
  }
  return dirs;
}

std::optional<fs::path> resolve_package_uri(std::string_view uri,
                                            const std::vector<fs::path>& search_dirs) {
  if (!uri.starts_with(kPackageScheme)) return std::nullopt;
  std::string_view after = uri.substr(kPackageScheme.size());
  const std::size_t slash = after.find('/');
  if (slash == std::string_view::npos || slash == 0) return std::nullopt;
  const std::string name(after.substr(0, slash));
  if (name == "." || name == "..") return std::nullopt;
  std::string_view rest_text = after.substr(slash + 1);
  while (rest_text.starts_with('/')) rest_text.remove_prefix(1);  // never an absolute REST
  if (rest_text.empty()) return std::nullopt;
  const fs::path rest{std::string(rest_text)};
  for (bool ignore_case : {false, true}) {
    for (const fs::path& dir : search_dirs) {
      if (auto found = find_in_dir(dir, name, rest, ignore_case)) return absolute_normal(*found);
    }
  }
  return std::nullopt;
}

std::optional<fs::path> resolve_urdf_filename(std::string_view filename, const fs::path& base_dir,
                                              const std::vector<fs::path>& search_dirs) {
  if (filename.starts_with(kPackageScheme)) return resolve_package_uri(filename, search_dirs);
  if (filename.starts_with(kFileScheme)) filename.remove_prefix(kFileScheme.size());
  else if (filename.find("://") != std::string_view::npos) return std::nullopt;
  if (filename.empty()) return std::nullopt;
  fs::path path{std::string(filename)};
  if (path.is_relative()) {
    if (base_dir.empty()) return std::nullopt;
    path = base_dir / path;
  }
  if (!existing_file(path)) return std::nullopt;
  return absolute_normal(path);
}

}  // namespace robodyn
