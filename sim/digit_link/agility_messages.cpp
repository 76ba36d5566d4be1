#include "sim/digit_link/agility_messages.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

namespace bipednav::sim::agility {
namespace {

using nlohmann::json;

std::string Frame(const char* type, json fields) { return json::array({type, std::move(fields)}).dump(); }

bool AllFinite(const json& array, std::size_t n) {
  if (!array.is_array() || array.size() != n) return false;
  for (const auto& v : array) {
    if (!v.is_number() || !std::isfinite(v.get<double>())) return false;
  }
  return true;
}

}  // namespace

std::string RequestPrivilege(int priority) {
  return Frame("request-privilege", {{"privilege", kActionPrivilege}, {"priority", priority}});
}

std::string GetPrivileges() { return Frame("get-privileges", json::object()); }

std::string ActionMove(const Twist2D& t) {
  return Frame("action-move",
               {{"velocity", {{"rpyxyz", json::array({0.0, 0.0, t.wz, t.vx, t.vy, 0.0})}}}});
}

std::string GetBaseKinematics() {
  return Frame("get-object-kinematics", {{"object", {{"robot-frame", "base"}}},
                                         {"relative-to", {{"special-frame", "world"}}},
                                         {"in-coordinates-of", json::object()}});
}

std::string Excerpt(const std::string& text, std::size_t max_chars) {
  if (text.size() <= max_chars) return text;
  return text.substr(0, max_chars) + "...";
}

Result<Message> ParseMessage(const std::string& text) {
  json doc = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded()) return MakeError("malformed JSON: '" + Excerpt(text) + "'");
  if (!doc.is_array() || doc.empty()) {
    return MakeError("not a [type, {fields}] array: '" + Excerpt(text) + "'");
  }
  if (!doc[0].is_string()) return MakeError("message type is not a string: '" + Excerpt(text) + "'");
  Message out;
  out.type = doc[0].get<std::string>();
  if (doc.size() >= 2 && !doc[1].is_null()) {
    if (!doc[1].is_object()) {
      return MakeError("fields of '" + out.type + "' are not an object: '" + Excerpt(text) + "'");
    }
    out.fields_json = doc[1].dump();
  } else {
    out.fields_json = "{}";
  }
  return out;
}

std::optional<bool> PrivilegeHeld(const Message& msg, const std::string& privilege) {
  const json f = json::parse(msg.fields_json, nullptr, false);
  if (!f.is_object()) return std::nullopt;
  auto from_entry = [&](const json& e) -> std::optional<bool> {
    if (e.is_string()) return e.get<std::string>() == privilege ? std::optional<bool>(true) : std::nullopt;
    if (!e.is_object()) return std::nullopt;
    const auto name = e.find("privilege");
    if (name == e.end() || !name->is_string() || name->get<std::string>() != privilege) return std::nullopt;
    const auto has = e.find("has");
    if (has != e.end() && has->is_boolean()) return has->get<bool>();
    return std::nullopt;
  };
  if (const auto list = f.find("privileges"); list != f.end()) {
    if (list->is_array()) {
      bool listed_names = false;
      for (const auto& e : *list) {
        if (auto held = from_entry(e)) return held;
        listed_names = listed_names || e.is_string();
      }
      if (listed_names) return false;  // a list of held names that lacks ours
      return std::nullopt;
    }
    if (list->is_object()) {
      const auto it = list->find(privilege);
      if (it != list->end() && it->is_boolean()) return it->get<bool>();
      return std::nullopt;
    }
  }
  return from_entry(f);
}

Eigen::Isometry3d PoseFromRpyXyz(double roll, double pitch, double yaw, double x, double y,
                                 double z) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                   Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                      .toRotationMatrix();
  pose.translation() = Eigen::Vector3d(x, y, z);
  return pose;
}

Result<Eigen::Isometry3d> ParseKinematics(const Message& msg) {
  const json f = json::parse(msg.fields_json, nullptr, false);
  const auto tf = f.is_object() ? f.find("transform") : f.end();
  if (!f.is_object() || tf == f.end() || !tf->is_object()) {
    return MakeError("object-kinematics without a 'transform' object: '" + Excerpt(msg.fields_json) + "'");
  }
  if (const auto r = tf->find("rpyxyz"); r != tf->end()) {
    if (!AllFinite(*r, 6)) {
      return MakeError("object-kinematics 'rpyxyz' is not 6 finite numbers: '" + Excerpt(r->dump()) + "'");
    }
    const auto v = r->get<std::vector<double>>();
    return PoseFromRpyXyz(v[0], v[1], v[2], v[3], v[4], v[5]);
  }
  if (const auto q = tf->find("qxyz"); q != tf->end()) {
    if (!AllFinite(*q, 7)) {
      return MakeError("object-kinematics 'qxyz' is not 7 finite numbers: '" + Excerpt(q->dump()) + "'");
    }
    const auto v = q->get<std::vector<double>>();
    Eigen::Quaterniond quat(v[0], v[1], v[2], v[3]);
    if (quat.norm() < 1e-9) return MakeError("object-kinematics 'qxyz' has a zero quaternion");
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = quat.normalized().toRotationMatrix();
    pose.translation() = Eigen::Vector3d(v[4], v[5], v[6]);
    return pose;
  }
  return MakeError("object-kinematics transform has neither 'rpyxyz' nor 'qxyz': '" +
                   Excerpt(tf->dump()) + "'");
}

std::string ErrorInfo(const Message& msg) {
  const json f = json::parse(msg.fields_json, nullptr, false);
  if (f.is_object()) {
    const auto info = f.find("info");
    if (info != f.end()) return info->is_string() ? info->get<std::string>() : info->dump();
  }
  return msg.fields_json;
}

}  // namespace bipednav::sim::agility
