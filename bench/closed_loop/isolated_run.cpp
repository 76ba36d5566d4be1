#include "bench/closed_loop/isolated_run.hpp"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <exception>

namespace bipednav::bench {
namespace {

bool WriteAll(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = write(fd, text.data() + done, text.size() - done);
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

double Seconds(const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); }

}  // namespace

Result<IsolatedResult> RunIsolated(const std::function<std::string()>& work) {
  int fds[2];
  if (pipe(fds) != 0) return MakeError(std::string("pipe: ") + std::strerror(errno));
  const pid_t pid = fork();
  if (pid < 0) return MakeError(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    close(fds[0]);
    int code = 0;
    std::string out;
    try {
      out = work();
    } catch (const std::exception& e) {
      out = e.what();
      code = 3;
    }
    _exit(WriteAll(fds[1], out) ? code : 4);
  }
  close(fds[1]);
  std::string output;
  char buffer[65536];
  for (;;) {
    const ssize_t n = read(fds[0], buffer, sizeof(buffer));
    if (n <= 0) break;
    output.append(buffer, static_cast<std::size_t>(n));
  }
  close(fds[0]);
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) != pid) return MakeError(std::string("wait4: ") + std::strerror(errno));
  if (WIFSIGNALED(status)) return MakeError("the measurement died of signal " + std::to_string(WTERMSIG(status)));
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return MakeError("the measurement failed: " + output);
  IsolatedResult r;
  r.output = std::move(output);
  r.peak_rss_mb = static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
  r.cpu_s = Seconds(usage.ru_utime) + Seconds(usage.ru_stime);
  return r;
}

}  // namespace bipednav::bench
