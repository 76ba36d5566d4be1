#include "sim/core/sensor_parameters.hpp"

#include <type_traits>

namespace bipednav::sim {
namespace {

using Config = SensorSuiteConfig;

Parameter<Config> RayBackendChoice() {
  return ChoiceParameter<Config>(
      "ray_backend", "ray casting: embree (BVH, exact primitives), culled (sphere culling + mju_rayGeom), mujoco (mj_ray per ray)",
      std::vector<RayBackend>{RayBackend::kEmbree, RayBackend::kCulled, RayBackend::kMujoco},
      [](Config& c) -> auto& { return c.ray_backend; });
}

// A depth-camera value, read from the front camera and written to both.
template <class Field>
Parameter<Config> BothCameras(Parameter<Config> p, Field field) {
  p.set = [field](Config& c, double v) {
    using T = std::decay_t<decltype(field(c.depth_front))>;
    const T value = std::is_same_v<T, bool> ? T(v != 0.0) : static_cast<T>(v);
    field(c.depth_front) = value;
    field(c.depth_rear) = value;
  };
  return p;
}

template <class Field>
Parameter<Config> CameraFlag(const char* key, const char* meaning, Field field) {
  return BothCameras(FlagParameter<Config>(key, meaning, [field](Config& c) -> auto& { return field(c.depth_front); }), field);
}

template <class Field>
Parameter<Config> CameraInteger(const char* key, const char* unit, const char* meaning, int lo, int hi, Field field) {
  return BothCameras(IntegerParameter<Config>(key, unit, meaning, lo, hi, [field](Config& c) -> auto& { return field(c.depth_front); }),
                     field);
}

template <class Field>
Parameter<Config> CameraNumber(const char* key, const char* unit, const char* meaning, double lo, double hi, Field field) {
  return BothCameras(NumberParameter<Config>(key, unit, meaning, lo, hi, [field](Config& c) -> auto& { return field(c.depth_front); }),
                     field);
}

}  // namespace

const std::vector<Parameter<SensorSuiteConfig>>& SensorParameters() {
  // At most the D430's largest depth mode (1280 x 720, 90 fps): beyond it a run only crawls.
  static const std::vector<Parameter<Config>> kTable = {
      RayBackendChoice(),
      FlagParameter<Config>("lidar.enabled", "simulate the VLP-16", [](Config& c) -> auto& { return c.lidar.enabled; }),
      NumberParameter<Config>("lidar.azimuth_resolution_deg", "deg", "between columns (0.2: 1800 per sweep)", 0.05, 30.0, [](Config& c) -> auto& { return c.lidar.azimuth_resolution_deg; }),
      NumberParameter<Config>("lidar.rate_hz", "Hz", "sweeps per second", 1.0, 50.0, [](Config& c) -> auto& { return c.lidar.rate_hz; }),
      NumberParameter<Config>("lidar.range_noise_stddev", "m", "range noise", 0.0, 0.5, [](Config& c) -> auto& { return c.lidar.range_noise_stddev; }),
      NumberParameter<Config>("lidar.max_range", "m", "farthest range returned", 1.0, 200.0, [](Config& c) -> auto& { return c.lidar.max_range; }),
      CameraFlag("depth.enabled", "simulate both D430s", [](DepthCameraConfig& d) -> auto& { return d.enabled; }),
      CameraInteger("depth.width", "px", "image width (native 848)", 2, 1280, [](DepthCameraConfig& d) -> auto& { return d.width; }),
      CameraInteger("depth.height", "px", "image height (native 480)", 2, 720, [](DepthCameraConfig& d) -> auto& { return d.height; }),
      CameraNumber("depth.rate_hz", "Hz", "frames per second (native 30)", 0.5, 90.0, [](DepthCameraConfig& d) -> auto& { return d.rate_hz; }),
      CameraNumber("depth.depth_noise_coeff", "1/m", "noise stddev = coeff * depth^2", 0.0, 0.5, [](DepthCameraConfig& d) -> auto& { return d.depth_noise_coeff; }),
      CameraNumber("depth.max_range", "m", "farthest range returned", 0.5, 50.0, [](DepthCameraConfig& d) -> auto& { return d.max_range; }),
      NumberParameter<Config>("odometry.scale_error_stddev", "", "per-run factor error of vx and vy, 1 sigma", 0.0, 0.49, [](Config& c) -> auto& { return c.odometry.scale_error_stddev; }),
      NumberParameter<Config>("odometry.yaw_scale_error_stddev", "", "per-run factor error of the yaw rate, 1 sigma", 0.0, 0.49, [](Config& c) -> auto& { return c.odometry.yaw_scale_error_stddev; }),
      NumberParameter<Config>("odometry.velocity_noise_stddev", "m/s", "white noise per reading (vx, vy)", 0.0, 2.0, [](Config& c) -> auto& { return c.odometry.velocity_noise_stddev; }),
      NumberParameter<Config>("odometry.yaw_rate_noise_stddev", "rad/s", "white noise per reading", 0.0, 2.0, [](Config& c) -> auto& { return c.odometry.yaw_rate_noise_stddev; }),
      NumberParameter<Config>("odometry.yaw_rate_bias_stddev", "rad/s", "stationary 1 sigma of the yaw-rate bias", 0.0, 0.5, [](Config& c) -> auto& { return c.odometry.yaw_rate_bias_stddev; }),
      NumberParameter<Config>("odometry.yaw_rate_bias_time_constant", "s", "time constant of the bias's Gauss-Markov process", 0.1, 1e6, [](Config& c) -> auto& { return c.odometry.yaw_rate_bias_time_constant; }),
      NumberParameter<Config>("odometry.slip_rate", "", "foot slips per second while walking", 0.0, 100.0, [](Config& c) -> auto& { return c.odometry.slip_rate; }),
      NumberParameter<Config>("odometry.slip_stddev", "m", "displacement error of one slip, per axis", 0.0, 1.0, [](Config& c) -> auto& { return c.odometry.slip_stddev; }),
      NumberParameter<Config>("odometry.slip_yaw_stddev", "rad", "heading error of one slip", 0.0, 1.0, [](Config& c) -> auto& { return c.odometry.slip_yaw_stddev; }),
      NumberParameter<Config>("odometry.slip_duration", "s", "time over which a slip's error accrues", 0.005, 10.0, [](Config& c) -> auto& { return c.odometry.slip_duration; }),
      NumberParameter<Config>("odometry.attitude_noise_stddev", "rad", "roll and pitch noise", 0.0, 0.5, [](Config& c) -> auto& { return c.odometry.attitude_noise_stddev; }),
      NumberParameter<Config>("odometry.height_noise_stddev", "m", "base height noise", 0.0, 0.5, [](Config& c) -> auto& { return c.odometry.height_noise_stddev; }),
  };
  return kTable;
}

Result<void> ValidateParameters(const SensorSuiteConfig& config) {
  return CheckParameters(SensorParameters(), config, "sensors.");
}

}  // namespace bipednav::sim
