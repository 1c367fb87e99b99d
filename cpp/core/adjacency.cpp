#include "adjacency.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace plocrl {

std::vector<int> label_grid(std::size_t grid_size, const std::vector<std::vector<int>>& region_indices) {
  std::vector<int> labels(grid_size, -1);
  for (std::size_t r = 0; r < region_indices.size(); ++r) {
    for (int i : region_indices[r]) {
      if (i < 0 || std::size_t(i) >= grid_size)
        throw std::invalid_argument("label_grid: region " + std::to_string(r + 1) + " holds point " +
                                    std::to_string(i) + ", outside the grid of " + std::to_string(grid_size));
      if (labels[std::size_t(i)] != -1)
        throw std::invalid_argument("label_grid: point " + std::to_string(i) + " is in regions " +
                                    std::to_string(labels[std::size_t(i)] + 1) + " and " + std::to_string(r + 1));
      labels[std::size_t(i)] = int(r);
    }
  }
  return labels;
}

namespace {

// The lateral distance is taken at p's depth (the two rays' separation
// there): q's own x, y would add the depth difference times the ray's
// slope, which off the optical axis lets a depth jump pass.
bool depth_consistent(const Point& p, const Point& q, const AdjacencyParams& params) {
  const double z = p.z(), scale = z / q.z();
  const double lateral = std::hypot(double(p.x()) - q.x() * scale, double(p.y()) - q.y() * scale);
  return std::abs(z - q.z()) <= params.max_slope * lateral + params.noise_at_1m * z * z;
}

void check(const OrganizedCloud& cloud, const std::vector<int>& labels, const AdjacencyParams& params) {
  if (labels.size() != cloud.size())
    throw std::invalid_argument("region_contacts: " + std::to_string(labels.size()) + " labels for a grid of " +
                                std::to_string(cloud.size()) + " points");
  if (params.gap < 0 || !(params.max_slope >= 0) || !(params.noise_at_1m >= 0))
    throw std::invalid_argument("region_contacts: gap, max_slope and noise_at_1m must be non-negative");
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] < -1) throw std::invalid_argument("region_contacts: label " + std::to_string(labels[i]) + " below -1");
    if (labels[i] >= 0 && !cloud.valid(i))
      throw std::invalid_argument("region_contacts: labelled point " + std::to_string(i) + " has no reading");
  }
}

}  // namespace

std::vector<RegionContact> region_contacts(const OrganizedCloud& cloud, const std::vector<int>& labels,
                                           const AdjacencyParams& params) {
  check(cloud, labels, params);
  const int w = cloud.width, h = cloud.height, reach = params.gap + 1;
  std::unordered_map<std::uint64_t, std::size_t> counts;
  std::vector<int> touched;  // the other regions one boundary pixel reaches
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      const int a = labels[std::size_t(cloud.index(c, r))];
      if (a < 0) continue;
      // Only boundary pixels look around: an inner pixel's contacts are
      // also a boundary pixel's between it and the other region.
      bool boundary = false;
      for (int dr = -1; dr <= 1 && !boundary; ++dr)
        for (int dc = -1; dc <= 1 && !boundary; ++dc) {
          const int rr = r + dr, cc = c + dc;
          if (rr >= 0 && rr < h && cc >= 0 && cc < w && labels[std::size_t(cloud.index(cc, rr))] != a) boundary = true;
        }
      if (!boundary) continue;
      const Point& p = cloud.at(c, r);
      touched.clear();
      for (int rr = std::max(0, r - reach); rr <= std::min(h - 1, r + reach); ++rr)
        for (int cc = std::max(0, c - reach); cc <= std::min(w - 1, c + reach); ++cc) {
          const int b = labels[std::size_t(cloud.index(cc, rr))];
          if (b < 0 || b == a || std::find(touched.begin(), touched.end(), b) != touched.end()) continue;
          if (depth_consistent(p, cloud.at(cc, rr), params)) touched.push_back(b);
        }
      for (int b : touched) ++counts[(std::uint64_t(std::min(a, b)) << 32) | std::uint32_t(std::max(a, b))];
    }
  }
  std::vector<RegionContact> out;
  out.reserve(counts.size());
  for (const auto& [key, n] : counts) out.push_back({int(key >> 32), int(key & 0xffffffffu), n});
  std::sort(out.begin(), out.end(), [](const RegionContact& x, const RegionContact& y) {
    return x.a != y.a ? x.a < y.a : x.b < y.b;
  });
  return out;
}

}  // namespace plocrl
