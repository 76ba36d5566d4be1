#include "sim/sensors/embree_ray_caster.hpp"

#include <algorithm>
#include <cmath>

namespace bipednav::sim {

Result<std::unique_ptr<EmbreeRayCaster>> EmbreeRayCaster::Create(const mjModel* model, const mjData* data,
                                                                  BodyPresence present, int num_threads) {
  auto scene = EmbreeScene::Create(model, std::move(present));
  if (!scene) return MakeError(scene.error());
  return std::unique_ptr<EmbreeRayCaster>(new EmbreeRayCaster(data, std::move(*scene), num_threads));
}

EmbreeRayCaster::EmbreeRayCaster(const mjData* data, std::unique_ptr<EmbreeScene> scene, int num_threads)
    : RayCaster(num_threads), data_(data), scene_(std::move(scene)) {}

void EmbreeRayCaster::CastPacket(const Ray* rays, int count, double max_range, double* ranges) const {
  alignas(64) RTCRayHit16 packet;
  alignas(64) int valid[kPacketSize];
  double best[kPacketSize];
  Eigen::Vector3d inverse[kPacketSize];
  // Hits at exactly max_range count (as in the other backends): start just above it.
  const double above = std::nextafter(max_range, INFINITY);
  const std::vector<Primitive>& planes = scene_->static_planes();
  for (int i = 0; i < kPacketSize; ++i) {
    const bool on = i < count;
    valid[i] = on ? -1 : 0;
    const Ray& r = rays[on ? i : 0];
    best[i] = above;
    for (int k = 0; k < 3; ++k) {
      const double dk = r.direction[k];
      inverse[i][k] = dk != 0.0 ? 1.0 / dk : std::copysign(1e300, dk);
    }
    for (const Primitive& plane : planes) {
      const double t = IntersectPrimitive(plane, r.origin.data(), r.direction.data());
      if (t >= 0.0 && t < best[i]) best[i] = t;
    }
    packet.ray.org_x[i] = static_cast<float>(r.origin.x());
    packet.ray.org_y[i] = static_cast<float>(r.origin.y());
    packet.ray.org_z[i] = static_cast<float>(r.origin.z());
    packet.ray.dir_x[i] = static_cast<float>(r.direction.x());
    packet.ray.dir_y[i] = static_cast<float>(r.direction.y());
    packet.ray.dir_z[i] = static_cast<float>(r.direction.z());
    packet.ray.tnear[i] = 0.0f;
    packet.ray.tfar[i] = RoundUpToFloat(best[i]);
    packet.ray.time[i] = 0.0f;
    packet.ray.mask[i] = 0xFFFFFFFFu;
    packet.ray.id[i] = static_cast<unsigned>(on ? i : 0);
    packet.ray.flags[i] = 0;
    packet.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
    packet.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
  }
  CastContext context;
  rtcInitIntersectContext(&context.embree);
  context.embree.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
  context.rays = rays;
  context.inverse_directions = inverse;
  context.best = best;
  rtcIntersect16(valid, scene_->root(), &context.embree, &packet);
  for (int i = 0; i < count; ++i) ranges[i] = best[i] <= max_range ? best[i] : kNoHit;
}

void EmbreeRayCaster::Cast(const std::vector<Ray>& rays, double max_range, std::vector<double>& ranges) {
  scene_->Sync(data_);
  const int n = static_cast<int>(rays.size());
  ranges.resize(rays.size());
  pool().Run((n + kPacketSize - 1) / kPacketSize, [&](int begin, int end) {
    for (int p = begin; p < end; ++p) {
      const int first = p * kPacketSize;
      CastPacket(rays.data() + first, std::min(kPacketSize, n - first), max_range, ranges.data() + first);
    }
  }, kMinPacketsToShare);
}

void EmbreeRayCaster::CastFan(const Eigen::Isometry3d& pose, const std::vector<Eigen::Vector3d>& directions,
                              double max_range, std::vector<double>& ranges) {
  scene_->Sync(data_);
  const int n = static_cast<int>(directions.size());
  ranges.resize(directions.size());
  const Eigen::Vector3d origin = pose.translation();
  const Eigen::Matrix3d R = pose.linear();
  pool().Run((n + kPacketSize - 1) / kPacketSize, [&](int begin, int end) {
    Ray rays[kPacketSize];
    for (int p = begin; p < end; ++p) {
      const int first = p * kPacketSize, count = std::min(kPacketSize, n - first);
      for (int i = 0; i < count; ++i) rays[i] = Ray{origin, R * directions[first + i]};
      CastPacket(rays, count, max_range, ranges.data() + first);
    }
  }, kMinPacketsToShare);
}

}  // namespace bipednav::sim
