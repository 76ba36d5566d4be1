#include "sim/reachability/scenario_route.hpp"

#include <string>

namespace bipednav::sim {

Result<ScenarioRoute> FindScenarioRoute(const Scenario& scenario, const RouteSearchConfig& config) {
  const ClearanceField field = ClearanceField::ForScenario(scenario);
  ScenarioRoute out;
  Eigen::Vector2d from(scenario.robot.start.x, scenario.robot.start.y);
  std::string from_name = "the start";
  for (std::size_t g = 0; g < scenario.goals.size(); ++g) {
    const Eigen::Vector2d to(scenario.goals[g].pose.x, scenario.goals[g].pose.y);
    const std::string to_name = "goals[" + std::to_string(g) + "]";
    auto leg = FindRoute(field, from, to, config);
    if (!leg) return MakeError(from_name + " to " + to_name + ": " + leg.error());
    out.length_m += leg->length_m;
    out.legs.push_back(std::move(*leg));
    from = to;
    from_name = to_name;
  }
  return out;
}

}  // namespace bipednav::sim
