// Curved fits on the OSD scenes, object by object: what the rule of
// curved_fit.hpp names the surfaces under each annotated object's regions,
// and why it names a cylinder's surfaces something else. It prints, per
// object of every osd/learn scene of the shared data (learn0..16 boxes, learn33..44 cylinders, min_region_base 20 as
// the osd experiments), the smooth components (curved_surfaces.hpp) its regions lie on, with what the component holds
// (points of this object, of the table, of other objects), the fits and the first test of the rule that fails; then per
// class the count of objects with a region on a cylinder, a sphere, only planes or nothing named (as rs_has_cylinder/1
// and rs_has_sphere/1 see the example). Each for the baseline rule (without the support plane split and the normal
// agreement test) and the default, with the CPU time of both on the same frames.
//
// With --uw: the uw-objects crops instead, every 5th crop of each instance
// folder in natural order (min_region_base 10, as the uw experiments and
// tests/prolog/test_curved.pl), per class the share of crops with a region
// on a cylinder, on a sphere, on either.
//
// Usage: bench_curved_kinds [-v | --uw]   (-v: every component, not only
// the objects); `./plocrl bench curved_kinds [-v | --uw]`. The current
// figures are in bench/RESULTS.md.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "curved_fit.hpp"
#include "curved_surfaces.hpp"
#include "frame.hpp"
#include "normals.hpp"
#include "pipeline.hpp"
#include "point_labels.hpp"
#include "scene_spec.hpp"
#include "segment.hpp"

using namespace plocrl;
namespace fs = std::filesystem;

