// Which regions touch (adjacency.hpp): ray-cast boxes and stairs with their
// ground-truth labels as the label grid (faces that meet, faces across a
// depth jump, regions far apart, a seam of unassigned pixels, the points
// next to an edge that convexity.hpp judges it by), and the regions our
// segmentation finds on the same box.
#include "adjacency.hpp"

#include "convexity.hpp"
#include "pipeline.hpp"
#include "synthetic_scenes.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <map>
#include <stdexcept>
#include <vector>

using namespace plocrl;

namespace {

// The renderer's labels (1, 2, ...; 0 = nothing) as a label grid (0-based; -1).
std::vector<int> truth_grid(const std::vector<int>& labels) {
  std::vector<int> out(labels.size());
  std::transform(labels.begin(), labels.end(), out.begin(), [](int l) { return l - 1; });
  return out;
}

// The contacts of labels a and b (1-based, as the renderer numbers them); 0 if none.
std::size_t contacts(const std::vector<RegionContact>& cs, int a, int b) {
  const int lo = std::min(a, b) - 1, hi = std::max(a, b) - 1;
  for (const RegionContact& c : cs)
    if (c.a == lo && c.b == hi) return c.contacts;
  return 0;
}

// A 0.4 x 0.3 x 0.3 m box (front and top faces) on a floor, a wall 1 m
// behind it; the Kinect 1 m above the floor, pitched down 35 degrees, with
// its noise (1.5 mm at 1 m) and whole millimetres.
struct BoxScene {
  synthetic::Scene scene{camera_by_name("kinect"), 1.0, 35};
  int floor, front, top, wall;
  std::vector<int> labels;
  OrganizedCloud cloud;
  BoxScene() {
    floor = scene.add_horizontal(0.0, -2, 2, 0.3, 2.6);
    front = scene.add_facing(1.3, -0.2, 0.2, 0.0, 0.3);
    top = scene.add_horizontal(0.3, -0.2, 0.2, 1.3, 1.6);
    wall = scene.add_facing(2.6, -2, 2, 0.0, 3.0);
    cloud = scene.render(&labels, 1.5);
  }
};

}  // namespace

TEST_CASE("Adjacency/BoxFacesTouchEachOtherAndTheFloor") {
  const BoxScene s;
  const std::vector<RegionContact> cs = region_contacts(s.cloud, truth_grid(s.labels));
  // The front and top meet along the box's 40 cm front edge, some 190
  // pixels wide in the image: every boundary pixel on either side counts.
  CHECK(contacts(cs, s.front, s.top) > 300);
  CHECK(contacts(cs, s.front, s.floor) > 300);  // the box stands on the floor
  CHECK(contacts(cs, s.floor, s.wall) > 300);   // the floor runs to the wall
  for (const RegionContact& c : cs) CHECK(c.a < c.b);
  CHECK(std::is_sorted(cs.begin(), cs.end(),
                       [](const RegionContact& x, const RegionContact& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; }));
}

TEST_CASE("Adjacency/DepthJumpIsNoContact") {
  // Behind the top's back edge the camera sees the floor 0.3 m lower and
  // farther away, next to it in the image: neighbours, not adjacent.
  const BoxScene s;
  const std::vector<RegionContact> cs = region_contacts(s.cloud, truth_grid(s.labels));
  CHECK(contacts(cs, s.top, s.floor) == 0);
  CHECK(contacts(cs, s.top, s.wall) == 0);
  CHECK(contacts(cs, s.front, s.wall) == 0);
}

TEST_CASE("Adjacency/PanelInFrontOfPanel") {
  // Two facing panels that overlap in the image, 30 cm apart in depth.
  synthetic::Scene scene(camera_by_name("kinect"), 1.0, 0);
  const int near = scene.add_facing(1.2, -0.2, 0.1, 0.8, 1.2);
  const int far = scene.add_facing(1.5, 0.0, 0.4, 0.7, 1.3);
  std::vector<int> labels;
  const OrganizedCloud cloud = scene.render(&labels, 1.5);
  const std::vector<RegionContact> cs = region_contacts(cloud, truth_grid(labels));
  CHECK(contacts(cs, near, far) == 0);
  CHECK(cs.empty());
}

