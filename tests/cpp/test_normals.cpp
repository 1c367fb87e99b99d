// Normal estimation on synthetic surfaces with known normals.
#include "frame.hpp"
#include "normals.hpp"
#include "synthetic_scenes.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

using namespace plocrl;
using plocrl::synthetic::Scene;

namespace {

double angle_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180.0 / 3.14159265358979323846;
}

}  // namespace

TEST_CASE("Normals/TiltedPlaneWithinOneDegree") {
  // A floor seen from 1.2 m, pitched 40 degrees down: exact depths.
  Scene scene(camera_by_name("kinect"), 1.2, 40.0);
  scene.add_horizontal(0.0, -5, 5, 0.0, 10.0);
  const OrganizedCloud cloud = scene.render(nullptr, 0.0, false);
  const std::vector<Point> normals = estimate_normals(cloud);
  REQUIRE(normals.size() == cloud.size());
  const Eigen::Vector3d up = scene.direction_to_camera({0, 1, 0});
  std::size_t checked = 0;
  double worst = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!cloud.valid(i)) continue;
    REQUIRE(is_valid(normals[i]));
    CHECK(normals[i].norm() == doctest::Approx(1.0).epsilon(1e-5));
    CHECK(normals[i].dot(cloud.points[i]) < 0);  // toward the camera
    worst = std::max(worst, angle_deg(normals[i].cast<double>(), up));
    ++checked;
  }
  CHECK(checked > 200000);
  CHECK(worst < 1.0);
}

TEST_CASE("Normals/NoisyPlaneMedianWithinTwoDegrees") {
  Scene scene(camera_by_name("kinect"), 1.2, 40.0);
  scene.add_horizontal(0.0, -5, 5, 0.0, 10.0);
  const OrganizedCloud cloud = scene.render(nullptr, 0.5, true);
  const std::vector<Point> normals = estimate_normals(cloud);
  const Eigen::Vector3d up = scene.direction_to_camera({0, 1, 0});
  std::vector<double> err;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (is_valid(normals[i])) err.push_back(angle_deg(normals[i].cast<double>(), up));
  REQUIRE(err.size() > 200000);
  std::nth_element(err.begin(), err.begin() + err.size() / 2, err.end());
  CHECK(err[err.size() / 2] < 2.0);
}

TEST_CASE("Normals/DoNotSmearAcrossDepthEdges") {
  // Two walls facing the camera, 1.0 m and 1.6 m away, meeting at x = 0 in
  // the image: every wall point's normal is the wall's, right up to the edge.
  Scene scene(camera_by_name("kinect"), 0.0, 0.0);
  scene.add_facing(1.0, -3, 0.0, -3, 3);
  scene.add_facing(1.6, 0.0, 3, -3, 3);
  const OrganizedCloud cloud = scene.render(nullptr, 0.0, false);
  const std::vector<Point> normals = estimate_normals(cloud);
  const Eigen::Vector3d toward(0, 0, -1);
  int edge_points = 0;
  for (int r = 10; r < 470; ++r) {
    for (int c = 300; c < 340; ++c) {  // the band around the depth edge
      const std::size_t i = std::size_t(cloud.index(c, r));
      if (!cloud.valid(i)) continue;
      REQUIRE(is_valid(normals[i]));
      CHECK(angle_deg(normals[i].cast<double>(), toward) < 1.0);
      ++edge_points;
    }
  }
  CHECK(edge_points > 15000);
}

TEST_CASE("Normals/InvalidAndIsolatedPointsHaveNone") {
  OrganizedCloud cloud(20, 20);
  cloud.at(10, 10) = Point(0, 0, 1);
  const std::vector<Point> normals = estimate_normals(cloud);
  for (const Point& n : normals) CHECK(!is_valid(n));
  CHECK(estimate_normals(OrganizedCloud()).empty());
  NormalOptions bad;
  bad.radius = 0;
  CHECK_THROWS_AS(estimate_normals(cloud, bad), std::invalid_argument);
}

TEST_CASE("Normals/SmoothingKeepsPlanesAndReducesNoise") {
  Scene scene(camera_by_name("kinect"), 1.2, 40.0);
  scene.add_horizontal(0.0, -5, 5, 0.0, 10.0);
  const OrganizedCloud cloud = scene.render(nullptr, 1.0, true);
  NormalOptions smooth;
  smooth.smoothing = true;
  const std::vector<Point> raw = estimate_normals(cloud), smoothed = estimate_normals(cloud, smooth);
  const Eigen::Vector3d up = scene.direction_to_camera({0, 1, 0});
  double raw_sum = 0, smooth_sum = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!is_valid(raw[i]) || !is_valid(smoothed[i])) continue;
    raw_sum += angle_deg(raw[i].cast<double>(), up);
    smooth_sum += angle_deg(smoothed[i].cast<double>(), up);
    ++n;
  }
  REQUIRE(n > 200000);
  CHECK(smooth_sum < 0.9 * raw_sum);
  CHECK(smooth_sum / double(n) < 3.0);
}

TEST_CASE("Normals/KernelBuildsAgreeBitForBit") {
  // The baseline and AVX2 builds of the kernel must give the same floats:
  // on a real frame, a real crop and a noisy synthetic scene, for the
  // default radius (unrolled) and others (generic loops), with smoothing.
  using detail::NormalsKernel;
  if (!detail::normals_avx2_available()) {
    MESSAGE("no AVX2 on this CPU: only the baseline kernel runs");
    OrganizedCloud cloud(3, 3);
    CHECK_THROWS_AS(detail::estimate_normals_with(cloud, NormalOptions(), NormalsKernel::avx2), std::invalid_argument);
    return;
  }
  const std::string data = PLOCRL_SHARED_DATA;
  std::vector<OrganizedCloud> clouds = {
      load_frame(data + "/uw-scenes/table_1/table_1_60_depth.png"),
      load_frame(data + "/uw-objects/cereal_box/cereal_box_1/cereal_box_1_1_193_depthcrop.png")};
  Scene scene(camera_by_name("kinect"), 1.2, 40.0);
  scene.add_horizontal(0.0, -5, 5, 0.0, 10.0);
  clouds.push_back(scene.render(nullptr, 1.0, true));
  for (int radius : {3, 1, 2, 5}) {
    for (bool smoothing : {false, true}) {
      NormalOptions options;
      options.radius = radius;
      options.smoothing = smoothing;
      for (const OrganizedCloud& cloud : clouds) {
        const std::vector<Point> a = detail::estimate_normals_with(cloud, options, NormalsKernel::baseline);
        const std::vector<Point> b = detail::estimate_normals_with(cloud, options, NormalsKernel::avx2);
        REQUIRE(a.size() == b.size());
        std::size_t valid = 0;
        for (const Point& n : a) valid += is_valid(n);
        CHECK(valid > cloud.size() / 4);  // a real comparison, not of NaNs
        CHECK(std::memcmp(a.data(), b.data(), a.size() * sizeof(Point)) == 0);
      }
    }
  }
}
