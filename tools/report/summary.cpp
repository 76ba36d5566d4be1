#include "tools/report/summary.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

namespace bipednav::report {
namespace {

int Severity(Outcome o) {
  switch (o) {
    case Outcome::kCrashed: return 0;
    case Outcome::kCollision: return 1;
    case Outcome::kTimeout: return 2;
    case Outcome::kFailed: return 3;
    case Outcome::kSucceeded: return 4;
  }
  return 0;
}

/// Groups rows by a label, labels in sorted order.
template <typename Key>
std::vector<GroupStats> GroupBy(const std::vector<RunRow>& rows, Key key) {
  std::map<std::string, std::vector<const RunRow*>> groups;
  for (const RunRow& r : rows) {
    if (auto k = key(r)) groups[*k].push_back(&r);
  }
  std::vector<GroupStats> out;
  for (const auto& [label, members] : groups) out.push_back(Aggregate(label, members));
  return out;
}

PairedGroup Paired(const std::string& label, const std::vector<std::pair<const RunRow*, const RunRow*>>& pairs) {
  PairedGroup g;
  g.label = label;
  g.pairs = static_cast<int>(pairs.size());
  std::vector<double> change;
  for (const auto& [h, t] : pairs) {
    if (h->success() && t->success()) {
      ++g.both;
      if (h->sim_time_s && t->sim_time_s) change.push_back(*h->sim_time_s - *t->sim_time_s);
    } else if (h->success()) {
      ++g.here_only;
    } else if (t->success()) {
      ++g.there_only;
    } else {
      ++g.neither;
    }
  }
  g.here = Wilson(g.both + g.here_only, g.pairs);
  g.there = Wilson(g.both + g.there_only, g.pairs);
  g.difference = g.here.value - g.there.value;
  g.mcnemar_p = McNemarExactP(g.here_only, g.there_only);
  g.time_change_s = Describe(change);
  return g;
}

}  // namespace

std::string DifficultyLabel(double d) {
  std::ostringstream s;
  s << std::round(d * 100.0) / 100.0;
  return s.str();
}

Distribution Describe(const std::vector<double>& v) {
  Distribution d;
  d.n = static_cast<int>(v.size());
  if (v.empty()) return d;
  d.min = *std::min_element(v.begin(), v.end());
  d.max = *std::max_element(v.begin(), v.end());
  d.p10 = Quantile(v, 0.1);
  d.median = Quantile(v, 0.5);
  d.p90 = Quantile(v, 0.9);
  d.mean = Mean(v);
  return d;
}

GroupStats Aggregate(const std::string& label, const std::vector<const RunRow*>& rows) {
  GroupStats g;
  g.label = label;
  std::vector<double> times, paths, clearances, ratios;
  for (const RunRow* r : rows) {
    ++g.runs;
    switch (r->outcome) {
      case Outcome::kSucceeded: ++g.succeeded; break;
      case Outcome::kCollision: ++g.collisions; break;
      case Outcome::kTimeout: ++g.timeouts; break;
      case Outcome::kFailed: ++g.failed; break;
      case Outcome::kCrashed: ++g.crashed; break;
    }
    if (r->score) g.scores.push_back(*r->score);
    if (r->min_clearance_m) clearances.push_back(*r->min_clearance_m);
    if (!r->success()) continue;
    if (r->sim_time_s) times.push_back(*r->sim_time_s);
    if (r->path_length_m) paths.push_back(*r->path_length_m);
    if (r->sim_time_s && r->optimal_time_s && *r->optimal_time_s > 0.0) ratios.push_back(*r->sim_time_s / *r->optimal_time_s);
  }
  g.success = Wilson(g.succeeded, g.runs);
  g.collision = Wilson(g.collisions, g.runs);
  g.timeout = Wilson(g.timeouts, g.runs);
  g.scored = static_cast<int>(g.scores.size());
  g.score_mean = Mean(g.scores);
  g.sim_time_s = Describe(times);
  g.path_length_m = Describe(paths);
  g.min_clearance_m = Describe(clearances);
  g.time_over_optimal = Describe(ratios);
  return g;
}

Result<Comparison> Compare(const std::vector<RunRow>& here, const std::vector<RunRow>& there, const std::string& against) {
  std::set<std::string> sets_here, sets_there;
  for (const RunRow& r : here) sets_here.insert(r.parameters_hash);
  for (const RunRow& r : there) sets_there.insert(r.parameters_hash);
  bool shared = false;
  for (const std::string& h : sets_here) shared = shared || sets_there.count(h) > 0;
  if (!shared && (sets_here.size() != 1 || sets_there.size() != 1)) {
    return MakeError("cannot pair the runs: the sweeps share no parameter set and one has several");
  }
  auto key = [&](const RunRow& r) {
    return r.scenario + "\n" + std::to_string(r.seed) + (shared ? "\n" + r.parameters_hash : std::string());
  };
  std::map<std::string, const RunRow*> theirs;
  for (const RunRow& r : there) theirs.emplace(key(r), &r);
  Comparison c;
  c.against = against;
  c.paired_by = shared ? "scenario, seed and parameter set" : "scenario and seed";
  std::map<std::string, std::vector<std::pair<const RunRow*, const RunRow*>>> by_family;
  std::vector<std::pair<const RunRow*, const RunRow*>> all;
  std::set<std::string> used;
  for (const RunRow& r : here) {
    auto it = theirs.find(key(r));
    if (it == theirs.end()) {
      ++c.unpaired_here;
      continue;
    }
    used.insert(it->first);
    all.push_back({&r, it->second});
    by_family[r.family].push_back({&r, it->second});
  }
  c.unpaired_there = static_cast<int>(theirs.size() - used.size());
  if (all.empty()) return MakeError("no run of " + against + " has the scenario and seed of a run here");
  c.all = Paired("all", all);
  for (const auto& [family, pairs] : by_family) c.families.push_back(Paired(family, pairs));
  return c;
}

Summary Summarize(const std::vector<RunRow>& rows, const nlohmann::json& sweep) {
  Summary s;
  if (sweep.is_object()) {
    s.name = sweep.value("name", std::string());
    s.description = sweep.value("description", std::string());
    if (sweep.contains("runs_planned") && sweep["runs_planned"].is_number_integer()) s.runs_planned = sweep["runs_planned"].get<int>();
  }
  std::set<std::string> revisions;
  std::vector<const RunRow*> all;
  for (const RunRow& r : rows) {
    revisions.insert(r.revision);
    all.push_back(&r);
  }
  s.revisions.assign(revisions.begin(), revisions.end());
  s.all = Aggregate("all", all);
  s.families = GroupBy(rows, [](const RunRow& r) { return std::optional<std::string>(r.family); });
  s.difficulties = GroupBy(rows, [](const RunRow& r) {
    return r.difficulty ? std::optional<std::string>(DifficultyLabel(*r.difficulty)) : std::nullopt;
  });
  s.family_difficulties = GroupBy(rows, [](const RunRow& r) {
    return r.difficulty ? std::optional<std::string>(r.family + " " + DifficultyLabel(*r.difficulty)) : std::nullopt;
  });
  s.parameter_sets = GroupBy(rows, [](const RunRow& r) { return std::optional<std::string>(r.parameters_hash); });
  for (GroupStats& g : s.parameter_sets) {
    const auto it = std::find_if(rows.begin(), rows.end(), [&](const RunRow& r) { return r.parameters_hash == g.label; });
    g.hash = g.label;
    g.parameters = it->parameters;
    g.label = ParametersLabel(it->parameters);
  }
  std::vector<RunRow> sorted = rows;
  std::stable_sort(sorted.begin(), sorted.end(), [](const RunRow& a, const RunRow& b) {
    const double sa = a.score.value_or(a.success() ? 1.0 : 0.0), sb = b.score.value_or(b.success() ? 1.0 : 0.0);
    const double ca = a.min_clearance_m.value_or(-1.0), cb = b.min_clearance_m.value_or(-1.0);
    return std::make_tuple(Severity(a.outcome), sa, ca) < std::make_tuple(Severity(b.outcome), sb, cb);
  });
  for (std::size_t i = 0; i < sorted.size() && i < kWorstRuns; ++i) s.worst.push_back(sorted[i]);
  return s;
}

}  // namespace bipednav::report
