// Cell cost values, as ROS costmap_2d defines them, so users can read our maps like theirs.
#pragma once

#include <cstdint>

namespace bipednav::cost {

constexpr std::uint8_t kFree = 0;              // known or assumed free
constexpr std::uint8_t kInscribed = 253;       // the robot's inscribed circle would touch an obstacle
constexpr std::uint8_t kLethal = 254;          // an obstacle is in this cell
constexpr std::uint8_t kNoInformation = 255;   // never observed (the paper's global map treats it as free)

/// Whether a robot centred in a cell of this cost is certainly in collision.
constexpr bool IsLethal(std::uint8_t c) { return c == kLethal || c == kInscribed; }

}  // namespace bipednav::cost
