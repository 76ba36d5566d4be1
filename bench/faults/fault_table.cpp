// Prints, as a Markdown table, how `bipednav` ends on every fault of issue 20: exit status, wall
// time from the fault (program start for bad input) to exit, the metrics written, and for a
// walking robot the time from the fault to the first stop command the (fake) robot received.
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "tests/cli/child_process.hpp"
#include "tests/digit_link/fake_digit.hpp"
#include "tests/digit_link/trickle_server.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using bipednav::Pose2D;
using bipednav::Twist2D;
using bipednav::sim::digit_test::FakeDigit;
using bipednav::sim::digit_test::TrickleServer;
using bipednav::test::ChildProcess;

const std::string kDir = "/tmp/bipednav_fault_table_" + std::to_string(getpid());
const std::string kHwStatic = std::string(BIPEDNAV_SOURCE_DIR) + "/scenarios/paper_hw_static.yaml";
const std::string kBase = "duration: 30\nrobot: {start: [0, 0, 0]}\ngoals: [{time: 0, pose: [3, 0, 0]}]\n";

double Ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

std::string Write(const std::string& name, const std::string& text) {
  const std::string path = kDir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string MetricsText(const std::string& path) {
  std::ifstream in(path);
  const nlohmann::json m = nlohmann::json::parse(in, nullptr, false);
  if (m.is_discarded()) return "none";
  std::string detail = m.value("outcome_detail", "");
  if (detail.size() > 70) detail = detail.substr(0, 70) + "...";
  return m.value("outcome", "?") + (detail.empty() ? "" : ": " + detail);
}

struct Row {
  std::string fault;
  int exit = -1000;
  double exit_ms = 0;
  std::string metrics = "none";
  std::string stop = "n/a";
};

void Print(const Row& r) {
  std::printf("| %s | %d | %.0f ms | %s | %s |\n", r.fault.c_str(), r.exit, r.exit_ms, r.metrics.c_str(), r.stop.c_str());
  std::fflush(stdout);
}

/// Runs `bipednav ARGS` to its end (bad input: the fault is the start).
Row Program(const std::string& fault, std::vector<std::string> args, const std::string& metrics = "") {
  args.insert(args.begin(), BIPEDNAV_BINARY);
  const auto start = Clock::now();
  ChildProcess child(args, kDir + "/out", kDir + "/err");
  Row r{fault};
  r.exit = child.Wait(120.0).value_or(-1000);
  r.exit_ms = Ms(Clock::now() - start);
  if (!metrics.empty()) r.metrics = MetricsText(metrics);
  return r;
}

bool Walking(const FakeDigit& fake) {
  for (const auto& m : fake.Moves()) {
    if (m.velocity.vx > 0.05) return true;
  }
  return false;
}

/// A Digit run against `fake`; `inject` is the fault, applied once the robot walks (or at once
/// when `before_start`).
Row DigitFault(const std::string& fault, FakeDigit& fake, const std::function<void(ChildProcess&)>& inject,
               bool before_start = false, const std::string& watchdog = "0.2") {
  const std::string metrics = kDir + "/m.json";
  std::remove(metrics.c_str());
  fake.SetPose(Pose2D{1.0, 4.3, 0.0});
  ChildProcess child({BIPEDNAV_BINARY, "run", kHwStatic, "--controller", "digit", "--digit-host",
                      "127.0.0.1:" + std::to_string(fake.port()), "--metrics", metrics, "--digit-watchdog", watchdog},
                     kDir + "/out", kDir + "/err");
  if (!before_start) {
    for (int i = 0; i < 3000 && !Walking(fake); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const auto t_fault = Clock::now();
  inject(child);
  Row r{fault};
  r.exit = child.Wait(120.0).value_or(-1000);
  r.exit_ms = Ms(Clock::now() - t_fault);
  r.metrics = MetricsText(metrics);
  if (!before_start) {
    for (const auto& m : fake.Moves()) {
      if (m.when >= t_fault && m.velocity.vx == 0.0 && m.velocity.vy == 0.0 && m.velocity.wz == 0.0) {
        r.stop = std::to_string(static_cast<int>(Ms(m.when - t_fault))) + " ms";
        break;
      }
    }
  }
  return r;
}

/// SIGINT/SIGTERM to a stand-in run once its loop is going (the first --verbose line).
Row StandInSignal(const std::string& fault, int signal) {
  const std::string metrics = kDir + "/m.json";
  std::remove(metrics.c_str());
  ChildProcess child({BIPEDNAV_BINARY, "run", std::string(BIPEDNAV_SOURCE_DIR) + "/scenarios/paper_sim_static.yaml",
                      "--verbose", "--metrics", metrics},
                     kDir + "/out", kDir + "/err");
  for (int i = 0; i < 3000; ++i) {
    std::ifstream err(kDir + "/err");
    const std::string text((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
    if (text.find("[t=") != std::string::npos) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const auto t_fault = Clock::now();
  child.Signal(signal);
  Row r{fault};
  r.exit = child.Wait(120.0).value_or(-1000);
  r.exit_ms = Ms(Clock::now() - t_fault);
  r.metrics = MetricsText(metrics);
  return r;
}

}  // namespace

int main() {
  mkdir(kDir.c_str(), 0755);
  std::printf("| fault | exit | time to exit | metrics written | fault to stop command |\n|---|---|---|---|---|\n");
  // Crashes and hangs (bad input: the time is from program start).
  Print(Program("name of 30 000 characters (check)", {"check", Write("long.yaml", "name: " + std::string(30000, 'a') + "\n" + kBase)}));
  Print(Program("alias cycle under nav: (run)", {"run", Write("cycle.yaml", "name: c\n" + kBase + "nav: &n {x: *n}\n")}));
  std::string bomb = "name: b\n" + kBase + "nav:\n  a0: &a0 [1, 1, 1, 1, 1, 1, 1, 1, 1]\n";
  for (int i = 1; i < 9; ++i) {
    bomb += "  a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int j = 0; j < 9; ++j) bomb += std::string(j ? ", " : "") + "*a" + std::to_string(i - 1);
    bomb += "]\n";
  }
  Print(Program("9 x 9 alias bomb under nav: (run)", {"run", Write("bomb.yaml", bomb)}));
  std::string aliased = "name: a\n" + kBase + "world:\n  obstacles:\n  - &o {shape: cylinder, xy: [10, 10], radius: 0.1, height: 1}\n";
  for (int i = 0; i < 100000; ++i) aliased += "  - *o\n";
  Print(Program("100 000-alias obstacle list (check)", {"check", Write("aliased.yaml", aliased)}));
  const std::string fifo = kDir + "/fifo.yaml";
  mkfifo(fifo.c_str(), 0600);
  Print(Program("FIFO as the scenario (check)", {"check", fifo}));
  Print(Program("/dev/zero as the scenario (check)", {"check", "/dev/zero"}));
  {
    std::ofstream big(kDir + "/big.yaml");
    big << "name: big\nduration: 30\nrobot: {start: [0, 0, 0]}\ngoals:\n";
    for (int i = 0; i < 1000000; ++i) big << "  - {time: 0, pose: [1, 1, 0]}\n";
  }
  Print(Program("50 MB file with 10^6 goals (check)", {"check", kDir + "/big.yaml"}));
  // Wrong accepts and misleading messages.
  Print(Program("bad nav: override (check)", {"check", Write("override.yaml", "name: o\n" + kBase + "nav: {max_vel_x: fast}\n")}));
  Print(Program("duration: !!str 90 (check)", {"check", Write("str.yaml", "name: s\nduration: !!str 90\nrobot: {start: [0, 0, 0]}\ngoals: [{time: 0, pose: [3, 0, 0]}]\n")}));
  Print(Program("start at 1e15 m (check)", {"check", Write("far.yaml", "name: f\nduration: 30\nrobot: {start: [1e15, 0, 0]}\ngoals: [{time: 0, pose: [3, 0, 0]}]\n")}));
  Print(Program("complex key under nav: (config)", {"config", Write("key.yaml", "name: k\n" + kBase + "nav:\n  ? [a, b]\n  : 3\n")}));
  Print(Program("1000 levels of nesting (check)", {"check", Write("deep.yaml", "name: d\n" + kBase + "nav: " + std::string(1000, '[') + std::string(1000, ']') + "\n")}));
  Print(Program("10 MB value (check)", {"check", Write("value.yaml", "name: v\n" + kBase + "description: " + std::string(1000000, 'x') + "\n")}));
  Print(Program("--digit-host ws://127.0.0.1:8080", {"run", kHwStatic, "--controller", "digit", "--digit-host", "ws://127.0.0.1:8080"}));
  // Data loss.
  Print(Program("--metrics /nonexistent/dir/m.json", {"run", kHwStatic, "--metrics", "/nonexistent/dir/m.json"}));
  const std::string m = kDir + "/m.json";
  std::remove(m.c_str());
  Print(Program("Digit link refused", {"run", kHwStatic, "--controller", "digit", "--digit-host", "127.0.0.1:1", "--metrics", m}, m));
  std::remove(m.c_str());
  Print(Program("Digit host unresolvable", {"run", kHwStatic, "--controller", "digit", "--digit-host", "no-such-digit.invalid", "--metrics", m}, m));
  {
    FakeDigit f;
    f.SetCloseOnOpen(true);
    Print(DigitFault("Digit closes the session at once", f, [](ChildProcess&) {}, true));
  }
  {
    FakeDigit f;
    f.SetPrivilegeMode(FakeDigit::PrivilegeMode::kSilent);
    Print(DigitFault("Digit silent in the handshake", f, [](ChildProcess&) {}, true));
  }
  {
    FakeDigit f;
    f.SetPrivilegeMode(FakeDigit::PrivilegeMode::kMalformed);
    Print(DigitFault("Digit malformed in the handshake", f, [](ChildProcess&) {}, true));
  }
  {
    TrickleServer trickle;
    std::remove(m.c_str());
    Print(Program("Digit handshake trickled", {"run", kHwStatic, "--controller", "digit", "--digit-host",
                                               "127.0.0.1:" + std::to_string(trickle.port()), "--metrics", m}, m));
  }
  Print(StandInSignal("SIGINT during a stand-in run", SIGINT));
  Print(StandInSignal("SIGTERM during a stand-in run", SIGTERM));
  {
    FakeDigit f;
    Print(DigitFault("SIGINT while walking (Digit)", f, [](ChildProcess& c) { c.Signal(SIGINT); }));
  }
  {
    FakeDigit f;
    Print(DigitFault("SIGTERM while walking (Digit)", f, [](ChildProcess& c) { c.Signal(SIGTERM); }));
  }
  {
    FakeDigit f;
    Print(DigitFault("Digit goes silent while walking", f, [&f](ChildProcess&) {
      f.SetKinematicsMode(FakeDigit::KinematicsMode::kSilent);
      f.SetPrivilegeMode(FakeDigit::PrivilegeMode::kSilent);
    }));
  }
  {
    FakeDigit f;
    Print(DigitFault("Digit refuses action-move while walking", f, [&f](ChildProcess&) { f.SetRefuseMoves(true); }));
  }
  {
    FakeDigit f;
    Print(DigitFault("Digit revokes the privilege while walking", f, [&f](ChildProcess&) {
      f.SendRaw(R"(["privileges", {"privileges": [{"privilege": "change-action-command", "has": false}]}])");
    }));
  }
  {
    FakeDigit f;
    Print(DigitFault("message nested 100 000 deep while walking (run goes on)", f, [&f](ChildProcess&) {
      f.SendRaw("[\"robot-status\", {\"x\": " + std::string(100000, '[') + std::string(100000, ']') + "}]");
    }, false, "1.0"));
  }
  {
    FakeDigit f;
    Print(DigitFault("error about no request of ours while walking (run goes on)", f, [&f](ChildProcess&) {
      f.SendRaw(R"(["error", {"info": "unknown message type get-privileges"}])");
    }, false, "1.0"));
  }
  return 0;
}
