// Test fixtures for the render suites: a tiny MJCF world loaded from memory, and a pinhole
// projection written independently of the renderer (MuJoCo free-camera convention), used as the
// truth for "where does this world point appear in the image".
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>

namespace bipednav::sim::render::testing {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

/// Compiles an MJCF string (nullptr on error, message in *error).
ModelPtr LoadMjcf(const std::string& xml, std::string* error);

/// A grey floor plane, a red box (half size 0.3, centre (0, 0, 0.3)) and a blue sphere body
/// (radius 0.25, centre (1.5, 1.0, 0.25)); headlight plus one light; default offscreen 640×480.
std::string TinyWorldXml();

/// Pixel (column, row; row 0 at the top, pixel centres at +0.5) where world point `p` appears
/// for a free camera (lookat, distance, azimuth/elevation in degrees, vertical fov in degrees)
/// and an image of width × height; nullopt behind the camera.
std::optional<Eigen::Vector2d> Project(const Eigen::Vector3d& p, const Eigen::Vector3d& lookat,
                                       double distance, double azimuth_deg, double elevation_deg,
                                       double fovy_deg, int width, int height);

}  // namespace bipednav::sim::render::testing
