// TextOverlay: key/value lines drawn over the rendered frame with mjr_overlay(mjFONT_NORMAL, …)
// in one corner (mjtGridPos). Keys go in the left column, values in the right one.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <utility>
#include <vector>

namespace bipednav::sim::render {

struct TextOverlay {
  std::vector<std::pair<std::string, std::string>> lines;  // (key, value)
  int grid_position = mjGRID_TOPLEFT;                      // mjtGridPos

  bool empty() const { return lines.empty(); }
  /// Keys joined by '\n' (first column of mjr_overlay).
  std::string KeyColumn() const;
  /// Values joined by '\n' (second column of mjr_overlay).
  std::string ValueColumn() const;
};

/// The standard status box of the video: sim time (s), navigator state, commanded velocity
/// (vx in m/s, wz in rad/s), e.g. {"Time", "12.30 s"}, {"State", "FOLLOWING"},
/// {"Cmd", "vx 0.30 m/s  wz -0.10 rad/s"}.
TextOverlay MakeStatusText(double sim_time_s, const std::string& navigator_state, double cmd_vx_mps,
                           double cmd_wz_radps);

}  // namespace bipednav::sim::render
