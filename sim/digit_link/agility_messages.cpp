#include "sim/digit_link/agility_messages.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "sim/input/printable.hpp"

namespace bipednav::sim::agility {
namespace {

using nlohmann::json;

std::string Frame(const char* type, json fields, std::int64_t ref) {
  return json::array({type, std::move(fields), ref}).dump();
}

/// Deepest nesting of arrays and objects in `text`, counting only brackets outside strings; stops
/// counting once `limit` is exceeded. Malformed text gets some number: the parser refuses it.
int NestingDepth(const std::string& text, int limit) {
  int depth = 0;
  int deepest = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') ++i;  // skip the escaped character
      else if (c == '"') in_string = false;
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
      if (deepest > limit) return deepest;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return deepest;
}

bool AllFinite(const json& array, std::size_t n) {
  if (!array.is_array() || array.size() != n) return false;
  for (const auto& v : array) {
    if (!v.is_number() || !std::isfinite(v.get<double>())) return false;
  }
  return true;
}

bool Near(double x, double y, double z) {
  return std::abs(x) <= kMaxPoseCoordinate && std::abs(y) <= kMaxPoseCoordinate && std::abs(z) <= kMaxPoseCoordinate;
}

}  // namespace

std::string RequestPrivilege(int priority, std::int64_t ref) {
  return Frame("request-privilege", {{"privilege", kActionPrivilege}, {"priority", priority}}, ref);
}

std::string ActionMove(const Twist2D& t, std::int64_t ref) {
  return Frame("action-move",
               {{"velocity", {{"rpyxyz", json::array({0.0, 0.0, t.wz, t.vx, t.vy, 0.0})}}}}, ref);
}

std::string GetBaseKinematics(std::int64_t ref) {
  return Frame("get-object-kinematics", {{"object", {{"robot-frame", "base"}}},
                                         {"relative-to", {{"special-frame", "world"}}},
                                         {"in-coordinates-of", json::object()}},
               ref);
}

std::string Excerpt(const std::string& text, std::size_t max_chars) { return input::Printable(text, max_chars); }

Result<Message> ParseMessage(const std::string& text) {
  if (text.size() > kMaxFrameBytes) {
    return MakeError("a frame of " + std::to_string(text.size()) + " bytes (the limit is " +
                     std::to_string(kMaxFrameBytes) + "): '" + Excerpt(text) + "'");
  }
  if (NestingDepth(text, kMaxNesting) > kMaxNesting) {
    return MakeError("JSON nested deeper than " + std::to_string(kMaxNesting) + " levels: '" + Excerpt(text) + "'");
  }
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
      return MakeError("fields of '" + Excerpt(out.type, 40) + "' are not an object: '" + Excerpt(text) + "'");
    }
    out.fields_json = doc[1].dump();
  } else {
    out.fields_json = "{}";
  }
  const bool fits = doc.size() >= 3 && doc[2].is_number_integer() &&
                    (!doc[2].is_number_unsigned() || doc[2].get<std::uint64_t>() <= INT64_MAX);
  if (fits) out.ref = doc[2].get<std::int64_t>();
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
    if (!Near(v[3], v[4], v[5])) return MakeError("object-kinematics position beyond 10 km: '" + Excerpt(r->dump()) + "'");
    return PoseFromRpyXyz(v[0], v[1], v[2], v[3], v[4], v[5]);
  }
  if (const auto q = tf->find("qxyz"); q != tf->end()) {
    if (!AllFinite(*q, 7)) {
      return MakeError("object-kinematics 'qxyz' is not 7 finite numbers: '" + Excerpt(q->dump()) + "'");
    }
    const auto v = q->get<std::vector<double>>();
    if (!Near(v[4], v[5], v[6])) return MakeError("object-kinematics position beyond 10 km: '" + Excerpt(q->dump()) + "'");
    Eigen::Quaterniond quat(v[0], v[1], v[2], v[3]);
    if (!(std::abs(quat.norm() - 1.0) <= 0.01)) {
      return MakeError("object-kinematics 'qxyz' is not a unit quaternion: '" + Excerpt(q->dump()) + "'");
    }
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = quat.normalized().toRotationMatrix();
    pose.translation() = Eigen::Vector3d(v[4], v[5], v[6]);
    return pose;
  }
  return MakeError("object-kinematics transform has neither 'rpyxyz' nor 'qxyz': '" +
                   Excerpt(tf->dump()) + "'");
}

std::string ErrorInfo(const Message& msg) {
  constexpr std::size_t kMaxInfoChars = 200;
  const json f = json::parse(msg.fields_json, nullptr, false);
  if (f.is_object()) {
    const auto info = f.find("info");
    if (info != f.end()) return Excerpt(info->is_string() ? info->get<std::string>() : info->dump(), kMaxInfoChars);
  }
  return Excerpt(msg.fields_json, kMaxInfoChars);
}

}  // namespace bipednav::sim::agility
