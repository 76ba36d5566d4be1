#include "sim/input/bounded_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace bipednav::sim::input {
namespace {

const char* KindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

/// Closes the descriptor on every path.
struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) close(fd);
  }
};

}  // namespace

std::string FormatBytes(std::size_t bytes) {
  if (bytes >= (1u << 20) && bytes % (1u << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  if (bytes >= (1u << 10) && bytes % (1u << 10) == 0) return std::to_string(bytes >> 10) + " KiB";
  return std::to_string(bytes) + " bytes";
}

Result<std::string> ReadRegularFile(const std::string& path, std::size_t max_bytes, const std::string& what) {
  const std::string prefix = path + ": cannot read the " + what + ": ";
  // O_NONBLOCK: opening a FIFO must not wait for a writer; it is refused below.
  Fd file{open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC)};
  if (file.fd < 0) return MakeError(prefix + std::strerror(errno));
  struct stat st {};
  if (fstat(file.fd, &st) != 0) return MakeError(prefix + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) {
    const std::string kind = KindOf(st.st_mode);
    return MakeError(prefix + "it is " + (kind.rfind("not", 0) == 0 ? kind : kind + ", not a regular file"));
  }
  const std::string limit = " (the limit is " + FormatBytes(max_bytes) + ")";
  if (static_cast<unsigned long long>(st.st_size) > max_bytes) {
    return MakeError(prefix + "it has " + std::to_string(st.st_size) + " bytes" + limit);
  }
  std::string text;
  text.resize(max_bytes + 1);  // one more: a file that grew after fstat is still caught
  std::size_t got = 0;
  while (got < text.size()) {
    const ssize_t n = read(file.fd, &text[got], text.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return MakeError(prefix + std::strerror(errno));
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  if (got > max_bytes) return MakeError(prefix + "it has more than " + FormatBytes(max_bytes) + limit);
  text.resize(got);
  return text;
}

}  // namespace bipednav::sim::input
