#include "curved_surfaces.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace plocrl {

namespace {

// The smooth components of the grid points with allowed[i] set (see
// smooth_components), in row order of their first point; seeds: the
// allowed points in row order (all grid points when empty).
std::vector<std::vector<int>> grow_components(const OrganizedCloud& cloud, const std::vector<Point>& normals,
                                              double delta, double min_cos, const std::vector<char>& allowed,
                                              const std::vector<int>& seeds = {}) {
  const int w = cloud.width, h = cloud.height;
  std::vector<char> taken(cloud.size(), 0);
  std::vector<std::vector<int>> out;
  const std::size_t seed_count = seeds.empty() ? cloud.size() : seeds.size();
  for (std::size_t k = 0; k < seed_count; ++k) {
    const std::size_t seed = seeds.empty() ? k : std::size_t(seeds[k]);
    if (taken[seed] || !allowed[seed]) continue;
    std::vector<int> members{int(seed)};
    taken[seed] = 1;
    // members doubles as the breadth-first queue.
    for (std::size_t head = 0; head < members.size(); ++head) {
      const int p = members[head];
      const int x = p % w, y = p / w;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          const std::size_t q = std::size_t(ny) * std::size_t(w) + std::size_t(nx);
          if (taken[q] || !allowed[q]) continue;
          if (double((cloud.points[q] - cloud.points[std::size_t(p)]).norm()) > delta) continue;
          if (double(normals[q].dot(normals[std::size_t(p)])) < min_cos) continue;
          taken[q] = 1;
          members.push_back(int(q));
        }
    }
    out.push_back(std::move(members));
  }
  return out;
}

double min_cos_of(double max_step_deg) { return std::cos(max_step_deg * 3.14159265358979323846 / 180.0); }

void sort_largest_first(std::vector<std::vector<int>>& components) {
  std::stable_sort(components.begin(), components.end(),
                   [](const auto& a, const auto& b) { return a.size() > b.size(); });
}

// Per region, the index of the component holding most of its points; -1
// when most of them lie in none (surface_of: per grid point, -1 for none).
std::vector<int> majority_components(const std::vector<Region>& regions, const std::vector<int>& surface_of,
                                     std::size_t count) {
  std::vector<int> out;
  out.reserve(regions.size());
  std::vector<std::size_t> votes(count);
  for (const Region& r : regions) {
    std::fill(votes.begin(), votes.end(), 0);
    std::size_t outside = 0;
    for (int i : r.indices) {
      const int s = surface_of.at(std::size_t(i));
      if (s < 0) ++outside; else ++votes[std::size_t(s)];
    }
    int best = -1;
    std::size_t best_votes = outside;  // a majority outside fitted components: none
    for (std::size_t s = 0; s < votes.size(); ++s)
      if (votes[s] > best_votes) best = int(s), best_votes = votes[s];
    out.push_back(best);
  }
  return out;
}

std::vector<int> surface_grid(std::size_t size, const std::vector<std::vector<int>>& components) {
  std::vector<int> out(size, -1);
  for (std::size_t s = 0; s < components.size(); ++s)
    for (int i : components[s]) out[std::size_t(i)] = int(s);
  return out;
}

}  // namespace

std::vector<std::vector<int>> smooth_components(const OrganizedCloud& cloud, const std::vector<Point>& normals,
                                                double delta, double max_step_deg) {
  if (normals.size() != cloud.size()) throw std::invalid_argument("smooth_components: one normal per grid point");
  if (!(max_step_deg > 0 && max_step_deg < 180))
    throw std::invalid_argument("smooth_components: max_step_deg must be in (0, 180)");
  std::vector<char> usable(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) usable[i] = cloud.valid(i) && normals[i].allFinite();
  return grow_components(cloud, normals, delta, min_cos_of(max_step_deg), usable);
}

double support_band(double z, const CurvedParams& fit) {
  return fit.max_curved_rms_factor * fit.noise_factor * kinect_axial_noise(z);
}

