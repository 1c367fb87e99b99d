// The scene simulator: geometry of the rendered frames, the
// sensor models' statistics, determinism, the dataset layout, and Hoover et
// al.'s segmentation measures on hand-made label grids with known answers.
#include "errors.hpp"
#include "frame.hpp"
#include "raycast.hpp"
#include "scene_model.hpp"
#include "segquality.hpp"
#include "sensor_noise.hpp"
#include "simulate.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <string>
#include <unistd.h>
#include <vector>

using namespace plocrl;
namespace fs = std::filesystem;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A temporary folder removed at the end of the test.
struct TempFolder {
  fs::path path;
  explicit TempFolder(const std::string& tag) {
    static int counter = 0;
    path = fs::temp_directory_path() / ("plocrl_sim_" + tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempFolder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// A wall facing the camera, filling the frame: 8 m x 6 m at distance d,
// the camera level with its middle and looking straight at it, so every
// pixel's true depth is d.
SceneModel frontal_wall(double d) {
  SceneModel s;
  s.class_name = "wall";
  s.polygons = place(build_wall(8, 6, 2), 0, {0, d, 0});
  s.camera_from_world = camera_pose({0, 0, 3}, 0, 0);
  return s;
}

// A box (0.6 m cube) 1.5 m ahead in front of a wall at 3 m; camera level with the box's middle.
SceneModel box_before_wall() {
  SceneModel s;
  s.class_name = "box";
  s.polygons = place(build_wall(8, 6, 1), 0, {0, 3, 0});
  for (ScenePolygon& p : build_box({0.6, 0.6, 0.6}, {0, 1.5}, 0, 0, 2)) s.polygons.push_back(p);
  s.camera_from_world = camera_pose({0, 0, 0.3}, 0, 0);
  return s;
}

// Mean and standard deviation of (reading - true depth) over the central
// window of half-size `half` pixels, readings only.
struct Stats {
  double mean = 0, sd = 0;
  std::size_t n = 0;
};
Stats depth_error(const SensorFrame& f, double z, int half) {
  Stats s;
  double sum = 0, sum2 = 0;
  const int cr = f.depth_mm.rows / 2, cc = f.depth_mm.cols / 2;
  for (int r = cr - half; r < cr + half; ++r)
    for (int c = cc - half; c < cc + half; ++c) {
      const std::uint16_t d = f.depth_mm.at<std::uint16_t>(r, c);
      if (!d) continue;
      const double e = d * 0.001 - z;
      sum += e, sum2 += e * e, ++s.n;
    }
  s.mean = sum / double(s.n);
  s.sd = std::sqrt(sum2 / double(s.n) - s.mean * s.mean);
  return s;
}

}  // namespace

TEST_CASE("Simulate/RenderedPlanePointsLieOnThePlaneWithinTheNoise") {
  const CameraModel kinect = camera_by_name("kinect");
  // A wall turned 30 degrees, 2 m ahead, with the floor: the wall's pixels
  // back-projected from the depth image must lie on its true plane.
  SceneModel s;
  s.polygons = build_floor(-6, 6, -1, 10, 1);
  for (ScenePolygon& p : place(build_wall(3, 2.5, 2), 30, {0, 2, 0})) s.polygons.push_back(p);
  s.camera_from_world = camera_pose({0, 0, 1.0}, 0, 15);
  RaycastOptions cast;
  cast.projector_shadows = true;
  const RaycastImage image = raycast(s, kinect, cast);
  const KinectNoiseModel model;
  for (bool noisy : {false, true}) {
    CAPTURE(noisy);
    const SensorFrame f = noisy ? apply_kinect_noise(image, model, 5) : ideal_frame(image);
    const std::vector<SurfaceTruth> truth = surface_truth(s, f);
    REQUIRE(truth.size() == 2);
    const SurfaceTruth& wall = truth[1];
    CHECK(wall.role == "wall");
    CHECK(wall.offset < 0);
    REQUIRE(wall.pixels > 20000);
    double sum2 = 0, expected2 = 0, worst = 0;
    std::size_t n = 0;
    for (int r = 0; r < f.labels.rows; ++r)
      for (int c = 0; c < f.labels.cols; ++c) {
        const std::uint16_t d = f.depth_mm.at<std::uint16_t>(r, c);
        if (!d || f.labels.at<std::uint16_t>(r, c) != wall.label()) continue;
        const Eigen::Vector3d p = kinect.back_project(c, r, d * 0.001).cast<double>();
        const double e = wall.normal.dot(p) - wall.offset;
        sum2 += e * e, ++n, worst = std::max(worst, std::abs(e));
        const double sd = kinect_expected_error_sd(model, p.z(), image.incidence_deg[image.index(c, r)]);
        expected2 += sd * sd;
      }
    REQUIRE(n == wall.pixels);
    const double rms = std::sqrt(sum2 / double(n));
    if (!noisy) {
      CHECK(worst < 0.0007);  // whole millimetres only: 0.5 mm along a ray up to 1.23 long
    } else {
      // Off-plane distance is the depth error times |n . ray| <= 1.
      CHECK(rms > 0.3 * std::sqrt(expected2 / double(n)));
      CHECK(rms < 1.05 * std::sqrt(expected2 / double(n)));
      CHECK(worst < 6 * kinect_expected_error_sd(model, 3.5, 80));
    }
  }
}

TEST_CASE("Simulate/StaircaseHasTheTreadsAndRisersAskedFor") {
  const CameraModel kinect = camera_by_name("kinect");
  for (int steps = 3; steps <= 7; ++steps) {
    CAPTURE(steps);
    StairsShape shape;
    shape.steps = steps;
    shape.rise = 0.17;
    shape.tread = 0.28;
    shape.width = 1.2;
    SceneModel s;
    s.polygons = build_floor(-6, 6, -1, 10, 1);
    for (ScenePolygon& p : place(build_stairs(shape, 2), 0, {0, 2.0, 0})) s.polygons.push_back(p);
    // Camera 1 m above the top tread, aimed at the staircase's middle.
    const double h = steps * shape.rise + 1.0, mid_y = 2.0 + steps * shape.tread / 2, mid_z = steps * shape.rise / 2;
    s.camera_from_world = camera_pose({0, 0, h}, 0, std::atan2(h - mid_z, mid_y) * 180 / kPi);
    const SensorFrame f = ideal_frame(raycast(s, kinect));
    std::map<std::uint16_t, std::string> role;
    for (const ScenePolygon& p : s.polygons) role[encode_label(p.object_id, p.surface_id)] = p.role;
    std::map<std::uint16_t, int> pixels;
    for (int r = 0; r < f.labels.rows; ++r)
      for (int c = 0; c < f.labels.cols; ++c) ++pixels[f.labels.at<std::uint16_t>(r, c)];
    int treads = 0, risers = 0;
    std::set<int> stair_objects;
    for (const auto& [label, n] : pixels) {
      if (label == 0 || n < 30) continue;
      REQUIRE(role.count(label));
      if (role[label] == "tread") ++treads, stair_objects.insert(label_object(label));
      if (role[label] == "riser") ++risers;
    }
    CHECK(treads == steps);
    CHECK(risers == steps);
    CHECK(stair_objects == std::set<int>{2});
    // Treads are parallel to the floor, risers perpendicular to it.
    const std::vector<SurfaceTruth> truth = surface_truth(s, f);
    for (const SurfaceTruth& t : truth) {
      const double c = std::abs(t.normal.dot(truth[0].normal));
      if (t.role == "tread") CHECK(c == doctest::Approx(1.0).epsilon(1e-9));
      if (t.role == "riser") CHECK(c == doctest::Approx(0.0).epsilon(1e-9));
    }
  }
  // Random staircases have 3 to 7 steps, each a riser and a tread, and vary.
  std::set<int> seen;
  for (std::uint32_t seed = 1; seed <= 40; ++seed) {
    const SceneModel s = random_scene("stairs", seed, seed);
    std::set<int> treads, risers;
    for (const ScenePolygon& p : s.polygons) {
      if (p.role == "tread") treads.insert(p.surface_id);
      if (p.role == "riser") risers.insert(p.surface_id);
    }
    CHECK(treads.size() == risers.size());
    CHECK(treads.size() >= 3);
    CHECK(treads.size() <= 7);
    seen.insert(int(treads.size()));
  }
  CHECK(seen.size() == 5);
}

TEST_CASE("Simulate/SameSeedGivesByteIdenticalFiles") {
  TempFolder a("a"), b("b"), c("c");
  DatasetOptions o;
  o.classes = {"stairs", "box", "roll_ramp"};
  o.count = 3;
  o.frames_per_instance = 2;
  o.seed = 42;
  o.camera = camera_by_name("kinect");
  o.out_dir = a.path.string();
  const std::vector<std::string> first = write_dataset(o);
  o.out_dir = b.path.string();
  const std::vector<std::string> second = write_dataset(o);
  o.seed = 43;
  o.out_dir = c.path.string();
  const std::vector<std::string> third = write_dataset(o);
  REQUIRE(first.size() == 3 * 3 * 3);
  REQUIRE(second.size() == first.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < first.size(); ++i) {
    CAPTURE(first[i]);
    const std::string bytes = file_bytes(first[i]);
    CHECK(bytes.size() > 0);
    CHECK(bytes == file_bytes(second[i]));
    differ += bytes != file_bytes(third[i]);
    CHECK(fs::relative(first[i], a.path) == fs::relative(second[i], b.path));
  }
  CHECK(differ == first.size());  // another seed: every file differs
  // The layout: <class>/<class>_<k>/<class>_<k>_1_<frame>_{depth,labels}.png, 2 frames per set.
  const FramePaths p = frame_paths(a.path.string(), "box", 2, 1);
  CHECK(p.depth == (a.path / "box" / "box_2" / "box_2_1_1_depth.png").string());
  CHECK(fs::exists(p.depth));
  CHECK(fs::exists(p.labels));
  CHECK(fs::exists(p.truth));
  CHECK_FALSE(fs::exists(frame_paths(a.path.string(), "box", 2, 2).depth));
  // The dataset tools read it unchanged: a full Kinect frame, one point per reading.
  const cv::Mat depth = read_depth_image(p.depth);
  const OrganizedCloud cloud = load_frame(p.depth);
  CHECK(cloud.width == 640);
  CHECK(cloud.height == 480);
  CHECK(cloud.valid_count() == std::size_t(cv::countNonZero(depth)));
  CHECK(cloud.valid_count() > 10000);
  // A frame in memory equals the one on disk.
  const SimulatedFrame f = simulate_frame("box", o.camera, 42, 2, 1);
  CHECK(cv::countNonZero(f.sensor.depth_mm != depth) == 0);
  CHECK(cv::countNonZero(f.sensor.labels != read_depth_image(p.labels)) == 0);
}

TEST_CASE("Simulate/KinectNoiseMatchesTheModelAt1mAnd3m") {
  const CameraModel kinect = camera_by_name("kinect");
  const KinectNoiseModel model;
  // Nguyen et al.: sigma_z(1 m) = 0.0012 + 0.0019 * 0.36 = 1.88 mm, sigma_z(3 m) = 14.04 mm.
  CHECK(kinect_axial_sigma(model, 1.0, 0) == doctest::Approx(0.001884).epsilon(1e-6));
  CHECK(kinect_axial_sigma(model, 3.0, 0) == doctest::Approx(0.014044).epsilon(1e-6));
  // Quantization z^2 / (8 * 580 * 0.075): 2.87 mm at 1 m, 25.9 mm at 3 m.
  CHECK(kinect_depth_step(model, 1.0) == doctest::Approx(0.0028736).epsilon(1e-4));
  CHECK(kinect_depth_step(model, 3.0) == doctest::Approx(0.025862).epsilon(1e-4));
  // White noise (every pixel independent) tests sigma and quantization on one frame.
  KinectNoiseModel white;
  white.high_frequency_share = 1;
  white.high_frequency_px = 0;
  for (double z : {1.0, 3.0}) {
    CAPTURE(z);
    const RaycastImage image = raycast(frontal_wall(z), kinect);
    // Central 200 x 200 pixels: within 10 degrees of the axis, true depth z everywhere.
    const Stats s = depth_error(apply_kinect_noise(image, white, 11), z, 100);
    REQUIRE(s.n == 40000);
    const double expected = kinect_expected_error_sd(white, z, 0);
    CHECK(s.sd == doctest::Approx(expected).epsilon(0.05));
    CHECK(std::abs(s.mean) < 0.15 * expected);
    // Readings come in disparity steps: neighbouring distinct values differ by the step.
    std::set<int> values;
    const SensorFrame f = apply_kinect_noise(image, white, 12);
    for (int r = 140; r < 340; ++r)
      for (int c = 220; c < 420; ++c) values.insert(f.depth_mm.at<std::uint16_t>(r, c));
    std::vector<int> v(values.begin(), values.end());
    REQUIRE(v.size() >= 3);
    const auto mid = std::lower_bound(v.begin(), v.end(), int(std::lround(z * 1000)));
    REQUIRE(mid != v.end());
    REQUIRE(mid + 1 != v.end());
    CHECK(double(*(mid + 1) - *mid) == doctest::Approx(kinect_depth_step(model, z) * 1000).epsilon(0.08));

    // The default model's correlated fields keep the per-pixel sigma: pooled
    // over 16 frames and all pixels, the RMS error about the true depth is the
    // model's (a field smooth over 40 px has about 15 independent values per
    // frame, so the pooled estimate is good to about 3.5 percent).
    double e2 = 0, x2 = 0;
    for (std::uint32_t seed = 1; seed <= 16; ++seed) {
      const SensorFrame g = apply_kinect_noise(image, model, seed);
      for (int r = 0; r < g.depth_mm.rows; ++r)
        for (int c = 0; c < g.depth_mm.cols; ++c) {
          const std::uint16_t d = g.depth_mm.at<std::uint16_t>(r, c);
          if (!d) continue;
          const double e = d * 0.001 - z, sd = kinect_expected_error_sd(model, z, image.incidence_deg[image.index(c, r)]);
          e2 += e * e, x2 += sd * sd;
        }
    }
    CHECK(std::sqrt(e2 / x2) == doctest::Approx(1.0).epsilon(0.10));
  }
  // Texture: white noise puts one-pixel level spikes (z[c-1] == z[c+1] != z[c])
  // everywhere; the default model, like a real Kinect, rarely (about 1.5
  // percent on the real desk of table_1_60, see bench_segquality).
  const RaycastImage image = raycast(frontal_wall(1.0), kinect);
  auto spikes = [&](const KinectNoiseModel& m) {
    const SensorFrame f = apply_kinect_noise(image, m, 3);
    std::size_t n = 0, k = 0;
    for (int r = 0; r < f.depth_mm.rows; ++r)
      for (int c = 1; c + 1 < f.depth_mm.cols; ++c) {
        const int a = f.depth_mm.at<std::uint16_t>(r, c - 1), b = f.depth_mm.at<std::uint16_t>(r, c), d = f.depth_mm.at<std::uint16_t>(r, c + 1);
        if (a && b && d) ++n, k += a == d && a != b;
      }
    return double(k) / double(n);
  };
  CHECK(spikes(white) > 0.10);
  CHECK(spikes(model) < 0.03);
  KinectNoiseModel bad;
  bad.high_frequency_share = 1.5;
  CHECK_THROWS_AS(apply_kinect_noise(image, bad, 1), std::invalid_argument);
}

TEST_CASE("Simulate/Sr3000NoiseMatchesTheModelAt2m") {
  const CameraModel sr3000 = camera_by_name("sr3000");
  const Sr3000NoiseModel model;
  CHECK(sr3000_axial_sigma(model, 2.0, 0) == doctest::Approx(0.010).epsilon(1e-9));
  const RaycastImage image = raycast(frontal_wall(2.0), sr3000);
  const Stats s = depth_error(apply_sr3000_noise(image, model, 3), 2.0, 30);
  REQUIRE(s.n == 3600);
  // Within 12 degrees of the axis: sigma grows by at most 1 / sqrt(cos 12 deg) = 1.011.
  CHECK(s.sd == doctest::Approx(0.0101).epsilon(0.06));
  CHECK(std::abs(s.mean) < 0.001);
}

TEST_CASE("Simulate/GrazingAnglesLoseTheirReadings") {
  const CameraModel kinect = camera_by_name("kinect");
  const KinectNoiseModel model;
  // The floor alone, camera 0.5 m up looking at the horizon: incidence runs
  // from 67 degrees at the image bottom to 90 at the horizon.
  SceneModel s;
  s.polygons = build_floor(-6, 6, -1, 10, 1);
  s.camera_from_world = camera_pose({0, 0, 0.5}, 0, 0);
  const RaycastImage image = raycast(s, kinect);
  const SensorFrame f = apply_kinect_noise(image, model, 9);
  std::size_t beyond = 0, beyond_read = 0, below = 0, below_read = 0, between = 0, between_read = 0;
  for (int r = 0; r < image.height; ++r)
    for (int c = 0; c < image.width; ++c) {
      const std::size_t i = image.index(c, r);
      if (image.depth[i] <= 0 || image.depth[i] > 4.5) continue;  // inside the operating range
      const bool read = f.depth_mm.at<std::uint16_t>(r, c) > 0;
      const float a = image.incidence_deg[i];
      if (a > 80) ++beyond, beyond_read += read;
      else if (a < 75) ++below, below_read += read;
      else ++between, between_read += read;
    }
  REQUIRE(beyond > 5000);
  REQUIRE(below > 5000);
  CHECK(beyond_read == 0);
  CHECK(below_read == below);
  // The linear ramp from 75 to 80 degrees keeps some readings, not all.
  CHECK(between_read > between / 5);
  CHECK(between_read < between * 4 / 5);
  // The SR3000 keeps readings to a steeper angle (ramp 80 to 87 degrees);
  // camera 0.3 m up so that the floor passes 87 degrees inside 7.3 m.
  s.camera_from_world = camera_pose({0, 0, 0.3}, 0, 0);
  const RaycastImage sr = raycast(s, camera_by_name("sr3000"));
  const SensorFrame g = apply_sr3000_noise(sr, Sr3000NoiseModel(), 9);
  std::size_t at78 = 0, at78_read = 0, past87 = 0, past87_read = 0;
  for (int r = 0; r < sr.height; ++r)
    for (int c = 0; c < sr.width; ++c) {
      const std::size_t i = sr.index(c, r);
      if (sr.depth[i] <= 0 || sr.depth[i] > 7.3) continue;
      const bool read = g.depth_mm.at<std::uint16_t>(r, c) > 0;
      if (sr.incidence_deg[i] > 76 && sr.incidence_deg[i] < 79) ++at78, at78_read += read;
      if (sr.incidence_deg[i] > 87) ++past87, past87_read += read;
    }
  REQUIRE(at78 > 100);
  REQUIRE(past87 > 10);
  CHECK(at78_read == at78);
  CHECK(past87_read == 0);
}

TEST_CASE("Simulate/KinectShadowsFallLeftOfObjectsAndSr3000EdgesFly") {
  const SceneModel s = box_before_wall();
  const CameraModel kinect = camera_by_name("kinect");
  RaycastOptions cast;
  cast.projector_shadows = true;
  const RaycastImage image = raycast(s, kinect, cast);
  const SensorFrame f = apply_kinect_noise(image, KinectNoiseModel(), 4);
  std::size_t shadowed = 0, wrong_side = 0, read_in_shadow = 0;
  for (int r = 0; r < image.height; ++r) {
    int box_left = image.width;
    for (int c = 0; c < image.width; ++c)
      if (image.object_id[image.index(c, r)] == 2) box_left = std::min(box_left, c);
    for (int c = 0; c < image.width; ++c) {
      if (!image.shadowed[image.index(c, r)]) continue;
      ++shadowed;
      wrong_side += c >= box_left;
      read_in_shadow += f.depth_mm.at<std::uint16_t>(r, c) > 0;
    }
  }
  // Box front at 1.2 m, wall at 3 m, baseline 7.5 cm: a band of about
  // f b (1/1.2 - 1/3) = 21 px, over the box's 270 rows or so.
  CHECK(shadowed > 3000);
  CHECK(shadowed < 10000);
  CHECK(wrong_side == 0);
  CHECK(read_in_shadow == 0);

  // SR3000: pixels on the box's outline read depths between box and wall
  // and belong to no surface.
  const CameraModel sr = camera_by_name("sr3000");
  const RaycastImage im = raycast(s, sr);
  const Sr3000NoiseModel model;
  const SensorFrame g = apply_sr3000_noise(im, model, 4);
  std::size_t mixed = 0, flying = 0, off_edge = 0;
  for (int r = 1; r + 1 < im.height; ++r)
    for (int c = 1; c + 1 < im.width; ++c) {
      const std::uint16_t d = g.depth_mm.at<std::uint16_t>(r, c);
      if (!d || g.labels.at<std::uint16_t>(r, c) != 0) continue;
      ++mixed;
      // Every mixed pixel sits on a depth jump of the ideal image.
      double lo = 1e9, hi = 0;
      for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc) {
          const double z = im.depth[im.index(c + dc, r + dr)];
          lo = std::min(lo, z), hi = std::max(hi, z);
        }
      off_edge += hi - lo < 0.5;
      const double z = d * 0.001;
      flying += z > lo + 0.1 && z < hi - 0.1;  // well away from both surfaces
    }
  CHECK(mixed > 100);
  CHECK(off_edge == 0);
  CHECK(flying > mixed / 4);
}

TEST_CASE("Simulate/BadInputIsRejected") {
  CHECK_THROWS_AS(random_scene("ladder", 1, 1), std::invalid_argument);
  CHECK_THROWS_AS(simulate_frame("stairs", camera_by_name("kinect"), 1, 0, 1), std::invalid_argument);
  CameraModel unknown = camera_by_name("kinect");
  unknown.name = "tof9000";
  CHECK_THROWS_AS(simulate_frame("stairs", unknown, 1, 1, 1), std::invalid_argument);
  CHECK_THROWS_AS(encode_label(66, 1), std::invalid_argument);
  CHECK_THROWS_AS(encode_label(1, 1000), std::invalid_argument);
  CHECK(encode_label(2, 13) == 2013);
  CHECK_THROWS_AS(make_polygon({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, 1, 1, "line"), std::invalid_argument);
  DatasetOptions o;
  o.classes = {"stairs"};
  o.count = 0;
  o.out_dir = "/tmp";
  CHECK_THROWS_AS(write_dataset(o), std::invalid_argument);
  o.count = 1;
  o.out_dir = "/proc/plocrl_no_such_folder";
  CHECK_THROWS_AS(write_dataset(o), InputError);
}

TEST_CASE("SegQuality/HooverMeasuresOnAHandMadeLabelPair") {
  // Truth: A = 1 (pixels 0-29), B = 2 (30-59), C = 3 (60-79), D = 4 (80-89),
  // E = 5 (90-99), then 5 pixels without truth (100-104).
  std::vector<int> truth(105, 0), machine(105, 0);
  for (int i = 0; i < 100; ++i) truth[std::size_t(i)] = i < 30 ? 1 : i < 60 ? 2 : i < 80 ? 3 : i < 90 ? 4 : 5;
  for (int i = 0; i < 29; ++i) machine[std::size_t(i)] = 10;       // A less one pixel: correct (29/30, 29/29)
  for (int i = 30; i < 45; ++i) machine[std::size_t(i)] = 11;      // B in two halves: over-segmented
  for (int i = 45; i < 60; ++i) machine[std::size_t(i)] = 12;
  for (int i = 60; i < 90; ++i) machine[std::size_t(i)] = 13;      // C and D together: under-segmented
  for (int i = 92; i < 97; ++i) machine[std::size_t(i)] = 14;      // half of E: E missed, 14 noise
  for (int i = 100; i < 105; ++i) machine[std::size_t(i)] = 15;    // no truth there: ignored
  const HooverResult r = hoover_compare(truth, machine, 0.8);
  CHECK(r.correct == std::vector<std::pair<int, int>>{{1, 10}});
  REQUIRE(r.over.size() == 1);
  CHECK(r.over[0].first == 2);
  CHECK(r.over[0].second == std::vector<int>{11, 12});
  REQUIRE(r.under.size() == 1);
  CHECK(r.under[0].first == 13);
  CHECK(r.under[0].second == std::vector<int>{3, 4});
  CHECK(r.missed == std::vector<int>{5});
  CHECK(r.noise == std::vector<int>{14});
  CHECK(r.truth_sizes.at(1) == 30);
  CHECK(r.machine_sizes.at(13) == 30);
  CHECK(r.machine_sizes.count(15) == 0);

  // Stricter tolerance: 29 of 30 pixels is no longer enough.
  const HooverResult strict = hoover_compare(truth, machine, 0.99);
  CHECK(strict.correct.empty());
  CHECK(strict.missed == std::vector<int>{1, 5});
  CHECK(strict.noise == std::vector<int>{10, 14});

  // Angle error over correct detections, sign-blind.
  const double a = 10 * kPi / 180;
  const std::map<int, Eigen::Vector3d> tn{{1, {0, 0, 1}}, {2, {1, 0, 0}}};
  const std::map<int, Eigen::Vector3d> mn{{10, {-std::sin(a), 0, -std::cos(a)}}, {11, {0, 1, 0}}};
  CHECK(mean_angle_error_deg(r, tn, mn) == doctest::Approx(10.0).epsilon(1e-9));
  CHECK(std::isnan(mean_angle_error_deg(strict, tn, mn)));

  // Truth regions of >= 15 pixels: A, B, C; A correctly detected.
  const DetectionRate d = detection_rate(r, 15);
  CHECK(d.truth_regions == 3);
  CHECK(d.correct == 1);

  // Machine label grid from regions.
  Region one, two;
  one.indices = {0, 2};
  two.indices = {3};
  CHECK(region_label_image({one, two}, 5) == std::vector<int>{1, 0, 1, 2, 0});
  CHECK_THROWS_AS(region_label_image({two}, 3), std::invalid_argument);
  CHECK_THROWS_AS(hoover_compare(truth, std::vector<int>(3, 0)), std::invalid_argument);
  CHECK_THROWS_AS(hoover_compare(truth, machine, 0.5), std::invalid_argument);
}

TEST_CASE("SegQuality/PerfectSegmentationOfASimulatedFrameScoresAllCorrect") {
  // The truth against itself: every region a correct detection, angle error 0.
  const SimulatedFrame f = simulate_frame("stairs", camera_by_name("sr3000"), 5, 1, 1);
  const std::vector<int> truth = reading_labels(f.sensor);
  const HooverResult r = hoover_compare(truth, truth);
  CHECK(r.correct.size() == r.truth_sizes.size());
  CHECK(r.correct.size() >= 5);
  CHECK(r.missed.empty());
  CHECK(r.noise.empty());
  CHECK(r.over.empty());
  CHECK(r.under.empty());
  std::map<int, Eigen::Vector3d> normals;
  for (const SurfaceTruth& s : f.surfaces) normals[s.label()] = s.normal;
  CHECK(mean_angle_error_deg(r, normals, normals) == doctest::Approx(0.0).epsilon(1e-9));
}

TEST_CASE("SegQuality/TruthRegionsAreConnectedPieces") {
  // 5 x 4 grid: label 7 in two pieces split by a column of label 2; a
  // diagonal touch joins (8-connectivity); 0 stays without truth.
  //   7 7 2 7 7
  //   7 7 2 0 7
  //   0 0 2 0 0
  //   0 9 0 0 0   (9 touches 2 only diagonally: its own region)
  const std::vector<int> truth{7, 7, 2, 7, 7, 7, 7, 2, 0, 7, 0, 0, 2, 0, 0, 0, 9, 0, 0, 0};
  const ConnectedTruth c = connected_truth(truth, 5, 4);
  CHECK(c.surface == std::vector<int>{0, 7, 2, 7, 9});
  CHECK(c.sizes == std::vector<std::size_t>{0, 4, 3, 3, 1});
  CHECK(c.labels == std::vector<int>{1, 1, 2, 3, 3, 1, 1, 2, 0, 3, 0, 0, 2, 0, 0, 0, 4, 0, 0, 0});
  // Diagonal neighbours of one label join.
  const ConnectedTruth d = connected_truth({5, 0, 0, 5}, 2, 2);
  CHECK(d.surface == std::vector<int>{0, 5});
  CHECK(d.sizes == std::vector<std::size_t>{0, 2});
  CHECK_THROWS_AS(connected_truth(truth, 4, 4), std::invalid_argument);
  // A simulated floor cut by a box: every piece is one truth region, the
  // pieces of a surface together hold exactly its readings.
  const SimulatedFrame f = simulate_frame("box", camera_by_name("sr3000"), 3, 1, 1);
  const std::vector<int> labels = reading_labels(f.sensor);
  const ConnectedTruth t = connected_truth(labels, f.sensor.labels.cols, f.sensor.labels.rows);
  std::map<int, std::size_t> by_surface;
  for (std::size_t k = 1; k < t.surface.size(); ++k) by_surface[t.surface[k]] += t.sizes[k];
  for (const SurfaceTruth& s : f.surfaces)
    if (s.pixels) CHECK(by_surface[s.label()] == std::size_t(std::count(labels.begin(), labels.end(), int(s.label()))));
}
