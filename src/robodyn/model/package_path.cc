// Resolution of package://, file:// and plain file names written in URDFs (rule in the header).
#include "robodyn/model/package_path.h"

#include <cstdlib>
#include <system_error>
#include <utility>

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

PackageResolver::PackageResolver(std::vector<fs::path> search_dirs) : search_dirs_(std::move(search_dirs)) {
  for (const fs::path& dir : search_dirs_) folder_names_.push_back(folder_name(dir));
}

std::optional<fs::path> PackageResolver::resolve(std::string_view uri) {
  if (!uri.starts_with(kPackageScheme)) return std::nullopt;
  std::string_view after = uri.substr(kPackageScheme.size());
  const std::size_t slash = after.find('/');
  if (slash == std::string_view::npos || slash == 0) return std::nullopt;
  const std::string_view name = after.substr(0, slash);
  if (name == "." || name == "..") return std::nullopt;
  std::string_view rest_text = after.substr(slash + 1);
  while (rest_text.starts_with('/')) rest_text.remove_prefix(1);  // never an absolute REST
  if (rest_text.empty()) return std::nullopt;
  const fs::path rest{std::string(rest_text)};

  auto it = roots_.find(name);
  if (it == roots_.end()) {
    // Folders serving NAME exactly, in search order: D/NAME, or D itself when named NAME.
    PackageRoots roots;
    for (std::size_t i = 0; i < search_dirs_.size(); ++i) {
      const fs::path& dir = search_dirs_[i];
      if (existing_dir(dir / name)) roots.exact.push_back(dir / name);
      if (folder_names_[i] == name) roots.exact.push_back(dir);
    }
    it = roots_.emplace(std::string(name), std::move(roots)).first;
  }
  PackageRoots& roots = it->second;
  for (const fs::path& root : roots.exact) {
    if (existing_file(root / rest)) return absolute_normal(root / rest);
  }
  if (!roots.ignoring_case) {
    // The same with folder names matched case-insensitively (models/atlas serves "Atlas").
    roots.ignoring_case.emplace();
    for (std::size_t i = 0; i < search_dirs_.size(); ++i) {
      const fs::path& dir = search_dirs_[i];
      std::error_code ec;
      for (fs::directory_iterator entry(dir, ec), end; !ec && entry != end; entry.increment(ec)) {
        if (equals_ignoring_ascii_case(entry->path().filename().string(), name) && existing_dir(entry->path())) {
          roots.ignoring_case->push_back(entry->path());
        }
      }
      if (equals_ignoring_ascii_case(folder_names_[i], name)) roots.ignoring_case->push_back(dir);
    }
  }
  for (const fs::path& root : *roots.ignoring_case) {
    if (existing_file(root / rest)) return absolute_normal(root / rest);
  }
  return std::nullopt;
}

std::optional<fs::path> resolve_package_uri(std::string_view uri, const std::vector<fs::path>& search_dirs) {
  return PackageResolver(search_dirs).resolve(uri);
}

std::optional<fs::path> resolve_urdf_filename(std::string_view filename, const fs::path& base_dir,
                                              PackageResolver& packages) {
  if (filename.starts_with(kPackageScheme)) return packages.resolve(filename);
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
