// Segmentation quality benchmark: Hoover et al. 1996's measures
// (cpp/core/segquality.hpp, tolerance T = 0.8) on simulated frames with
// ground truth (cpp/core/simulate.hpp): Kinect and SR3000 frames of all six
// rescue-domain classes, objects 1-3 m from the camera. Scored on the same
// frames, in the same run:
//   - ours with the defaults (NormalOptions radius 3; SegmentParams: theta
//     20 deg, distance threshold delta = 4 s of report 3.2.1,
//     min_region_size_base 175, the camera's density), then without the
//     distance threshold;
//   - Kinect only: the "kinect_far" preset (cpp/core/segment_presets.hpp:
//     normals radius 7, delta = 12 s, back-fill of 8 rounds), without the
//     distance threshold and the fill, the neighbouring radius 9 / delta
//     8 s, without the fill, and with 4 rounds or another tolerance;
//   - PCL's IntegralImageNormalEstimation + OrganizedMultiPlaneSegmentation,
//     with the parameters of bench_segment.cpp (PCL's tutorial values);
//   - ours with the defaults on the same views without depth noise and
//     quantization (dropouts, shadows, range limits and SR3000 mixed pixels
//     kept), to separate what the geometry costs from what the noise costs.
//
// Ground truth scored (Hoover's regions are connected patches of the
// image): the labels of the pixels with a reading within 3 m (the range of
// the target; pixels beyond have no truth, so a region reaching past 3 m
// is judged by its part within), split into 8-connected pieces
// (connected_truth); a piece larger than the minimum region size is a
// "large" truth plane. Each is counted once as correctly detected, over-
// segmented, under-segmented or missed; noise counts the machine regions
// in no correct, over- or under-segmentation. The "whole %" column scores
// as this bench did before (a surface's readings at any depth as one
// region, scored when larger than the minimum size with mean depth <= 3 m):
// a plane cut in two by the object standing on it, or a tread seen edge-on
// that grazing dropouts leave as specks, could never be correct there.
// Target: >= 90 percent of the large truth planes correctly
// detected on Kinect frames.
//
// Self-check before any figure: the truth scored against itself is all
// correct detections, and every method finds regions. First, the Kinect
// model against real Kinect planes: the one-pixel level spikes and the
// spread of normals on the desk of uw-scenes/table_1 frame 60, then the
// spread about the plane of every large plane of table_1 frames 10, 60 and
// 100 (0.8-1.4 m), real and simulated on the same pixels.
//
// Usage: bench_segquality [FRAMES_PER_CLASS [SEED]]   (default 5 and 1;
// `./plocrl bench segquality`)
#include "depth_io.hpp"
#include "frame.hpp"
#include "normals.hpp"
#include "pcl_baseline.hpp"
#include "pipeline.hpp"
#include "segment.hpp"
#include "segment_presets.hpp"
#include "segquality.hpp"
#include "simulate.hpp"


#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <string>
#include <vector>

using namespace plocrl;

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

struct Tally {
  std::size_t frames = 0, large = 0, correct = 0, over = 0, under = 0, missed = 0, noise = 0, machine = 0;
  double angle_sum = 0;
  std::size_t angle_n = 0;
  double ms = 0;
  void add(const HooverResult& r, const std::set<int>& large_truth, const std::map<int, Eigen::Vector3d>& truth_normals,
           const std::map<int, Eigen::Vector3d>& machine_normals, double elapsed) {
    ++frames;
    ms += elapsed;
    large += large_truth.size();
    machine += r.machine_sizes.size();
    noise += r.noise.size();
    for (const auto& [m, n] : r.correct)
      if (large_truth.count(m)) {
        ++correct;
        const double c = std::abs(truth_normals.at(m).normalized().dot(machine_normals.at(n).normalized()));
        angle_sum += std::acos(std::min(1.0, c)) * 180.0 / 3.14159265358979;
        ++angle_n;
      }
    for (const auto& [m, parts] : r.over) over += large_truth.count(m);
    for (const auto& [n, parts] : r.under)
      for (int m : parts) under += large_truth.count(m);
    for (int m : r.missed) missed += large_truth.count(m);
  }
  double rate() const { return large ? 100.0 * double(correct) / double(large) : 0.0; }
};

