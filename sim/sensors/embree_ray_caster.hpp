// RayCaster backend on Embree 3 (the default): the sensor-visible primitives as user geometry
// with exact analytic hits (embree_scene.hpp: a static BVH built once, moving bodies as
// instances re-posed each call), cast in packets of 16 rays (rtcIntersect16).
//
// Rays are packed in call order, 16 consecutive rays per packet, so callers that order rays
// coherently get coherent packets: the LiDAR passes a block of columns ring by ring (a packet is
// 16 neighbouring azimuths of one ring: sim_bench's full sweep in the 600-tree forest takes about
// 0.41 ms against 0.63 ms with one packet per column, whose rings fan over 30 degrees), a depth
// camera passes row by row (packets of 16 pixels along a row; CastFan makes each packet's rays on
// the fly). Packets are traversed as incoherent (RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT): on this
// workload that took about 15 % less time per closed-loop sensor step than the coherent flag.
// Each ray first meets the static planes (the floor) analytically, which bounds its traversal.
// Packets are split across the thread pool in contiguous chunks; every ray's range is the exact
// minimum over the primitives it meets, so results do not depend on thread count, timing or how
// rays are grouped into packets.
// Ranges equal mj_ray's up to double rounding (|difference| < 1e-9 m for ranges up to 1 km).
#pragma once

#include <memory>
#include <vector>

#include "nav/common/result.hpp"
#include "sim/sensors/embree_scene.hpp"

namespace bipednav::sim {

class EmbreeRayCaster final : public RayCaster {
 public:
  /// `model` and `data` must outlive the caster; `present` tells which moving bodies are in the
  /// world now (empty: all); `num_threads` <= 0: all cores. Fails on geoms it cannot cast.
  static Result<std::unique_ptr<EmbreeRayCaster>> Create(const mjModel* model, const mjData* data,
                                                         BodyPresence present, int num_threads);
  void Cast(const std::vector<Ray>& rays, double max_range, std::vector<double>& ranges) override;
  /// Generates each packet's rays on the fly (no ray array).
  void CastFan(const Eigen::Isometry3d& pose, const std::vector<Eigen::Vector3d>& directions, double max_range,
               std::vector<double>& ranges) override;

  static constexpr int kPacketSize = 16;
  static constexpr int kMinPacketsToShare = 2;  // a packet is ~2-5 us of work: two are worth sharing

 private:
  EmbreeRayCaster(const mjData* data, std::unique_ptr<EmbreeScene> scene, int num_threads);
  /// Up to kPacketSize rays (`count` of them) into ranges[0, count).
  void CastPacket(const Ray* rays, int count, double max_range, double* ranges) const;

  const mjData* data_;
  std::unique_ptr<EmbreeScene> scene_;
};

}  // namespace bipednav::sim
