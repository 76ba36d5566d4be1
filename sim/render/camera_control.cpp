#include "sim/render/camera_control.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace bipednav::sim::render {

mjvCamera CameraView::ToMjvCamera() const {
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  cam.type = mjCAMERA_FREE;
  for (int i = 0; i < 3; ++i) cam.lookat[i] = lookat[i];
  cam.distance = distance;
  cam.azimuth = azimuth_deg;
  cam.elevation = elevation_deg;
  return cam;
}

WorldBounds Including(WorldBounds bounds, const std::vector<Eigen::Vector2d>& points) {
  for (const Eigen::Vector2d& p : points) {
    bounds.min = bounds.min.cwiseMin(p);
    bounds.max = bounds.max.cwiseMax(p);
  }
  return bounds;
}

Result<CameraView> TopDownView(const WorldBounds& bounds, double aspect, double fovy_deg,
                               double margin_m, double ground_z, const ImageInsets& insets) {
  if (!(bounds.max.x() > bounds.min.x() && bounds.max.y() > bounds.min.y())) {
    return MakeError("TopDownView: bounds must have max > min on both axes");
  }
  if (!(aspect > 0.0) || !(fovy_deg > 0.0 && fovy_deg < 180.0) || !(margin_m >= 0.0)) {
    return MakeError("TopDownView: need aspect > 0, 0 < fovy_deg < 180 and margin_m >= 0");
  }
  const double usable = 1.0 - insets.top - insets.bottom;
  if (!(insets.top >= 0.0 && insets.bottom >= 0.0 && usable > 0.05)) {
    return MakeError("TopDownView: insets must be >= 0 and leave at least 5 % of the image");
  }
  const double size_x = bounds.max.x() - bounds.min.x() + 2.0 * margin_m;
  const double size_y = bounds.max.y() - bounds.min.y() + 2.0 * margin_m;
  const double tan_half = std::tan(0.5 * fovy_deg / kRadToDeg);
  const double visible_height = std::max(size_y / usable, size_x / aspect);  // at ground_z
  CameraView view;
  view.lookat = Eigen::Vector3d(0.5 * (bounds.min.x() + bounds.max.x()),
                                0.5 * (bounds.min.y() + bounds.max.y()) -
                                    0.5 * (insets.bottom - insets.top) * visible_height,
                                ground_z);
  view.distance = 0.5 * visible_height / tan_half;
  view.azimuth_deg = 90.0;  // image up = +y, image right = +x
  view.elevation_deg = -90.0;
  return view;
}

}  // namespace bipednav::sim::render