TEST_CASE("Adjacency/FarApart") {
  synthetic::Scene scene(camera_by_name("kinect"), 1.0, 0);
  const int left = scene.add_facing(1.2, -0.5, -0.3, 0.8, 1.2);
  const int right = scene.add_facing(1.2, 0.3, 0.5, 0.8, 1.2);
  std::vector<int> labels;
  const OrganizedCloud cloud = scene.render(&labels);
  CHECK(contacts(region_contacts(cloud, truth_grid(labels)), left, right) == 0);
}

TEST_CASE("Adjacency/StairStep") {
  // A tread, the riser above its back edge, the next tread on top: each
  // tread touches the riser, the two treads do not touch each other.
  synthetic::Scene scene(camera_by_name("kinect"), 1.0, 35);
  const int lower = scene.add_horizontal(0.0, -0.4, 0.4, 1.0, 1.3);
  const int riser = scene.add_facing(1.3, -0.4, 0.4, 0.0, 0.18);
  const int upper = scene.add_horizontal(0.18, -0.4, 0.4, 1.3, 1.6);
  std::vector<int> labels;
  const OrganizedCloud cloud = scene.render(&labels, 1.5);
  const std::vector<RegionContact> cs = region_contacts(cloud, truth_grid(labels));
  CHECK(contacts(cs, lower, riser) > 300);
  CHECK(contacts(cs, riser, upper) > 300);
  CHECK(contacts(cs, lower, upper) == 0);
}

TEST_CASE("Adjacency/SeamWithinTheGap") {
  // Unassign the box front's pixels within `width` rows of the top face,
  // as region growing leaves a crease: a 2-pixel seam is bridged, a
  // 4-pixel one is not (gap 2).
  const BoxScene s;
  const std::vector<int> truth = truth_grid(s.labels);
  const auto with_seam = [&](int width) {
    std::vector<int> labels = truth;
    for (int r = 0; r < s.cloud.height; ++r)
      for (int c = 0; c < s.cloud.width; ++c) {
        if (labels[std::size_t(s.cloud.index(c, r))] != s.front - 1) continue;
        for (int k = 1; k <= width; ++k)
          if (r - k >= 0 && truth[std::size_t(s.cloud.index(c, r - k))] == s.top - 1)
            labels[std::size_t(s.cloud.index(c, r))] = -1;
      }
    return contacts(region_contacts(s.cloud, labels), s.front, s.top);
  };
  CHECK(adjacent(RegionContact{0, 1, with_seam(2)}));
  CHECK(with_seam(4) == 0);
}

TEST_CASE("Adjacency/SegmentedBox") {
  // Our own regions of the same frame: the seams region growing leaves at
  // the box's creases are within the gap.
  const BoxScene s;
  const Segmentation seg = segment_cloud(s.cloud, NormalOptions(), SegmentParams());
  std::vector<std::vector<int>> indices;
  std::map<int, std::vector<int>> by_truth;  // truth label -> region indices
  for (std::size_t j = 0; j < seg.regions.size(); ++j) {
    indices.push_back(seg.regions[j].indices);
    std::map<int, std::size_t> votes;
    for (int i : seg.regions[j].indices) ++votes[s.labels[std::size_t(i)]];
    by_truth[std::max_element(votes.begin(), votes.end(), [](auto& x, auto& y) { return x.second < y.second; })->first]
        .push_back(int(j));
  }
  const std::vector<RegionContact> cs = region_contacts(seg.cloud, label_grid(seg.cloud.size(), indices));
  const auto touching = [&](int truth_a, int truth_b) {
    for (const RegionContact& c : cs)
      for (int a : by_truth[truth_a])
        for (int b : by_truth[truth_b])
          if (adjacent(c) && ((c.a == a && c.b == b) || (c.a == b && c.b == a))) return true;
    return false;
  };
  REQUIRE(!by_truth[s.front].empty());
  REQUIRE(!by_truth[s.top].empty());
  CHECK(touching(s.front, s.top));
  CHECK(touching(s.front, s.floor));
  CHECK_FALSE(touching(s.top, s.floor));
}

