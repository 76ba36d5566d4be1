// Sizes of a figure: a panel's pixel size follows the framed world's aspect ratio, and the
// number of panels per row makes the whole strip's shape closest to a target aspect.
#pragma once

namespace bipednav::sim::render {

struct PanelSizing {
  int area_px = 640 * 640;  // panel width x height is about this many pixels
  int min_side_px = 160;    // neither side smaller (very long worlds get a wider margin)
  int max_side_px = 1280;   // nor larger
};

struct PanelSize {
  int width = 0;
  int height = 0;
};

/// The panel for a world of world_width x world_height (m, > 0): width / height equals the
/// world's aspect ratio unless a side hits a limit; both sides even.
PanelSize PanelSizeFor(double world_width_m, double world_height_m, const PanelSizing& sizing = {});

/// Panels per row (a divisor of n, so every row is full) whose strip of n panels of panel_width x panel_height px is closest in
/// aspect ratio (on a log scale) to `target_aspect`; ties go to more panels per row.
int StripColumnsFor(int n, int panel_width, int panel_height, double target_aspect = 2.5);

}  // namespace bipednav::sim::render
