#include "tools/sweep/process_pool.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <map>
#include <thread>

extern char** environ;

namespace bipednav::sweep {
namespace {

using Clock = std::chrono::steady_clock;

std::atomic<int> g_stop_signal{0};

extern "C" void OnStopSignal(int signal) { g_stop_signal.store(signal); }

/// Installs the stop handlers for its lifetime and restores the previous ones.
class StopSignals {
 public:
  StopSignals() {
    g_stop_signal.store(0);
    struct sigaction sa {};
    sa.sa_handler = OnStopSignal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  bool stopped() const { return g_stop_signal.load() != 0; }

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

struct Running {
  std::size_t index = 0;
  Clock::time_point started;
  Clock::time_point term_sent{};  // when SIGTERM went out (zero: not yet)
  bool timed_out = false;
};

/// Starts one child; its pid, or -1 with `error` set.
pid_t Spawn(const std::string& program, const ChildSpec& spec, std::string& error) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, spec.log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t defaults, empty;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  sigaddset(&defaults, SIGPIPE);
  sigemptyset(&empty);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setsigmask(&attr, &empty);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
  std::vector<char*> argv;
  for (const std::string& a : spec.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, program.c_str(), &actions, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) {
    error = "cannot start " + program + ": " + std::strerror(rc);
    return -1;
  }
  return pid;
}

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

}  // namespace

std::string SignalName(int signal) {
  switch (signal) {
    case SIGKILL: return "SIGKILL";
    case SIGTERM: return "SIGTERM";
    case SIGINT: return "SIGINT";
    case SIGSEGV: return "SIGSEGV";
    case SIGABRT: return "SIGABRT";
    case SIGBUS: return "SIGBUS";
    case SIGFPE: return "SIGFPE";
    case SIGILL: return "SIGILL";
    default: return "signal " + std::to_string(signal);
  }
}

bool RunPool(const PoolOptions& options, const std::vector<ChildSpec>& specs,
             const std::function<void(const ChildResult&)>& on_done, const std::function<void(int)>& on_tick) {
  StopSignals stop;
  std::map<pid_t, Running> running;
  std::size_t next = 0;
  const auto kill_grace = std::chrono::seconds(5);
  while (next < specs.size() || !running.empty()) {
    while (!stop.stopped() && next < specs.size() && static_cast<int>(running.size()) < std::max(1, options.jobs)) {
      std::string error;
      const pid_t pid = Spawn(options.program, specs[next], error);
      if (pid < 0) {
        ChildResult r;
        r.index = next;
        r.spawn_error = error;
        on_done(r);
      } else {
        running[pid] = Running{next, Clock::now()};
      }
      ++next;
    }
    if (stop.stopped()) next = specs.size();
    // Reap every child that has ended.
    for (;;) {
      int status = 0;
      const pid_t pid = ::waitpid(-1, &status, WNOHANG);
      if (pid <= 0) break;
      auto it = running.find(pid);
      if (it == running.end()) continue;
      ChildResult r;
      r.index = it->second.index;
      r.wall_time_s = Seconds(Clock::now() - it->second.started);
      r.timed_out = it->second.timed_out;
      if (WIFEXITED(status)) {
        r.exit_code = WEXITSTATUS(status);
      } else if (WIFSIGNALED(status)) {
        r.signal = WTERMSIG(status);
        r.exit_code = 128 + r.signal;
      }
      const bool stopped_by_us = stop.stopped() && r.signal != 0 && !r.timed_out;
      running.erase(it);
      if (!stopped_by_us) on_done(r);
    }
    // Time limits, and the stop request.
    const Clock::time_point now = Clock::now();
    for (auto& [pid, child] : running) {
      const double limit = specs[child.index].time_limit_s;
      const bool over = limit > 0.0 && Seconds(now - child.started) > limit;
      if ((over || stop.stopped()) && child.term_sent == Clock::time_point{}) {
        child.timed_out = over && !stop.stopped();
        child.term_sent = now;
        ::kill(pid, SIGTERM);
      } else if (child.term_sent != Clock::time_point{} && now - child.term_sent > kill_grace) {
        ::kill(pid, SIGKILL);
      }
    }
    on_tick(static_cast<int>(running.size()));
    if (!running.empty() || next < specs.size()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return !stop.stopped();
}

}  // namespace bipednav::sweep
