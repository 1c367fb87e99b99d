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
  // The baseline, AVX2 and AVX-512 builds of the kernel must give the same
  // floats: on a real frame, a real crop and a noisy synthetic scene, for
  // the default radius (unrolled) and others (generic loops), with
  // smoothing. A build the CPU lacks must be refused, not run.
  using detail::NormalsKernel;
  std::vector<NormalsKernel> builds;
  if (detail::normals_avx2_available()) builds.push_back(NormalsKernel::avx2);
  if (detail::normals_avx512_available()) builds.push_back(NormalsKernel::avx512);
  OrganizedCloud tiny(3, 3);
  if (!detail::normals_avx2_available())
    CHECK_THROWS_AS(detail::estimate_normals_with(tiny, NormalOptions(), NormalsKernel::avx2), std::invalid_argument);
  if (!detail::normals_avx512_available())
    CHECK_THROWS_AS(detail::estimate_normals_with(tiny, NormalOptions(), NormalsKernel::avx512), std::invalid_argument);
  if (builds.empty()) {
    MESSAGE("neither AVX2 nor AVX-512 on this CPU: only the baseline kernel runs");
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
        std::size_t valid = 0;
        for (const Point& n : a) valid += is_valid(n);
        CHECK(valid > cloud.size() / 4);  // a real comparison, not of NaNs
        for (NormalsKernel build : builds) {
          const std::vector<Point> b = detail::estimate_normals_with(cloud, options, build);
          REQUIRE(a.size() == b.size());
          CHECK(std::memcmp(a.data(), b.data(), a.size() * sizeof(Point)) == 0);
        }
      }
    }
  }
}

namespace {

// A plain implementation of the method in normals.hpp, straight from its
// description: per point, loops over its window in double precision, no
// box sums, no ring, no vectors. The fast kernel must agree with it.
struct PlainSums {
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  int n = 0;
  void add(const Point& p) { s += p.cast<double>(), ++n; }
  Eigen::Vector3d mean() const { return s / n; }
};

bool plain_jump(float a, float b, double factor) {
  if (!std::isfinite(a) || !std::isfinite(b)) return false;
  return std::abs(double(a) - double(b)) > factor * double(std::min(a, b));
}

// Line means of the window through p: column c + k (vertical = false) or
// row r + k; false when the line has no valid point.
bool plain_line_mean(const OrganizedCloud& cloud, int c, int r, int R, bool vertical, int k, Eigen::Vector3d& m) {
  PlainSums s;
  for (int t = -R; t <= R; ++t) {
    const int cc = vertical ? c + t : c + k, rr = vertical ? r + k : r + t;
    if (cc < 0 || rr < 0 || cc >= cloud.width || rr >= cloud.height) continue;
    const Point& q = cloud.points[std::size_t(cloud.index(cc, rr))];
    if (is_valid(q)) s.add(q);
  }
  if (s.n == 0) return false;
  m = s.mean();
  return true;
}

// The tangent of one direction with the crease rule (45 degrees, ratio 4).
Eigen::Vector3d plain_chord(const OrganizedCloud& cloud, int c, int r, int R, bool vertical, const Eigen::Vector3d& centre,
                            const Eigen::Vector3d& before, const Eigen::Vector3d& after) {
  const Eigen::Vector3d a = centre - before, b = after - centre;
  const double ab = a.dot(b);
  if ((ab > 0 && ab * ab >= 0.5 * a.squaredNorm() * b.squaredNorm()) || R < 2) return after - before;
  auto bend = [&](int sign) {
    Eigen::Vector3d outer;
    if (!plain_line_mean(cloud, c, r, R, vertical, sign * R, outer)) return std::numeric_limits<double>::infinity();
    const Eigen::Vector3d dir = (outer - centre).normalized();
    double sum = 0;
    for (int k = 1; k < R; ++k) {
      Eigen::Vector3d m;
      if (plain_line_mean(cloud, c, r, R, vertical, sign * k, m)) sum += (m - centre).cross(dir).squaredNorm();
    }
    return sum;
  };
  const double before_bend = bend(-1), after_bend = bend(+1);
  if (before_bend * 4 < after_bend) return a;
  if (after_bend * 4 < before_bend) return b;
  return after - before;
}

std::vector<Point> plain_normals(const OrganizedCloud& cloud, const NormalOptions& o) {
  const int w = cloud.width, h = cloud.height, R = o.radius;
  const double f = o.depth_change_factor;
  std::vector<Point> out(cloud.size(), invalid_point());
  auto at = [&](int c, int r) {
    return (c < 0 || r < 0 || c >= w || r >= h) ? invalid_point() : cloud.points[std::size_t(cloud.index(c, r))];
  };
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      const Point p = at(c, r);
      if (!is_valid(p)) continue;
      // A depth jump between any point of the window and its right or lower neighbour?
      bool jumps = false;
      for (int dr = -R; dr <= R && !jumps; ++dr)
        for (int dc = -R; dc <= R && !jumps; ++dc) {
          const Point q = at(c + dc, r + dr);
          jumps = plain_jump(q.z(), at(c + dc + 1, r + dr).z(), f) || plain_jump(q.z(), at(c + dc, r + dr + 1).z(), f);
        }
      // Half windows (left, right, up, down) and centre lines, gated near jumps.
      PlainSums left, right, up, down, col, row;
      for (int dr = -R; dr <= R; ++dr)
        for (int dc = -R; dc <= R; ++dc) {
          const Point q = at(c + dc, r + dr);
          if (!is_valid(q)) continue;
          if (jumps && !(std::abs(double(q.z()) - double(p.z())) <= f * double(p.z()) * std::max(std::abs(dc), std::abs(dr))))
            continue;
          (dc < 0 ? left : dc > 0 ? right : col).add(q);
          (dr < 0 ? up : dr > 0 ? down : row).add(q);
        }
      if (left.n + right.n + col.n - 1 < o.min_valid_neighbours) continue;
      const bool has_l = left.n > 0, has_r = right.n > 0, has_u = up.n > 0, has_d = down.n > 0;
      if ((!has_l && !has_r) || (!has_u && !has_d)) continue;
      const Eigen::Vector3d C = col.mean(), M = row.mean();
      Eigen::Vector3d tu, tv;
      if (!jumps && has_l && has_r)
        tu = plain_chord(cloud, c, r, R, false, C, left.mean(), right.mean());
      else
        tu = (has_r ? right.mean() : C) - (has_l ? left.mean() : C);
      if (!jumps && has_u && has_d)
        tv = plain_chord(cloud, c, r, R, true, M, up.mean(), down.mean());
      else
        tv = (has_d ? down.mean() : M) - (has_u ? up.mean() : M);
      Eigen::Vector3d n = tu.cross(tv);
      if (!(n.norm() > 1e-6 * tu.norm() * tv.norm()) || n.norm() == 0) continue;
      n.normalize();
      if (n.dot(p.cast<double>()) > 0) n = -n;
      out[std::size_t(cloud.index(c, r))] = n.cast<float>();
    }
  }
  return out;
}

}  // namespace

