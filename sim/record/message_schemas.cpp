#include "sim/record/message_schemas.hpp"

#include <initializer_list>
#include <utility>

#include "sim/record/foxglove_json.hpp"

namespace bipednav::sim::record {
namespace {

using Props = std::initializer_list<std::pair<const char*, Json>>;

Json Typed(const char* type, const char* description) { return Json{{"type", type}, {"description", description}}; }
Json Num(const char* d) { return Typed("number", d); }
Json Str(const char* d) { return Typed("string", d); }
Json Bool(const char* d) { return Typed("boolean", d); }
Json Count(const char* d) {
  Json j = Typed("integer", d);
  j["minimum"] = 0;
  return j;
}
Json Bytes(const char* d) {
  Json j = Str(d);
  j["contentEncoding"] = "base64";
  return j;
}
Json Array(Json items, const char* d) {
  Json j = Typed("array", d);
  j["items"] = std::move(items);
  return j;
}
/// An object whose every property is required.
Json Object(const char* title, const char* d, Props props) {
  Json j = Typed("object", d);
  if (title != nullptr) j["title"] = title;
  Json p = Json::object(), required = Json::array();
  for (const auto& [name, schema] : props) {
    p[name] = schema;
    required.push_back(name);
  }
  j["properties"] = std::move(p);
  j["required"] = std::move(required);
  return j;
}
Json Enum(const char* title, const char* d, std::initializer_list<std::pair<const char*, int>> values) {
  Json j{{"title", title}, {"description", d}, {"oneOf", Json::array()}};
  for (const auto& [name, value] : values) j["oneOf"].push_back(Json{{"title", name}, {"const", value}});
  return j;
}

Json Time(const char* d) {
  Json j{{"type", "object"}, {"title", "time"}, {"description", d}};
  j["properties"] = {{"sec", Count("whole seconds")},
                     {"nsec", Json{{"type", "integer"}, {"minimum", 0}, {"maximum", 999999999}, {"description", "nanoseconds"}}}};
  return j;
}
Json Duration(const char* d) {
  Json j{{"type", "object"}, {"title", "duration"}, {"description", d}};
  j["properties"] = {{"sec", Typed("integer", "whole seconds")},
                     {"nsec", Json{{"type", "integer"}, {"minimum", 0}, {"maximum", 999999999}, {"description", "nanoseconds"}}}};
  return j;
}
Json Vec3(const char* d) { return Object("foxglove.Vector3", d, {{"x", Num("m")}, {"y", Num("m")}, {"z", Num("m")}}); }
Json Point3(const char* d) { return Object("foxglove.Point3", d, {{"x", Num("m")}, {"y", Num("m")}, {"z", Num("m")}}); }
Json Vec2(const char* d) { return Object("foxglove.Vector2", d, {{"x", Num("m")}, {"y", Num("m")}}); }
Json Quat(const char* d) {
  return Object("foxglove.Quaternion", d, {{"x", Num("x")}, {"y", Num("y")}, {"z", Num("z")}, {"w", Num("w")}});
}
Json Pose(const char* d) {
  return Object("foxglove.Pose", d, {{"position", Vec3("position")}, {"orientation", Quat("orientation")}});
}
Json Color(const char* d) {
  return Object("foxglove.Color", d, {{"r", Num("red, 0-1")}, {"g", Num("green, 0-1")}, {"b", Num("blue, 0-1")}, {"a", Num("alpha, 0-1")}});
}
Json PackedFields() {
  return Array(Object("foxglove.PackedElementField", "one field of each packed element",
                      {{"name", Str("field name")},
                       {"offset", Count("byte offset inside the element")},
                       {"type", Enum("foxglove.NumericType", "numeric type (little-endian)",
                                     {{"UNKNOWN", 0}, {"UINT8", 1}, {"INT8", 2}, {"UINT16", 3}, {"INT16", 4},
                                      {"UINT32", 5}, {"INT32", 6}, {"FLOAT32", 7}, {"FLOAT64", 8}})}}),
               "fields of each element");
}
Json FrameTransforms() {
  const Json transform = Object("foxglove.FrameTransform", "the pose of a child frame in its parent",
                                {{"timestamp", Time("sim time of the transform")},
                                 {"parent_frame_id", Str("parent frame")},
                                 {"child_frame_id", Str("child frame")},
                                 {"translation", Vec3("child origin in the parent frame")},
                                 {"rotation", Quat("child orientation in the parent frame")}});
  return Object("foxglove.FrameTransforms", "a batch of frame transforms", {{"transforms", Array(transform, "transforms")}});
}

Json PoseInFrame() {
  return Object("foxglove.PoseInFrame", "a timestamped pose in a named frame",
                {{"timestamp", Time("sim time")}, {"frame_id", Str("frame")}, {"pose", Pose("pose in the frame")}});
}

Json PointCloud() {
  return Object("foxglove.PointCloud", "packed points",
                {{"timestamp", Time("sim time of the cloud")},
                 {"frame_id", Str("frame of the points")},
                 {"pose", Pose("origin of the cloud in its frame")},
                 {"point_stride", Count("bytes per point")},
                 {"fields", PackedFields()},
                 {"data", Bytes("packed points")}});
}

Json Grid() {
  return Object("foxglove.Grid", "a 2-D grid of packed cells, row-major from the origin corner",
                {{"timestamp", Time("sim time of the grid")},
                 {"frame_id", Str("frame of the grid")},
                 {"pose", Pose("origin (corner of cell 0) and orientation of the grid")},
                 {"column_count", Count("cells per row")},
                 {"cell_size", Vec2("cell size (m)")},
                 {"row_stride", Count("bytes per row")},
                 {"cell_stride", Count("bytes per cell")},
                 {"fields", PackedFields()},
                 {"data", Bytes("packed cells")}});
}

Json SceneUpdate() {
  const Json shaped_pose = Pose("pose of the primitive's centre");
  const Json arrow = Object("foxglove.ArrowPrimitive", "an arrow along +x of its pose",
                            {{"pose", Pose("pose of the arrow's tail")}, {"shaft_length", Num("m")},
                             {"shaft_diameter", Num("m")}, {"head_length", Num("m")}, {"head_diameter", Num("m")},
                             {"color", Color("colour")}});
  const Json cube = Object("foxglove.CubePrimitive", "a box",
                           {{"pose", shaped_pose}, {"size", Vec3("edge lengths (m)")}, {"color", Color("colour")}});
  const Json sphere = Object("foxglove.SpherePrimitive", "an ellipsoid",
                             {{"pose", shaped_pose}, {"size", Vec3("diameters (m)")}, {"color", Color("colour")}});
  const Json cylinder = Object("foxglove.CylinderPrimitive", "a cylinder or cone along z",
                               {{"pose", shaped_pose}, {"size", Vec3("bounding box (m)")},
                                {"bottom_scale", Num("bottom radius scale")}, {"top_scale", Num("top radius scale")},
                                {"color", Color("colour")}});
  const Json line = Object("foxglove.LinePrimitive", "a polyline",
                           {{"type", Enum("foxglove.LineType", "how points connect",
                                          {{"LINE_STRIP", 0}, {"LINE_LOOP", 1}, {"LINE_LIST", 2}})},
                            {"pose", Pose("pose of the points' frame")},
                            {"thickness", Num("line width")},
                            {"scale_invariant", Bool("width in pixels instead of metres")},
                            {"points", Array(Point3("vertex"), "vertices")},
                            {"color", Color("colour")},
                            {"colors", Array(Color("vertex colour"), "per-vertex colours (or empty)")},
                            {"indices", Array(Count("index"), "vertex indices (or empty: all in order)")}});
  const Json text = Object("foxglove.TextPrimitive", "a text label",
                           {{"pose", Pose("pose of the text")}, {"billboard", Bool("faces the camera")},
                            {"font_size", Num("font size")}, {"scale_invariant", Bool("size in pixels")},
                            {"color", Color("colour")}, {"text", Str("the text")}});
  const Json unused = Json{{"type", "array"}, {"maxItems", 0}, {"description", "not used by bipednav (always empty)"}};
  const Json entity =
      Object("foxglove.SceneEntity", "a visual element in a frame",
             {{"timestamp", Time("sim time")},
              {"frame_id", Str("frame")},
              {"id", Str("identifier: an update replaces the entity of the same id")},
              {"lifetime", Duration("how long it is shown (0: until replaced)")},
              {"frame_locked", Bool("moves with its frame")},
              {"metadata", Array(Object("foxglove.KeyValuePair", "a key and its value", {{"key", Str("key")}, {"value", Str("value")}}), "metadata")},
              {"arrows", Array(arrow, "arrows")},
              {"cubes", Array(cube, "boxes")},
              {"spheres", Array(sphere, "spheres")},
              {"cylinders", Array(cylinder, "cylinders")},
              {"lines", Array(line, "lines")},
              {"triangles", unused},
              {"texts", Array(text, "labels")},
              {"models", unused}});
  const Json deletion = Object("foxglove.SceneEntityDeletion", "removes entities",
                               {{"timestamp", Time("sim time")},
                                {"type", Enum("foxglove.SceneEntityDeletionType", "what to delete", {{"MATCHING_ID", 0}, {"ALL", 1}})},
                                {"id", Str("entity id (MATCHING_ID)")}});
  return Object("foxglove.SceneUpdate", "entities to add, replace or delete",
                {{"deletions", Array(deletion, "deletions")}, {"entities", Array(entity, "entities")}});
}

Json Log() {
  return Object("foxglove.Log", "a log line",
                {{"timestamp", Time("sim time")},
                 {"level", Enum("foxglove.LogLevel", "severity",
                                {{"UNKNOWN", 0}, {"DEBUG", 1}, {"INFO", 2}, {"WARNING", 3}, {"ERROR", 4}, {"FATAL", 5}})},
                 {"message", Str("text")},
                 {"name", Str("source")},
                 {"file", Str("source file (empty)")},
                 {"line", Count("source line (0)")}});
}

Json NavStatusSchema() {
  const Json twist = Object(nullptr, "planar body-frame velocity",
                            {{"vx", Num("forward, m/s")}, {"vy", Num("left, m/s")}, {"wz", Num("yaw rate, rad/s")}});
  Json timing{{"type", "object"},
              {"description", "milliseconds spent per navigator stage since the previous status (stages that ran)"},
              {"additionalProperties", Num("ms")}};
  return Object("bipednav.NavStatus", "the navigator's state at one instant, for plots",
                {{"timestamp", Time("sim time")},
                 {"state", Str("executive state: idle, planning, following, recovering, succeeded, failed")},
                 {"recovery_phase", Str("none, stopping, backing_off, replanning")},
                 {"goal_index", Typed("integer", "current goal (0-based), -1 before the first")},
                 {"command", twist},
                 {"measured", twist},
                 {"clearance_m", Num("robot collision geometry to the nearest obstacle or wall now (ground truth), m")},
                 {"min_clearance_m", Num("smallest clearance so far, m")},
                 {"localization_error_m", Num("planar distance of the estimate from the true base, m")},
                 {"goal_distance_m", Num("planar distance of the estimate from the current goal, m (0 without goal)")},
                 {"timing_ms", timing}});
}

}  // namespace

const char* SchemaName(MessageType type) {
  switch (type) {
    case MessageType::kFrameTransforms: return "foxglove.FrameTransforms";
    case MessageType::kPoseInFrame: return "foxglove.PoseInFrame";
    case MessageType::kPointCloud: return "foxglove.PointCloud";
    case MessageType::kGrid: return "foxglove.Grid";
    case MessageType::kSceneUpdate: return "foxglove.SceneUpdate";
    case MessageType::kLog: return "foxglove.Log";
    case MessageType::kNavStatus: return "bipednav.NavStatus";
  }
  return "";
}

std::string SchemaText(MessageType type) {
  switch (type) {
    case MessageType::kFrameTransforms: return FrameTransforms().dump();
    case MessageType::kPoseInFrame: return PoseInFrame().dump();
    case MessageType::kPointCloud: return PointCloud().dump();
    case MessageType::kGrid: return Grid().dump();
    case MessageType::kSceneUpdate: return SceneUpdate().dump();
    case MessageType::kLog: return Log().dump();
    case MessageType::kNavStatus: return NavStatusSchema().dump();
  }
  return "{}";
}

}  // namespace bipednav::sim::record
