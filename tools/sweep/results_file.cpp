#include "tools/sweep/results_file.hpp"

#include <algorithm>
#include <fstream>
#include <set>

#include "tools/sweep/run_plan.hpp"

namespace bipednav::sweep {

namespace fs = std::filesystem;

fs::path ResultsPath(const fs::path& out_dir, int shard, int shards) {
  if (shards <= 0) return out_dir / "results.jsonl";
  return out_dir / "shards" / ("results-" + std::to_string(shard) + "-of-" + std::to_string(shards) + ".jsonl");
}

std::string RunKeyOf(const nlohmann::json& line) {
  if (!line.is_object() || !line.contains("scenario_file") || !line.contains("seed") ||
      !line.contains("parameters_hash") || !line["scenario_file"].is_string() || !line["seed"].is_number_unsigned() ||
      !line["parameters_hash"].is_string()) {
    return "";
  }
  return RunKey(line["scenario_file"].get<std::string>(), line["seed"].get<std::uint64_t>(),
                line["parameters_hash"].get<std::string>());
}

ResultLines ReadResults(const fs::path& out_dir) {
  ResultLines out;
  std::vector<fs::path> files;
  std::error_code ec;
  if (fs::is_regular_file(out_dir / "results.jsonl", ec)) files.push_back(out_dir / "results.jsonl");
  std::vector<fs::path> shards;
  for (const auto& entry : fs::directory_iterator(out_dir / "shards", ec)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && name.rfind("results-", 0) == 0 && entry.path().extension() == ".jsonl") {
      shards.push_back(entry.path());
    }
  }
  std::sort(shards.begin(), shards.end());
  files.insert(files.end(), shards.begin(), shards.end());
  std::set<std::string> seen;
  for (const fs::path& file : files) {
    out.files.push_back(file.string());
    std::ifstream in(file);
    std::string text;
    for (int line = 1; std::getline(in, text); ++line) {
      if (text.empty()) continue;
      nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
      const std::string key = j.is_discarded() ? "" : RunKeyOf(j);
      if (key.empty()) {
        out.warnings.push_back(file.string() + ":" + std::to_string(line) +
                               ": not a run's results line (a writer stopped mid-line?); skipped");
        continue;
      }
      if (seen.insert(key).second) out.runs.push_back(std::move(j));
    }
  }
  return out;
}

}  // namespace bipednav::sweep