// PCL's organized plane segmentation (pcl_baseline.hpp): machine labels and plane normals.
std::vector<int> pcl_planes(const OrganizedCloud& cloud, double min_size, std::map<int, Eigen::Vector3d>& normals) {
  const auto pc = bench::to_pcl(cloud);
  pcl::PointCloud<pcl::Normal>::Ptr pn(new pcl::PointCloud<pcl::Normal>);
  pcl::IntegralImageNormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
  bench::set_tutorial_normals(ne);
  ne.setInputCloud(pc);
  ne.compute(*pn);
  std::vector<pcl::ModelCoefficients> coefficients;
  std::vector<pcl::PointIndices> inliers;
  pcl::OrganizedMultiPlaneSegmentation<pcl::PointXYZ, pcl::Normal, pcl::Label> mps;
  bench::set_tutorial_planes(mps, min_size);
  mps.setInputNormals(pn);
  mps.setInputCloud(pc);
  mps.segment(coefficients, inliers);
  std::vector<int> labels(cloud.size(), 0);
  for (std::size_t k = 0; k < inliers.size(); ++k) {
    for (int i : inliers[k].indices) labels[std::size_t(i)] = int(k) + 1;
    const auto& v = coefficients[k].values;
    normals[int(k) + 1] = Eigen::Vector3d(v[0], v[1], v[2]);
  }
  return labels;
}

// One-pixel level spikes along rows and the median / 90th percentile angle
// of the normals to the plane (n, offset), over the pixels of `mask`.
struct Texture {
  double spikes = 0, median = 0, p90 = 0;
};
Texture texture(const OrganizedCloud& cloud, const cv::Mat& depth, const std::vector<int>& mask, const Eigen::Vector3d& n) {
  const std::vector<Point> normals = estimate_normals(cloud, NormalOptions());
  std::vector<double> angles;
  std::size_t spikes = 0, runs = 0;
  for (int i : mask) {
    if (is_valid(normals[std::size_t(i)]))
      angles.push_back(std::acos(std::min(1.0, std::abs(n.dot(normals[std::size_t(i)].cast<double>())))) * 180 / 3.14159265358979);
    const int r = i / cloud.width, c = i % cloud.width;
    const int a = depth.at<std::uint16_t>(r, c - 1), b = depth.at<std::uint16_t>(r, c), d = depth.at<std::uint16_t>(r, c + 1);
    if (a && b && d) ++runs, spikes += a == d && a != b;
  }
  std::sort(angles.begin(), angles.end());
  if (angles.empty() || runs == 0) return {};
  return {double(spikes) / double(runs), angles[angles.size() / 2], angles[angles.size() * 9 / 10]};
}

// A region's least-squares plane: the mean of its points and the normal
// (smallest eigenvector of their scatter) turned toward the camera.
struct PlaneFit {
  Eigen::Vector3d mean, normal;
};
PlaneFit fit_plane(const OrganizedCloud& cloud, const Region& region) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int i : region.indices) mean += cloud.points[std::size_t(i)].cast<double>();
  mean /= double(region.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int i : region.indices) {
    const Eigen::Vector3d d = cloud.points[std::size_t(i)].cast<double>() - mean;
    cov += d * d.transpose();
  }
  Eigen::Vector3d n = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov).eigenvectors().col(0);
  if (n.dot(mean) > 0) n = -n;
  return {mean, n};
}

// The region's pixels whose (2 margin + 1)^2 neighbourhood is all region:
// no edge effects.
std::vector<int> interior_pixels(const OrganizedCloud& cloud, const Region& region, int margin) {
  const int w = cloud.width, h = cloud.height;
  std::vector<char> in(cloud.size(), 0);
  for (int i : region.indices) in[std::size_t(i)] = 1;
  std::vector<int> mask;
  for (int i : region.indices) {
    const int r = i / w, c = i % w;
    bool inside = r >= margin && r < h - margin && c >= margin && c < w - margin;
    for (int dr = -margin; dr <= margin && inside; ++dr)
      for (int dc = -margin; dc <= margin && inside; ++dc) inside = in[std::size_t((r + dr) * w + c + dc)];
    if (inside) mask.push_back(i);
  }
  return mask;
}

