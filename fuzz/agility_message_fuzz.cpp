// Fuzz target: every frame the robot (or anything on its network) can send DigitLink goes through
// agility::ParseMessage and, by type, the field readers. Besides "no crash, no hang, no sanitizer
// report" it checks: errors are short (they end up in logs and metrics), an accepted frame's
// fields are a JSON object, and an accepted pose is finite, near and a proper rotation.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "fuzz/fuzz_check.hpp"
#include "sim/digit_link/agility_messages.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace bipednav::sim;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto msg = agility::ParseMessage(text);
  if (!msg.ok()) {
    FUZZ_CHECK(!msg.error().empty() && msg.error().size() <= 200, msg.error());
    return 0;
  }
  const nlohmann::json fields = nlohmann::json::parse(msg->fields_json, nullptr, false);
  FUZZ_CHECK(fields.is_object(), msg->fields_json);
  (void)agility::PrivilegeHeld(*msg, agility::kActionPrivilege);
  FUZZ_CHECK(agility::ErrorInfo(*msg).size() <= 203, "error info too long");
  const auto pose = agility::ParseKinematics(*msg);
  if (pose.ok()) {
    const Eigen::Vector3d t = pose->translation();
    FUZZ_CHECK(t.allFinite() && t.cwiseAbs().maxCoeff() <= agility::kMaxPoseCoordinate, msg->fields_json);
    const Eigen::Matrix3d r = pose->linear();
    FUZZ_CHECK(r.allFinite() && (r * r.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-6,
               msg->fields_json);
  } else {
    FUZZ_CHECK(pose.error().size() <= 300, pose.error());
  }
  return 0;
}
