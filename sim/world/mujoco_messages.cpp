#include "sim/world/mujoco_messages.hpp"

#include <mujoco/mujoco.h>

#include <mutex>

namespace bipednav::sim {
namespace {

std::mutex& Mutex() {
  static std::mutex m;
  return m;
}
std::vector<std::string>& Warnings() {
  static std::vector<std::string> w;
  return w;
}

void OnWarning(const char* msg) {
  std::lock_guard<std::mutex> lock(Mutex());
  Warnings().emplace_back(msg ? msg : "");
}

void OnError(const char* msg) { throw MujocoError(std::string("MuJoCo error: ") + (msg ? msg : "")); }

}  // namespace

void InstallMujocoMessageHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_warning = OnWarning;
    mju_user_error = OnError;
  });
}

std::vector<std::string> TakeMujocoWarnings() {
  std::lock_guard<std::mutex> lock(Mutex());
  std::vector<std::string> out;
  out.swap(Warnings());
  return out;
}

}  // namespace bipednav::sim
