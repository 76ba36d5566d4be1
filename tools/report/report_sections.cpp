#include "tools/report/report_sections.hpp"

#include <cmath>
#include <cstdio>

#include "tools/report/summary_json.hpp"

namespace bipednav::report {
namespace {

std::string Fixed(double x, int decimals) {
  if (!std::isfinite(x)) return "-";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, x);
  return buffer;
}

std::string Spread(const Distribution& d, int decimals) {
  if (d.n == 0) return "-";
  return Fixed(d.median, decimals) + " (" + Fixed(d.p10, decimals) + "-" + Fixed(d.p90, decimals) + ")";
}

/// A table row: the `leading` cells (the group's labels), then its outcome columns (kOutcomeHeader).
std::vector<Cell> OutcomeRow(std::vector<Cell> leading, const GroupStats& g) {
  leading.insert(leading.end(), {{std::to_string(g.runs)},
                                 {RateText(g.success)},
                                 {RateText(g.collision)},
                                 {RateText(g.timeout)},
                                 {std::to_string(g.failed) + " / " + std::to_string(g.crashed)},
                                 {g.scored > 0 ? Fixed(g.score_mean, 3) : "-"}});
  return leading;
}

const std::vector<std::string> kOutcomeHeader = {"runs", "success", "collision", "timeout", "failed / crashed",
                                                 "BARN score"};

std::vector<std::string> With(std::vector<std::string> first, const std::vector<std::string>& rest) {
  first.insert(first.end(), rest.begin(), rest.end());
  return first;
}

Section Headline(const Summary& s, const std::string& dir) {
  Section sec;
  sec.heading = "Outcomes";
  std::string recorded = std::to_string(s.all.runs) + " runs recorded";
  if (s.runs_planned) recorded += " of " + std::to_string(*s.runs_planned) + " planned";
  std::string revisions;
  for (const std::string& r : s.revisions) revisions += (revisions.empty() ? "" : ", ") + r;
  sec.paragraphs.push_back(recorded + " in " + dir + " (revision " + revisions + ").");
  if (s.revisions.size() > 1) sec.paragraphs.push_back("Warning: the runs come from more than one revision.");
  Table t{With({"family"}, kOutcomeHeader), {}};
  t.rows.push_back(OutcomeRow({{"all"}}, s.all));
  for (const GroupStats& g : s.families) t.rows.push_back(OutcomeRow({{g.label}}, g));
  sec.tables.push_back(t);
  sec.plots = {"rates.png"};
  sec.captions = {"Success, collision and timeout rates per family with Wilson 95 % intervals"};
  return sec;
}

Section ByDifficulty(const Summary& s) {
  Section sec;
  sec.heading = "By difficulty";
  Table t{With({"family", "difficulty"}, kOutcomeHeader), {}};
  for (const GroupStats& g : s.family_difficulties) {
    const std::size_t space = g.label.rfind(' ');
    t.rows.push_back(OutcomeRow({{g.label.substr(0, space)}, {g.label.substr(space + 1)}}, g));
  }
  for (const GroupStats& g : s.difficulties) t.rows.push_back(OutcomeRow({{"all"}, {g.label}}, g));
  sec.tables.push_back(t);
  sec.plots = {"difficulty.png"};
  sec.captions = {"Success rate against difficulty per family (Wilson 95 %)"};
  return sec;
}

Section ByParameters(const Summary& s) {
  Section sec;
  sec.heading = "By parameter set";
  Table t{With({"parameters", "hash"}, kOutcomeHeader), {}};
  for (const GroupStats& g : s.parameter_sets) {
    t.rows.push_back(OutcomeRow({{g.label, true}, {g.hash.substr(0, 8)}}, g));
  }
  sec.tables.push_back(t);
  if (s.parameter_sets.size() > 1) {
    sec.plots = {"parameters.png"};
    sec.captions = {"Success rate per parameter set (Wilson 95 %)"};
  }
  return sec;
}

Section Distributions(const Summary& s) {
  Section sec;
  sec.heading = "Time, path length and clearance";
  sec.paragraphs.push_back("Median (10th-90th percentile). Time and path length of succeeded runs; time over "
                           "optimal = sim time / optimal time; clearance of every run (0 after a collision).");
  Table t{{"family", "succeeded", "time s", "time / optimal", "path m", "clearance m", "min clearance m"}, {}};
  std::vector<const GroupStats*> groups{&s.all};
  for (const GroupStats& g : s.families) groups.push_back(&g);
  for (const GroupStats* g : groups) {
    t.rows.push_back({{g->label}, {std::to_string(g->succeeded)}, {Spread(g->sim_time_s, 1)},
                      {Spread(g->time_over_optimal, 2)}, {Spread(g->path_length_m, 2)}, {Spread(g->min_clearance_m, 2)},
                      {Fixed(g->min_clearance_m.min, 2)}});
  }
  sec.tables.push_back(t);
  sec.plots = {"distributions.png"};
  sec.captions = {"Distributions per family"};
  return sec;
}

Section Worst(const Summary& s, const std::string& dir) {
  Section sec;
  sec.heading = "Worst runs";
  sec.paragraphs.push_back("Crashes first, then collisions, timeouts, navigation failures, then the lowest BARN "
                           "scores; each with the command that reproduces it.");
  Table t{{"#", "scenario", "seed", "outcome", "t s", "clearance m", "score", "why", "reproduce"}, {}};
  for (std::size_t i = 0; i < s.worst.size(); ++i) {
    const RunRow& r = s.worst[i];
    t.rows.push_back({{std::to_string(i + 1)}, {r.scenario}, {std::to_string(r.seed)}, {ToString(r.outcome)},
                      {r.sim_time_s ? Fixed(*r.sim_time_s, 1) : "-"},
                      {r.min_clearance_m ? Fixed(*r.min_clearance_m, 2) : "-"}, {r.score ? Fixed(*r.score, 3) : "-"},
                      {r.detail.substr(0, 160)}, {RunCommand(r, dir), true}});
    sec.plots.push_back(WorstWorldPlot(i));
    sec.captions.push_back("#" + std::to_string(i + 1) + " " + r.scenario + " seed " + std::to_string(r.seed) + ": " +
                           ToString(r.outcome));
  }
  sec.tables.push_back(t);
  return sec;
}

Section Against(const Comparison& c) {
  Section sec;
  sec.heading = "Against " + c.against;
  sec.paragraphs.push_back("Runs paired by " + c.paired_by + " (" + std::to_string(c.all.pairs) + " pairs; unpaired: " +
                           std::to_string(c.unpaired_here) + " here, " + std::to_string(c.unpaired_there) +
                           " there). Difference = success here - success there; McNemar's exact test on the "
                           "discordant pairs; time change = median of paired sim-time differences where both succeeded.");
  Table t{{"family", "pairs", "success here", "success there", "difference", "only here / only there", "McNemar p",
           "time change s"},
          {}};
  std::vector<const PairedGroup*> groups{&c.all};
  for (const PairedGroup& g : c.families) groups.push_back(&g);
  for (const PairedGroup* g : groups) {
    t.rows.push_back({{g->label}, {std::to_string(g->pairs)}, {RateText(g->here)}, {RateText(g->there)},
                      {(g->difference >= 0 ? "+" : "") + Fixed(100.0 * g->difference, 1) + " pp"},
                      {std::to_string(g->here_only) + " / " + std::to_string(g->there_only)}, {Fixed(g->mcnemar_p, 3)},
                      {g->time_change_s.n > 0 ? Fixed(g->time_change_s.median, 1) : "-"}});
  }
  sec.tables.push_back(t);
  sec.plots = {"against.png"};
  sec.captions = {"Success per family here and there (Wilson 95 %)"};
  return sec;
}

Section HowToRead() {
  Section sec;
  sec.heading = "How to read this";
  sec.paragraphs = {
      "Rates are shares of runs with Wilson 95 % score intervals. A run succeeds when it reaches its last goal "
      "within tolerance before the scenario's duration without touching anything; collision and timeout are the "
      "other outcomes of the run's metrics; crashed means the run wrote no metrics.",
      "BARN score = success x optimal time / clip(time, 2 x optimal, 8 x optimal), at most 0.5; optimal time = "
      "the A* route length for the 0.3 m footprint on the ground-truth occupancy / nav.max_vel_x."};
  return sec;
}

}  // namespace

std::string RateText(const Proportion& p) {
  if (p.trials == 0) return "-";
  return Fixed(100.0 * p.value, 1) + " % (" + Fixed(100.0 * p.lower, 1) + "-" + Fixed(100.0 * p.upper, 1) + ")";
}

std::string WorstWorldPlot(std::size_t i) { return "worst_" + std::to_string(i + 1) + ".png"; }

std::vector<Section> ReportSections(const Summary& s, const std::string& dir) {
  std::vector<Section> out{Headline(s, dir)};
  if (!s.family_difficulties.empty()) out.push_back(ByDifficulty(s));
  out.push_back(ByParameters(s));
  out.push_back(Distributions(s));
  if (s.against) out.push_back(Against(*s.against));
  out.push_back(Worst(s, dir));
  out.push_back(HowToRead());
  return out;
}

}  // namespace bipednav::report
