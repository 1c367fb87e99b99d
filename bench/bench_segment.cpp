// Segmentation benchmark: median wall time (std::chrono::steady_clock) of
// load, normals and region growing on a real 640x480 Kinect frame and a real
// uw-objects crop, against PCL's IntegralImageNormalEstimation +
// OrganizedMultiPlaneSegmentation on the same cloud in the same run.
// Each figure is checked first (regions found, the desk and wall of the
// table frame), so a fast wrong answer never counts. Never fails on time.
//
// Usage: bench_segment [RUNS]   (default 15; `./plocrl bench segment`)
//
// The machine is a shared VM, so the thread CPU column is the steadier one;
// pin to one core (`taskset -c 1 ./plocrl bench segment`) for comparable
// runs. The current figures are in bench/RESULTS.md.
#include "frame.hpp"
#include "normals.hpp"
#include "pcl_baseline.hpp"
#include "pipeline.hpp"
#include "segment.hpp"


#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <string>
#include <vector>

using namespace plocrl;

namespace {

using Clock = std::chrono::steady_clock;
const std::string kData = PLOCRL_SHARED_DATA;

// This thread's CPU time: on a shared machine it drops the time spent
// waiting for a core, which wall time includes.
double thread_cpu_ms() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) / 1e6;
}

struct Timing {
  double wall = 0, cpu = 0;  // medians, ms
};

Timing median_ms(int runs, const std::function<void()>& f) {
  std::vector<double> wall, cpu;
  for (int k = 0; k < runs; ++k) {
    const double c0 = thread_cpu_ms();
    const auto start = Clock::now();
    f();
    wall.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
    cpu.push_back(thread_cpu_ms() - c0);
  }
  std::sort(wall.begin(), wall.end());
  std::sort(cpu.begin(), cpu.end());
  return {wall[wall.size() / 2], cpu[cpu.size() / 2]};
}

double angle_deg(const Point& a, const Point& b) {
  return std::acos(std::clamp(double(a.normalized().dot(b.normalized())), -1.0, 1.0)) * 180.0 / 3.14159265358979;
}

// As tests/cpp/test_real_frames.cpp: the largest region within 55 degrees of
// -y is the desk; some region among the 8 largest stands at 90 +- 15 to it.
bool desk_and_wall(const std::vector<Region>& regions, double& desk_tilt, double& wall_angle) {
  int desk = -1;
  for (std::size_t i = 0; i < regions.size(); ++i)
    if (angle_deg(regions[i].normal, Point(0, -1, 0)) < 55 &&
        (desk < 0 || regions[i].size() > regions[std::size_t(desk)].size()))
      desk = int(i);
  if (desk < 0 || regions[std::size_t(desk)].size() < 40000) return false;
  desk_tilt = angle_deg(regions[std::size_t(desk)].normal, Point(0, -1, 0));
  std::vector<std::size_t> order(regions.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return regions[a].size() > regions[b].size(); });
  order.resize(std::min<std::size_t>(8, order.size()));
  double best = 180;
  for (std::size_t i : order) {
    if (int(i) == desk) continue;
    const double a = angle_deg(regions[i].normal, regions[std::size_t(desk)].normal);
    if (std::abs(a - 90) < best) best = std::abs(a - 90), wall_angle = a;
  }
  return best < 15;
}


struct Figures {
  Timing load, normals, grow_on, grow_off;
  std::size_t regions_on = 0, regions_off = 0, valid_normals = 0;
  Timing pcl_normals, pcl_planes, pcl_covariance;
  std::size_t pcl_regions = 0;
};

