// The baseline's depth descriptor and SVM: a synthetic
// plane with a known normal and size, determinism on a real crop, and the
// SVM on a separable toy problem.
#include "descriptor.hpp"
#include "pipeline.hpp"
#include "svm_baseline.hpp"

#include <doctest/doctest.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

using namespace plocrl;

namespace {

constexpr double kPi = 3.14159265358979323846;

// An organized grid of points on a plane through `centre` with unit normal
// n (toward the camera at the origin): cols x rows points spaced `step`.
OrganizedCloud plane_cloud(const Point& centre, const Point& n, int cols, int rows, float step) {
  const Point e1 = n.unitOrthogonal();
  const Point e2 = n.cross(e1).normalized();
  OrganizedCloud cloud(cols, rows);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c)
      cloud.at(c, r) = centre + (float(c) - (cols - 1) / 2.0f) * step * e1 + (float(r) - (rows - 1) / 2.0f) * step * e2;
  return cloud;
}

Point unit_normal(double azimuth_deg, double tilt_deg) {
  const double a = azimuth_deg * kPi / 180, t = tilt_deg * kPi / 180;
  return Point(float(std::sin(t) * std::cos(a)), float(std::sin(t) * std::sin(a)), float(-std::cos(t)));
}

std::string uw_crop(const std::string& rel) { return std::string(PLOCRL_SHARED_DATA) + "/uw-objects/" + rel; }

}  // namespace

TEST_CASE("Descriptor/LayoutMatchesNames") {
  DescriptorOptions o;
  CHECK(descriptor_size(o) == 8 * 6 + 6 + 13);
  const auto names = descriptor_names(o);
  REQUIRE(names.size() == descriptor_size(o));
  CHECK(names.front() == "normal_t0_p0");
  CHECK(names[48] == "relative_0");
  CHECK(names[54] == "obb_d1");
  CHECK(names[57] == "point_count");
  CHECK(names[60] == "largest_region_fraction");
  CHECK(names[61] == "robust_d1");
  CHECK(names[64] == "depth_median");
  CHECK(names.back() == "sum_z2");
  o.tilt_bins = 0;
  CHECK_THROWS_AS(descriptor_size(o), std::invalid_argument);
}

TEST_CASE("Descriptor/NormalAngles") {
  const NormalAngles facing = normal_angles(Point(0, 0, -1));
  CHECK(facing.azimuth == doctest::Approx(0));
  CHECK(facing.tilt == doctest::Approx(0));
  const NormalAngles a = normal_angles(unit_normal(112.5, 40));
  CHECK(a.azimuth == doctest::Approx(112.5).epsilon(1e-5));
  CHECK(a.tilt == doctest::Approx(40).epsilon(1e-5));
  CHECK(normal_angles(Point(0, -1, 0)).azimuth == doctest::Approx(-90));
  CHECK(normal_angles(Point(0, -1, 0)).tilt == doctest::Approx(90));
}