std::vector<std::vector<int>> split_support_planes(const OrganizedCloud& cloud, const std::vector<Point>& normals,
                                                   const std::vector<Region>& regions, double delta,
                                                   std::vector<std::vector<int>> components,
                                                   const CurvedSceneParams& params) {
  if (normals.size() != cloud.size()) throw std::invalid_argument("split_support_planes: one normal per grid point");
  // Largest first, ties in the given order, so that the parts' order does
  // not hang on the order the components come in beyond that.
  sort_largest_first(components);
  std::vector<std::vector<int>> out;
  std::vector<std::vector<int>> todo;
  for (auto& c : components)
    if (c.size() >= params.min_component_points) todo.push_back(std::move(c));
  if (!(params.support_min_share > 0)) {
    sort_largest_first(todo);
    return todo;
  }
  std::vector<int> region_of(cloud.size(), -1);
  for (std::size_t r = 0; r < regions.size(); ++r)
    for (int i : regions[r].indices) region_of.at(std::size_t(i)) = int(r);
  const double min_cos = min_cos_of(params.max_step_deg);
  std::vector<std::size_t> count(regions.size(), 0);
  std::vector<char> rest_mask(cloud.size(), 0);
  while (!todo.empty()) {
    std::vector<int> members = std::move(todo.back());
    todo.pop_back();
    // The region with most points in the component.
    int best = -1;
    for (int i : members) {
      const int r = region_of[std::size_t(i)];
      if (r < 0) continue;
      ++count[std::size_t(r)];
      if (best < 0 || count[std::size_t(r)] > count[std::size_t(best)]) best = r;
    }
    const std::size_t best_count = best < 0 ? 0 : count[std::size_t(best)];
    for (int i : members)
      if (region_of[std::size_t(i)] >= 0) count[std::size_t(region_of[std::size_t(i)])] = 0;
    if (best < 0 || double(best_count) < params.support_min_share * double(members.size()) ||
        regions[std::size_t(best)].size() < 3) {
      out.push_back(std::move(members));
      continue;
    }
    const PlaneFit plane = fit_plane(region_points(cloud, regions[std::size_t(best)]));
    std::vector<int> on_plane, rest;
    for (int i : members) {
      const Eigen::Vector3d p = cloud.points[std::size_t(i)].cast<double>();
      const bool near = std::abs((p - plane.centroid).dot(plane.normal)) <= support_band(p.z(), params.fit);
      (near ? on_plane : rest).push_back(i);
    }
    // (Every step takes points off: the parts are smaller than the component.)
    if (rest.empty() || on_plane.empty()) {
      out.push_back(std::move(members));
      continue;
    }
    if (on_plane.size() >= params.min_component_points) out.push_back(std::move(on_plane));
    // What the plane joined, parted again (the smooth components among the
    // rest's own points), and each split again in turn.
    for (int i : rest) rest_mask[std::size_t(i)] = 1;
    std::sort(rest.begin(), rest.end());  // row order, as smooth_components seeds
    for (auto& part : grow_components(cloud, normals, delta, min_cos, rest_mask, rest))
      if (part.size() >= params.min_component_points) todo.push_back(std::move(part));
    for (int i : rest) rest_mask[std::size_t(i)] = 0;
  }
  sort_largest_first(out);
  return out;
}

CurvedScene curved_components(const OrganizedCloud& cloud, const std::vector<Point>& normals,
                              const std::vector<Region>& regions, double delta, const CurvedSceneParams& params) {
  std::vector<std::vector<int>> components =
      split_support_planes(cloud, normals, regions, delta, smooth_components(cloud, normals, delta, params.max_step_deg),
                           params);
  CurvedScene out;
  out.region_surface = majority_components(regions, surface_grid(cloud.size(), components), components.size());
  out.surfaces.reserve(components.size());
  for (auto& members : components) {
    CurvedSurface s;
    s.indices = std::move(members);
    out.surfaces.push_back(std::move(s));
  }
  return out;
}

ComponentSample component_sample(const OrganizedCloud& cloud, const std::vector<Point>& normals,
                                 const std::vector<int>& members, const CurvedSceneParams& params) {
  ComponentSample out;
  const std::size_t cap = std::max<std::size_t>(params.max_fit_points, 1);
  const std::size_t step = std::max<std::size_t>((members.size() + cap - 1) / cap, 1);
  out.points.reserve(members.size() / step + 1);
  out.normals.reserve(members.size() / step + 1);
  for (std::size_t k = 0; k < members.size(); k += step) {
    const std::size_t i = std::size_t(members[k]);
    out.points.push_back(cloud.points[i]);
    out.normals.push_back(normals[i]);
  }
  return out;
}

CurvedScene curved_scene(const OrganizedCloud& cloud, const std::vector<Point>& normals,
                         const std::vector<Region>& regions, double delta, const CurvedSceneParams& params) {
  CurvedScene out = curved_components(cloud, normals, regions, delta, params);
  for (CurvedSurface& s : out.surfaces) {
    const ComponentSample sample = component_sample(cloud, normals, s.indices, params);
    s.fit = fit_surface(sample.points, sample.normals, params.fit);
  }
  return out;
}

}  // namespace plocrl
