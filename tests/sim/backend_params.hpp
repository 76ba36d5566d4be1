// Value-parameterised tests over every sensor ray backend:
//   INSTANTIATE_TEST_SUITE_P(AllBackends, Suite, testing::kAllRayBackends, testing::RayBackendName);
#pragma once

#include <gtest/gtest.h>

#include <ostream>
#include <string>

#include "sim/sensors/ray_caster_factory.hpp"

namespace bipednav::sim {
inline void PrintTo(RayBackend b, std::ostream* os) { *os << ToString(b); }
}  // namespace bipednav::sim

namespace bipednav::sim::testing {

inline const auto kAllRayBackends = ::testing::Values(RayBackend::kEmbree, RayBackend::kCulled, RayBackend::kMujoco);

inline std::string RayBackendName(const ::testing::TestParamInfo<RayBackend>& p) { return ToString(p.param); }

}  // namespace bipednav::sim::testing