TEST_CASE("Descriptor/SyntheticPlaneOneBin") {
  // Azimuth 112.5 (bin 6 of 8 over [-180, 180)), tilt 40 (bin 2 of 6 over
  // [0, 90]): both mid-bin, so estimation noise cannot move a normal.
  const Point n = unit_normal(112.5, 40);
  const OrganizedCloud cloud = plane_cloud(Point(0, 0, 1.5f), n, 81, 61, 0.005f);  // 0.4 x 0.3 m
  SegmentParams params;
  params.min_region_size_base = 10;
  const Segmentation seg = segment_cloud(cloud, NormalOptions(), params);
  REQUIRE(seg.regions.size() == 1);
  const DescriptorOptions o;
  const std::vector<double> d = descriptor(seg.cloud, seg.normals, seg.regions, o);
  REQUIRE(d.size() == descriptor_size(o));
  const std::size_t expected_bin = 6 * 6 + 2;
  CHECK(d[expected_bin] == doctest::Approx(1.0));
  CHECK(std::accumulate(d.begin(), d.begin() + 48, 0.0) == doctest::Approx(1.0));
  CHECK(d[48] == doctest::Approx(1.0));  // every normal within 30 degrees of the plane's
  CHECK(d[54] == doctest::Approx(0.4).epsilon(1e-3));
  CHECK(d[55] == doctest::Approx(0.3).epsilon(1e-3));
  CHECK(d[56] == doctest::Approx(0.0).epsilon(1e-4));
  CHECK(d[57] == 81 * 61);
  CHECK(d[58] == 1);
  CHECK(d[59] == doctest::Approx(double(seg.regions[0].size()) / (81 * 61)));
  CHECK(d[60] == doctest::Approx(d[59]));
  CHECK(d[59] > 0.9);
  // 5th-95th percentile of a uniform grid: 0.9 of each side.
  CHECK(d[61] == doctest::Approx(0.36).epsilon(0.02));
  CHECK(d[62] == doctest::Approx(0.27).epsilon(0.02));
  CHECK(d[63] == doctest::Approx(0.0).epsilon(1e-4));
  CHECK(d[64] == doctest::Approx(1.5).epsilon(1e-3));  // symmetric about the centre
  double sum_z2 = 0, zmin = 1e9, zmax = -1e9;
  for (const Point& p : cloud.points) {
    sum_z2 += double(p.z()) * p.z();
    zmin = std::min(zmin, double(p.z()));
    zmax = std::max(zmax, double(p.z()));
  }
  CHECK(d[65] == doctest::Approx(0.9 * (zmax - zmin)).epsilon(0.03));
  CHECK(d[66] == doctest::Approx(sum_z2).epsilon(1e-6));
}

TEST_CASE("Descriptor/RobustExtentsIgnoreStrayPoints") {
  const Point n = unit_normal(0, 10);
  OrganizedCloud cloud = plane_cloud(Point(0, 0, 1), n, 41, 41, 0.005f);  // 0.2 x 0.2 m
  for (int c = 0; c < 10; ++c) cloud.at(c, 0) = Point(0.5f + 0.01f * c, 0.3f, 2.5f);  // far background, 10 of 1681
  const std::vector<Point> normals(cloud.size(), n);
  const std::vector<double> d = descriptor(cloud, normals, {});
  CHECK(d[54] > 1.0);  // the plain OBB spans the stray points
  CHECK(d[61] == doctest::Approx(0.18).epsilon(0.05));
  CHECK(d[62] == doctest::Approx(0.18).epsilon(0.05));
  CHECK(d[64] == doctest::Approx(1.0).epsilon(0.01));
}

TEST_CASE("Descriptor/NoRegionsNoRelativeHistogram") {
  const Point n = unit_normal(-45, 20);
  const OrganizedCloud cloud = plane_cloud(Point(0, 0, 1), n, 21, 21, 0.01f);
  const std::vector<Point> normals(cloud.size(), n);
  const std::vector<double> d = descriptor(cloud, normals, {});
  CHECK(d[3 * 6 + 1] == doctest::Approx(1.0));  // azimuth -45: bin 3; tilt 20: bin 1
  CHECK(std::accumulate(d.begin() + 48, d.begin() + 54, 0.0) == 0.0);
  CHECK(d[58] == 0);
  CHECK(d[60] == 0);
}

TEST_CASE("Descriptor/BadInput") {
  OrganizedCloud two(2, 1);
  two.points = {Point(0, 0, 1), Point(0.1f, 0, 1)};
  CHECK_THROWS_AS(descriptor(two, std::vector<Point>(2, Point(0, 0, -1)), {}), std::invalid_argument);
  const OrganizedCloud plane = plane_cloud(Point(0, 0, 1), Point(0, 0, -1), 5, 5, 0.01f);
  CHECK_THROWS_AS(descriptor(plane, std::vector<Point>(3, Point(0, 0, -1)), {}), std::invalid_argument);
}

TEST_CASE("Descriptor/RealCropDeterministic") {
  SegmentParams params;
  params.min_region_size_base = 10;
  const std::string path = uw_crop("cereal_box/cereal_box_1/cereal_box_1_1_5_depthcrop.png");
  const Segmentation a = segment_file(path, FrameOptions(), NormalOptions(), params);
  const Segmentation b = segment_file(path, FrameOptions(), NormalOptions(), params);
  const std::vector<double> da = descriptor(a.cloud, a.normals, a.regions);
  const std::vector<double> db = descriptor(b.cloud, b.normals, b.regions);
  CHECK(da == db);
  CHECK(std::accumulate(da.begin(), da.begin() + 48, 0.0) == doctest::Approx(1.0));
  CHECK(da[57] == double(a.cloud.valid_count()));
  // A tabletop crop: the points span tens of centimetres, not metres.
  CHECK(da[54] > 0.1);
  CHECK(da[54] < 3.0);
  CHECK(da[54] >= da[55]);
  CHECK(da[55] >= da[56]);
}

