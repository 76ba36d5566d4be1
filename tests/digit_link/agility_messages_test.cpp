#include "sim/digit_link/agility_messages.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

namespace bipednav::sim::agility {
namespace {

using nlohmann::json;

Message Parsed(const std::string& text) {
  auto m = ParseMessage(text);
  EXPECT_TRUE(m.ok()) << m.error();
  return m.ok() ? *m : Message{};
}

TEST(AgilityMessages, RequestsHaveTheDocumentedShapeAndCarryTheirReference) {
  EXPECT_EQ(json::parse(RequestPrivilege(0, 1)),
            json::parse(R"(["request-privilege", {"privilege": "change-action-command", "priority": 0}, 1])"));
  EXPECT_EQ(json::parse(ActionMove(Twist2D{0.5, -0.1, 0.25}, 7)),
            json::parse(R"(["action-move", {"velocity": {"rpyxyz": [0, 0, 0.25, 0.5, -0.1, 0]}}, 7])"));
  EXPECT_EQ(json::parse(GetBaseKinematics(42)),
            json::parse(R"(["get-object-kinematics", {"object": {"robot-frame": "base"},
                            "relative-to": {"special-frame": "world"}, "in-coordinates-of": {}}, 42])"));
}

TEST(AgilityMessages, ParsesFramesWithOrWithoutFieldsAndReference) {
  const Message with_ref = Parsed(R"(["event", {"info": "x"}, 17])");
  EXPECT_EQ(with_ref.type, "event");
  EXPECT_EQ(with_ref.ref, std::optional<std::int64_t>(17));
  EXPECT_EQ(Parsed(R"(["get-timestamp"])").fields_json, "{}");
  EXPECT_FALSE(Parsed(R"(["get-timestamp"])").ref.has_value());
  EXPECT_FALSE(Parsed(R"(["x", {}, "17"])").ref.has_value());                   // not an integer
  EXPECT_FALSE(Parsed(R"(["x", {}, 18446744073709551615])").ref.has_value());  // beyond int64
  for (const char* bad : {"", "{not json", "{\"a\": 1}", "[]", "[3, {}]", "[\"x\", [1]]", "[\"x\", 2]"}) {
    EXPECT_FALSE(ParseMessage(bad).ok()) << bad;
  }
}

TEST(AgilityMessages, DeepOrHugeFramesAreRefusedBeforeParsing) {
  // 100 000 levels of nesting used to overflow the stack while the frame was parsed and dumped.
  const std::string deep = "[\"x\", {\"a\": " + std::string(100000, '[') + std::string(100000, ']') + "}]";
  auto r = ParseMessage(deep);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("nested deeper than 32"), std::string::npos) << r.error();
  EXPECT_LT(r.error().size(), 200u);
  // Exactly at the limit is fine; brackets inside strings do not count.
  const auto nested = [](int arrays) {
    return "[\"x\", {\"a\": " + std::string(arrays, '[') + std::string(arrays, ']') + "}]";
  };
  EXPECT_TRUE(ParseMessage(nested(kMaxNesting - 2)).ok());
  EXPECT_FALSE(ParseMessage(nested(kMaxNesting - 1)).ok());
  EXPECT_TRUE(ParseMessage("[\"x\", {\"s\": \"" + std::string(1000, '[') + "\\\"\"}]").ok());
  const std::string huge = "[\"x\", {\"s\": \"" + std::string(kMaxFrameBytes, 'a') + "\"}]";
  auto h = ParseMessage(huge);
  ASSERT_FALSE(h.ok());
  EXPECT_NE(h.error().find("bytes (the limit is"), std::string::npos) << h.error().substr(0, 200);
}

