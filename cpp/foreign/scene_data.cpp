#include "scene_data.hpp"

#include "binning.hpp"
#include "pair_features.hpp"

#include "directional.hpp"
#include "region_features.hpp"

#include <stdexcept>
#include <unordered_map>

namespace plocrl::foreign {

const std::vector<std::string>& bin_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out = angle_bin_names();
    for (const std::string& r : ratio_bin_names()) out.push_back(r);
    for (Axis a : {Axis::X, Axis::Y, Axis::Z}) out.push_back(axis_name(a));
    for (Direction d : {Direction::north, Direction::east, Direction::south, Direction::west, Direction::covers,
                        Direction::is_covered, Direction::connected})
      out.push_back(direction_name(d));
    return out;
  }();
  return names;
}

BinCode bin_code(const std::string& name) {
  static const std::unordered_map<std::string, BinCode> codes = [] {
    std::unordered_map<std::string, BinCode> out;
    const auto& names = bin_names();
    for (std::size_t i = 0; i < names.size(); ++i) out.emplace(names[i], BinCode(i));
    return out;
  }();
  auto it = codes.find(name);
  if (it == codes.end()) throw std::invalid_argument("not a bin name: " + name);
  return it->second;
}

SceneData::SceneData(std::vector<RegionData> regions, FeatureCounters& counters,
                     std::shared_ptr<const CurvedSummary> stored_curved,
                     std::shared_ptr<const SegmentedFrame> frame)
    : regions_(std::move(regions)),
      counters_(counters),
      stored_curved_(std::move(stored_curved)),
      frame_(std::move(frame)),
      region_once_(new std::once_flag[regions_.size()]),
      region_features_(regions_.size()),
      region_bins_(regions_.size()) {}

SceneData::~SceneData() {
  if (!pair_table_) return;
  const std::size_t n = regions_.size(), slots = n * (n - 1) / 2;
  for (std::size_t k = 0; k < slots; ++k) delete pair_table_[k].load(std::memory_order_relaxed);
}

namespace {
BinCode ratio_code(const Ratio& r) { return bin_code(ratio_bin(r.numerator, r.denominator)); }
BinCode angle_code(double degrees) { return bin_code(angle_bin(degrees)); }
}  // namespace

const RegionFeatures& SceneData::region(std::size_t i) {
  if (i >= regions_.size()) throw std::out_of_range("region index");
  // call_once: a throwing describe() leaves the flag unset, so the next
  // query raises the same error instead of reading a half-built entry.
  std::call_once(region_once_[i], [&] {
    RegionFeatures f = describe(regions_[i].points, regions_[i].normal);
    region_bins_[i] = {angle_code(f.normal_spherical.theta), angle_code(f.normal_spherical.phi),
                       ratio_code(f.ch_ratio),          ratio_code(f.ratio_xy),
                       ratio_code(f.ratio_yz),          ratio_code(f.ratio_xz),
                       bin_code(axis_name(f.distributed_along)), ratio_code(f.obb_ratio12),
                       ratio_code(f.obb_ratio13),       ratio_code(f.obb_ratio23)};
    region_features_[i] = std::move(f);
    ++counters_.regions;
  });
  return region_features_[i];
}

BinCode SceneData::region_bin(std::size_t i, RegionBin b) {
  region(i);
  return region_bins_[i][std::size_t(b)];
}

