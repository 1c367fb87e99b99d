// Curved summary benchmark: where the time of one scene's curved summary
// (pl_curved.cpp's compute: frame load, normals, smooth components, their
// split at support planes, fits,
// region assignment) goes, stage by stage, on real uw-objects crops, each
// stage timed alone in this thread's CPU time (the machine is shared).
// The fits are split into the first plane, sphere and cylinder fits and
// the trimmed refits (fit_surface's total minus the three first fits).
// Each stage's output is checked against curved_scene() on the same input,
// so a stage that skips work never counts. The fits are also made with
// refits every round (CurvedParams::stop_at_fixed_point false, the
// baseline) and compared field by field, bit for bit, with the default's,
// which stops when a round keeps the last fit's points. Never fails on time.
//
// Usage: bench_curved [EVERY]   every EVERY-th crop of uw-objects in name
// order (default 20: 103 of the 2051 crops); `./plocrl bench curved`.
// The current figures are in bench/RESULTS.md.
#include "curved_fit.hpp"
#include "curved_surfaces.hpp"
#include "frame.hpp"
#include "normals.hpp"
#include "pipeline.hpp"
#include "segment.hpp"

#include "scene_spec.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

using namespace plocrl;
namespace fs = std::filesystem;

namespace {

const std::string kData = PLOCRL_SHARED_DATA;

double thread_cpu_ms() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) / 1e6;
}

// Runs f and adds its CPU time to total.
template <class F>
auto timed(double& total, F&& f) {
  const double c0 = thread_cpu_ms();
  auto result = f();
  total += thread_cpu_ms() - c0;
  return result;
}

template <class T>
bool same_bits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

bool same_fit(const SurfaceFit& f, const SurfaceFit& g) {
  bool same = f.kind == g.kind && same_bits(f.plane.centroid, g.plane.centroid) &&
              same_bits(f.plane.normal, g.plane.normal) && same_bits(f.plane.rms, g.plane.rms) &&
              same_bits(f.noise, g.noise) && same_bits(f.cylinder_inliers, g.cylinder_inliers) &&
              same_bits(f.sphere_inliers, g.sphere_inliers) && f.sphere.has_value() == g.sphere.has_value() &&
              f.cylinder.has_value() == g.cylinder.has_value();
  if (same && f.sphere)
    same = same_bits(f.sphere->centre, g.sphere->centre) && same_bits(f.sphere->radius, g.sphere->radius) &&
           same_bits(f.sphere->rms, g.sphere->rms) && same_bits(f.sphere->coverage_deg, g.sphere->coverage_deg) &&
           same_bits(f.sphere->normal_deviation_deg, g.sphere->normal_deviation_deg);
  if (same && f.cylinder)
    same = same_bits(f.cylinder->axis, g.cylinder->axis) && same_bits(f.cylinder->point, g.cylinder->point) &&
           same_bits(f.cylinder->radius, g.cylinder->radius) && same_bits(f.cylinder->rms, g.cylinder->rms) &&
           same_bits(f.cylinder->coverage_deg, g.cylinder->coverage_deg) &&
           same_bits(f.cylinder->length, g.cylinder->length) &&
           same_bits(f.cylinder->normal_flatness, g.cylinder->normal_flatness) &&
           same_bits(f.cylinder->normal_deviation_deg, g.cylinder->normal_deviation_deg);
  return same;
}

}  // namespace

