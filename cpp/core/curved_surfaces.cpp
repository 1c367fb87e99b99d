#include "curved_surfaces.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace plocrl {

std::vector<std::vector<int>> smooth_components(const OrganizedCloud& cloud, const std::vector<Point>& normals,
                                                double delta, double max_step_deg) {
  if (normals.size() != cloud.size()) throw std::invalid_argument("smooth_components: one normal per grid point");
  if (!(max_step_deg > 0 && max_step_deg < 180))
    throw std::invalid_argument("smooth_components: max_step_deg must be in (0, 180)");
  const double min_cos = std::cos(max_step_deg * 3.14159265358979323846 / 180.0);
  const int w = cloud.width, h = cloud.height;
  const auto usable = [&](std::size_t i) { return cloud.valid(i) && normals[i].allFinite(); };
  std::vector<int> component(cloud.size(), -1);
  std::vector<std::vector<int>> out;
  for (std::size_t seed = 0; seed < cloud.size(); ++seed) {
    if (component[seed] >= 0 || !usable(seed)) continue;
    const int id = int(out.size());
    std::vector<int> members{int(seed)};
    component[seed] = id;
    // members doubles as the breadth-first queue.
    for (std::size_t head = 0; head < members.size(); ++head) {
      const int p = members[head];
      const int x = p % w, y = p / w;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          const std::size_t q = std::size_t(ny) * std::size_t(w) + std::size_t(nx);
          if (component[q] >= 0 || !usable(q)) continue;
          if (double((cloud.points[q] - cloud.points[std::size_t(p)]).norm()) > delta) continue;
          if (double(normals[q].dot(normals[std::size_t(p)])) < min_cos) continue;
          component[q] = id;
          members.push_back(int(q));
        }
    }
    out.push_back(std::move(members));
  }
  return out;
}

CurvedScene curved_components(const OrganizedCloud& cloud, const std::vector<Point>& normals,
                              const std::vector<Region>& regions, double delta, const CurvedSceneParams& params) {
  std::vector<std::vector<int>> components = smooth_components(cloud, normals, delta, params.max_step_deg);
  std::stable_sort(components.begin(), components.end(),
                   [](const auto& a, const auto& b) { return a.size() > b.size(); });
  CurvedScene out;
  std::vector<int> surface_of(cloud.size(), -1);
  for (auto& members : components) {
    if (members.size() < params.min_component_points) break;
    for (int i : members) surface_of[std::size_t(i)] = int(out.surfaces.size());
    CurvedSurface s;
    s.indices = std::move(members);
    out.surfaces.push_back(std::move(s));
  }
  out.region_surface.reserve(regions.size());
  std::vector<std::size_t> votes(out.surfaces.size());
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
    out.region_surface.push_back(best);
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