const SceneData::PairEntry& SceneData::pair_entry(std::size_t lo, std::size_t hi) {
  const std::size_t n = regions_.size();
  std::call_once(pair_table_once_, [&] {
    const std::size_t slots = n * (n - 1) / 2;
    pair_table_.reset(new std::atomic<const PairEntry*>[slots]);
    for (std::size_t k = 0; k < slots; ++k) pair_table_[k].store(nullptr, std::memory_order_relaxed);
  });
  // Row lo of the upper triangle starts after the rows 0..lo-1.
  std::atomic<const PairEntry*>& slot = pair_table_[lo * (2 * n - lo - 1) / 2 + (hi - lo - 1)];
  if (const PairEntry* e = slot.load(std::memory_order_acquire)) return *e;
  std::lock_guard<std::mutex> lock(pair_mutex_);
  if (const PairEntry* e = slot.load(std::memory_order_relaxed)) return *e;  // another thread made it
  // Mass and normal as segmentation gave them: a pair query needs no
  // single-region features.
  const RegionData& p = regions_[lo];
  const RegionData& q = regions_[hi];
  const PairFrameFeature forward = rel_dif_nv(p.mass, p.normal, q.mass, q.normal);
  const PairFrameFeature backward = rel_dif_nv(q.mass, q.normal, p.mass, p.normal);
  const double angle = angle_between_normals(p.normal, q.normal);
  auto e = std::make_unique<PairEntry>(PairEntry{
      angle, forward.alpha, forward.phi, forward.theta, backward.phi, backward.theta, angle_code(angle),
      angle_code(forward.alpha), angle_code(forward.phi), angle_code(forward.theta), angle_code(backward.phi),
      angle_code(backward.theta)});
  slot.store(e.get(), std::memory_order_release);
  ++counters_.pairs;
  return *e.release();
}

PairValues SceneData::pair(std::size_t a, std::size_t b) {
  if (a >= regions_.size() || b >= regions_.size()) throw std::out_of_range("region index");
  if (a == b) throw std::invalid_argument("a pair feature needs two different regions");
  const bool forward = a < b;
  const PairEntry& entry = forward ? pair_entry(a, b) : pair_entry(b, a);
  PairValues v;
  v.angle = entry.angle;
  v.alpha = entry.alpha;
  v.phi = forward ? entry.phi_ab : entry.phi_ba;
  v.theta = forward ? entry.theta_ab : entry.theta_ba;
  v.angle_bin = entry.angle_bin;
  v.alpha_bin = entry.alpha_bin;
  v.phi_bin = forward ? entry.phi_ab_bin : entry.phi_ba_bin;
  v.theta_bin = forward ? entry.theta_ab_bin : entry.theta_ba_bin;
  return v;
}

void SceneData::build_directional() {
  std::call_once(directional_once_, [&] {
    std::vector<ViewRectangle> front, top;
    front.reserve(regions_.size());
    top.reserve(regions_.size());
    for (const RegionData& r : regions_) {
      // The bounding cube only: cheaper than the full region features.
      const AlignedBox box = aligned_box(r.points);
      front.push_back(front_view(box));
      top.push_back(top_view(box));
    }
    dr_xy_ = DirectionalTable(front);
    dr_xz_ = DirectionalTable(top);
    ++counters_.directional;
  });
}

const DirectionalTable& SceneData::dr_xy() {
  build_directional();
  return dr_xy_;
}

const DirectionalTable& SceneData::dr_xz() {
  build_directional();
  return dr_xz_;
}

const SceneData::SetEntry& SceneData::set_entry(const std::vector<std::size_t>& indices) {
  if (indices.empty()) throw std::invalid_argument("a region set needs at least one region");
  for (std::size_t i : indices)
    if (i >= regions_.size()) throw std::out_of_range("region index");
  std::lock_guard<std::mutex> lock(set_mutex_);
  auto it = sets_.find(indices);
  if (it != sets_.end()) return *it->second;
  std::vector<const std::vector<Point>*> parts;
  parts.reserve(indices.size());
  for (std::size_t i : indices) parts.push_back(&regions_[i].points);
  SetFeatures f = describe_set(parts);
  const std::array<BinCode, 3> bins{ratio_code(f.rs_obb_ratio12), ratio_code(f.rs_obb_ratio13),
                                    ratio_code(f.rs_obb_ratio23)};
  auto entry = std::make_unique<SetEntry>(SetEntry{std::move(f), bins});
  ++counters_.sets;
  return *sets_.emplace(indices, std::move(entry)).first->second;
}

}  // namespace plocrl::foreign
