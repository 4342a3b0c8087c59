// Bounded whole-file reads (bounded_file.h).
#include "robodyn/common/bounded_file.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "robodyn/common/error.h"

namespace robodyn {

std::string read_bounded_file(const std::string& path, const char* what, std::size_t max_bytes) {
  struct stat info = {};
  if (::stat(path.c_str(), &info) != 0)
    throw Error(path + ": cannot open the " + what + ": " + std::strerror(errno));
  if (!S_ISREG(info.st_mode))
    throw Error(path + ": the " + what + " is not a regular file (a device, pipe or directory cannot be read as one)");
  if (static_cast<unsigned long long>(info.st_size) > max_bytes)
    throw Error(path + ": the " + what + " has " + std::to_string(info.st_size) + " bytes; the limit is " +
                std::to_string(max_bytes));
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) throw Error(path + ": cannot open the " + what + ": " + std::strerror(errno));
  std::string bytes(static_cast<std::size_t>(info.st_size), '\0');
  const std::size_t got = bytes.empty() ? 0 : std::fread(bytes.data(), 1, bytes.size(), file.get());
  // A file that grew while we read is cut at its size when stat() ran; one that shrank is short.
  if (got != bytes.size() || std::ferror(file.get()))
    throw Error(path + ": reading the " + what + " failed after " + std::to_string(got) + " of " +
                std::to_string(bytes.size()) + " bytes");
  return bytes;
}

}  // namespace robodyn
