#include "sim/worldgen/world_family.hpp"

#include "sim/input/printable.hpp"

namespace bipednav::sim {

const char* ToString(WorldFamily family) {
  switch (family) {
    case WorldFamily::kForest: return "forest";
    case WorldFamily::kRooms: return "rooms";
    case WorldFamily::kPedestrians: return "pedestrians";
    case WorldFamily::kOpen: return "open";
  }
  return "?";
}

const std::vector<WorldFamily>& AllWorldFamilies() {
  static const std::vector<WorldFamily> kAll = {WorldFamily::kForest, WorldFamily::kRooms, WorldFamily::kPedestrians,
                                                WorldFamily::kOpen};
  return kAll;
}

Result<WorldFamily> ParseWorldFamily(const std::string& name) {
  std::string names;
  for (WorldFamily f : AllWorldFamilies()) {
    if (name == ToString(f)) return f;
    names += (names.empty() ? "" : ", ") + std::string(ToString(f));
  }
  // The name may come from a user's file: escaped and cut, so the message stays one short line.
  return MakeError("unknown scenario family '" + input::Printable(name, 60) + "' (families: " + names + ")");
}

}  // namespace bipednav::sim
