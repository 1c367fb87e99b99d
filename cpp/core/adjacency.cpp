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
  if (params.gap < 0 || params.band < 0 || !(params.max_slope >= 0) || !(params.noise_at_1m >= 0))
    throw std::invalid_argument("region_contacts: gap, band, max_slope and noise_at_1m must be non-negative");
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] < -1) throw std::invalid_argument("region_contacts: label " + std::to_string(labels[i]) + " below -1");
    if (labels[i] >= 0 && !cloud.valid(i))
      throw std::invalid_argument("region_contacts: labelled point " + std::to_string(i) + " has no reading");
  }
}

// The contact pixels of one pair, per side: each boundary pixel that
// touches the other region, and the first pixel of the other it touched.
struct PairWork {
  std::size_t contacts = 0;
  std::vector<int> pixels_a, pixels_b;
};

// The mean point of region `label`'s pixels within `band` steps of the
// seeds, through the region's own 8-neighbours (breadth first; stamp
// marks the pixels seen in this search).
Point near_edge_mean(const OrganizedCloud& cloud, const std::vector<int>& labels, const std::vector<int>& seeds,
                     int label, int band, std::vector<std::uint32_t>& stamp, std::uint32_t mark) {
  std::vector<std::pair<int, int>> queue;  // pixel, steps
  for (int i : seeds)
    if (stamp[std::size_t(i)] != mark) stamp[std::size_t(i)] = mark, queue.push_back({i, 0});
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const auto [i, steps] = queue[head];
    sum += cloud.points[std::size_t(i)].cast<double>();
    if (steps == band) continue;
    const int c = i % cloud.width, r = i / cloud.width;
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        const int rr = r + dr, cc = c + dc;
        if (rr < 0 || rr >= cloud.height || cc < 0 || cc >= cloud.width) continue;
        const std::size_t j = std::size_t(cloud.index(cc, rr));
        if (labels[j] != label || stamp[j] == mark) continue;
        stamp[j] = mark;
        queue.push_back({int(j), steps + 1});
      }
  }
  return (sum / double(queue.size())).cast<float>();
}

}  // namespace

std::vector<RegionContact> region_contacts(const OrganizedCloud& cloud, const std::vector<int>& labels,
                                           const AdjacencyParams& params) {
  check(cloud, labels, params);
  const int w = cloud.width, h = cloud.height, reach = params.gap + 1;
  std::unordered_map<std::uint64_t, PairWork> pairs;
  std::vector<std::pair<int, int>> touched;  // the other regions one boundary pixel reaches, and where
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      const int i = cloud.index(c, r), a = labels[std::size_t(i)];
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
      const Point& p = cloud.points[std::size_t(i)];
      touched.clear();
      for (int rr = std::max(0, r - reach); rr <= std::min(h - 1, r + reach); ++rr)
        for (int cc = std::max(0, c - reach); cc <= std::min(w - 1, c + reach); ++cc) {
          const int j = cloud.index(cc, rr), b = labels[std::size_t(j)];
          if (b < 0 || b == a) continue;
          if (std::find_if(touched.begin(), touched.end(), [b](const auto& t) { return t.first == b; }) != touched.end())
            continue;
          if (depth_consistent(p, cloud.points[std::size_t(j)], params)) touched.push_back({b, j});
        }
      for (const auto& [b, j] : touched) {
        PairWork& work = pairs[(std::uint64_t(std::min(a, b)) << 32) | std::uint32_t(std::max(a, b))];
        ++work.contacts;
        (a < b ? work.pixels_a : work.pixels_b).push_back(i);
        (a < b ? work.pixels_b : work.pixels_a).push_back(j);
      }
    }
  }
  std::vector<RegionContact> out;
  out.reserve(pairs.size());
  std::vector<std::uint32_t> stamp(cloud.size(), 0);
  std::uint32_t mark = 0;
  for (const auto& [key, work] : pairs) {
    RegionContact contact;
    contact.a = int(key >> 32);
    contact.b = int(key & 0xffffffffu);
    contact.contacts = work.contacts;
    contact.near_a = near_edge_mean(cloud, labels, work.pixels_a, contact.a, params.band, stamp, ++mark);
    contact.near_b = near_edge_mean(cloud, labels, work.pixels_b, contact.b, params.band, stamp, ++mark);
    out.push_back(contact);
  }
  std::sort(out.begin(), out.end(), [](const RegionContact& x, const RegionContact& y) {
    return x.a != y.a ? x.a < y.a : x.b < y.b;
  });
  return out;
}

}  // namespace plocrl
