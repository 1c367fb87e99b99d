#include "lazy_curved_scene.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace plocrl {

namespace {

// The eight neighbours in smooth_components' order (rows above, same, below).
constexpr int kDx[8] = {-1, 0, 1, -1, 1, -1, 0, 1};
constexpr int kDy[8] = {-1, -1, -1, 0, 0, 1, 1, 1};

double checked_min_cos(double max_step_deg) {
  if (!(max_step_deg > 0 && max_step_deg < 180))
    throw std::invalid_argument("smooth_components: max_step_deg must be in (0, 180)");
  return std::cos(max_step_deg * 3.14159265358979323846 / 180.0);
}

}  // namespace

LazyCurvedScene::LazyCurvedScene(std::shared_ptr<const OrganizedCloud> cloud,
                                 std::shared_ptr<const std::vector<Point>> normals, std::vector<Region> regions,
                                 double delta, const CurvedSceneParams& params)
    : cloud_(std::move(cloud)),
      normals_(std::move(normals)),
      regions_(std::move(regions)),
      delta_(delta),
      params_(params),
      join_(delta, checked_min_cos(params.max_step_deg)),
      region_surface_(regions_.size(), -2) {
  if (!cloud_ || !normals_ || normals_->size() != cloud_->size())
    throw std::invalid_argument("smooth_components: one normal per grid point");
}

std::uint8_t LazyCurvedScene::join_bits(std::size_t p) {
  std::uint16_t& bits = joins_[p];
  if (bits & 256) return std::uint8_t(bits);
  const OrganizedCloud& cloud = *cloud_;
  const std::vector<Point>& normals = *normals_;
  const int w = cloud.width, h = cloud.height;
  const int x = int(p % std::size_t(w)), y = int(p / std::size_t(w));
  bits = 256;
  if (smooth_usable(cloud, normals, p))
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kDx[k], ny = y + kDy[k];
      if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
      const std::size_t q = std::size_t(ny) * std::size_t(w) + std::size_t(nx);
      // the pair in row order, as smooth_components tests it
      if (smooth_usable(cloud, normals, q) && join_.joins(cloud, normals, std::min(p, q), std::max(p, q)))
        bits |= std::uint16_t(1u << k);
    }
  return std::uint8_t(bits);
}

void LazyCurvedScene::find_component(std::size_t from) {
  const std::ptrdiff_t w = cloud_->width;
  const std::ptrdiff_t offset[8] = {-w - 1, -w, -w + 1, -1, 1, w - 1, w, w + 1};
  // Its points, by a search from `from` (marked 1)...
  std::vector<int> members{int(from)};
  searched_[from] = 1;
  for (std::size_t head = 0; head < members.size(); ++head) {
    const std::size_t p = std::size_t(members[head]);
    for (unsigned m = join_bits(p); m; m &= m - 1) {
      const std::size_t q = std::size_t(std::ptrdiff_t(p) + offset[__builtin_ctz(m)]);
      if (searched_[q] != -2) continue;
      searched_[q] = 1;
      members.push_back(int(q));
    }
  }
  // ... then in smooth_components' order: breadth first from its first
  // point in row order, neighbours in their order (marked 0, found).
  const int seed = *std::min_element(members.begin(), members.end());
  const std::size_t size = members.size();
  members.clear();
  members.push_back(seed);
  searched_[std::size_t(seed)] = 0;
  for (std::size_t head = 0; head < members.size(); ++head) {
    const std::size_t p = std::size_t(members[head]);
    for (unsigned m = join_bits(p); m; m &= m - 1) {
      const std::size_t q = std::size_t(std::ptrdiff_t(p) + offset[__builtin_ctz(m)]);
      if (searched_[q] != 1) continue;
      searched_[q] = 0;
      members.push_back(int(q));
    }
  }
  if (members.size() != size) throw std::logic_error("LazyCurvedScene: a component searched twice differs");
  if (size < params_.min_component_points) return;
  if (!splitter_) splitter_ = std::make_unique<SupportSplitter>(*cloud_, *normals_, regions_, delta_, params_);
  std::vector<std::vector<int>> parts;
  splitter_->split(std::move(members), parts);
  for (std::size_t k = 0; k < parts.size(); ++k) {
    for (int i : parts[k]) part_of_[std::size_t(i)] = std::int32_t(parts_.size());
    Part part;
    part.size = parts[k].size();
    part.members = std::move(parts[k]);
    part.component_size = size;
    part.component_seed = seed;
    part.place = k;
    parts_.push_back(std::move(part));
  }
}

