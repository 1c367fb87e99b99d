#pragma once
// One segmented scene in memory, with its features computed lazily: a
// region's single-region features on the first query about it, a pair's
// angle and rel_dif_nv on the first query about that pair, the directional
// tables (which need every region's bounding cube, for the redundancy
// elimination) on the first dr_xy / dr_xz query, a region set's features on
// the first query about that set. Each is computed once and kept; every
// accessor is safe to call from several threads at once.

#include "feature_table.hpp"
#include "directional.hpp"
#include "scene_features.hpp"
#include "set_features.hpp"

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace plocrl::foreign {

// A region as segmentation leaves it: its points (camera frame, metres, in
// growth order), mass and normal.
struct RegionData {
  std::vector<Point> points;
  Point mass = Point::Zero();
  Point normal = Point::Zero();
};

struct CurvedSummary;   // curved_summary.hpp
struct SegmentedFrame;  // segmented_frame.hpp

// How many features were computed, over all scenes (tests use it to check
// that computation is lazy).
struct FeatureCounters {
  std::atomic<long> regions{0};      // single-region feature sets (describe)
  std::atomic<long> pairs{0};        // unordered pairs (angle + rel_dif_nv both ways)
  std::atomic<long> directional{0};  // scenes whose dr tables were built
  std::atomic<long> sets{0};         // region sets
};

// A bin as a small number: its index in bin_names(), which lists the angle
// bins, the ratio bins, the axes and the directions, in that order. The
// Prolog layer maps it to an atom made once, so that a cached query
// compares integers and formats no text.
using BinCode = std::uint16_t;
const std::vector<std::string>& bin_names();
// Throws std::invalid_argument for a name that is not in bin_names().
BinCode bin_code(const std::string& name);

// The pair features of (a, b), in that order, raw and binned.
struct PairValues {
  double angle = 0;  // commutative
  double alpha = 0;  // commutative: always computed from (min, max)
  double phi = 0;    // Darboux frame at a
  double theta = 0;  // Darboux frame at a
  BinCode angle_bin = 0, alpha_bin = 0, phi_bin = 0, theta_bin = 0;
};

// The paper's binned single-region features, in the table's order.
enum class RegionBin { PLOCRL_REGION_BINNED(PLOCRL_FEATURE_NAME) };
constexpr std::size_t region_bin_count = 0 PLOCRL_REGION_BINNED(PLOCRL_FEATURE_COUNT);

class SceneData {
 public:
  // stored_curved: the scene's curved summary as its disk cache file held
  // it, or null. frame: what its segmentation made besides the regions,
  // kept for a scene that lives only in memory, or null.
  SceneData(std::vector<RegionData> regions, FeatureCounters& counters,
            std::shared_ptr<const CurvedSummary> stored_curved = nullptr,
            std::shared_ptr<const SegmentedFrame> frame = nullptr);
  ~SceneData();
  SceneData(const SceneData&) = delete;
  SceneData& operator=(const SceneData&) = delete;

  std::size_t region_count() const { return regions_.size(); }
  const RegionData& region_data(std::size_t i) const { return regions_.at(i); }
  const std::vector<RegionData>& regions() const { return regions_; }
  // The curved summary read with the regions from disk, or null; it never
  // changes (library(plocrl/curved) keeps what it computes itself).
  const std::shared_ptr<const CurvedSummary>& stored_curved() const { return stored_curved_; }
  // The segmentation's cloud, normals and region indices, or null; they
  // never change and go with this SceneData.
  const std::shared_ptr<const SegmentedFrame>& frame() const { return frame_; }

  // 0-based indices; throw std::out_of_range past region_count().
  const RegionFeatures& region(std::size_t i);
  // The bins of region(i), computed with it once, so that a cached query
  // costs no formatting.
  BinCode region_bin(std::size_t i, RegionBin bin);
  PairValues pair(std::size_t a, std::size_t b);  // a != b
  const DirectionalTable& dr_xy();
  const DirectionalTable& dr_xz();
  // Indices as given (a region listed twice counts twice); non-empty.
  const SetFeatures& set(const std::vector<std::size_t>& indices) { return set_entry(indices).features; }
  // The bins of rs_obb_ratio12, 13, 23, made with set(indices) once.
  const std::array<BinCode, 3>& set_bins(const std::vector<std::size_t>& indices) {
    return set_entry(indices).bins;
  }

 private:
  struct PairEntry {
    double angle, alpha;
    double phi_ab, theta_ab, phi_ba, theta_ba;  // a < b
    BinCode angle_bin, alpha_bin, phi_ab_bin, theta_ab_bin, phi_ba_bin, theta_ba_bin;
  };
  struct SetEntry {
    SetFeatures features;
    std::array<BinCode, 3> bins;
  };
  void build_directional();
  const SetEntry& set_entry(const std::vector<std::size_t>& indices);
  const PairEntry& pair_entry(std::size_t lo, std::size_t hi);

  std::vector<RegionData> regions_;
  FeatureCounters& counters_;
  std::shared_ptr<const CurvedSummary> stored_curved_;
  std::shared_ptr<const SegmentedFrame> frame_;

  std::unique_ptr<std::once_flag[]> region_once_;
  std::vector<RegionFeatures> region_features_;
  std::vector<std::array<BinCode, region_bin_count>> region_bins_;

  // One slot per unordered pair (lo < hi), made on the first pair query: a
  // cached pair is one atomic load, no lock (the ILP engine asks for every
  // pair of a region set on every example). Entries are written under
  // pair_mutex_, published with release and never change after.
  std::once_flag pair_table_once_;
  std::unique_ptr<std::atomic<const PairEntry*>[]> pair_table_;
  std::mutex pair_mutex_;

  std::once_flag directional_once_;
  DirectionalTable dr_xy_, dr_xz_;

  std::mutex set_mutex_;
  std::map<std::vector<std::size_t>, std::unique_ptr<SetEntry>> sets_;
};

}  // namespace plocrl::foreign
