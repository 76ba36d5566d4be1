#include "tests/render/test_scene.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>

namespace bipednav::sim::render::testing {

ModelPtr LoadMjcf(const std::string& xml, std::string* error) {
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  const char* name = "render_test.xml";
  if (mj_makeEmptyFileVFS(&vfs, name, static_cast<int>(xml.size())) != 0) {
    *error = "VFS full";
    return nullptr;
  }
  const int id = mj_findFileVFS(&vfs, name);
  std::memcpy(vfs.filedata[id], xml.data(), xml.size());
  char buf[1000] = {0};
  mjModel* m = mj_loadXML(name, &vfs, buf, sizeof(buf));
  mj_deleteVFS(&vfs);
  if (m == nullptr) *error = buf;
  return ModelPtr(m);
}

std::string TinyWorldXml() {
  return R"(<mujoco model="render_test">
  <visual><headlight ambient="0.3 0.3 0.3" diffuse="0.6 0.6 0.6"/></visual>
  <worldbody>
    <light pos="0 0 6" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="10 10 0.1" rgba="0.5 0.5 0.5 1"/>
    <geom name="box" type="box" pos="0 0 0.3" size="0.3 0.3 0.3" rgba="1 0 0 1"/>
    <body name="ball" pos="1.5 1.0 0.25">
      <freejoint/>
      <geom name="ball" type="sphere" size="0.25" rgba="0 0 1 1"/>
    </body>
  </worldbody>
</mujoco>)";
}

std::optional<Eigen::Vector2d> Project(const Eigen::Vector3d& p, const Eigen::Vector3d& lookat,
                                       double distance, double azimuth_deg, double elevation_deg,
                                       double fovy_deg, int width, int height) {
  const double az = azimuth_deg * M_PI / 180.0;
  const double el = elevation_deg * M_PI / 180.0;
  const Eigen::Vector3d forward(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                                std::sin(el));
  const Eigen::Vector3d up(-std::sin(el) * std::cos(az), -std::sin(el) * std::sin(az),
                           std::cos(el));
  const Eigen::Vector3d right = forward.cross(up);
  const Eigen::Vector3d eye = lookat - distance * forward;
  const Eigen::Vector3d rel = p - eye;
  const double z = rel.dot(forward);
  if (z <= 1e-6) return std::nullopt;
  const double f = 0.5 * height / std::tan(0.5 * fovy_deg * M_PI / 180.0);
  return Eigen::Vector2d(0.5 * width + f * rel.dot(right) / z, 0.5 * height - f * rel.dot(up) / z);
}

}  // namespace bipednav::sim::render::testing