bool LazyCurvedScene::before(const Part& a, const Part& b) const {
  if (a.size != b.size) return a.size > b.size;
  // unsplit: split_support_planes keeps the components' sorted order
  // (ties: first point in row order)
  if (!(params_.support_min_share > 0)) return a.component_seed < b.component_seed;
  // split smallest component first, ties the last in row order first
  if (a.component_size != b.component_size) return a.component_size < b.component_size;
  if (a.component_seed != b.component_seed) return a.component_seed > b.component_seed;
  return a.place < b.place;
}

int LazyCurvedScene::region_surface(std::size_t i) {
  std::lock_guard<std::mutex> lock(mutex_);
  int& out = region_surface_.at(i);
  if (out != -2) return out;
  const OrganizedCloud& cloud = *cloud_;
  const std::vector<Point>& normals = *normals_;
  if (joins_.empty()) {
    joins_.assign(cloud.size(), 0);
    searched_.assign(cloud.size(), -2);
    part_of_.assign(cloud.size(), -1);
  }
  const std::vector<int>& indices = regions_[i].indices;
  for (int p : indices) {
    const std::size_t q = std::size_t(p);
    if (q >= cloud.size()) throw std::out_of_range("LazyCurvedScene: a region's point lies off the grid");
    if (searched_[q] != -2) continue;
    if (smooth_usable(cloud, normals, q)) find_component(q);
    else searched_[q] = -1;
  }
  // The votes of the kept parts, and of the points in none.
  std::vector<std::size_t> votes(parts_.size(), 0);
  std::size_t outside = 0;
  for (int p : indices) {
    const std::int32_t s = part_of_[std::size_t(p)];
    if (s < 0) ++outside; else ++votes[std::size_t(s)];
  }
  std::vector<std::size_t> voted;
  for (std::size_t s = 0; s < votes.size(); ++s)
    if (votes[s] > 0) voted.push_back(s);
  std::sort(voted.begin(), voted.end(), [&](std::size_t a, std::size_t b) { return before(parts_[a], parts_[b]); });
  // majority_components' choice, in the whole scene's order
  int best = -1;
  std::size_t best_votes = outside;
  for (std::size_t s : voted)
    if (votes[s] > best_votes) best = int(s), best_votes = votes[s];
  if (best < 0) return out = -1;
  Part& part = parts_[std::size_t(best)];
  if (part.surface < 0) {
    auto surface = std::make_unique<Surface>();
    surface->sample = component_sample(cloud, normals, part.members, params_);
    part.members = std::vector<int>();
    part.surface = int(surfaces_.size());
    surfaces_.push_back(std::move(surface));
  }
  return out = part.surface;
}

const SurfaceFit& LazyCurvedScene::fit(std::size_t s) {
  Surface* surface;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    surface = surfaces_.at(s).get();
  }
  std::call_once(surface->once, [&] {
    surface->fit = fit_surface(surface->sample.points, surface->sample.normals, params_.fit);
    surface->sample = ComponentSample();
  });
  return surface->fit;
}

std::size_t LazyCurvedScene::surface_count() {
  std::lock_guard<std::mutex> lock(mutex_);
  return surfaces_.size();
}

}  // namespace plocrl
