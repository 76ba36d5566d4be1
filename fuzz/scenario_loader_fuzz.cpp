// Fuzz target: the whole textual validation of a scenario file, as `check` and `run` do it
// before the world is built: the bounded YAML walk, the strict scenario readers and checks, and
// the nav:/sensors: overrides onto the default run options. Besides "no crash, no hang, no
// sanitizer report" it checks the contract: every rejection is a set of `FILE...` lines of
// bounded length, and an accepted scenario is within the documented limits.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz/fuzz_check.hpp"
#include "sim/scenario/scenario_loader.hpp"
#include "tools/cli/parameters.hpp"

namespace {

using namespace bipednav;

constexpr const char* kSource = "fuzz.yaml";
constexpr std::size_t kMaxMessageLine = 1000;

bool Within(double v, double bound) { return std::isfinite(v) && std::abs(v) <= bound; }

void CheckAccepted(const sim::Scenario& s) {
  FUZZ_CHECK(!s.name.empty() && s.name.size() <= sim::kMaxNameChars, s.name);
  for (char c : s.name) FUZZ_CHECK((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_', s.name);
  FUZZ_CHECK(s.duration > 0.0 && s.duration <= sim::kMaxDuration, std::to_string(s.duration));
  FUZZ_CHECK(!s.goals.empty() && s.goals.size() <= sim::kMaxGoals, "goals");
  for (std::size_t i = 0; i < s.goals.size(); ++i) {
    const sim::Goal& g = s.goals[i];
    FUZZ_CHECK(g.time >= 0.0 && g.time < s.duration, "goal time");
    FUZZ_CHECK(i == 0 || g.time >= s.goals[i - 1].time, "goals sorted");
    FUZZ_CHECK(Within(g.pose.x, sim::kWorldBound) && Within(g.pose.y, sim::kWorldBound), "goal position");
    FUZZ_CHECK(Within(g.pose.yaw, sim::kAngleBound), "goal yaw");
  }
  FUZZ_CHECK(Within(s.robot.start.x, sim::kWorldBound) && Within(s.robot.start.y, sim::kWorldBound), "start");
  FUZZ_CHECK(s.obstacles.size() <= sim::kMaxObstacles, "obstacles");
  for (const sim::Obstacle& o : s.obstacles) {
    FUZZ_CHECK(Within(o.xy.x(), sim::kWorldBound) && Within(o.xy.y(), sim::kWorldBound), "obstacle xy");
    FUZZ_CHECK(o.height > 0.0 && o.height <= sim::kWorldBound, "height");
    FUZZ_CHECK(o.shape != sim::ObstacleShape::kCylinder || (o.radius > 0.0 && o.radius <= sim::kWorldBound), "radius");
    FUZZ_CHECK(o.shape != sim::ObstacleShape::kBox || (o.size.x() > 0.0 && o.size.y() > 0.0), "size");
    FUZZ_CHECK(o.vanish > o.appear, "appear/vanish");
    if (o.motion) {
      FUZZ_CHECK(!o.motion->waypoints.empty() && o.motion->waypoints.size() <= sim::kMaxWaypoints, "waypoints");
      FUZZ_CHECK(o.motion->speed > 0.0 && o.motion->speed <= sim::kMaxSpeed, "speed");
      FUZZ_CHECK((o.xy - o.motion->waypoints.front()).norm() <= 1e-9, "xy is the first waypoint");
    }
  }
  FUZZ_CHECK(s.nav.IsMap() && s.sensors.IsMap(), "overrides are maps");
  FUZZ_CHECK(s.source == kSource, s.source);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const Result<sim::Scenario> scenario = sim::ParseScenario(text, kSource);
  if (!scenario) {
    FUZZ_CHECK(!scenario.error().empty(), "an empty error");
    FUZZ_CHECK(fuzz::LinesStartWith(scenario.error(), kSource, kMaxMessageLine), scenario.error());
    return 0;
  }
  CheckAccepted(*scenario);
  sim::RunOptions options;
  const Result<bool> applied = cli::ApplyParameterOverrides(scenario->nav, scenario->sensors, kSource, options);
  if (!applied) FUZZ_CHECK(fuzz::LinesStartWith(applied.error(), kSource, kMaxMessageLine), applied.error());
  return 0;
}
