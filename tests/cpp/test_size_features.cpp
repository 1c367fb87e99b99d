// Absolute sizes of regions and region sets (size_features.hpp): constructed
// rectangles and boxes, the bins' edges, and real uw-objects crops.
#include "size_features.hpp"

#include "pipeline.hpp"

#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

using namespace plocrl;

namespace {

// A w x h rectangle sampled on a grid of `step`, edges included, turned by
// `rotation` and moved to `origin` (a camera-frame plane 1 m away).
std::vector<Point> rectangle(double w, double h, double step, const Eigen::Matrix3f& rotation, const Point& origin) {
  std::vector<Point> out;
  const int nx = int(std::lround(w / step)), ny = int(std::lround(h / step));
  for (int i = 0; i <= nx; ++i)
    for (int j = 0; j <= ny; ++j)
      out.push_back(origin + rotation * Point(float(i * w / nx), float(j * h / ny), 0.0f));
  return out;
}

Eigen::Matrix3f tilt() {
  return (Eigen::AngleAxisf(0.4f, Eigen::Vector3f::UnitX()) * Eigen::AngleAxisf(-0.7f, Eigen::Vector3f::UnitY()) *
          Eigen::AngleAxisf(0.3f, Eigen::Vector3f::UnitZ()))
      .toRotationMatrix();
}

double relative_error(double got, double want) { return std::abs(got - want) / want; }

std::vector<const std::vector<Point>*> pointers(const std::vector<std::vector<Point>>& parts) {
  std::vector<const std::vector<Point>*> out;
  for (const auto& p : parts) out.push_back(&p);
  return out;
}

struct CropSize {
  SetSize all;                // every region of the crop
  RegionSize largest_region;  // by area
};

CropSize crop_size(const std::string& relative) {
  SegmentParams params;
  params.min_region_size_base = 10;  // the report's base for household objects
  const Segmentation seg = segment_file(std::string(PLOCRL_SHARED_DATA) + "/uw-objects/" + relative, FrameOptions(),
                                        NormalOptions(), params);
  std::vector<std::vector<Point>> parts;
  for (const Region& r : seg.regions) parts.push_back(region_points(seg.cloud, r));
  REQUIRE(!parts.empty());
  CropSize out;
  out.all = set_size(pointers(parts));
  for (const auto& p : parts) {
    const RegionSize s = region_size(p);
    if (s.area > out.largest_region.area) out.largest_region = s;
  }
  return out;
}

}  // namespace

TEST_CASE("SizeFeatures/RectangleExtentsAndArea") {
  for (const Eigen::Matrix3f& rot : {Eigen::Matrix3f(Eigen::Matrix3f::Identity()), tilt()}) {
    const RegionSize s = region_size(rectangle(0.2, 0.1, 0.005, rot, Point(-0.1f, 0.05f, 1.0f)));
    CHECK(relative_error(s.extents(0), 0.2) < 0.01);
    CHECK(relative_error(s.extents(1), 0.1) < 0.01);
    CHECK(s.extents(2) < 1e-4);
    CHECK(relative_error(s.area, 0.02) < 0.01);
  }
}

TEST_CASE("SizeFeatures/AreaIsTheOutlineArea") {
  // A disc of radius 5 cm sampled on a 2 mm grid: its hull's area is about
  // pi r² (a little less: the hull goes through the outermost samples).
  std::vector<Point> disc;
  for (int i = -25; i <= 25; ++i)
    for (int j = -25; j <= 25; ++j)
      if (i * i + j * j <= 625) disc.push_back(Point(0.002f * i, 0.002f * j, 0.8f));
  const RegionSize s = region_size(disc);
  const double pi_r2 = 3.14159265358979 * 0.05 * 0.05;
  CHECK(s.area < pi_r2);
  CHECK(relative_error(s.area, pi_r2) < 0.02);
  CHECK(relative_error(s.extents(0), 0.1) < 0.01);
  CHECK(relative_error(s.extents(1), 0.1) < 0.01);
}

TEST_CASE("SizeFeatures/PolygonArea") {
  const std::vector<Eigen::Vector2d> ccw = {{0, 0}, {2, 0}, {2, 1}, {0, 1}};
  CHECK(polygon_area(ccw) == doctest::Approx(2.0));
  CHECK(polygon_area({ccw.rbegin(), ccw.rend()}) == doctest::Approx(-2.0));
  CHECK(polygon_area({{0, 0}, {1, 1}}) == 0.0);
}

