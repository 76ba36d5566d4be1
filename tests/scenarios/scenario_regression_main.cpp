// scenario_regression: runs `bipednav run` on one scenario headless and checks its metrics
// against tests/baselines/<name>.json (see regression_check.hpp), printing a table of expected
// against measured. With --update it writes the measured metrics as the new baseline instead
// (scripts/update-baselines.sh does this for every scenario, deliberately).
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "tests/scenarios/regression_check.hpp"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  std::string bipednav, scenario, baselines, out_dir;
  bool update = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--bipednav") bipednav = next();
    else if (a == "--scenario") scenario = next();
    else if (a == "--baselines") baselines = next();
    else if (a == "--out") out_dir = next();
    else if (a == "--update") update = true;
    else {
      std::cerr << "usage: scenario_regression --bipednav BIN --scenario FILE.yaml --baselines DIR --out DIR [--update]\n";
      return 2;
    }
  }
  if (bipednav.empty() || scenario.empty() || baselines.empty() || out_dir.empty()) {
    std::cerr << "scenario_regression: --bipednav, --scenario, --baselines and --out are required\n";
    return 2;
  }
  const std::string name = fs::path(scenario).stem().string();
  fs::create_directories(out_dir);
  const std::string metrics = (fs::path(out_dir) / (name + ".json")).string();
  const std::string command = "'" + bipednav + "' run '" + scenario + "' --metrics '" + metrics + "' --no-progress";
  const int status = std::system(command.c_str());
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(metrics);
  if (!in) {
    std::cerr << name << ": bipednav run wrote no metrics (exit " << code << ")\n";
    return 1;
  }
  const nlohmann::json measured = nlohmann::json::parse(in, nullptr, false);
  if (measured.is_discarded()) {
    std::cerr << name << ": metrics file is not valid JSON\n";
    return 1;
  }
  const std::string baseline_path = (fs::path(baselines) / (name + ".json")).string();
  if (update) {
    std::ofstream(baseline_path) << measured.dump(2) << "\n";
    std::cout << name << ": baseline written to " << baseline_path << "\n";
    return 0;
  }
  std::ifstream bin(baseline_path);
  if (!bin) {
    std::cerr << name << ": no baseline " << baseline_path << " (run scripts/update-baselines.sh)\n";
    return 1;
  }
  const nlohmann::json baseline = nlohmann::json::parse(bin, nullptr, false);
  const auto rows = bipednav::regression::CompareMetrics(baseline, measured);
  std::cout << bipednav::regression::FormatTable(name, rows);
  bool ok = code == 0 || !baseline.value("success", false);
  for (const auto& r : rows) ok &= r.ok;
  if (!ok) std::cout << name << ": REGRESSION against " << baseline_path << "\n";
  return ok ? 0 : 1;
}
