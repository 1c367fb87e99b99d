// Convex hull, diameter and width (report 4.1.2): known shapes, degenerate
// inputs, a brute-force cross-check, a tilted disc through region_hull, and
// the interior filter against the chain alone on random and real regions.
#include "hull.hpp"
#include "obb.hpp"
#include "pipeline.hpp"

#include <doctest/doctest.h>
#include <Eigen/Geometry>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

using namespace plocrl;
using Vec2 = Eigen::Vector2d;

namespace {

double signed_area(const std::vector<Vec2>& h) {
  double a = 0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    const Vec2& p = h[i];
    const Vec2& q = h[(i + 1) % h.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return a / 2;
}

double brute_diameter(const std::vector<Vec2>& h) {
  double best = 0;
  for (const Vec2& a : h)
    for (const Vec2& b : h) best = std::max(best, (a - b).norm());
  return best;
}

// Width by definition: the minimum over directions of the projection range,
// sampled finely (the minimum is attained at an edge normal, so sample those too).
double brute_width(const std::vector<Vec2>& h) {
  double best = 1e300;
  auto range = [&](const Vec2& dir) {
    double lo = 1e300, hi = -1e300;
    for (const Vec2& p : h) {
      lo = std::min(lo, p.dot(dir));
      hi = std::max(hi, p.dot(dir));
    }
    return hi - lo;
  };
  for (std::size_t i = 0; i < h.size(); ++i) {
    const Vec2 e = h[(i + 1) % h.size()] - h[i];
    best = std::min(best, range(Vec2(-e.y(), e.x()).normalized()));
  }
  return best;
}

}  // namespace

TEST_CASE("Hull/SquareHasFourCounterClockwiseVertices") {
  std::vector<Vec2> points = {{1, 1}, {0, 0}, {1, 0}, {0, 1}, {0.5, 0.5}, {0.2, 0.7}};
  const std::vector<Vec2> hull = convex_hull_2d(points);
  REQUIRE(hull.size() == 4);
  CHECK(hull[0] == Vec2(0, 0));  // lexicographically smallest first
  CHECK(hull[1] == Vec2(1, 0));
  CHECK(hull[2] == Vec2(1, 1));
  CHECK(hull[3] == Vec2(0, 1));
  CHECK(signed_area(hull) == doctest::Approx(1.0));
}

TEST_CASE("Hull/CollinearAndDuplicatePointsAreDropped") {
  // Points on every edge of a 2 x 1 rectangle, corners repeated.
  std::vector<Vec2> points;
  for (int i = 0; i <= 4; ++i) {
    points.emplace_back(0.5 * i, 0);
    points.emplace_back(0.5 * i, 1);
    points.emplace_back(0.5 * i, 0);
  }
  points.emplace_back(0, 0.5);
  points.emplace_back(2, 0.5);
  const std::vector<Vec2> hull = convex_hull_2d(points);
  CHECK(hull.size() == 4);
  CHECK(signed_area(hull) == doctest::Approx(2.0));

  // All collinear: the two ends; all equal: one point; none: none.
  const std::vector<Vec2> line = convex_hull_2d({{0, 0}, {3, 3}, {1, 1}, {2, 2}, {1, 1}});
  REQUIRE(line.size() == 2);
  CHECK(line[0] == Vec2(0, 0));
  CHECK(line[1] == Vec2(3, 3));
  CHECK(convex_hull_2d({{2, 5}, {2, 5}, {2, 5}}).size() == 1);
  CHECK(convex_hull_2d({}).empty());
  CHECK_THROWS_AS(convex_hull_2d({{0, 0}, {1, 0}, {0, std::nan("")}}), std::invalid_argument);
}

TEST_CASE("Hull/DiameterAndWidthOfATwoByOneRectangle") {
  const std::vector<Vec2> hull = convex_hull_2d({{0, 0}, {2, 0}, {2, 1}, {0, 1}, {1, 0.5}});
  CHECK(hull_diameter(hull) == doctest::Approx(std::sqrt(5.0)).epsilon(1e-12));
  CHECK(hull_width(hull) == doctest::Approx(1.0).epsilon(1e-12));

  // Rotated by 30 degrees and moved: same numbers.
  const Eigen::Rotation2Dd R(M_PI / 6);
  std::vector<Vec2> moved;
  for (const Vec2& p : hull) moved.push_back(R * p + Vec2(-3, 7));
  const std::vector<Vec2> moved_hull = convex_hull_2d(moved);
  CHECK(hull_diameter(moved_hull) == doctest::Approx(std::sqrt(5.0)).epsilon(1e-12));
  CHECK(hull_width(moved_hull) == doctest::Approx(1.0).epsilon(1e-12));
}

TEST_CASE("Hull/TriangleWidthIsItsSmallestHeight") {
  // Sides 3, 4, 5: heights 4, 3 and 12/5; the width is the smallest, 2.4.
  const std::vector<Vec2> hull = convex_hull_2d({{0, 0}, {3, 0}, {0, 4}});
  REQUIRE(hull.size() == 3);
  CHECK(hull_width(hull) == doctest::Approx(2.4).epsilon(1e-12));
  CHECK(hull_diameter(hull) == doctest::Approx(5.0).epsilon(1e-12));
}

TEST_CASE("Hull/DegenerateHullsHaveZeroWidth") {
  CHECK(hull_width({}) == 0.0);
  CHECK(hull_diameter({}) == 0.0);
  CHECK(hull_width({Vec2(1, 1)}) == 0.0);
  CHECK(hull_diameter({Vec2(1, 1)}) == 0.0);
  const std::vector<Vec2> segment = convex_hull_2d({{0, 0}, {3, 4}, {1.5, 2}});
  CHECK(hull_width(segment) == 0.0);
  CHECK(hull_diameter(segment) == doctest::Approx(5.0));
}

TEST_CASE("Hull/CalipersAgreeWithBruteForceOnRandomClouds") {
  std::mt19937 rng(42);
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<Vec2> points;
    const double sx = 0.1 + trial * 0.05;  // from round to elongated
    for (int i = 0; i < 200; ++i) points.emplace_back(sx * gauss(rng), gauss(rng));
    const std::vector<Vec2> hull = convex_hull_2d(points);
    REQUIRE(hull.size() >= 3);
    CHECK(signed_area(hull) > 0);
    int outside = 0;  // points strictly right of some hull edge
    for (std::size_t i = 0; i < hull.size(); ++i)
      for (const Vec2& p : points) {
        const Vec2 e = hull[(i + 1) % hull.size()] - hull[i];
        const Vec2 d = p - hull[i];
        outside += e.x() * d.y() - e.y() * d.x() < -1e-12;
      }
    CHECK(outside == 0);
    CHECK(hull_diameter(hull) == doctest::Approx(brute_diameter(hull)).epsilon(1e-12));
    CHECK(hull_width(hull) == doctest::Approx(brute_width(hull)).epsilon(1e-12));
  }
}