// One big polygon (40 m square) on the fitted plane, to ray-cast the same
// plane simulated on the same pixels.
SceneModel plane_model(const PlaneFit& fit, const std::string& name) {
  const Eigen::Vector3d &mean = fit.mean, &n = fit.normal;
  const Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u);
  SceneModel plane;
  plane.polygons.push_back(
      make_polygon({mean - 20 * u - 20 * v, mean + 20 * u - 20 * v, mean + 20 * u + 20 * v, mean - 20 * u + 20 * v}, 1, 1, name));
  return plane;
}

// The Kinect model against the real desk of table_1 frame 60.
void check_noise_texture() {
  const std::string path = std::string(PLOCRL_SHARED_DATA) + "/uw-scenes/table_1/table_1_60_depth.png";
  const CameraModel kinect = camera_by_name("kinect");
  const Segmentation seg = segment_file(path, FrameOptions(), NormalOptions(), SegmentParams());
  int desk = -1;
  for (std::size_t i = 0; i < seg.regions.size(); ++i)
    if (std::abs(seg.regions[i].normal.y()) > 0.6 && (desk < 0 || seg.regions[i].size() > seg.regions[std::size_t(desk)].size()))
      desk = int(i);
  if (desk < 0 || seg.regions[std::size_t(desk)].size() < 40000) throw std::runtime_error(path + ": desk not found");
  const Region& region = seg.regions[std::size_t(desk)];
  const PlaneFit fit = fit_plane(seg.cloud, region);
  const Eigen::Vector3d &mean = fit.mean, &n = fit.normal;
  const std::vector<int> mask = interior_pixels(seg.cloud, region, 4);
  const Texture real = texture(seg.cloud, read_depth_image(path), mask, n);
  // The same plane simulated: one big polygon on it, the same pixels.
  const RaycastImage image = raycast(plane_model(fit, "desk"), kinect);
  std::printf("  Kinect noise texture, desk of table_1_60 (%zu pixels, mean z %.2f m, incidence %.0f deg):\n", mask.size(),
              mean.z(), std::acos(std::abs(n.dot(mean.normalized()))) * 180 / 3.14159265358979);
  std::printf("    %-44s %8s %14s %10s\n", "", "spikes %", "normal median", "p90");
  std::printf("    %-44s %8.2f %13.2f° %9.2f°\n", "real Kinect", 100 * real.spikes, real.median, real.p90);
  KinectNoiseModel white, all_high, model;
  white.high_frequency_share = 1, white.high_frequency_px = 0;
  all_high.high_frequency_share = 1;
  const std::pair<const char*, KinectNoiseModel> models[] = {{"model (default)", model},
                                                            {"model, white noise", white},
                                                            {"model, all of sigma at 1.5 px", all_high}};
  for (const auto& [name, m] : models) {
    const SensorFrame f = apply_kinect_noise(image, m, 1);
    const Texture t = texture(depth_to_cloud(f.depth_mm, kinect, nullptr, "simulated desk"), f.depth_mm, mask, n);
    std::printf("    %-44s %8.2f %13.2f° %9.2f°\n", name, 100 * t.spikes, t.median, t.p90);
  }
}