TEST(AgilityMessages, PrivilegeRepliesInSeveralShapes) {
  const std::string p = kActionPrivilege;
  EXPECT_EQ(PrivilegeHeld(Parsed(R"(["privileges", {"privileges": [{"privilege": "change-action-command",
            "has": true, "priority": 0}]}])"), p), std::optional<bool>(true));
  EXPECT_EQ(PrivilegeHeld(Parsed(R"(["privileges", {"privileges": [{"privilege": "other", "has": true},
            {"privilege": "change-action-command", "has": false}]}])"), p), std::optional<bool>(false));
  EXPECT_EQ(PrivilegeHeld(Parsed(R"(["privileges", {"privileges": ["change-action-command"]}])"), p),
            std::optional<bool>(true));
  EXPECT_EQ(PrivilegeHeld(Parsed(R"(["privileges", {"privileges": ["other"]}])"), p), std::optional<bool>(false));
  EXPECT_EQ(PrivilegeHeld(Parsed(R"(["privileges", {"privileges": {"change-action-command": true}}])"), p),
            std::optional<bool>(true));
  EXPECT_EQ(PrivilegeHeld(Parsed(R"(["privileges", {"privilege": "change-action-command", "has": true}])"), p),
            std::optional<bool>(true));
  EXPECT_FALSE(PrivilegeHeld(Parsed(R"(["privileges", {"privileges": []}])"), p).has_value());
  EXPECT_FALSE(PrivilegeHeld(Parsed(R"(["privileges", {}])"), p).has_value());
}

TEST(AgilityMessages, KinematicsRpyXyzMatchesZyxEulerConvention) {
  const double roll = 0.1, pitch = -0.2, yaw = 2.5;
  auto pose = ParseKinematics(Parsed(R"(["object-kinematics", {"transform": {"rpyxyz": [0.1, -0.2, 2.5, 1, 2, 3]}}])"));
  ASSERT_TRUE(pose.ok()) << pose.error();
  EXPECT_TRUE(pose->translation().isApprox(Eigen::Vector3d(1, 2, 3)));
  // Independent truth: R = Rz(yaw) Ry(pitch) Rx(roll) written out element by element.
  const double cr = std::cos(roll), sr = std::sin(roll), cp = std::cos(pitch), sp = std::sin(pitch);
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  Eigen::Matrix3d r;
  r << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
      sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,   //
      -sp, cp * sr, cp * cr;
  EXPECT_TRUE(pose->linear().isApprox(r, 1e-12));
}

TEST(AgilityMessages, KinematicsQxyzAndBadTransforms) {
  const double h = 0.5 * 1.0;  // quaternion of a yaw of 1 rad
  const std::string q = "[\"object-kinematics\", {\"transform\": {\"qxyz\": [" + std::to_string(std::cos(h)) +
                        ", 0, 0, " + std::to_string(std::sin(h)) + ", 4, 5, 6]}}]";
  auto pose = ParseKinematics(Parsed(q));
  ASSERT_TRUE(pose.ok()) << pose.error();
  EXPECT_NEAR(std::atan2(pose->linear()(1, 0), pose->linear()(0, 0)), 1.0, 1e-6);
  EXPECT_TRUE(pose->translation().isApprox(Eigen::Vector3d(4, 5, 6)));
  for (const char* bad : {R"(["object-kinematics", {}])", R"(["object-kinematics", {"transform": {}}])",
                          R"(["object-kinematics", {"transform": {"rpyxyz": [1, 2, 3]}}])",
                          R"(["object-kinematics", {"transform": {"rpyxyz": [0, 0, 0, "x", 0, 0]}}])",
                          R"(["object-kinematics", {"transform": {"qxyz": [0, 0, 0, 0, 1, 2, 3]}}])",
                          R"(["object-kinematics", {"transform": {"qxyz": [2, 0, 0, 0, 1, 2, 3]}}])",
                          R"(["object-kinematics", {"transform": {"rpyxyz": [0, 0, 0, 1e15, 0, 0]}}])"}) {
    auto r = ParseKinematics(Parsed(bad));
    EXPECT_FALSE(r.ok()) << bad;
  }
}

TEST(AgilityMessages, ErrorInfoText) {
  EXPECT_EQ(ErrorInfo(Parsed(R"(["error", {"info": "robot is not standing"}])")), "robot is not standing");
  EXPECT_EQ(ErrorInfo(Parsed(R"(["error", {"code": 3}])")), R"({"code":3})");
  EXPECT_LE(ErrorInfo(Parsed("[\"error\", {\"info\": \"" + std::string(100000, 'x') + "\"}]")).size(), 203u);
}

}  // namespace
}  // namespace bipednav::sim::agility
