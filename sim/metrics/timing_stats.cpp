#include "sim/metrics/timing_stats.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace bipednav::sim {
namespace {

double NearestRank(const std::vector<double>& sorted, double p) {
  const std::size_t n = sorted.size();
  std::size_t rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(n)));
  rank = std::clamp<std::size_t>(rank, 1, n);
  return sorted[rank - 1];
}

}  // namespace

std::map<std::string, TimingSummary> TimingStats::Summaries() const {
  std::map<std::string, TimingSummary> out;
  for (const auto& [stage, samples] : samples_) {
    if (samples.empty()) continue;
    std::vector<double> sorted = samples;
    std::sort(sorted.begin(), sorted.end());
    TimingSummary s;
    s.count = static_cast<long>(sorted.size());
    s.mean = std::accumulate(sorted.begin(), sorted.end(), 0.0) / static_cast<double>(sorted.size());
    s.p50 = NearestRank(sorted, 0.50);
    s.p99 = NearestRank(sorted, 0.99);
    s.max = sorted.back();
    out[stage] = s;
  }
  return out;
}

}  // namespace bipednav::sim
