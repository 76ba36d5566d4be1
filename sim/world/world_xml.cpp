#include "sim/world/world_xml.hpp"

#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>
#include <utility>
#include <vector>

namespace bipednav::sim {
namespace {

constexpr const char* kObstacleClass = R"(group="0" contype="2" conaffinity="1")";

std::string Rgba(const float (&c)[4]) {
  std::ostringstream s;
  s << " rgba=\"" << c[0] << ' ' << c[1] << ' ' << c[2] << ' ' << c[3] << "\"";
  return s.str();
}

std::string ObstacleGeom(const Obstacle& o, int index, bool local) {
  std::ostringstream g;
  g << std::setprecision(9);
  const double cx = local ? 0.0 : o.xy.x(), cy = local ? 0.0 : o.xy.y();
  g << "<geom name=\"obstacle_" << index << "\" " << kObstacleClass;
  if (o.shape == ObstacleShape::kCylinder) {
    g << " type=\"cylinder\" size=\"" << o.radius << ' ' << 0.5 * o.height << "\"";
    g << Rgba(kCylinderRgba);
  } else {
    g << " type=\"box\" size=\"" << 0.5 * o.size.x() << ' ' << 0.5 * o.size.y() << ' ' << 0.5 * o.height << "\"";
    g << " euler=\"0 0 " << (local ? 0.0 : o.yaw) << "\"" << Rgba(kBoxRgba);
  }
  g << " pos=\"" << cx << ' ' << cy << ' ' << 0.5 * o.height << "\"/>";
  return g.str();
}

// One static geom's MJCF line and the ground point that chooses its tile.
struct StaticGeom {
  Eigen::Vector2d centre;
  std::string xml;
};

void AddWallGeoms(const Walls& w, std::vector<StaticGeom>* out) {
  const double t = kWallThickness, h = kWallHeight;
  const double sx = w.max.x() - w.min.x(), sy = w.max.y() - w.min.y();
  const double cx = 0.5 * (w.min.x() + w.max.x()), cy = 0.5 * (w.min.y() + w.max.y());
  struct Box { const char* name; double x, y, hx, hy; };
  const Box boxes[] = {
      {"wall_xmin", w.min.x() - 0.5 * t, cy, 0.5 * t, 0.5 * sy + t},
      {"wall_xmax", w.max.x() + 0.5 * t, cy, 0.5 * t, 0.5 * sy + t},
      {"wall_ymin", cx, w.min.y() - 0.5 * t, 0.5 * sx + t, 0.5 * t},
      {"wall_ymax", cx, w.max.y() + 0.5 * t, 0.5 * sx + t, 0.5 * t},
  };
  for (const Box& b : boxes) {
    std::ostringstream g;
    g << std::setprecision(9);
    g << "<geom name=\"" << b.name << "\" " << kObstacleClass << " type=\"box\" size=\"" << b.hx << ' ' << b.hy
      << ' ' << 0.5 * h << "\" pos=\"" << b.x << ' ' << b.y << ' ' << 0.5 * h << "\"" << Rgba(kWallRgba) << "/>";
    out->push_back(StaticGeom{Eigen::Vector2d(b.x, b.y), g.str()});
  }
}

// The static bodies: one per occupied tile, tiles in (row, column) order, geoms in input order.
std::string StaticBodies(const std::vector<StaticGeom>& geoms) {
  std::map<std::pair<long, long>, std::vector<const StaticGeom*>> tiles;
  for (const StaticGeom& g : geoms) {
    const auto key = std::make_pair(static_cast<long>(std::floor(g.centre.y() / kStaticTileSize)),
                                    static_cast<long>(std::floor(g.centre.x() / kStaticTileSize)));
    tiles[key].push_back(&g);
  }
  std::ostringstream out;
  int k = 0;
  for (const auto& [key, members] : tiles) {
    out << "  <body name=\"" << kStaticWorldBodyPrefix << k++ << "\">\n";
    for (const StaticGeom* g : members) out << "    " << g->xml << "\n";
    out << "  </body>\n";
  }
  return out.str();
}

}  // namespace

bool NeedsMocap(const Obstacle& o) { return o.changes_over_time(); }

Result<std::string> BuildWorldXml(const Scenario& s, const std::string& robot_mjcf) {
  const std::string tag = "<worldbody>";
  const std::size_t at = robot_mjcf.find(tag);
  if (at == std::string::npos) return MakeError("robot model has no <worldbody>");
  std::ostringstream head;
  head << R"(<visual>
    <global offwidth="1920" offheight="1080"/>
    <quality shadowsize="0"/>
    <map znear="0.01" zfar="200"/>
  </visual>
  <asset>
    <texture name="floor_tex" type="2d" builtin="checker" rgb1="0.82 0.82 0.8" rgb2="0.7 0.7 0.68" width="256" height="256"/>
    <material name="floor_mat" texture="floor_tex" texrepeat="1 1" texuniform="true"/>
  </asset>
  )";
  std::ostringstream world;
  world << "\n    <light name=\"sun\" directional=\"true\" pos=\"0 0 10\" dir=\"0.3 0.2 -1\" castshadow=\"false\"/>\n";
  world << "    <geom name=\"floor\" type=\"plane\" size=\"0 0 0.05\" material=\"floor_mat\" group=\"0\" contype=\"0\" conaffinity=\"0\"/>\n";
  std::vector<StaticGeom> fixed;  // the static bodies' geoms, last in the model
  if (s.walls) AddWallGeoms(*s.walls, &fixed);
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const Obstacle& o = s.obstacles[i];
    if (NeedsMocap(o)) {
      world << "    <body name=\"obstacle_" << i << "\" mocap=\"true\" pos=\"" << o.xy.x() << ' ' << o.xy.y()
            << " 0\" euler=\"0 0 " << o.yaw << "\">" << ObstacleGeom(o, static_cast<int>(i), true) << "</body>\n";
    } else {
      fixed.push_back(StaticGeom{o.xy, ObstacleGeom(o, static_cast<int>(i), false)});
    }
  }
  std::string xml = robot_mjcf;
  const std::string end_tag = "</worldbody>";
  const std::size_t end = xml.rfind(end_tag);
  if (end == std::string::npos || end < at) return MakeError("robot model has no </worldbody>");
  if (!fixed.empty()) xml.insert(end, StaticBodies(fixed) + "  ");
  xml.insert(at + tag.size(), world.str());
  xml.insert(at, head.str());
  return xml;
}

}  // namespace bipednav::sim