TEST_CASE("Hull/TiltedDiscGivesDiameterTwiceTheRadius") {
  const double r = 0.15;
  const Eigen::Matrix3f R =
      Eigen::AngleAxisf(0.9f, Eigen::Vector3f(0.3f, -1.0f, 0.5f).normalized()).toRotationMatrix();
  const Point centre(0.2f, -0.1f, 1.3f);
  std::vector<Point> disc;
  for (int ring = 1; ring <= 10; ++ring)
    for (int k = 0; k < 12 * ring; ++k) {
      const double a = 2 * M_PI * k / (12 * ring), rr = r * ring / 10;
      disc.push_back(R * Point(float(rr * std::cos(a)), float(rr * std::sin(a)), 0.0f) + centre);
    }
  const OrientedBox box = fit_obb(disc);
  const RegionHull hull = region_hull(disc, box);
  CHECK(hull.diameter == doctest::Approx(2 * r).epsilon(0.01));
  CHECK(hull.width == doctest::Approx(2 * r).epsilon(0.01));
  CHECK(hull.points2d.size() == 120);  // the outer ring, nothing inside
  REQUIRE(hull.points3d.size() == hull.points2d.size());
  const Eigen::Vector3f normal = R.col(2);
  for (const Point& p : hull.points3d) {
    CHECK(std::abs((p - centre).dot(normal)) < 1e-5f);            // back in the disc's plane
    CHECK((p - centre).norm() == doctest::Approx(r).epsilon(1e-4));  // on the rim
  }
}

TEST_CASE("Hull/RegionHullOfAThickSlabUsesTheTwoLargestAxes") {
  // A 0.4 x 0.2 x 0.05 slab: the hull is the 0.4 x 0.2 rectangle, the
  // thickness is projected away.
  std::vector<Point> slab;
  const Eigen::Matrix3f R = Eigen::AngleAxisf(0.5f, Eigen::Vector3f::UnitY()).toRotationMatrix();
  for (int i = 0; i <= 8; ++i)
    for (int j = 0; j <= 4; ++j)
      for (int k = 0; k <= 2; ++k)
        slab.push_back(R * Point(0.05f * i - 0.2f, 0.05f * j - 0.1f, 0.025f * k - 0.025f));
  const RegionHull hull = region_hull(slab, fit_obb(slab));
  CHECK(hull.points2d.size() == 4);
  CHECK(hull.diameter == doctest::Approx(std::sqrt(0.4 * 0.4 + 0.2 * 0.2)).epsilon(1e-5));
  CHECK(hull.width == doctest::Approx(0.2).epsilon(1e-5));
  CHECK_THROWS_AS(region_hull({Point(0, 0, 1), Point(1, 0, 1)}, OrientedBox{}), std::invalid_argument);
}