namespace {

const std::string kData = PLOCRL_SHARED_DATA;

// The first test of fit_surface's rule a component fails for a cylinder.
std::string cylinder_verdict(const SurfaceFit& f, const CurvedParams& p, std::size_t points) {
  if (points < p.min_points) return "few points";
  if (f.kind == SurfaceKind::cylinder) return "cylinder";
  if (f.plane.rms <= f.noise) return "plane rms under noise";
  if (!f.cylinder) return "no cylinder fit";
  const CylinderFit& c = *f.cylinder;
  const double bound = p.max_curved_rms_factor * f.noise;
  std::string why;
  const auto add = [&](const std::string& s) { why += (why.empty() ? "" : ", ") + s; };
  if (c.radius < p.min_radius || c.radius > p.max_radius) add("radius");
  if (c.coverage_deg < p.min_cylinder_coverage_deg) add("coverage");
  if (c.rms > bound) add("cyl rms > bound");
  if (f.plane.rms < p.curved_gain * c.rms) add("gain");
  if (c.normal_flatness > p.max_cylinder_flatness) add("flatness");
  if (c.normal_deviation_deg > p.max_normal_deviation_deg) add("normal deviation");
  if (why.empty()) add("sphere better");
  return why;
}

// The rule without the support plane split (curved_surfaces.hpp) and the
// normal agreement test (curved_fit.hpp): the baseline both are measured
// against in the same run.
CurvedSceneParams baseline_params() {
  CurvedSceneParams p;
  p.support_min_share = 0;
  p.fit.max_normal_deviation_deg = 90;
  return p;
}

const char* const rule_names[2] = {"baseline (no support plane split, no normal agreement test):",
                                   "default (CurvedSceneParams()):"};

double thread_cpu_ms() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) / 1e6;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "-v") != 0 && std::strcmp(argv[1], "--uw") != 0) {
    std::fprintf(stderr, "usage: bench_curved_kinds [-v | --uw]\n");
    return 2;
  }
  const bool verbose = argc > 1 && std::strcmp(argv[1], "-v") == 0;
  if (argc > 1 && std::strcmp(argv[1], "--uw") == 0) {
    // uw-objects: every 5th crop of each instance folder, in natural order
    const fs::path uw = fs::path(kData) / "uw-objects";
    const CurvedSceneParams params[2] = {baseline_params(), CurvedSceneParams()};
    // per rule: class -> crops, with cylinder, with sphere, with either
    std::map<std::string, std::array<int, 4>> counts[2];
    std::vector<fs::path> instances;
    for (const auto& c : fs::directory_iterator(uw))
      if (c.is_directory())
        for (const auto& i : fs::directory_iterator(c.path()))
          if (i.is_directory()) instances.push_back(i.path());
    std::sort(instances.begin(), instances.end());
    for (const fs::path& inst : instances) {
      std::vector<std::pair<std::vector<long>, std::string>> crops;
      for (const auto& e : fs::directory_iterator(inst)) {
        const std::string name = e.path().filename().string();
        if (name.size() <= 14 || name.compare(name.size() - 14, 14, "_depthcrop.png") != 0) continue;
        std::vector<long> key;  // natural order: the numbers in the name
        long v = -1;
        for (char ch : name) {
          if (ch >= '0' && ch <= '9')
            v = (v < 0 ? 0 : v * 10) + (ch - '0');
          else if (v >= 0)
            key.push_back(v), v = -1;
        }
        crops.push_back({key, e.path().string()});
      }
      std::sort(crops.begin(), crops.end());
      const std::string cls = inst.parent_path().filename().string();
      for (std::size_t k = 4; k < crops.size(); k += 5) {
        foreign::SceneSpec spec;
        spec.id = "uw";
        spec.file = crops[k].second;
        spec.options.min_region_base = 10;
        const foreign::CoreOptions options = foreign::core_options(spec);
        const Segmentation seg = segment_file(spec.file, options.frame, options.normals, options.params);
        const std::vector<Point> normals = estimate_normals(seg.cloud, options.normals);
        const double delta = effective_distance_threshold(seg.cloud, options.params);
        for (int rule = 0; rule < 2; ++rule) {
          const CurvedScene scene = curved_scene(seg.cloud, normals, seg.regions, delta, params[rule]);
          bool cyl = false, sph = false;
          for (std::size_t r = 0; r < seg.regions.size(); ++r)
            if (const CurvedSurface* s = scene.of_region(r)) {
              cyl |= s->fit.kind == SurfaceKind::cylinder;
              sph |= s->fit.kind == SurfaceKind::sphere;
            }
          auto& c = counts[rule][cls];
          ++c[0], c[1] += cyl, c[2] += sph, c[3] += cyl || sph;
        }
      }
    }
    std::printf(
        "uw-objects, every 5th crop of each instance (min_region_base 10): crops with a region on a\n"
        "cylinder, on a sphere, on either\n");
    for (int rule = 0; rule < 2; ++rule) {
      std::printf("%s\n", rule_names[rule]);
      for (const auto& [cls, c] : counts[rule])
        std::printf("  %-13s %4d crops  cylinder %4d (%.3f)  sphere %4d (%.3f)  either %4d (%.3f)\n", cls.c_str(), c[0],
                    c[1], double(c[1]) / c[0], c[2], double(c[2]) / c[0], c[3], double(c[3]) / c[0]);
    }
    return 0;
  }
  const fs::path root = fs::path(kData) / "osd" / "learn";
  if (!fs::is_directory(root)) {
    std::fprintf(stderr, "bench curved_kinds: %s is missing\n", root.c_str());
    return 1;
  }
  std::vector<int> numbers;
  for (int k = 0; k <= 16; ++k) numbers.push_back(k);
  for (int k = 33; k <= 44; ++k) numbers.push_back(k);
  double component_ms[2] = {0, 0}, scene_ms[2] = {0, 0};
  std::size_t component_mismatches = 0;
  for (int rule = 0; rule < 2; ++rule) {
    const CurvedSceneParams cp = rule == 0 ? baseline_params() : CurvedSceneParams();
    const bool show = verbose && rule == 1;
    // class -> named kind -> objects; class -> cylinder verdict of the object's
    // largest own component -> objects
    std::map<std::string, std::map<std::string, int>> named, verdicts;
    for (int number : numbers) {
      const std::string cls = number <= 16 ? "box" : "cylinder";
      foreign::SceneSpec spec;
      spec.id = "learn" + std::to_string(number);
      spec.file = (root / (spec.id + ".pcd")).string();
      if (!fs::exists(spec.file)) continue;
      spec.options.min_region_base = 20;  // the osd experiments' scene option
      const foreign::CoreOptions options = foreign::core_options(spec);
      const Segmentation seg = segment_file(spec.file, options.frame, options.normals, options.params);
      const OrganizedCloud& cloud = seg.cloud;
      const std::vector<Point> normals = estimate_normals(cloud, options.normals);
      const double delta = effective_distance_threshold(cloud, options.params);
      const double s0 = thread_cpu_ms();
      const CurvedScene scene = curved_scene(cloud, normals, seg.regions, delta, cp);
      scene_ms[rule] += thread_cpu_ms() - s0;
      {
        // What the components and the region assignment cost (no fits),
        // this thread's CPU time.
        const double c0 = thread_cpu_ms();
        const CurvedScene bare = curved_components(cloud, normals, seg.regions, delta, cp);
        component_ms[rule] += thread_cpu_ms() - c0;
        if (bare.surfaces.size() != scene.surfaces.size()) ++component_mismatches;
      }
      const LabelGrid labels = read_point_labels(spec.file);
      const std::vector<int> owner = region_majority_objects(seg.regions, cloud.width, labels);
      const auto object_of = [&](int i) {
        return labels.labels[std::size_t(i)] == 0 ? -1 : int(labels.labels[std::size_t(i)] / 10);
      };
      std::set<int> objects;
      for (int o : owner)
        if (o > 0) objects.insert(o);
      for (int obj : objects) {
        std::size_t own_points = 0;
        for (std::size_t i = 0; i < cloud.size(); ++i)
          if (cloud.valid(i) && object_of(int(i)) == obj) ++own_points;
        std::set<int> surfaces;
        int regions = 0, unfitted_regions = 0;
        for (std::size_t r = 0; r < seg.regions.size(); ++r) {
          if (owner[r] != obj) continue;
          ++regions;
          const int s = scene.region_surface[r];
          if (s < 0)
            ++unfitted_regions;
          else
            surfaces.insert(s);
        }
        bool has_cyl = false, has_sph = false, has_plane = false;
        std::string best_verdict = "no fitted component";
        std::size_t best_own = 0;
        if (show)
          std::printf("%-8s %-8s obj %d: %zu points, %d regions (%d on no fitted component), z %.2f m\n",
                      spec.id.c_str(), cls.c_str(), obj, own_points, regions, unfitted_regions, [&] {
                        double z = 0;
                        std::size_t n = 0;
                        for (std::size_t i = 0; i < cloud.size(); ++i)
                          if (cloud.valid(i) && object_of(int(i)) == obj) z += cloud.points[i].z(), ++n;
                        return n ? z / double(n) : 0.0;
                      }());
        for (int s : surfaces) {
          const CurvedSurface& surf = scene.surfaces[std::size_t(s)];
          std::size_t mine = 0, table = 0, other = 0;
          for (int i : surf.indices) {
            const int o = object_of(i);
            if (o == obj)
              ++mine;
            else if (o == 0)
              ++table;
            else
              ++other;
          }
          const SurfaceFit& f = surf.fit;
          has_cyl |= f.kind == SurfaceKind::cylinder;
          has_sph |= f.kind == SurfaceKind::sphere;
          has_plane |= f.kind == SurfaceKind::plane;
          const std::size_t sample = std::min(surf.indices.size(), cp.max_fit_points);
          const std::string verdict = cylinder_verdict(f, cp.fit, sample);
          if (mine > best_own) best_own = mine, best_verdict = verdict;
          if (!show) continue;
          std::printf(
              "   comp %3d: %6zu pts (own %.2f, table %.2f, other %.2f) kind %-8s plane_rms %.2f mm noise %.2f mm", s,
              surf.indices.size(), double(mine) / double(surf.indices.size()),
              double(table) / double(surf.indices.size()), double(other) / double(surf.indices.size()),
              surface_kind_name(f.kind), 1e3 * f.plane.rms, 1e3 * f.noise);
          if (f.cylinder)
            std::printf(" | cyl r %.1f cm rms %.2f mm cov %.0f len %.1f cm flat %.3f dev %.1f inl %.2f",
                        1e2 * f.cylinder->radius, 1e3 * f.cylinder->rms, f.cylinder->coverage_deg,
                        1e2 * f.cylinder->length, f.cylinder->normal_flatness, f.cylinder->normal_deviation_deg,
                        f.cylinder_inliers);
          if (f.sphere)
            std::printf(" | sph r %.1f cm rms %.2f mm cov %.0f dev %.1f", 1e2 * f.sphere->radius, 1e3 * f.sphere->rms,
                        f.sphere->coverage_deg, f.sphere->normal_deviation_deg);
          std::printf(" | %s\n", verdict.c_str());
        }
        const std::string kind = has_cyl ? "cylinder" : has_sph ? "sphere" : has_plane ? "plane only" : "none";
        ++named[cls][kind];
        ++named[cls]["(objects)"];
        if (has_cyl) ++named[cls]["(rs_has_cylinder)"];
        if (has_sph) ++named[cls]["(rs_has_sphere)"];
        ++verdicts[cls][best_verdict];
        if (show) std::printf("   -> %s (largest own component: %s)\n", kind.c_str(), best_verdict.c_str());
      }
    }
    std::printf(
        "\n%s\nosd objects: with a region on a cylinder (rs_has_cylinder), on a sphere (rs_has_sphere);\n"
        "by the first that holds of cylinder, sphere, plane only, none:\n",
        rule_names[rule]);
    for (auto& [cls, counts] : named) {
      std::printf("  %-8s %2d objects  rs_has_cylinder %2d  rs_has_sphere %2d |", cls.c_str(), counts["(objects)"],
                  counts["(rs_has_cylinder)"], counts["(rs_has_sphere)"]);
      for (const char* k : {"cylinder", "sphere", "plane only", "none"}) std::printf("  %s %d", k, counts[k]);
      std::printf("\n");
    }
    std::printf("the cylinder test on the component holding most of the object's points:\n");
    for (const auto& [cls, counts] : verdicts) {
      std::printf("  %-8s", cls.c_str());
      for (const auto& [k, n] : counts) std::printf("  [%s] %d", k.c_str(), n);
      std::printf("\n");
    }
  }
  const double frames = double(numbers.size());
  std::printf(
      "\ncomponents and region assignment (curved_components, no fits), ms CPU per OSD frame: baseline %.1f, "
      "default %.1f, ratio %.2f\n",
      component_ms[0] / frames, component_ms[1] / frames, component_ms[1] / component_ms[0]);
  std::printf("the same with every component fitted (curved_scene): baseline %.1f, default %.1f, ratio %.2f\n",
              scene_ms[0] / frames, scene_ms[1] / frames, scene_ms[1] / scene_ms[0]);
  return component_mismatches ? 1 : 0;
}
