#include "tools/cli/output_paths.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace bipednav::cli {

Result<bool> CheckOutputPath(const std::string& option, const std::string& path) {
  const std::string where = option + " " + path + ": cannot create it: ";
  if (path.empty()) return MakeError(option + ": an empty file name");
  struct stat st {};
  if (stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    return MakeError(where + (S_ISDIR(st.st_mode) ? "it is a directory" : "it exists and is not a regular file"));
  }
  std::filesystem::path dir = std::filesystem::path(path).parent_path();
  if (dir.empty()) dir = ".";
  if (stat(dir.c_str(), &st) != 0) return MakeError(where + "the directory " + dir.string() + " does not exist");
  if (!S_ISDIR(st.st_mode)) return MakeError(where + dir.string() + " is not a directory");
  // Probe the directory with a file next to the final one (the metrics go there as a temporary
  // file first, then are renamed into place).
  const std::string probe = path + ".probe-" + std::to_string(getpid());
  const int fd = open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) return MakeError(where + std::strerror(errno));
  close(fd);
  unlink(probe.c_str());
  return true;
}

}  // namespace bipednav::cli