TEST_CASE("Hull/RealDeskPatchDiameterIsItsLongerDiagonal") {
  // table_1 frame 10, the bare desk patch of OBB/RealDeskPatchIsThin. A
  // pixel rectangle on a plane is a quadrilateral in 3-D (a homography keeps
  // lines), so the hull's diameter is the longer diagonal between the
  // corners' 3-D points (each from the median depth of a 5 x 5 window).
  const std::string file = std::string(PLOCRL_SHARED_DATA) + "/uw-scenes/table_1/table_1_10_depth.png";
  const cv::Mat depth = cv::imread(file, cv::IMREAD_UNCHANGED);
  REQUIRE(depth.type() == CV_16UC1);
  auto back_project = [](int col, int row, float z) {
    return Point((float(col + 1) - 320.0f) * z / 570.3f, (float(row + 1) - 240.0f) * z / 570.3f, z);
  };
  auto corner = [&](int col, int row) {
    std::vector<unsigned short> window;
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx) window.push_back(depth.at<unsigned short>(row + dy, col + dx));
    std::nth_element(window.begin(), window.begin() + 12, window.end());
    REQUIRE(window[12] > 0);
    return back_project(col, row, window[12] / 1000.0f);
  };
  const int left = 270, right = 349, top = 340, bottom = 389;
  std::vector<Point> points;
  for (int row = top; row <= bottom; ++row)
    for (int col = left; col <= right; ++col)
      if (const unsigned short d = depth.at<unsigned short>(row, col)) points.push_back(back_project(col, row, d / 1000.0f));
  REQUIRE(points.size() > 3000);
  const RegionHull hull = region_hull(points, fit_obb(points));
  const double diagonal = std::max((corner(left, top) - corner(right, bottom)).norm(),
                                   (corner(right, top) - corner(left, bottom)).norm());
  MESSAGE("desk patch hull: " << hull.points2d.size() << " vertices, diameter " << hull.diameter << " m, width "
                              << hull.width << " m, longer diagonal " << diagonal << " m");
  CHECK(hull.diameter == doctest::Approx(diagonal).epsilon(0.03));
  CHECK(hull.width < hull.diameter);
  CHECK(hull.width > 0.5 * hull.diameter);  // 80 x 50 pixels seen obliquely: not a sliver
}

TEST_CASE("Hull/InteriorFilterKeepsTheChainsResult") {
  // Bit for bit the chain's hull on all the points, for clouds round,
  // elongated, on a grid (many collinear and duplicate points), in a thin
  // sliver and far from the origin; the filter drops most of a large cloud.
  std::mt19937 rng(7);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_int_distribution<int> cell(0, 30);
  for (int trial = 0; trial < 200; ++trial) {
    CAPTURE(trial);
    std::vector<Vec2> points;
    const int n = 64 + trial * 20;
    for (int i = 0; i < n; ++i) {
      switch (trial % 4) {
        case 0: points.emplace_back(gauss(rng), gauss(rng)); break;
        case 1: points.emplace_back(0.01 * gauss(rng), 3.0 * gauss(rng)); break;
        case 2: points.emplace_back(0.01 * cell(rng), 0.02 * cell(rng)); break;
        default: points.emplace_back(1000.0 + 1e-3 * gauss(rng), -500.0 + 1e-6 * gauss(rng)); break;
      }
    }
    const std::vector<Vec2> chain = monotone_chain(points);
    const std::vector<Vec2> hull = convex_hull_2d(points);
    REQUIRE(hull.size() == chain.size());
    for (std::size_t i = 0; i < hull.size(); ++i) {
      CHECK(hull[i].x() == chain[i].x());
      CHECK(hull[i].y() == chain[i].y());
    }
    if (trial % 4 == 0 && n > 1000) CHECK(drop_interior_points(points).size() < points.size() / 5);
  }
}

TEST_CASE("Hull/InteriorFilterKeepsTheChainsResultOnRealRegions") {
  // Every region of two table_1 frames, projected as region_hull projects.
  int regions = 0;
  std::size_t kept = 0, total = 0;
  for (int frame : {10, 60}) {
    const std::string file = std::string(PLOCRL_SHARED_DATA) + "/uw-scenes/table_1/table_1_" + std::to_string(frame) + "_depth.png";
    const Segmentation seg = segment_file(file, FrameOptions(), NormalOptions(), SegmentParams());
    for (const Region& r : seg.regions) {
      const std::vector<Point> points = region_points(seg.cloud, r);
      if (points.size() < 3) continue;
      const std::vector<Vec2> flat = obb_plane_points(points, fit_obb(points));
      const std::vector<Vec2> chain = monotone_chain(flat);
      const std::vector<Vec2> hull = convex_hull_2d(flat);
      REQUIRE(hull.size() == chain.size());
      for (std::size_t i = 0; i < hull.size(); ++i) REQUIRE((hull[i].array() == chain[i].array()).all());
      kept += drop_interior_points(flat).size();
      total += flat.size();
      ++regions;
    }
  }
  MESSAGE(regions << " regions, the filter keeps " << kept << " of " << total << " points");
  CHECK(regions > 20);
  CHECK(kept < total / 4);
}