TEST_CASE("Adjacency/NearEdgePointsJudgeTheBoxOnTheFloor") {
  // A box 1 m in front of the camera's foot on a floor that runs 2.5 m on
  // behind it: the floor's mass lies behind the front face's plane while
  // the face stands above the floor, so whole masses give no verdict.
  // Next to the box's bottom edge the camera sees only floor in front of
  // it: concave. The near points lie within a few centimetres of the edge
  // (the band is 12 pixels; a pixel spans about 2 mm here, more on the
  // face seen at a slant).
  synthetic::Scene scene(camera_by_name("kinect"), 1.0, 35);
  const int floor = scene.add_horizontal(0.0, -2, 2, 0.3, 3.5);
  const int front = scene.add_facing(1.0, -0.2, 0.2, 0.0, 0.3);
  const int top = scene.add_horizontal(0.3, -0.2, 0.2, 1.0, 1.3);
  std::vector<int> labels;
  const OrganizedCloud cloud = scene.render(&labels, 1.5);
  const std::vector<RegionContact> cs = region_contacts(cloud, truth_grid(labels));
  const auto contact = [&](int a, int b) {
    for (const RegionContact& c : cs)
      if (c.a == std::min(a, b) - 1 && c.b == std::max(a, b) - 1) return c;
    FAIL("no contact");
    return RegionContact{};
  };
  std::map<int, Eigen::Vector3d> mass;
  std::map<int, int> n;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (labels[i] <= 0) continue;
    mass.try_emplace(labels[i], Eigen::Vector3d::Zero()).first->second += cloud.points[i].cast<double>();
    ++n[labels[i]];
  }
  for (auto& [l, m] : mass) m /= n[l];
  const Eigen::Vector3d up = scene.direction_to_camera({0, 1, 0}), facing = scene.direction_to_camera({0, 0, -1});
  CHECK(edge_shape(mass[floor], up, mass[front], facing).kind == EdgeKind::neither);
  const RegionContact c = contact(floor, front);  // floor: label 1, side a
  CHECK(edge_shape(c.near_a.cast<double>(), up, c.near_b.cast<double>(), facing).kind == EdgeKind::concave);
  // The box's bottom edge, world (x, 0, 1), in the camera frame.
  const Eigen::Vector3d edge = scene.to_camera({0, 0, 1.0}), along = scene.direction_to_camera({1, 0, 0});
  const auto off_edge = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d d = p - edge;
    return (d - d.dot(along) * along).norm();
  };
  CHECK(off_edge(c.near_a.cast<double>()) < 0.05);
  CHECK(off_edge(c.near_b.cast<double>()) < 0.05);
  CHECK(off_edge(mass[floor]) > 0.2);
  // Faces meeting at the box's top edge: convex by their near points too.
  const RegionContact t = contact(front, top);
  CHECK(edge_shape(t.near_a.cast<double>(), facing, t.near_b.cast<double>(), up).kind == EdgeKind::convex);
}

TEST_CASE("Adjacency/BadInput") {
  OrganizedCloud cloud(3, 2);
  for (int c = 0; c < 3; ++c) cloud.at(c, 0) = Point(float(c) * 0.01f, 0, 1);
  CHECK_THROWS_AS(region_contacts(cloud, std::vector<int>(5, -1)), std::invalid_argument);
  CHECK_THROWS_AS(region_contacts(cloud, {0, 0, 1, 1, -1, -1}), std::invalid_argument);  // no reading at (0, 1)
  CHECK_THROWS_AS(region_contacts(cloud, {0, -2, 1, -1, -1, -1}), std::invalid_argument);
  AdjacencyParams bad;
  bad.gap = -1;
  CHECK_THROWS_AS(region_contacts(cloud, std::vector<int>(6, -1), bad), std::invalid_argument);
  CHECK(region_contacts(cloud, {0, 0, 1, -1, -1, -1}).size() == 1);
  CHECK(region_contacts(cloud, std::vector<int>(6, -1)).empty());

  CHECK(label_grid(4, {{0, 1}, {3}}) == std::vector<int>{0, 0, -1, 1});
  CHECK_THROWS_AS(label_grid(4, {{0, 4}}), std::invalid_argument);
  CHECK_THROWS_AS(label_grid(4, {{0, 1}, {1}}), std::invalid_argument);
}
