// One parameter table, two readers: the program's registry (scenario sections and --set) and the
// validating factories (Navigator::Create, the sensor suite's ValidateParameters). For every
// parameter of both tables: the default is inside its own range; a value at either end is taken
// by both readers; a value just outside is refused by both, each naming the key; what the registry
// reads lands in the field the table names (read back through `bipednav config`'s text).
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <sstream>
#include <string>

#include "nav/navigator/navigator.hpp"
#include "nav/navigator/navigator_parameters.hpp"
#include "sim/core/sensor_parameters.hpp"
#include "tools/cli/parameters.hpp"

namespace bipednav {
namespace {

std::string Text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// The YAML text of `v` for parameter `p` (integers without a fraction).
template <class C>
std::string Literal(const Parameter<C>& p, double v) {
  if (p.kind == ParameterKind::kInteger) return std::to_string(static_cast<long long>(v));
  return Text(v);
}

// Just outside [lo, hi] on each side, as the registry would see it typed by a user.
template <class C>
std::vector<double> Outside(const Parameter<C>& p) {
  const double step = p.kind == ParameterKind::kInteger ? 1.0 : std::max(1e-6, 1e-3 * (p.hi - p.lo));
  return {p.lo - step, p.hi + step};
}

Result<bool> SetOne(const std::string& key, const std::string& value, sim::RunOptions& o) {
  return cli::ApplySetOptions({key + "=" + value}, o);
}

TEST(ParameterTable, DefaultsAreInsideTheirOwnRanges) {
  EXPECT_TRUE(nav::ValidateParameters(nav::NavigatorConfig{}).ok());
  EXPECT_TRUE(sim::ValidateParameters(sim::SensorSuiteConfig{}).ok());
  for (const auto& p : nav::NavigatorParameters()) EXPECT_TRUE(p.Admits(p.get(nav::NavigatorConfig{}))) << p.key;
  for (const auto& p : sim::SensorParameters()) EXPECT_TRUE(p.Admits(p.get(sim::SensorSuiteConfig{}))) << p.key;
}

TEST(ParameterTable, KeysAreUnique) {
  std::set<std::string> keys;
  for (const auto& p : nav::NavigatorParameters()) EXPECT_TRUE(keys.insert("nav." + p.key).second) << p.key;
  for (const auto& p : sim::SensorParameters()) EXPECT_TRUE(keys.insert("sensors." + p.key).second) << p.key;
}

template <class C, class Section>
void CheckBothReadersAgree(const char* prefix, const std::vector<Parameter<C>>& table, Section section,
                           Result<void> (*validate)(const C&)) {
  for (const Parameter<C>& p : table) {
    if (p.kind != ParameterKind::kNumber && p.kind != ParameterKind::kInteger) continue;
    const std::string key = std::string(prefix) + p.key;
    for (const double v : {p.lo, p.hi}) {
      sim::RunOptions o;
      const auto read = SetOne(key, Literal(p, v), o);
      ASSERT_TRUE(read.ok()) << key << "=" << v << ": " << read.error();
      EXPECT_EQ(p.get(section(o)), v) << key << ": the registry set another field than the table reads";
      EXPECT_TRUE(validate(section(o)).ok()) << key << "=" << v;
    }
    for (const double v : Outside(p)) {
      sim::RunOptions o;
      const auto read = SetOne(key, Literal(p, v), o);
      ASSERT_FALSE(read.ok()) << key << "=" << v << " was read";
      EXPECT_NE(read.error().find(p.key), std::string::npos) << read.error();
      C config = section(o);
      p.set(config, v);
      const auto valid = validate(config);
      ASSERT_FALSE(valid.ok()) << key << "=" << v << " passed validation";
      EXPECT_NE(valid.error().find(key + " must be"), std::string::npos) << valid.error();
    }
  }
}

TEST(ParameterTable, RegistryAndNavigatorValidationShareEveryRange) {
  CheckBothReadersAgree<nav::NavigatorConfig>("nav.", nav::NavigatorParameters(),
                                              [](sim::RunOptions& o) -> nav::NavigatorConfig& { return o.nav; },
                                              &nav::ValidateParameters);
}

TEST(ParameterTable, RegistryAndSensorValidationShareEveryRange) {
  CheckBothReadersAgree<sim::SensorSuiteConfig>(
      "sensors.", sim::SensorParameters(),
      [](sim::RunOptions& o) -> sim::SensorSuiteConfig& { return o.simulation.sensors; }, &sim::ValidateParameters);
}

TEST(ParameterTable, NavigatorCreateRefusesAnOutOfRangeValueByName) {
  nav::NavigatorConfig c;
  c.global_map_frequency = 0.05;  // below the registry's 0.1 Hz
  const auto made = nav::Navigator::Create(c, Eigen::Isometry3d::Identity(), 0.0);
  ASSERT_FALSE(made.ok());
  EXPECT_NE(made.error().find("nav.global_map_frequency must be in [0.1, 50], got 0.05"), std::string::npos)
      << made.error();
}

TEST(ParameterTable, OneDepthValueSetsBothCameras) {
  sim::RunOptions o;
  ASSERT_TRUE(cli::ApplySetOptions({"sensors.depth.width=212", "sensors.depth.enabled=false"}, o).ok());
  EXPECT_EQ(o.simulation.sensors.depth_front.width, 212);
  EXPECT_EQ(o.simulation.sensors.depth_rear.width, 212);
  EXPECT_FALSE(o.simulation.sensors.depth_front.enabled);
  EXPECT_FALSE(o.simulation.sensors.depth_rear.enabled);
}

TEST(ParameterTable, ChoicesAndSidestepping) {
  sim::RunOptions o;
  ASSERT_TRUE(cli::ApplySetOptions({"nav.localization=ground_truth", "sensors.ray_backend=culled", "nav.max_vel_y=0.2"}, o).ok());
  EXPECT_EQ(o.nav.localization, odometry::LocalizationSource::kGroundTruth);
  EXPECT_EQ(o.simulation.sensors.ray_backend, sim::RayBackend::kCulled);
  EXPECT_EQ(planning::DriveModeOf(o.nav.local_planner), planning::DriveMode::kOmnidirectional);
  ASSERT_TRUE(cli::ApplySetOptions({"nav.max_vel_y=0"}, o).ok());
  EXPECT_EQ(planning::DriveModeOf(o.nav.local_planner), planning::DriveMode::kDifferential);
  const auto bad = cli::ApplySetOptions({"nav.localization=gps"}, o);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().find("nav.localization"), std::string::npos) << bad.error();
}

TEST(ParameterTable, TebLimitsSetThePassingDecisionsCopies) {
  sim::RunOptions o;
  ASSERT_TRUE(cli::ApplySetOptions({"nav.max_vel_x=0.4", "nav.acc_lim_x=0.25", "nav.max_vel_theta=0.7"}, o).ok());
  EXPECT_EQ(o.nav.executive.max_vel_theta, 0.7);
  EXPECT_EQ(o.nav.passing.decision.max_speed, 0.4);
  EXPECT_EQ(o.nav.passing.decision.accel_limit, 0.25);
  EXPECT_TRUE(nav::Navigator::Create(o.nav, Eigen::Isometry3d::Identity(), 0.0).ok());
}

TEST(ParameterTable, ConfigTextShowsEveryParameterWithItsRange) {
  const std::string text = cli::FormatParameters(sim::RunOptions{});
  EXPECT_NE(text.find("  global_map_frequency: 2  # Hz, global map updates (paper 2), in [0.1, 50]"), std::string::npos)
      << text;
  EXPECT_NE(text.find("    width: 106  # px, image width (native 848), in [2, 1280]"), std::string::npos) << text;
  std::size_t lines = 0;
  for (const char ch : text) lines += ch == '\n';
  // One line per parameter plus the section and sub-section headings.
  EXPECT_GE(lines, nav::NavigatorParameters().size() + sim::SensorParameters().size());
}

}  // namespace
}  // namespace bipednav
