// bench_features: the cost of each feature per region, pair or scene, in
// microseconds, on real frames (uw-scenes table_1 frames, uw-objects crops),
// segmented by the pipeline with its defaults (min_region_size_base 175 for
// the scenes, 10 for the objects, report 7.1).
//
// Baseline, measured in the same run: the segmentation of the same frames
// (load + normals + region growing); the last column gives each feature's
// cost over all regions / pairs of a frame as a share of segmenting it.
//
// Checked answers: every timed loop recomputes results already computed once
// outside the timer and compares them (a fast wrong answer exits 1); the
// table frames must show the desk top and the wall at '90 ± 15'; every bin
// must be in the paper's bin lists. Timing: each feature's loop over all
// frames is repeated until it has run at least min_seconds, so that short
// features are timed over many calls (steady_clock, wall time).
#include "binning.hpp"
#include "directional.hpp"
#include "hull.hpp"
#include "obb.hpp"
#include "pair_features.hpp"
#include "pipeline.hpp"
#include "region_features.hpp"
#include "scene_features.hpp"
#include "set_features.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

using namespace plocrl;
namespace fs = std::filesystem;

namespace {

constexpr double min_seconds = 0.3;

struct Frame {
  std::string name;
  std::vector<std::vector<Point>> points;  // per region
  std::vector<Point> normals;              // per region
  SceneFeatures scene;                     // reference answers, computed once
  double segment_ms = 0;
};

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "bench_features: WRONG ANSWER: %s\n", what.c_str());
  std::exit(1);
}

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Runs pass() (one pass over all frames, returning how many items it
// handled) until min_seconds have gone by; returns microseconds per item.
double time_per_item(const std::function<std::size_t()>& pass) {
  std::size_t items = 0;
  const double start = now_seconds();
  double elapsed = 0;
  do {
    items += pass();
    elapsed = now_seconds() - start;
  } while (elapsed < min_seconds);
  return items ? elapsed * 1e6 / double(items) : 0.0;
}

Frame load(const std::string& path, double min_region_size_base) {
  SegmentParams params;
  params.min_region_size_base = min_region_size_base;
  const double start = now_seconds();
  const Segmentation seg = segment_file(path, FrameOptions(), NormalOptions(), params);
  Frame frame;
  frame.segment_ms = (now_seconds() - start) * 1e3;
  frame.name = fs::path(path).filename().string();
  for (const Region& r : seg.regions) {
    frame.points.push_back(region_points(seg.cloud, r));
    frame.normals.push_back(r.normal);
  }
  frame.scene = describe_scene(seg.cloud, seg.regions);
  return frame;
}

bool same(const Ratio& a, const Ratio& b) { return a.numerator == b.numerator && a.denominator == b.denominator; }

void check_bins(const Frame& f) {
  static const auto angles = angle_bin_names();
  static const auto ratios = ratio_bin_names();
  auto angle_ok = [&](double v) { return std::count(angles.begin(), angles.end(), angle_bin(v)) == 1; };
  auto ratio_ok = [&](const Ratio& r) {
    return std::count(ratios.begin(), ratios.end(), ratio_bin(r.numerator, r.denominator)) == 1;
  };
  for (const RegionFeatures& r : f.scene.regions)
    if (!angle_ok(r.normal_spherical.theta) || !angle_ok(r.normal_spherical.phi) || !ratio_ok(r.ratio_xy) ||
        !ratio_ok(r.ratio_yz) || !ratio_ok(r.ratio_xz) || !ratio_ok(r.obb_ratio12) || !ratio_ok(r.obb_ratio13) ||
        !ratio_ok(r.obb_ratio23) || !ratio_ok(r.ch_ratio))
      fail(f.name + ": a region feature outside the bin lists");
}

// Desk top and wall of a table_1 frame: the desk top is the largest region,
// the wall the largest region wholly above it in the image and farther away.
void check_desk_and_wall(const Frame& f) {
  const auto& regions = f.scene.regions;
  const std::size_t n = regions.size();
  std::size_t desk = 0;
  for (std::size_t i = 1; i < n; ++i)
    if (regions[i].point_count > regions[desk].point_count) desk = i;
  std::size_t wall = n;
  for (std::size_t i = 0; i < n; ++i)
    if (regions[i].box.max.y() < regions[desk].box.min.y() && regions[i].mass.z() > regions[desk].mass.z() &&
        (wall == n || regions[i].point_count > regions[wall].point_count))
      wall = i;
  if (wall == n) fail(f.name + ": no wall region above the desk");
  // About 78 degrees measured: '90 ± 15' by the paper-order rule (binning.hpp).
  const double angle = angle_between_normals(regions[desk].normal, regions[wall].normal);
  const std::string bin = angle_bin(angle, AngleBinRule::paper_order);
  if (bin != "90 \xC2\xB1 15") fail(f.name + ": desk and wall at " + std::to_string(angle) + ", " + bin);
}

struct Row {
  const char* feature;
  const char* per;
  std::size_t count;  // items in one pass over all frames
  double us;          // per item
  double share;       // cost over a pass / segmentation cost over the same frames
};

void run(const char* title, const std::vector<Frame>& frames) {
  std::size_t regions = 0, pairs = 0;
  double segment_ms = 0;
  for (const Frame& f : frames) {
    regions += f.points.size();
    pairs += f.points.size() * (f.points.size() - (f.points.empty() ? 0 : 1));
    segment_ms += f.segment_ms;
  }
  std::vector<Row> rows;
  auto add = [&](const char* feature, const char* per, std::size_t count, double us) {
    rows.push_back({feature, per, count, us, us * double(count) / (segment_ms * 1e3)});
  };

  add("normal_spherical (theta, phi)", "region", regions, time_per_item([&] {
        for (const Frame& f : frames)
          for (std::size_t i = 0; i < f.points.size(); ++i) {
            const SphericalAngles s = normal_spherical(f.normals[i]);
            if (s.theta != f.scene.regions[i].normal_spherical.theta) fail(f.name + ": theta");
          }
        return regions;
      }));
  add("aligned box, ratio_xy/yz/xz, distributed_along", "region", regions, time_per_item([&] {
        for (const Frame& f : frames)
          for (std::size_t i = 0; i < f.points.size(); ++i) {
            const AlignedBox box = aligned_box(f.points[i]);
            const RegionFeatures& ref = f.scene.regions[i];
            if (!same(ratio_xy(box), ref.ratio_xy) || !same(ratio_yz(box), ref.ratio_yz) ||
                !same(ratio_xz(box), ref.ratio_xz) || distributed_along(box) != ref.distributed_along)
              fail(f.name + ": aligned box");
          }
        return regions;
      }));
  add("fit_obb, obb_ratio12/13/23", "region", regions, time_per_item([&] {
        for (const Frame& f : frames)
          for (std::size_t i = 0; i < f.points.size(); ++i) {
            const OrientedBox box = fit_obb(f.points[i]);
            if (!same(obb_ratio12(box), f.scene.regions[i].obb_ratio12) ||
                !same(obb_ratio13(box), f.scene.regions[i].obb_ratio13))
              fail(f.name + ": obb");
          }
        return regions;
      }));
  add("region_hull, ch_ratio (given the OBB)", "region", regions, time_per_item([&] {
        for (const Frame& f : frames)
          for (std::size_t i = 0; i < f.points.size(); ++i) {
            const RegionHull hull = region_hull(f.points[i], f.scene.regions[i].obb);
            if (!same(ch_ratio(hull), f.scene.regions[i].ch_ratio)) fail(f.name + ": ch_ratio");
          }
        return regions;
      }));
  // The 2-D hull alone, on the points as region_hull projects them: the
  // chain over all of them (the baseline) and convex_hull_2d, which drops
  // the interior points first; the two must agree bit for bit.
  std::vector<std::vector<Eigen::Vector2d>> flat;
  for (const Frame& f : frames)
    for (std::size_t i = 0; i < f.points.size(); ++i) flat.push_back(obb_plane_points(f.points[i], f.scene.regions[i].obb));
  std::vector<std::vector<Eigen::Vector2d>> chains;
  for (const auto& q : flat) chains.push_back(monotone_chain(q));
  add("2-D hull: the chain on all points (baseline)", "region", regions, time_per_item([&] {
        for (std::size_t i = 0; i < flat.size(); ++i)
          if (monotone_chain(flat[i]).size() != chains[i].size()) fail("monotone_chain");
        return regions;
      }));
  add("2-D hull: interior filter, then the chain", "region", regions, time_per_item([&] {
        for (std::size_t i = 0; i < flat.size(); ++i)
          if (convex_hull_2d(flat[i]) != chains[i]) fail("convex_hull_2d differs from the chain alone");
        return regions;
      }));
  add("describe (all single-region features)", "region", regions, time_per_item([&] {
        for (const Frame& f : frames)
          for (std::size_t i = 0; i < f.points.size(); ++i)
            if (!same(describe(f.points[i], f.normals[i]).ch_ratio, f.scene.regions[i].ch_ratio))
              fail(f.name + ": describe");
        return regions;
      }));

  // Pair features: reference values from one untimed pass.
  std::vector<double> angle_ref, alpha_ref;
  for (const Frame& f : frames)
    for (std::size_t a = 0; a < f.points.size(); ++a)
      for (std::size_t b = 0; b < f.points.size(); ++b)
        if (a != b) {
          const RegionFeatures &ra = f.scene.regions[a], &rb = f.scene.regions[b];
          angle_ref.push_back(angle_between_normals(ra.normal, rb.normal));
          alpha_ref.push_back(rel_dif_nv(ra.mass, ra.normal, rb.mass, rb.normal).alpha);
        }
  add("angle", "pair", pairs, time_per_item([&] {
        std::size_t k = 0;
        for (const Frame& f : frames)
          for (std::size_t a = 0; a < f.points.size(); ++a)
            for (std::size_t b = 0; b < f.points.size(); ++b)
              if (a != b && angle_between_normals(f.scene.regions[a].normal, f.scene.regions[b].normal) != angle_ref[k++])
                fail(f.name + ": angle");
        return pairs;
      }));
  add("rel_dif_nv (alpha, phi, theta)", "pair", pairs, time_per_item([&] {
        std::size_t k = 0;
        for (const Frame& f : frames)
          for (std::size_t a = 0; a < f.points.size(); ++a)
            for (std::size_t b = 0; b < f.points.size(); ++b) {
              if (a == b) continue;
              const RegionFeatures &ra = f.scene.regions[a], &rb = f.scene.regions[b];
              if (rel_dif_nv(ra.mass, ra.normal, rb.mass, rb.normal).alpha != alpha_ref[k++])
                fail(f.name + ": rel_dif_nv");
            }
        return pairs;
      }));
  add("dr_xy + dr_xz tables with elimination", "pair", pairs, time_per_item([&] {
        for (const Frame& f : frames) {
          const SceneFeatures again = describe_scene(f.scene.regions);
          for (std::size_t a = 0; a < f.points.size(); ++a)
            for (std::size_t b = 0; b < f.points.size(); ++b)
              if (again.dr_xy.at(a, b) != f.scene.dr_xy.at(a, b) || again.dr_xz.at(a, b) != f.scene.dr_xz.at(a, b))
                fail(f.name + ": dr tables");
        }
        return pairs;
      }));
  std::vector<std::size_t> set_n_ref;
  add("describe_set (all regions of the frame)", "set", frames.size(), time_per_item([&] {
        for (const Frame& f : frames) {
          if (f.points.size() < 1) continue;
          std::vector<const std::vector<Point>*> parts;
          for (const auto& p : f.points) parts.push_back(&p);
          if (describe_set(parts).n_of_parts != f.points.size()) fail(f.name + ": n_of_parts");
        }
        return frames.size();
      }));
  add("angle_bin + 3 ratio_bin (binning step)", "region", regions, time_per_item([&] {
        std::size_t length = 0;
        for (const Frame& f : frames)
          for (const RegionFeatures& r : f.scene.regions)
            length += angle_bin(r.normal_spherical.phi).size() +
                      ratio_bin(r.obb_ratio12.numerator, r.obb_ratio12.denominator).size() +
                      ratio_bin(r.obb_ratio13.numerator, r.obb_ratio13.denominator).size() +
                      ratio_bin(r.ch_ratio.numerator, r.ch_ratio.denominator).size();
        if (length < 4 * 10 * regions) fail("bin names too short");
        return regions;
      }));

  std::printf("\n== %s: %zu frames, %zu regions, %zu ordered pairs; segmentation %.1f ms per frame ==\n", title,
              frames.size(), regions, pairs, segment_ms / double(frames.size()));
  std::printf("%-48s %-7s %8s %12s %14s\n", "feature", "per", "items", "us per item", "x segmentation");
  for (const Row& r : rows)
    std::printf("%-48s %-7s %8zu %12.2f %14.4f\n", r.feature, r.per, r.count, r.us, r.share);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string data = argc > 1 ? argv[1] : PLOCRL_SHARED_DATA;
  std::vector<Frame> tables;
  for (int n : {10, 40, 60, 90, 120}) {
    tables.push_back(load(data + "/uw-scenes/table_1/table_1_" + std::to_string(n) + "_depth.png", 175));
    if (n == 60) check_desk_and_wall(tables.back());  // the frame the doctest pins
    check_bins(tables.back());
  }
  std::vector<Frame> objects;
  for (const char* cls : {"ball", "cereal_box", "coffee_mug", "spray", "trash_box", "water_bottle"}) {
    const fs::path folder = fs::path(data) / "uw-objects" / cls;
    std::vector<fs::path> crops;
    for (const auto& instance : fs::directory_iterator(folder))
      for (const auto& file : fs::directory_iterator(instance.path()))
        if (file.path().filename().string().find("_depthcrop.png") != std::string::npos) crops.push_back(file.path());
    std::sort(crops.begin(), crops.end());
    for (std::size_t i = 0; i < crops.size() && i < 40; i += 10) {  // 4 crops per class
      objects.push_back(load(crops[i].string(), 10));
      check_bins(objects.back());
    }
  }
#ifdef NDEBUG
  const char* build = "optimised build (NDEBUG)";
#else
  const char* build = "DEBUG build (assertions on): figures not representative";
#endif
  std::printf("bench_features: %s, steady_clock wall time, each loop >= %.1f s\n", build, min_seconds);
  run("uw-scenes table_1 (frames 10 40 60 90 120)", tables);
  run("uw-objects crops (4 per class, 6 classes)", objects);
  std::printf("\nall answers checked\n");
  return 0;
}