TEST_CASE("SvmBaseline/SeparableToyProblem") {
  // Three well-separated Gaussian blobs in 4-D, one feature constant.
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.3);
  const std::vector<std::vector<double>> centres = {{0, 0, 0}, {4, 0, 1}, {0, 5, -2}};
  std::vector<std::vector<double>> train, test;
  std::vector<int> train_y, test_y, folds;
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 40; ++i) {
      std::vector<double> v = {centres[std::size_t(k)][0] + noise(rng), centres[std::size_t(k)][1] + noise(rng),
                               centres[std::size_t(k)][2] + noise(rng), 7.0};
      if (i < 30) {
        train.push_back(v);
        train_y.push_back(10 + k);
        folds.push_back(i % 2);
      } else {
        test.push_back(v);
        test_y.push_back(10 + k);
      }
    }
  const SvmClassifier svm = SvmClassifier::train(train, train_y, folds);
  CHECK(svm.dimension() == 4);
  CHECK(svm.choice().folds == 2);
  CHECK(svm.choice().cv_accuracy == doctest::Approx(1.0));
  int hits = 0;
  for (std::size_t i = 0; i < test.size(); ++i) hits += svm.predict(test[i]) == test_y[i];
  CHECK(hits == int(test.size()));

  // Same data, same choice and predictions.
  const SvmClassifier again = SvmClassifier::train(train, train_y, folds);
  CHECK(again.choice().c == svm.choice().c);
  CHECK(again.choice().gamma == svm.choice().gamma);
  for (const auto& v : test) CHECK(again.predict(v) == svm.predict(v));

  // Without fold ids: round-robin folds.
  const SvmClassifier round_robin = SvmClassifier::train(train, train_y);
  CHECK(round_robin.choice().folds == 3);
}

TEST_CASE("SvmBaseline/NotSeparableByScaleAlone") {
  // Classes differ only in a feature a thousand times larger than the
  // others' noise: standardisation must keep the small informative one.
  std::vector<std::vector<double>> x;
  std::vector<int> y;
  for (int i = 0; i < 40; ++i) {
    x.push_back({1000.0 * (i % 7), (i % 2) ? 1.0 : -1.0});
    y.push_back(i % 2);
  }
  const SvmClassifier svm = SvmClassifier::train(x, y);
  CHECK(svm.predict({3000.0, 0.9}) == 1);
  CHECK(svm.predict({3000.0, -0.9}) == 0);
}

TEST_CASE("SvmBaseline/BadInput") {
  const std::vector<std::vector<double>> x = {{0, 1}, {1, 0}, {2, 2}};
  CHECK_THROWS_AS(SvmClassifier::train({}, {}), std::invalid_argument);
  CHECK_THROWS_AS(SvmClassifier::train(x, {1, 1, 1}), std::invalid_argument);            // one class
  CHECK_THROWS_AS(SvmClassifier::train(x, {1, 2}), std::invalid_argument);               // label count
  CHECK_THROWS_AS(SvmClassifier::train({{0, 1}, {1}}, {1, 2}), std::invalid_argument);   // ragged
  CHECK_THROWS_AS(SvmClassifier::train({{0, NAN}, {1, 0}}, {1, 2}), std::invalid_argument);
  CHECK_THROWS_AS(SvmClassifier::train(x, {1, 2, 1}, {0, 1}), std::invalid_argument);    // fold count
  SvmOptions bad;
  bad.c_values = {-1};
  CHECK_THROWS_AS(SvmClassifier::train(x, {1, 2, 1}, {}, bad), std::invalid_argument);
  const SvmClassifier svm = SvmClassifier::train(x, {1, 2, 1});
  CHECK_THROWS_AS(svm.predict({1.0}), std::invalid_argument);
}