TEST_CASE("SizeFeatures/SetOfTwoFacesOfABox") {
  // Two faces of a 0.3 x 0.2 x 0.1 m box meeting at an edge: the front
  // (0.3 x 0.2, in the xy plane) and the top (0.3 x 0.1, in the xz plane).
  std::vector<std::vector<Point>> faces;
  faces.push_back(rectangle(0.3, 0.2, 0.005, Eigen::Matrix3f::Identity(), Point(0, 0, 1.0f)));
  const Eigen::Matrix3f to_xz = Eigen::AngleAxisf(float(M_PI / 2), Eigen::Vector3f::UnitX()).toRotationMatrix();
  faces.push_back(rectangle(0.3, 0.1, 0.005, to_xz, Point(0, 0, 1.0f)));
  const SetSize s = set_size(pointers(faces));
  CHECK(s.regions == 2);
  CHECK(relative_error(s.area, 0.06 + 0.03) < 0.01);
  // The covariance box of an L-shaped point set is not always the tight
  // box, but it contains every point, so it is at least the box's size.
  CHECK(s.extents(0) >= 0.3 - 1e-3);
  CHECK(s.extents(0) <= 0.37);
  CHECK(s.extents(1) >= 0.1 - 1e-3);
  CHECK(s.extents(0) >= s.extents(1));
  CHECK(s.extents(1) >= s.extents(2));
  CHECK(s.extents(2) > 0.05);  // not flat: the top face sticks out of the front's plane

  // Given sizes are used as given (a scene passes its cached ones).
  std::vector<RegionSize> sizes = {region_size(faces[0]), region_size(faces[1])};
  sizes[1].area = 1.0;
  CHECK(set_size(pointers(faces), sizes).area == doctest::Approx(1.0 + sizes[0].area));
}

TEST_CASE("SizeFeatures/RegionListedTwiceCountsTwice") {
  const std::vector<Point> r = rectangle(0.2, 0.1, 0.01, Eigen::Matrix3f::Identity(), Point(0, 0, 1.0f));
  const SetSize s = set_size({&r, &r});
  CHECK(s.regions == 2);
  CHECK(relative_error(s.area, 0.04) < 0.01);
  CHECK(relative_error(s.extents(0), 0.2) < 0.01);
}

TEST_CASE("SizeFeatures/BadInput") {
  CHECK_THROWS_AS(region_size({Point(0, 0, 1), Point(0.1f, 0, 1)}), std::invalid_argument);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  CHECK_THROWS_AS(region_size({Point(0, 0, 1), Point(0.1f, 0, 1), Point(nan, 0, 1)}), std::invalid_argument);
  CHECK_THROWS_AS(set_size(std::vector<const std::vector<Point>*>{}), std::invalid_argument);
  CHECK_THROWS_AS(set_size({nullptr}), std::invalid_argument);
  const std::vector<Point> r = rectangle(0.2, 0.1, 0.01, Eigen::Matrix3f::Identity(), Point(0, 0, 1.0f));
  CHECK_THROWS_AS(set_size({&r}, {}), std::invalid_argument);
  CHECK_THROWS_AS(length_bin(-0.01), std::invalid_argument);
  CHECK_THROWS_AS(area_bin(std::numeric_limits<double>::infinity()), std::invalid_argument);
}

TEST_CASE("SizeFeatures/Bins") {
  const auto& lengths = length_bin_names();
  REQUIRE(lengths.size() == 12);
  CHECK(lengths.front() == "0-1cm");
  CHECK(lengths[5] == "8-12cm");
  CHECK(lengths.back() == "64cm+");
  CHECK(lengths[length_bin(0.0)] == "0-1cm");
  CHECK(lengths[length_bin(0.10)] == "8-12cm");
  CHECK(lengths[length_bin(0.12)] == "12-16cm");  // an edge goes up
  CHECK(lengths[length_bin(0.25)] == "24-32cm");
  CHECK(lengths[length_bin(5.0)] == "64cm+");
  const auto& areas = area_bin_names();
  REQUIRE(areas.size() == 12);
  CHECK(areas[5] == "64-144cm2");
  CHECK(areas.back() == "4096cm2+");
  CHECK(areas[area_bin(0.02)] == "144-256cm2");  // 200 cm²
  // A square of side in length bin k has its area in area bin k.
  for (double side : {0.005, 0.015, 0.05, 0.1, 0.2, 0.4, 0.7}) CHECK(area_bin(side * side) == length_bin(side));
}

TEST_CASE("SizeFeatures/RealCropsCerealBoxLargerThanMug") {
  // Crops without masks: the regions include some table and background,
  // but a crop is the object's bounding box, so it scales with the object.
  const CropSize box = crop_size("cereal_box/cereal_box_1/cereal_box_1_1_105_depthcrop.png");
  const CropSize mug = crop_size("coffee_mug/coffee_mug_1/coffee_mug_1_1_15_depthcrop.png");
  MESSAGE("cereal box set d1 " << box.all.extents(0) << " area " << box.all.area << " largest " << box.largest_region.area
                               << "; mug set d1 " << mug.all.extents(0) << " area " << mug.all.area << " largest "
                               << mug.largest_region.area);
  CHECK(box.all.extents(0) > mug.all.extents(0));
  CHECK(box.all.extents(1) > mug.all.extents(1));
  CHECK(box.all.area > mug.all.area);
  CHECK(box.largest_region.area > 2 * mug.largest_region.area);
  // Plausible sizes for tabletop objects seen from about a metre.
  CHECK(box.all.extents(0) > 0.15);
  CHECK(box.all.extents(0) < 1.0);
  CHECK(mug.all.extents(0) > 0.05);
  CHECK(mug.all.extents(0) < 0.4);
}