// Spread of real planes against the model: every plane of over 15000
// points in table_1 frames 10, 60 and 100 (found with normals radius 7 and
// no distance threshold, so planes come whole), its pixels whose 9x9
// neighbourhood is all plane; on the same pixels of the same plane
// simulated: the RMS distance to the plane (fitted to the real points),
// the high-frequency spread (RMS of the second difference of the depth
// along rows, / sqrt 6: sigma for white noise, 0 for any plane), and the
// share of row neighbours at different depth levels.
struct Spread {
  double rms_mm = 0, high_frequency_mm = 0, level_changes = 0;
};
Spread spread(const OrganizedCloud& cloud, const cv::Mat& depth, const std::vector<int>& mask, const Eigen::Vector3d& n,
              double offset) {
  double sum = 0, sum_hf = 0;
  std::size_t count = 0, count_hf = 0, pairs = 0, changes = 0;
  for (int i : mask) {
    const Point& p = cloud.points[std::size_t(i)];
    if (!is_valid(p)) continue;
    const double d = n.dot(p.cast<double>()) - offset;
    sum += d * d, ++count;
    const int r = i / cloud.width, c = i % cloud.width;
    const int a = depth.at<std::uint16_t>(r, c - 1), b = depth.at<std::uint16_t>(r, c), e = depth.at<std::uint16_t>(r, c + 1);
    if (a && b && e) sum_hf += double(a - 2 * b + e) * double(a - 2 * b + e), ++count_hf;
    if (a && b) ++pairs, changes += a != b;
  }
  if (!count || !count_hf || !pairs) return {};
  return {1000 * std::sqrt(sum / double(count)), std::sqrt(sum_hf / double(count_hf) / 6), double(changes) / double(pairs)};
}

void check_plane_spread() {
  const CameraModel kinect = camera_by_name("kinect");
  const KinectNoiseModel model;
  std::printf("  Kinect planes of table_1, real against simulated on the same pixels (mm; levels: share of row\n"
              "  neighbours at another depth level):\n");
  std::printf("    %5s %7s %6s %5s | %6s %6s %6s | %6s %6s %6s | %9s %7s\n", "frame", "pixels", "z m", "inc", "rms", "hf",
              "levels", "rms", "hf", "levels", "model sd", "step");
  for (const int frame : {10, 60, 100}) {
    const std::string path = std::string(PLOCRL_SHARED_DATA) + "/uw-scenes/table_1/table_1_" + std::to_string(frame) + "_depth.png";
    NormalOptions normals;
    normals.radius = 7;
    SegmentParams params;
    params.use_distance_threshold = false;
    const Segmentation seg = segment_file(path, FrameOptions(), normals, params);
    const cv::Mat depth = read_depth_image(path);
    for (const Region& region : seg.regions) {
      if (region.size() < 15000) continue;
      const PlaneFit fit = fit_plane(seg.cloud, region);
      const Eigen::Vector3d &mean = fit.mean, &n = fit.normal;
      const std::vector<int> mask = interior_pixels(seg.cloud, region, 4);
      if (mask.size() < 5000) continue;
      const Spread real = spread(seg.cloud, depth, mask, n, n.dot(mean));
      const SensorFrame f = apply_kinect_noise(raycast(plane_model(fit, "plane"), kinect), model, std::uint32_t(frame));
      const Spread sim = spread(depth_to_cloud(f.depth_mm, kinect, nullptr, "simulated plane"), f.depth_mm, mask, n, n.dot(mean));
      const double incidence = std::acos(std::abs(n.dot(mean.normalized()))) * 180 / 3.14159265358979;
      std::printf("    %5d %7zu %6.2f %4.0f° | %6.2f %6.2f %6.2f | %6.2f %6.2f %6.2f | %9.2f %7.2f\n", frame, mask.size(), mean.z(),
                  incidence, real.rms_mm, real.high_frequency_mm, real.level_changes, sim.rms_mm, sim.high_frequency_mm,
                  sim.level_changes, 1000 * kinect_expected_error_sd(model, mean.z(), incidence),
                  1000 * kinect_depth_step(model, mean.z()));
    }
  }
  std::printf("    (columns: real | simulated | the model's expected sd of a reading and its quantization step)\n");
}

struct Method {
  std::string name;
  int normals_radius = 3;
  bool distance_threshold = true;
  double distance_factor = 4;
  bool pcl = false, ideal = false, kinect_only = false;
  int fill_passes = 0;  // SegmentParams::fill_passes and its tolerance
  double fill_distance = 0.005, fill_distance_z2 = 0.005;
};

[[noreturn]] void invalid(const std::string& why) {
  std::fprintf(stderr, "bench_segquality: %s: figures not valid\n", why.c_str());
  std::exit(1);
}

