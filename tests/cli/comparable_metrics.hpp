// A run's metrics file without the keys that change from run to run of the same seed (wall time,
// real-time factor, per-stage timing), for checking that an option changes no metric.
#pragma once

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace bipednav {

/// The metrics JSON at `path` minus wall_time_s, real_time_factor and timing_ms; discarded
/// (is_discarded()) when the file is missing or not JSON.
inline nlohmann::json ComparableMetrics(const std::string& path) {
  std::ifstream in(path);
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded()) return j;
  for (const char* volatile_key : {"wall_time_s", "real_time_factor", "timing_ms"}) j.erase(volatile_key);
  return j;
}

}  // namespace bipednav
