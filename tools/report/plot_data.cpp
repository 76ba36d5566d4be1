#include "tools/report/plot_data.hpp"

#include <cmath>
#include <map>

#include "tools/report/report_sections.hpp"

namespace bipednav::report {
namespace {

nlohmann::json Interval(const Proportion& p) { return {p.value, p.lower, p.upper, p.trials}; }

nlohmann::json Point(double x, double y) { return {x, y}; }

nlohmann::json Values(const std::vector<const RunRow*>& rows, std::optional<double> RunRow::*field, bool succeeded_only) {
  nlohmann::json out = nlohmann::json::array();
  for (const RunRow* r : rows) {
    if (succeeded_only && !r->success()) continue;
    if ((r->*field)) out.push_back(*(r->*field));
  }
  return out;
}

}  // namespace

nlohmann::json WorldSketch(const sim::Scenario& s, const std::optional<sim::ScenarioRoute>& route, const std::string& title) {
  nlohmann::json w;
  w["title"] = title;
  w["walls"] = s.walls ? nlohmann::json{Point(s.walls->min.x(), s.walls->min.y()), Point(s.walls->max.x(), s.walls->max.y())}
                       : nlohmann::json(nullptr);
  nlohmann::json obstacles = nlohmann::json::array();
  for (const sim::Obstacle& o : s.obstacles) {
    nlohmann::json j{{"shape", sim::ToString(o.shape)}, {"xy", Point(o.xy.x(), o.xy.y())}};
    if (o.shape == sim::ObstacleShape::kCylinder) {
      j["radius"] = o.radius;
    } else {
      j["size"] = Point(o.size.x(), o.size.y());
      j["yaw"] = o.yaw;
    }
    if (o.motion) {
      nlohmann::json path = nlohmann::json::array();
      for (const Eigen::Vector2d& p : o.motion->waypoints) path.push_back(Point(p.x(), p.y()));
      j["path"] = path;
    }
    obstacles.push_back(j);
  }
  w["obstacles"] = obstacles;
  w["start"] = {s.robot.start.x, s.robot.start.y, s.robot.start.yaw};
  nlohmann::json goals = nlohmann::json::array();
  for (const sim::Goal& g : s.goals) goals.push_back({g.pose.x, g.pose.y, g.pose.yaw});
  w["goals"] = goals;
  nlohmann::json line = nlohmann::json::array();
  if (route) {
    for (const sim::Route& leg : route->legs) {
      for (const Eigen::Vector2d& p : leg.points) line.push_back(Point(p.x(), p.y()));
    }
  }
  w["route"] = line;
  return w;
}

nlohmann::json PlotData(const Summary& s, const std::vector<RunRow>& rows, const std::vector<nlohmann::json>& worlds) {
  nlohmann::json d;
  d["title"] = s.name.empty() ? "sweep" : s.name;
  std::map<std::string, std::vector<const RunRow*>> by_family;
  for (const RunRow& r : rows) by_family[r.family].push_back(&r);
  nlohmann::json families = nlohmann::json::array();
  for (const GroupStats& g : s.families) {
    const auto& members = by_family[g.label];
    nlohmann::json f{{"name", g.label},
                     {"success", Interval(g.success)},
                     {"collision", Interval(g.collision)},
                     {"timeout", Interval(g.timeout)},
                     {"scores", g.scores},
                     {"sim_time_s", Values(members, &RunRow::sim_time_s, true)},
                     {"path_length_m", Values(members, &RunRow::path_length_m, true)},
                     {"min_clearance_m", Values(members, &RunRow::min_clearance_m, false)}};
    nlohmann::json ratios = nlohmann::json::array();
    for (const RunRow* r : members) {
      if (r->success() && r->sim_time_s && r->optimal_time_s && *r->optimal_time_s > 0) ratios.push_back(*r->sim_time_s / *r->optimal_time_s);
    }
    f["time_over_optimal"] = ratios;
    nlohmann::json by_difficulty = nlohmann::json::array();
    for (const GroupStats& fd : s.family_difficulties) {
      if (fd.label.rfind(g.label + " ", 0) != 0) continue;
      by_difficulty.push_back({std::stod(fd.label.substr(g.label.size() + 1)), Interval(fd.success)});
    }
    f["difficulty"] = by_difficulty;
    families.push_back(f);
  }
  d["families"] = families;
  nlohmann::json sets = nlohmann::json::array();
  for (const GroupStats& g : s.parameter_sets) sets.push_back({{"label", g.label}, {"success", Interval(g.success)}});
  d["parameter_sets"] = sets;
  d["against"] = nullptr;
  if (s.against) {
    nlohmann::json a = nlohmann::json::array();
    for (const PairedGroup& g : s.against->families) {
      a.push_back({{"name", g.label}, {"here", Interval(g.here)}, {"there", Interval(g.there)}, {"p", g.mcnemar_p}});
    }
    d["against"] = {{"label", s.against->against}, {"families", a}};
  }
  nlohmann::json w = nlohmann::json::array();
  for (std::size_t i = 0; i < worlds.size(); ++i) {
    if (worlds[i].is_null()) continue;
    nlohmann::json world = worlds[i];
    world["file"] = WorstWorldPlot(i);
    w.push_back(world);
  }
  d["worlds"] = w;
  return d;
}

}  // namespace bipednav::report