// The truth scored (see the top of the file): labels of readings within
// max_depth_m, in connected pieces; sizes, surface normals and mean depth per piece.
struct ScoredTruth {
  ConnectedTruth pieces;
  std::set<int> large;
  std::map<int, Eigen::Vector3d> normals;
  std::map<int, double> mean_depth;
};
ScoredTruth scored_truth(const SimulatedFrame& f, double min_size, double max_depth_m) {
  std::vector<int> labels = reading_labels(f.sensor);
  const int width = f.sensor.depth_mm.cols;
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (f.sensor.depth_mm.at<std::uint16_t>(int(i) / width, int(i) % width) > max_depth_m * 1000) labels[i] = 0;
  ScoredTruth t;
  t.pieces = connected_truth(labels, width, f.sensor.depth_mm.rows);
  std::map<int, Eigen::Vector3d> by_surface;
  for (const SurfaceTruth& s : f.surfaces) by_surface[s.label()] = s.normal;
  std::vector<double> depth_sum(t.pieces.surface.size(), 0.0);
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (t.pieces.labels[i]) depth_sum[std::size_t(t.pieces.labels[i])] += f.sensor.depth_mm.at<std::uint16_t>(int(i) / width, int(i) % width) * 0.001;
  for (std::size_t k = 1; k < t.pieces.surface.size(); ++k) {
    t.normals[int(k)] = by_surface.at(t.pieces.surface[k]);
    t.mean_depth[int(k)] = depth_sum[k] / double(t.pieces.sizes[k]);
    if (double(t.pieces.sizes[k]) > min_size) t.large.insert(int(k));
  }
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  const int per_class = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const std::uint32_t seed = argc > 2 ? std::uint32_t(std::strtoul(argv[2], nullptr, 10)) : 1;
  constexpr double max_depth_m = 3.0;
  std::printf("bench_segquality: Hoover et al. 1996 measures, T = 0.8; %d frames per class per camera, seed %u\n",
              per_class, seed);
  std::printf("  simulated scenes: %s, objects 1-3 m away; truth planes scored: connected pieces of a surface's\n"
              "  readings within %.0f m, larger than the min region size (\"whole %%\": whole surfaces, mean depth <= 3 m)\n",
              "stairs pitch_ramp roll_ramp box wall floor", max_depth_m);
  const SegmentationSettings far = segmentation_preset("kinect_far", camera_by_name("kinect"));
  char far_name[80], far_no_delta[80];
  std::snprintf(far_name, sizeof far_name, "kinect_far: r %d, delta %.0f s, fill %d", far.normals.radius,
                far.params.distance_factor, far.params.fill_passes);
  std::snprintf(far_no_delta, sizeof far_no_delta, "kinect_far, no distance thr., no fill");
  const double fd = far.params.fill_distance, fz = far.params.fill_distance_z2;
  const std::vector<Method> methods = {
      {"ours: defaults (radius 3, delta 4 s)", 3, true, 4, false, false, false},
      {"ours: no distance threshold", 3, false, 4, false, false, false},
      {far_name, far.normals.radius, true, far.params.distance_factor, false, false, true, far.params.fill_passes, fd, fz},
      {far_no_delta, far.normals.radius, false, 4, false, false, true},
      {"ours: radius 9, delta 8 s", 9, true, 8, false, false, true},
      {"kinect_far without fill (radius 7, 12 s)", far.normals.radius, true, far.params.distance_factor, false, false, true},
      {"kinect_far, fill 4 rounds", far.normals.radius, true, far.params.distance_factor, false, false, true, 4, fd, fz},
      {"kinect_far, fill tolerance 5 mm + 5 mm z^2", far.normals.radius, true, far.params.distance_factor, false, false, true,
       far.params.fill_passes, 0.005, 0.005},
      {"PCL IINE + OMPS", 3, true, 4, true, false, false},
      {"ours: defaults, no noise/quantization", 3, true, 4, false, true, false}};
  double kinect_rate = 0, far_rate = 0, best_rate = 0;
  std::string best_name;
  try {
    check_noise_texture();
    check_plane_spread();
    for (const std::string camera_name : {"kinect", "sr3000"}) {
      const CameraModel camera = camera_by_name(camera_name);
      SegmentParams base;
      base.camera_density = camera.density;
      const double min_size = base.min_region_size();
      std::vector<Tally> tally(methods.size()), whole(methods.size());
      std::vector<std::map<std::string, Tally>> by_class(methods.size());
      std::vector<std::vector<Tally>> by_depth(methods.size(), std::vector<Tally>(4));
      std::size_t truth_planes = 0;
      double sim_ms = 0;
      for (const std::string& cls : scene_classes())
        for (int k = 1; k <= per_class; ++k)
          for (bool ideal : {false, true}) {
            SimulationOptions options;
            if (ideal) {
              options.kinect.sigma_base_m = options.kinect.sigma_quadratic_per_m = options.kinect.sigma_angle_m = 0;
              options.kinect.disparity_step_px = 1e-9;
              options.sr3000.sigma_per_m = 0;
            }
            auto t0 = Clock::now();
            const SimulatedFrame f = simulate_frame(cls, camera, seed, k, 1, options);
            if (!ideal) sim_ms += ms_since(t0);
            const std::string id = cls + "_" + std::to_string(k) + "_1_1";
            const OrganizedCloud cloud = depth_to_cloud(f.sensor.depth_mm, camera, nullptr, id);
            const ScoredTruth truth = scored_truth(f, min_size, max_depth_m);
            // As scored before: whole surfaces at any depth.
            const std::vector<int> whole_truth = reading_labels(f.sensor);
            std::map<int, Eigen::Vector3d> whole_normals;
            std::set<int> whole_large;
            for (const SurfaceTruth& s : f.surfaces) {
              whole_normals[s.label()] = s.normal;
              if (double(s.pixels) > min_size && s.mean_depth <= max_depth_m) whole_large.insert(s.label());
            }
            // Self-check: the truth against itself, and the cloud against the image.
            const HooverResult self = hoover_compare(truth.pieces.labels, truth.pieces.labels);
            if (self.correct.size() != self.truth_sizes.size() || !self.missed.empty()) invalid(id + ": truth vs truth");
            for (std::size_t i = 0; i < cloud.size(); ++i)
              if (cloud.valid(i) != (f.sensor.depth_mm.at<std::uint16_t>(int(i) / cloud.width, int(i) % cloud.width) > 0))
                invalid(id + ": cloud and depth image disagree");
            if (!ideal) truth_planes += self.truth_sizes.size();
            std::map<int, std::vector<Point>> normals_by_radius;  // computed once, timed once, charged to each method
            std::map<int, double> normals_ms;
            for (std::size_t m = 0; m < methods.size(); ++m) {
              const Method& method = methods[m];
              if (method.ideal != ideal || (method.kinect_only && camera_name != "kinect")) continue;
              std::map<int, Eigen::Vector3d> machine_normals;
              std::vector<int> machine;
              t0 = Clock::now();
              if (method.pcl) {
                machine = pcl_planes(cloud, min_size, machine_normals);
              } else {
                NormalOptions no;
                no.radius = method.normals_radius;
                if (!normals_by_radius.count(no.radius)) {
                  normals_by_radius[no.radius] = estimate_normals(cloud, no);
                  normals_ms[no.radius] = ms_since(t0);
                  t0 = Clock::now();
                }
                SegmentParams p = base;
                p.use_distance_threshold = method.distance_threshold;
                p.distance_factor = method.distance_factor;
                p.fill_passes = method.fill_passes;
                p.fill_distance = method.fill_distance;
                p.fill_distance_z2 = method.fill_distance_z2;
                const std::vector<Region> regions = grow_regions(cloud, normals_by_radius[no.radius], p);
                for (std::size_t r = 0; r < regions.size(); ++r) machine_normals[int(r) + 1] = regions[r].normal.cast<double>();
                machine = region_label_image(regions, cloud.size());
              }
              const double elapsed = ms_since(t0) + (method.pcl ? 0.0 : normals_ms[method.normals_radius]);
              const HooverResult h = hoover_compare(truth.pieces.labels, machine);
              tally[m].add(h, truth.large, truth.normals, machine_normals, elapsed);
              by_class[m][cls].add(h, truth.large, truth.normals, machine_normals, elapsed);
              whole[m].add(hoover_compare(whole_truth, machine), whole_large, whole_normals, machine_normals, elapsed);
              // By the truth piece's mean depth, 0.5 m bins from 1 m.
              for (int bin = 0; bin < 4; ++bin) {
                std::set<int> in_bin;
                for (int piece : truth.large) {
                  const double z = truth.mean_depth.at(piece);
                  if (z > 1 + 0.5 * bin - (bin == 0 ? 1 : 0) && z <= 1.5 + 0.5 * bin) in_bin.insert(piece);
                }
                by_depth[m][std::size_t(bin)].add(h, in_bin, truth.normals, machine_normals, elapsed);
              }
            }
          }
      for (std::size_t m = 0; m < methods.size(); ++m)
        if (tally[m].frames && tally[m].machine == 0) invalid(camera_name + ": a method found no region");

      std::printf("\n%s (%dx%d, min region size %.0f px): %zu frames, %zu truth pieces seen, %zu scored; simulation %.0f ms/frame\n",
                  camera_name.c_str(), camera.width, camera.height, min_size, tally[0].frames, truth_planes,
                  tally[0].large, sim_ms / double(tally[0].frames));
      std::printf("  %-40s %7s %6s %5s %5s %6s %5s %9s %8s %7s\n", "method", "correct", "%", "over", "under", "missed",
                  "noise", "angle err", "ms/frame", "whole %");
      for (std::size_t m = 0; m < methods.size(); ++m) {
        const Tally& t = tally[m];
        if (!t.frames) continue;
        std::printf("  %-40s %7zu %6.1f %5zu %5zu %6zu %5zu %8.2f° %8.1f %7.1f\n", methods[m].name.c_str(), t.correct, t.rate(),
                    t.over, t.under, t.missed, t.noise, t.angle_n ? t.angle_sum / double(t.angle_n) : 0.0,
                    t.ms / double(t.frames), whole[m].rate());
        if (camera_name == "kinect" && !methods[m].ideal && t.rate() > best_rate) best_rate = t.rate(), best_name = methods[m].name;
      }
      std::printf("  correct / scored by the piece's mean depth:   <= 1.5 m  1.5-2 m  2-2.5 m  2.5-3 m\n");
      for (std::size_t m = 0; m < methods.size(); ++m) {
        if (!tally[m].frames) continue;
        std::printf("  %-40s", methods[m].name.c_str());
        for (const Tally& t : by_depth[m]) std::printf("  %3zu/%-3zu", t.correct, t.large);
        std::printf("\n");
      }
      for (std::size_t m : {std::size_t(0), std::size_t(2)}) {
        if (!tally[m].frames) continue;
        std::printf("  per class, %s (correct / scored):", methods[m].name.c_str());
        for (const std::string& cls : scene_classes())
          std::printf(" %s %zu/%zu", cls.c_str(), by_class[m][cls].correct, by_class[m][cls].large);
        std::printf("\n");
      }
      if (camera_name == "kinect") kinect_rate = tally[0].rate(), far_rate = tally[2].rate();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_segquality: %s\n", e.what());
    return 1;
  }
  // Why delta = 4 s breaks planes on Kinect frames: on a plane facing the
  // camera the grid spacing is s = z / f and the depth step z^2 q / (f b),
  // so steps exceed 4 s beyond z = 4 b / q.
  const KinectNoiseModel km;
  std::printf("\nKinect depth step z^2 q / (f b) exceeds delta = 4 s (s = z / f on a frontal plane) beyond z = 4 b / q = %.2f m\n",
              4 * km.baseline_m / km.disparity_step_px);
  std::printf("target (>= 90%% of large truth planes correctly detected, Kinect, <= 3 m): defaults %.1f%%, kinect_far %.1f%%, "
              "best %s %.1f%% — %s\n",
              kinect_rate, far_rate, best_name.c_str(), best_rate, best_rate >= 90.0 ? "met" : "NOT met");
  return 0;
}
