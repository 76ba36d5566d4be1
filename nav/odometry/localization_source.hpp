// Which pose source drives the navigator (issue #4 item 6): LOAM odometry (the paper's, the
// default) or the simulator's ground truth. Parsing of the user's string lives here so the
// scenario loader and the command line accept the same names: "loam", "ground_truth".
#pragma once

#include <string>

#include "nav/common/result.hpp"

namespace bipednav::odometry {

enum class LocalizationSource { kLoam, kGroundTruth };

inline const char* ToString(LocalizationSource s) {
  return s == LocalizationSource::kLoam ? "loam" : "ground_truth";
}

inline Result<LocalizationSource> ParseLocalizationSource(const std::string& s) {
  if (s == "loam") return LocalizationSource::kLoam;
  if (s == "ground_truth") return LocalizationSource::kGroundTruth;
  return MakeError("unknown localization source '" + s + "' (expected loam or ground_truth)");
}

}  // namespace bipednav::odometry
