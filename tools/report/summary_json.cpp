#include "tools/report/summary_json.hpp"

#include <cmath>
#include <filesystem>

#include "tools/sweep/sweep_runner.hpp"

namespace bipednav::report {
namespace {

nlohmann::ordered_json Num(double x) { return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr); }
nlohmann::ordered_json Opt(const std::optional<double>& x) { return x ? Num(*x) : nlohmann::ordered_json(nullptr); }

nlohmann::ordered_json Rate(const Proportion& p) {
  return {{"value", Num(p.value)}, {"lower", Num(p.lower)}, {"upper", Num(p.upper)}, {"successes", p.successes},
          {"trials", p.trials}};
}

nlohmann::ordered_json Dist(const Distribution& d) {
  return {{"n", d.n},         {"min", Num(d.min)}, {"p10", Num(d.p10)}, {"median", Num(d.median)},
          {"p90", Num(d.p90)}, {"max", Num(d.max)}, {"mean", Num(d.mean)}};
}

nlohmann::ordered_json Group(const GroupStats& g) {
  nlohmann::ordered_json j;
  if (!g.hash.empty()) {
    j["parameters"] = g.parameters;
    j["label"] = g.label;
  }
  j["runs"] = g.runs;
  j["succeeded"] = g.succeeded;
  j["collisions"] = g.collisions;
  j["timeouts"] = g.timeouts;
  j["failed"] = g.failed;
  j["crashed"] = g.crashed;
  j["success_rate"] = Rate(g.success);
  j["collision_rate"] = Rate(g.collision);
  j["timeout_rate"] = Rate(g.timeout);
  j["barn_score"] = {{"mean", Num(g.score_mean)}, {"runs", g.scored}};
  j["distributions"] = {{"sim_time_s", Dist(g.sim_time_s)},
                        {"path_length_m", Dist(g.path_length_m)},
                        {"min_clearance_m", Dist(g.min_clearance_m)},
                        {"time_over_optimal", Dist(g.time_over_optimal)}};
  return j;
}

nlohmann::ordered_json Groups(const std::vector<GroupStats>& groups, bool by_hash) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const GroupStats& g : groups) j[by_hash ? g.hash : g.label] = Group(g);
  return j;
}

nlohmann::ordered_json PairedJson(const PairedGroup& g) {
  return {{"pairs", g.pairs},
          {"both_succeeded", g.both},
          {"only_here", g.here_only},
          {"only_there", g.there_only},
          {"neither", g.neither},
          {"success_here", Rate(g.here)},
          {"success_there", Rate(g.there)},
          {"difference", Num(g.difference)},
          {"mcnemar_p", Num(g.mcnemar_p)},
          {"time_change_s", Dist(g.time_change_s)}};
}

}  // namespace

std::string RunCommand(const RunRow& r, const std::string& sweep_dir) {
  const std::filesystem::path file(r.scenario_file);
  const std::string shown = file.is_absolute() || sweep_dir.empty() ? file.string() : (std::filesystem::path(sweep_dir) / file).string();
  return sweep::ReproduceCommand(shown, r.seed, r.parameters);
}

nlohmann::ordered_json SummaryJson(const Summary& s) {
  nlohmann::ordered_json j;
  j["name"] = s.name;
  j["description"] = s.description;
  j["runs_planned"] = s.runs_planned ? nlohmann::ordered_json(*s.runs_planned) : nlohmann::ordered_json(nullptr);
  j["revisions"] = s.revisions;
  const nlohmann::ordered_json all = Group(s.all);
  for (const auto& [key, value] : all.items()) j[key] = value;
  j["families"] = Groups(s.families, false);
  j["difficulties"] = Groups(s.difficulties, false);
  j["family_difficulties"] = Groups(s.family_difficulties, false);
  j["parameter_sets"] = Groups(s.parameter_sets, true);
  nlohmann::ordered_json worst = nlohmann::ordered_json::array();
  for (const RunRow& r : s.worst) {
    worst.push_back({{"scenario", r.scenario},
                     {"scenario_file", r.scenario_file},
                     {"family", r.family},
                     {"seed", r.seed},
                     {"parameters", r.parameters},
                     {"outcome", ToString(r.outcome)},
                     {"detail", r.detail},
                     {"sim_time_s", Opt(r.sim_time_s)},
                     {"min_clearance_m", Opt(r.min_clearance_m)},
                     {"barn_score", Opt(r.score)},
                     {"command", RunCommand(r, "")}});
  }
  j["worst_runs"] = worst;
  if (s.against) {
    nlohmann::ordered_json a;
    a["against"] = s.against->against;
    a["paired_by"] = s.against->paired_by;
    a["unpaired_here"] = s.against->unpaired_here;
    a["unpaired_there"] = s.against->unpaired_there;
    a["all"] = PairedJson(s.against->all);
    nlohmann::ordered_json fam = nlohmann::ordered_json::object();
    for (const PairedGroup& g : s.against->families) fam[g.label] = PairedJson(g);
    a["families"] = fam;
    j["against"] = a;
  }
  return j;
}

}  // namespace bipednav::report