Figures run(const std::string& path, int runs, const SegmentParams& base, bool table) {
  FrameOptions frame;
  Figures f;
  OrganizedCloud cloud;
  f.load = median_ms(runs, [&] { cloud = load_frame(path, frame); });
  SegmentParams on = base, off = base;
  on.camera_density = off.camera_density = frame.camera.density;
  off.use_distance_threshold = false;

  std::vector<Point> normals;
  const NormalOptions normal_options;
  f.normals = median_ms(runs, [&] { normals = estimate_normals(cloud, normal_options); });
  std::vector<Region> regions_on, regions_off;
  f.grow_on = median_ms(runs, [&] { regions_on = grow_regions(cloud, normals, on); });
  f.grow_off = median_ms(runs, [&] { regions_off = grow_regions(cloud, normals, off); });
  f.regions_on = regions_on.size();
  f.regions_off = regions_off.size();
  for (const Point& n : normals) f.valid_normals += is_valid(n);

  // Check before reporting.
  if (regions_on.empty() || regions_off.empty()) {
    std::fprintf(stderr, "bench_segment: %s: no regions found: figures not valid\n", path.c_str());
    std::exit(1);
  }
  if (table) {
    double tilt = 0, wall = 0;
    if (!desk_and_wall(regions_on, tilt, wall)) {
      std::fprintf(stderr, "bench_segment: %s: desk and wall not found: figures not valid\n", path.c_str());
      std::exit(1);
    }
    std::printf("  check: %zu regions; desk %.1f deg from -y, wall at %.1f deg to it\n", regions_on.size(), tilt, wall);
  }

  // PCL baseline on the same cloud (pcl_baseline.hpp: the tutorial's
  // parameters, planes of >= min_region_size inliers).
  const auto pcl_cloud = bench::to_pcl(cloud);
  pcl::PointCloud<pcl::Normal>::Ptr pcl_normals(new pcl::PointCloud<pcl::Normal>);
  pcl::IntegralImageNormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
  bench::set_tutorial_normals(ne);
  f.pcl_normals = median_ms(runs, [&] {
    ne.setInputCloud(pcl_cloud);
    ne.compute(*pcl_normals);
  });
  // The covariance alternative (a 3x3 eigen problem per point from
  // integral images of the second moments), for the choice in normals.hpp.
  pcl::PointCloud<pcl::Normal> covariance_normals;
  pcl::IntegralImageNormalEstimation<pcl::PointXYZ, pcl::Normal> ce;
  ce.setNormalEstimationMethod(ce.COVARIANCE_MATRIX);
  ce.setMaxDepthChangeFactor(0.02f);
  ce.setNormalSmoothingSize(7.0f);  // our 7x7 window
  f.pcl_covariance = median_ms(runs, [&] {
    ce.setInputCloud(pcl_cloud);
    ce.compute(covariance_normals);
  });
  std::vector<pcl::ModelCoefficients> coefficients;
  std::vector<pcl::PointIndices> inliers;
  pcl::OrganizedMultiPlaneSegmentation<pcl::PointXYZ, pcl::Normal, pcl::Label> mps;
  bench::set_tutorial_planes(mps, on.min_region_size());
  f.pcl_planes = median_ms(runs, [&] {
    coefficients.clear();
    inliers.clear();
    mps.setInputNormals(pcl_normals);
    mps.setInputCloud(pcl_cloud);
    mps.segment(coefficients, inliers);
  });
  f.pcl_regions = inliers.size();
  return f;
}

void print(const char* what, const std::string& path, const Figures& f) {
  const double ours = f.normals.wall + f.grow_on.wall, theirs = f.pcl_normals.wall + f.pcl_planes.wall;
  const double ours_cpu = f.normals.cpu + f.grow_on.cpu, theirs_cpu = f.pcl_normals.cpu + f.pcl_planes.cpu;
  std::printf("%s: %s\n", what, path.c_str());
  std::printf("  %-32s %8s %8s %6s | %8s %8s %6s\n", "median ms", "plocrl", "PCL", "ratio", "cpu ours", "cpu PCL", "ratio");
  auto row = [](const char* name, const Timing& a, const Timing* b) {
    if (b)
      std::printf("  %-32s %8.2f %8.2f %6.2f | %8.2f %8.2f %6.2f\n", name, a.wall, b->wall, a.wall / b->wall, a.cpu,
                  b->cpu, a.cpu / b->cpu);
    else
      std::printf("  %-32s %8.2f %8s %6s | %8.2f %8s %6s\n", name, a.wall, "-", "-", a.cpu, "-", "-");
  };
  row("load", f.load, nullptr);
  row("normals", f.normals, &f.pcl_normals);
  row("normals vs PCL covariance 7x7", f.normals, &f.pcl_covariance);
  row("planes (distance threshold on)", f.grow_on, &f.pcl_planes);
  row("planes (distance threshold off)", f.grow_off, nullptr);
  std::printf("  %-32s %8.2f %8.2f %6.2f | %8.2f %8.2f %6.2f\n", "normals + planes", ours, theirs, ours / theirs, ours_cpu,
              theirs_cpu, ours_cpu / theirs_cpu);
  std::printf("  regions: %zu with delta, %zu without; PCL planes: %zu; points with a normal: %zu\n", f.regions_on,
              f.regions_off, f.pcl_regions, f.valid_normals);
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 15;
  std::printf("bench_segment: %d runs per figure, one thread; medians of steady_clock wall time and of\n"
              "  the thread's CPU time (the machine may be shared)\n", runs);
  const std::string table = kData + "/uw-scenes/table_1/table_1_60_depth.png";
  const std::string crop = kData + "/uw-objects/cereal_box/cereal_box_1/cereal_box_1_1_193_depthcrop.png";
  try {
    print("full frame 640x480", table, run(table, runs, SegmentParams(), true));
    SegmentParams objects;
    objects.min_region_size_base = 10;  // report 7.1
    print("crop 188x256", crop, run(crop, runs, objects, false));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_segment: %s\n", e.what());
    return 1;
  }
  return 0;
}
