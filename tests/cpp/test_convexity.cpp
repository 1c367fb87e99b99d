// Convex and concave edges between planar regions (convexity.hpp):
// constructed masses and normals of a box's edge, the strip along it, a
// stair step's inner corner, a box standing on a table, parallel planes; and the faces of a
// ray-cast box with masses from their points.
#include "convexity.hpp"

#include "synthetic_scenes.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

using namespace plocrl;

namespace {

using V = Eigen::Vector3d;

// Camera frame: x right, y down, z forward; the camera is the origin.
// A box's top at y = 0.3 (below the camera) over z in [1, 1.3], and its
// front face at z = 1 from y = 0.3 down to 0.5.
const V top_mass(0, 0.3, 1.15), up(0, -1, 0);
const V front_mass(0, 0.4, 1.0), toward_camera(0, 0, -1);

// The mean point of each ground-truth label of a rendered cloud.
std::map<int, V> label_masses(const OrganizedCloud& cloud, const std::vector<int>& labels) {
  std::map<int, V> sum;
  std::map<int, int> n;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (labels[i] <= 0) continue;
    sum.try_emplace(labels[i], V::Zero()).first->second += cloud.points[i].cast<double>();
    ++n[labels[i]];
  }
  for (auto& [l, s] : sum) s /= n[l];
  return sum;
}

}  // namespace

TEST_CASE("Convexity/BoxEdgeIsConvex") {
  const EdgeShape e = edge_shape(top_mass, up, front_mass, toward_camera);
  CHECK(e.kind == EdgeKind::convex);
  CHECK(e.angle == doctest::Approx(90).epsilon(1e-9));
  CHECK(e.elevation_ab < -30);  // the front lies below the top's plane
  CHECK(e.elevation_ba < -30);  // the top lies behind the front's plane
  // Commutative, and the same with normals given pointing away.
  CHECK(edge_shape(front_mass, toward_camera, top_mass, up).kind == EdgeKind::convex);
  CHECK(edge_shape(top_mass, -up, front_mass, -toward_camera).kind == EdgeKind::convex);
}

TEST_CASE("Convexity/CreaseStripIsConvex") {
  // The narrow strip segmentation leaves along the box's edge, its normal
  // halfway between the two faces': its mass lies almost on the front
  // face's plane, so only one elevation is clearly negative.
  const V strip(0, 0.302, 1.002), halfway = (up + toward_camera).normalized();
  const EdgeShape e = edge_shape(front_mass, toward_camera, strip, halfway);
  CHECK(e.elevation_ab == doctest::Approx(-1.17).epsilon(0.01));
  CHECK(e.elevation_ba < -40);
  CHECK(e.kind == EdgeKind::convex);
  CHECK(edge_shape(top_mass, up, strip, halfway).kind == EdgeKind::convex);
}

TEST_CASE("Convexity/StairInnerCornerIsConcave") {
  // A tread at y = 0.5 over z in [1, 1.3], the riser above its back edge.
  const V tread(0, 0.5, 1.15), riser(0, 0.4, 1.3);
  const EdgeShape e = edge_shape(tread, up, riser, toward_camera);
  CHECK(e.kind == EdgeKind::concave);
  CHECK(e.elevation_ab > 30);
  CHECK(e.elevation_ba > 30);
  CHECK(edge_shape(riser, toward_camera, tread, up).kind == EdgeKind::concave);
}

TEST_CASE("Convexity/BoxOnTableIsNeither") {
  // The table runs from in front of the box's face to behind it: the face
  // lies above the table, the table's mass behind the face's plane. The
  // two views disagree, so no answer (the sum test would say convex).
  const V table(0, 0.5, 1.4), face(0, 0.4, 1.0);
  const EdgeShape e = edge_shape(table, up, face, toward_camera);
  CHECK(e.elevation_ab > 0);
  CHECK(e.elevation_ba < 0);
  CHECK(e.kind == EdgeKind::neither);
}

TEST_CASE("Convexity/ParallelPlanesAreNeither") {
  // A tread and the next one down, 2 cm lower and tilted 10 degrees.
  const V tilted(0, -std::cos(10 * 3.14159265358979323846 / 180), -std::sin(10 * 3.14159265358979323846 / 180));
  const EdgeShape e = edge_shape(V(0, 0.5, 1.0), up, V(0, 0.52, 1.3), tilted);
  CHECK(e.angle == doctest::Approx(10).epsilon(1e-6));
  CHECK(e.kind == EdgeKind::neither);
  CHECK(edge_shape(V(0, 0.5, 1.0), up, V(0, 0.52, 1.3), up).angle == doctest::Approx(0));
}

TEST_CASE("Convexity/RenderedBox") {
  synthetic::Scene scene(camera_by_name("kinect"), 1.0, 35);
  const int floor = scene.add_horizontal(0.0, -2, 2, 0.3, 2.6);
  const int front = scene.add_facing(1.3, -0.2, 0.2, 0.0, 0.3);
  const int top = scene.add_horizontal(0.3, -0.2, 0.2, 1.3, 1.6);
  const int wall = scene.add_facing(2.6, -2, 2, 0.0, 3.0);
  std::vector<int> labels;
  const OrganizedCloud cloud = scene.render(&labels, 1.5);
  std::map<int, V> m = label_masses(cloud, labels);
  const V world_up = scene.direction_to_camera({0, 1, 0}), facing = scene.direction_to_camera({0, 0, -1});
  CHECK(edge_shape(m[front], facing, m[top], world_up).kind == EdgeKind::convex);
  CHECK(edge_shape(m[floor], world_up, m[wall], facing).kind == EdgeKind::concave);
  CHECK(edge_shape(m[top], world_up, m[floor], world_up).kind == EdgeKind::neither);
}

TEST_CASE("Convexity/BadInput") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(edge_shape(top_mass, V::Zero(), front_mass, up), std::invalid_argument);
  CHECK_THROWS_AS(edge_shape(top_mass, up, top_mass, toward_camera), std::invalid_argument);
  CHECK_THROWS_AS(edge_shape(V(nan, 0, 1), up, front_mass, toward_camera), std::invalid_argument);
  ConvexityParams bad;
  bad.margin_deg = -1;
  CHECK_THROWS_AS(edge_shape(top_mass, up, front_mass, toward_camera, bad), std::invalid_argument);
  CHECK(std::string(edge_kind_name(EdgeKind::concave)) == "concave");
}
