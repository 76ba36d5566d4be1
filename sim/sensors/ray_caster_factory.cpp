#include "sim/sensors/ray_caster_factory.hpp"

#include "sim/sensors/culled_ray_caster.hpp"
#include "sim/sensors/embree_ray_caster.hpp"
#include "sim/sensors/mujoco_ray_caster.hpp"

namespace bipednav::sim {

Result<std::unique_ptr<RayCaster>> MakeRayCaster(RayBackend backend, const World& world, int num_threads) {
  switch (backend) {
    case RayBackend::kEmbree: {
      const World* w = &world;
      auto caster = EmbreeRayCaster::Create(world.model(), world.data(), [w](int body) { return w->BodyPresent(body); },
                                            num_threads);
      if (!caster) return MakeError(caster.error());
      return std::unique_ptr<RayCaster>(std::move(*caster));
    }
    case RayBackend::kCulled:
      return std::unique_ptr<RayCaster>(std::make_unique<CulledRayCaster>(world.model(), world.data(), num_threads));
    case RayBackend::kMujoco:
      return std::unique_ptr<RayCaster>(std::make_unique<MujocoRayCaster>(world.model(), world.data(), num_threads));
  }
  return MakeError("unknown ray backend");
}

}  // namespace bipednav::sim