TEST_CASE("Normals/FastKernelMatchesPlainImplementation") {
  // The box-sum kernel against plain per-point loops in double: the same
  // points get a normal, and the normals agree to rounding. Threshold tests
  // (crease, gate, chord choice) may flip on a few points where a value
  // sits on the threshold within float rounding.
  const std::string data = PLOCRL_SHARED_DATA;
  Scene scene(camera_by_name("kinect"), 1.2, 40.0);
  scene.add_horizontal(0.0, -5, 5, 0.0, 10.0);
  struct Case {
    OrganizedCloud cloud;
    int radius;
  };
  std::vector<Case> cases;
  cases.push_back({load_frame(data + "/uw-scenes/table_1/table_1_60_depth.png"), 3});
  cases.push_back({load_frame(data + "/uw-objects/cereal_box/cereal_box_1/cereal_box_1_1_193_depthcrop.png"), 3});
  cases.push_back({load_frame(data + "/uw-objects/cereal_box/cereal_box_1/cereal_box_1_1_193_depthcrop.png"), 2});
  cases.push_back({scene.render(nullptr, 1.0, true), 3});
  for (const Case& k : cases) {
    NormalOptions options;
    options.radius = k.radius;
    const std::vector<Point> fast = estimate_normals(k.cloud, options), plain = plain_normals(k.cloud, options);
    std::size_t both = 0, only_one = 0, close = 0;
    std::vector<double> errors;
    for (std::size_t i = 0; i < fast.size(); ++i) {
      const bool a = is_valid(fast[i]), b = is_valid(plain[i]);
      if (a != b) ++only_one;
      if (!a || !b) continue;
      ++both;
      const double e = angle_deg(fast[i].cast<double>(), plain[i].cast<double>());
      errors.push_back(e);
      close += e < 0.05;
    }
    INFO("cloud " << k.cloud.width << "x" << k.cloud.height << ", radius " << k.radius << ": " << both << " in both, "
                  << only_one << " in one only, " << close << " within 0.05 deg");
    REQUIRE(both > k.cloud.size() / 4);
    CHECK(double(only_one) < 1e-3 * double(both));
    CHECK(double(close) > 0.998 * double(both));
    std::sort(errors.begin(), errors.end());
    CHECK(errors[errors.size() / 2] < 0.005);
  }
}