int main(int argc, char** argv) {
  const int every = argc > 1 ? std::max(1, std::atoi(argv[1])) : 20;
  std::vector<std::string> crops;
  const fs::path root = fs::path(kData) / "uw-objects";
  if (!fs::is_directory(root)) {
    std::fprintf(stderr, "bench curved: %s is missing\n", root.c_str());
    return 1;
  }
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    const std::string name = e.path().filename().string();
    if (name.size() > 14 && name.compare(name.size() - 14, 14, "_depthcrop.png") == 0) crops.push_back(e.path().string());
  }
  std::sort(crops.begin(), crops.end());
  double load = 0, normals_ms = 0, segment = 0, delta_ms = 0, components = 0, sort_ms = 0, split_ms = 0, plane = 0, sphere = 0,
         cylinder = 0, surface = 0, assign = 0, whole = 0, every_round = 0;
  std::size_t scenes = 0, fitted = 0, mismatches = 0, baseline_differs = 0;
  for (std::size_t k = 0; k < crops.size(); k += std::size_t(every)) {
    foreign::SceneSpec spec;
    spec.id = "bench";
    spec.file = crops[k];
    spec.options.min_region_base = 10;  // the experiments' scene option
    const foreign::CoreOptions options = foreign::core_options(spec);
    // The regions are the segmentation's (cached in a learning run, so
    // not part of the summary's cost; timed for scale).
    const std::vector<Region> regions = timed(segment, [&] {
      return segment_file(spec.file, options.frame, options.normals, options.params).regions;
    });
    const OrganizedCloud cloud = timed(load, [&] { return load_frame(spec.file, options.frame); });
    const std::vector<Point> normals = timed(normals_ms, [&] { return estimate_normals(cloud, options.normals); });
    const double delta = timed(delta_ms, [&] { return effective_distance_threshold(cloud, options.params); });
    const CurvedSceneParams cp;
    std::vector<std::vector<int>> comps =
        timed(components, [&] { return smooth_components(cloud, normals, delta, cp.max_step_deg); });
    timed(sort_ms, [&] {
      std::stable_sort(comps.begin(), comps.end(), [](const auto& a, const auto& b) { return a.size() > b.size(); });
      return 0;
    });
    comps = timed(split_ms, [&] { return split_support_planes(cloud, normals, regions, delta, comps, cp); });
    std::vector<SurfaceFit> fits;
    for (const auto& members : comps) {
      if (members.size() < cp.min_component_points) break;
      const std::size_t step = (members.size() + cp.max_fit_points - 1) / cp.max_fit_points;
      std::vector<Point> pts, nrm;
      for (std::size_t i = 0; i < members.size(); i += step)
        pts.push_back(cloud.points[std::size_t(members[i])]), nrm.push_back(normals[std::size_t(members[i])]);
      timed(plane, [&] { return fit_plane(pts); });
      timed(sphere, [&] { return fit_sphere(pts); });
      timed(cylinder, [&] { return fit_cylinder(pts, nrm); });
      fits.push_back(timed(surface, [&] { return fit_surface(pts, nrm, cp.fit); }));
      CurvedParams baseline = cp.fit;
      baseline.stop_at_fixed_point = false;
      const SurfaceFit refit_all = timed(every_round, [&] { return fit_surface(pts, nrm, baseline); });
      if (!same_fit(refit_all, fits.back())) ++baseline_differs;
      ++fitted;
    }
    // The assignment: curved_scene's whole cost minus its parts above.
    const CurvedScene scene = timed(whole, [&] { return curved_scene(cloud, normals, regions, delta, cp); });
    bool same = scene.surfaces.size() == fits.size();
    for (std::size_t i = 0; same && i < fits.size(); ++i)
      same = scene.surfaces[i].fit.kind == fits[i].kind && scene.surfaces[i].fit.plane.rms == fits[i].plane.rms;
    if (!same) ++mismatches;
    ++scenes;
  }
  assign = whole - components - sort_ms - split_ms - surface;
  const double refits = surface - plane - sphere - cylinder;
  const double summary = load + normals_ms + delta_ms + whole;
  const double n = double(scenes);
  std::printf("bench curved: %zu uw-objects crops (every %d-th of %zu), %zu fitted components; ms CPU per crop\n",
              scenes, every, crops.size(), fitted);
  std::printf("  %-34s %8.2f  (segmentation, cached in a run: for scale)\n", "segment_file", segment / n);
  const struct { const char* name; double ms; } rows[] = {
      {"frame load (load_frame)", load},
      {"normals (estimate_normals)", normals_ms},
      {"distance threshold", delta_ms},
      {"smooth components", components},
      {"sort components", sort_ms},
      {"support plane split", split_ms},
      {"fit: plane (first fit)", plane},
      {"fit: sphere (first fit)", sphere},
      {"fit: cylinder (first fit)", cylinder},
      {"fit: trimmed refits and rule", refits},
      {"region assignment and copies", assign},
  };
  for (const auto& r : rows) std::printf("  %-34s %8.2f  %5.1f %%\n", r.name, r.ms / n, 100 * r.ms / summary);
  std::printf("  %-34s %8.2f\n", "summary (load + normals + scene)", summary / n);
  std::printf("fit_surface, ms CPU per crop: %.2f stopping at a fixed point, %.2f refitting every round "
              "(baseline), ratio %.2f; fits bit for bit the same: %zu of %zu\n",
              surface / n, every_round / n, surface / every_round, fitted - baseline_differs, fitted);
  if (baseline_differs) return 1;
  if (mismatches) {
    std::printf("bench curved: %zu scenes' stage-by-stage fits differ from curved_scene's\n", mismatches);
    return 1;
  }
  return 0;
}
