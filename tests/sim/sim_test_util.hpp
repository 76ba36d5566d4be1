// Shared helpers for the simulator tests: scenarios from inline YAML, and a fixture that fails
// any test on a MuJoCo warning or error.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "sim/scenario/scenario_loader.hpp"
#include "sim/world/mujoco_messages.hpp"

namespace bipednav::sim::testing {

inline Scenario ScenarioFromYaml(const std::string& yaml) {
  auto s = ParseScenario(yaml, "inline.yaml");
  if (!s) ADD_FAILURE() << s.error();
  return s ? *s : Scenario{};
}

/// Every simulator test derives from this: MuJoCo warnings turn into test failures.
class MujocoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    InstallMujocoMessageHandlers();
    TakeMujocoWarnings();
  }
  void TearDown() override {
    for (const std::string& w : TakeMujocoWarnings()) ADD_FAILURE() << "MuJoCo warning: " << w;
  }
};

constexpr const char* kModelPath = "models/digit.xml";
constexpr const char* kUrdfPath = "models/digit.urdf";

}  // namespace bipednav::sim::testing
