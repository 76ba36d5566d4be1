#include "tools/os/atomic_file.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace bipednav::os {
namespace {

std::string Why() { return std::strerror(errno); }

/// Writes all of `data` (write(2) may write less than asked).
bool WriteAll(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

Result<bool> MakeParent(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (parent.empty()) return true;
  std::error_code ec;
  std::filesystem::create_directories(parent, ec);
  if (ec) return MakeError(path + ": cannot create its folder " + parent.string() + ": " + ec.message());
  return true;
}

}  // namespace

Result<bool> WriteFileAtomically(const std::string& path, const std::string& text) {
  if (auto made = MakeParent(path); !made) return made;
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return MakeError(path + ": cannot write it: " + Why());
  const bool written = WriteAll(fd, text.data(), text.size()) && ::fsync(fd) == 0;
  const std::string why = written ? "" : Why();
  ::close(fd);
  if (!written || std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string reason = written ? Why() : why;
    std::remove(tmp.c_str());
    return MakeError(path + ": cannot write it: " + reason);
  }
  return true;
}

Result<bool> AppendLine(const std::string& path, const std::string& line) {
  if (auto made = MakeParent(path); !made) return made;
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) return MakeError(path + ": cannot append to it: " + Why());
  if (::flock(fd, LOCK_EX) != 0) {
    const std::string why = Why();
    ::close(fd);
    return MakeError(path + ": cannot lock it: " + why);
  }
  std::string record = line + "\n";
  struct stat st {};
  if (::fstat(fd, &st) == 0 && st.st_size > 0) {
    char last = '\n';
    if (::pread(fd, &last, 1, st.st_size - 1) == 1 && last != '\n') record.insert(record.begin(), '\n');
  }
  const bool ok = WriteAll(fd, record.data(), record.size()) && ::fsync(fd) == 0;
  const std::string why = ok ? "" : Why();
  ::flock(fd, LOCK_UN);
  ::close(fd);
  if (!ok) return MakeError(path + ": cannot append to it: " + why);
  return true;
}

Result<std::string> ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return MakeError(path + ": cannot read it: " + Why());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace bipednav::os
