// Support and background apart (support.hpp): constructed geometry (a box
// on a floor in front of a wall, ray-cast with its ground truth) and real
// frames (uw-objects crops with a table in view, table_1's desk).
#include "pipeline.hpp"
#include "point_labels.hpp"
#include "support.hpp"
#include "synthetic_scenes.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

using namespace plocrl;

namespace {

const std::string kData = PLOCRL_SHARED_DATA;

double angle_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180.0 / 3.14159265358979323846;
}

// The ground-truth label holding most of a region's points.
int majority_label(const Region& r, const std::vector<int>& labels) {
  std::map<int, std::size_t> votes;
  for (int i : r.indices) ++votes[labels[std::size_t(i)]];
  return std::max_element(votes.begin(), votes.end(), [](auto& a, auto& b) { return a.second < b.second; })->first;
}

// Points of the regions of each role.
std::size_t role_points(const Segmentation& seg, const SupportScene& s, RegionRole role) {
  std::size_t n = 0;
  for (std::size_t j = 0; j < seg.regions.size(); ++j)
    if (s.roles[j] == role) n += seg.regions[j].size();
  return n;
}

// A 0.4 x 0.3 x 0.3 m box (front and top faces) standing on a floor, a
// wall 1 m behind it; the Kinect 1 m above the floor, pitched down 35
// degrees (so the floor's normal is 35 degrees from the camera's -y).
struct BoxOnFloor {
  static constexpr double pitch = 35, height = 0.3;
  synthetic::Scene scene{camera_by_name("kinect"), 1.0, pitch};
  int floor, front, top, wall;
  std::vector<int> labels;
  Segmentation seg;
  BoxOnFloor() {
    floor = scene.add_horizontal(0.0, -2, 2, 0.3, 2.6);
    front = scene.add_facing(1.3, -0.2, 0.2, 0.0, height);
    top = scene.add_horizontal(height, -0.2, 0.2, 1.3, 1.6);
    wall = scene.add_facing(2.6, -2, 2, 0.0, 3.0);
    const OrganizedCloud cloud = scene.render(&labels, 1.5);
    seg = segment_cloud(cloud, NormalOptions(), SegmentParams());
  }
  Eigen::Vector3d world_up() const {
    const double a = pitch * 3.14159265358979323846 / 180.0;
    return {0, -std::cos(a), -std::sin(a)};
  }
};

}  // namespace

TEST_CASE("Support/BoxOnFloorInFrontOfWall") {
  const BoxOnFloor b;
  REQUIRE(b.seg.regions.size() >= 4);
  const SupportScene s = classify_support(b.seg.cloud, b.seg.regions);
  REQUIRE(s.has_support);
  CHECK(angle_deg(s.up.cast<double>(), b.world_up()) < 1.0);
  // The plane is the floor: the camera stands 1 m above it.
  CHECK(s.offset == doctest::Approx(1.0).epsilon(0.01));
  std::size_t floor_regions = 0, wall_regions = 0, box_regions = 0;
  for (std::size_t j = 0; j < b.seg.regions.size(); ++j) {
    const int truth = majority_label(b.seg.regions[j], b.labels);
    CAPTURE(j);
    CAPTURE(truth);
    if (truth == b.floor) {
      CHECK(s.roles[j] == RegionRole::support);
      ++floor_regions;
    } else if (truth == b.wall) {
      CHECK(s.roles[j] == RegionRole::background);
      ++wall_regions;
    } else {
      CHECK(s.roles[j] == RegionRole::object);
      ++box_regions;
    }
    if (truth == b.top) CHECK(s.mass_height[j] == doctest::Approx(BoxOnFloor::height).epsilon(0.03));
    if (truth == b.front) {
      CHECK(s.mass_height[j] == doctest::Approx(BoxOnFloor::height / 2).epsilon(0.05));
      CHECK(std::abs(s.base_height[j]) < 0.02);  // it stands on the floor
    }
  }
  CHECK(floor_regions >= 1);
  CHECK(wall_regions >= 1);
  CHECK(box_regions >= 2);
  // The object's depth interval holds the box (1.3-1.6 m along the floor,
  // seen along the pitched axis) and stops before the wall.
  CHECK(s.object_far < 2.0);
  CHECK(s.object_near > 0.9);
}

TEST_CASE("Support/BoxAloneHasNoSupport") {
  // The box's top is horizontal, but the rest of the box is under it.
  synthetic::Scene scene(camera_by_name("kinect"), 1.0, 35);
  scene.add_facing(1.3, -0.2, 0.2, 0.0, 0.3);
  scene.add_horizontal(0.3, -0.2, 0.2, 1.3, 1.6);
  const Segmentation seg = segment_cloud(scene.render(nullptr, 1.5), NormalOptions(), SegmentParams());
  REQUIRE(seg.regions.size() >= 2);
  const SupportScene s = classify_support(seg.cloud, seg.regions);
  CHECK_FALSE(s.has_support);
  CHECK(s.count(RegionRole::support) == 0);
  CHECK(s.count(RegionRole::background) == 0);
  CHECK(std::isnan(s.mass_height[0]));
}

TEST_CASE("Support/FloorSeenFromBelowIsNoSupport") {
  // A ceiling over a box: horizontal, but its visible side faces down.
  synthetic::Scene scene(camera_by_name("kinect"), 1.0, -30);
  scene.add_horizontal(2.0, -3, 3, 0.3, 4.0);
  scene.add_facing(2.0, -0.3, 0.3, 0.5, 1.5);
  const Segmentation seg = segment_cloud(scene.render(nullptr, 1.5), NormalOptions(), SegmentParams());
  REQUIRE(seg.regions.size() >= 2);
  CHECK_FALSE(classify_support(seg.cloud, seg.regions).has_support);
}

TEST_CASE("Support/EmptyAndBadInput") {
  const SupportScene none = classify_support(std::vector<RegionView>{});
  CHECK_FALSE(none.has_support);
  CHECK(none.roles.empty());
  CHECK(none.core == -1);
  CHECK_THROWS_AS(classify_support(std::vector<RegionView>{{nullptr, 3, Point(0, -1, 0)}}), std::invalid_argument);
  SupportParams bad;
  bad.max_tilt_deg = 0;
  CHECK_THROWS_AS(classify_support(std::vector<RegionView>{}, bad), std::invalid_argument);
  bad = SupportParams();
  bad.depth_gap = -1;
  CHECK_THROWS_AS(classify_support(std::vector<RegionView>{}, bad), std::invalid_argument);
  OrganizedCloud cloud(2, 2);
  Region r;
  r.indices = {0, 7};
  CHECK_THROWS_AS(classify_support(cloud, std::vector<Region>{r}), std::invalid_argument);
}

namespace {

Segmentation segment_crop(const std::string& relative) {
  SegmentParams params;
  params.min_region_size_base = 10;  // the household objects' base (7.1), as the experiments use
  return segment_file(kData + "/uw-objects/" + relative + "_depthcrop.png", FrameOptions(), NormalOptions(), params);
}

}  // namespace

TEST_CASE("Support/TableFoundInUwObjectCrops") {
  // Crops whose table shows below the object (looked at in the label
  // pictures), of three classes: the support is a near-horizontal plane
  // 15-35 degrees from the camera's -y, holding 1-15 % of the crop, and
  // the object's biggest region stands on it.
  struct Case {
    const char* crop;
    std::size_t min_support_points;
  };
  for (const Case& c : {Case{"cereal_box/cereal_box_1/cereal_box_1_1_11", 2500},
                        Case{"water_bottle/water_bottle_2/water_bottle_2_1_101", 300},
                        Case{"spray/spray_2/spray_2_2_25", 80}, Case{"ball/ball_1/ball_1_2_10", 80}}) {
    CAPTURE(c.crop);
    const Segmentation seg = segment_crop(c.crop);
    const SupportScene s = classify_support(seg.cloud, seg.regions);
    REQUIRE(s.has_support);
    const double tilt = angle_deg(s.up.cast<double>(), Eigen::Vector3d(0, -1, 0));
    CHECK(tilt > 15);
    CHECK(tilt < 35);
    std::size_t total = 0;
    for (const Region& r : seg.regions) total += r.size();
    const std::size_t support = role_points(seg, s, RegionRole::support);
    CHECK(support >= c.min_support_points);
    CHECK(support < total * 15 / 100);
    // The largest object region lies above the table, within its height.
    std::size_t biggest = 0;
    for (std::size_t j = 1; j < seg.regions.size(); ++j)
      if (s.roles[j] == RegionRole::object &&
          (s.roles[biggest] != RegionRole::object || seg.regions[j].size() > seg.regions[biggest].size()))
        biggest = j;
    REQUIRE(s.roles[biggest] == RegionRole::object);
    CHECK(s.mass_height[biggest] > 0.01);
    CHECK(s.mass_height[biggest] < 0.4);
  }
}

TEST_CASE("Support/WallBehindCerealBoxIsBackground") {
  // cereal_box_1_1_11: the room shows at 1.05-1.15 m above and left of
  // the box (0.55-0.80 m).
  const Segmentation seg = segment_crop("cereal_box/cereal_box_1/cereal_box_1_1_11");
  const SupportScene s = classify_support(seg.cloud, seg.regions);
  CHECK(s.count(RegionRole::background) >= 5);
  CHECK(s.object_far < 0.9);
  for (std::size_t j = 0; j < seg.regions.size(); ++j) {
    CAPTURE(j);
    if (s.roles[j] == RegionRole::background) CHECK(seg.regions[j].mass.z() > 1.0f);
    if (seg.regions[j].mass.z() > 1.0f) CHECK(s.roles[j] == RegionRole::background);
  }
}

TEST_CASE("Support/MaskedCropsHaveNeitherTableNorWall") {
  // The coffee mug and trash box crops are already cut to the object
  // (depth spans 3-8 cm): nothing is dropped.
  for (const char* crop : {"coffee_mug/coffee_mug_1/coffee_mug_1_1_10", "trash_box/trash_box_1/trash_box_1_1_10",
                           "trash_box/trash_box_2/trash_box_2_1_55"}) {
    CAPTURE(crop);
    const Segmentation seg = segment_crop(crop);
    const SupportScene s = classify_support(seg.cloud, seg.regions);
    CHECK(s.count(RegionRole::object) == seg.regions.size());
  }
}

namespace {

struct ObjectBox {
  std::string category;
  int top, bottom, left, right;  // 1-based pixel rows / columns, inclusive
};

// The dataset's annotations of one table_1 frame (bboxes.csv).
std::vector<ObjectBox> object_boxes(int frame) {
  std::ifstream in(kData + "/uw-scenes/table_1/bboxes.csv");
  REQUIRE(in);
  std::vector<ObjectBox> out;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    int f = 0, instance = 0;
    ObjectBox b;
    if (fields >> f >> b.category >> instance >> b.top >> b.bottom >> b.left >> b.right && f == frame)
      out.push_back(b);
  }
  return out;
}

bool inside_box(const Region& r, int width, const ObjectBox& b) {
  for (int i : r.indices) {
    const int col = i % width + 1, row = i / width + 1;
    if (col < b.left || col > b.right || row < b.top || row > b.bottom) return false;
  }
  return !r.indices.empty();
}

}  // namespace

TEST_CASE("Support/DeskTopSupportsTheObjectsOnTable1") {
  // table_1: the desk top is the support (its plane 15-45 degrees from -y,
  // the floor and the shelf being smaller), and the dataset's annotated
  // objects on it stand on it: the regions whose mass falls in an object's
  // box lie above the plane, within 0.35 m.
  for (int frame : {10, 30, 60, 90, 120}) {
    CAPTURE(frame);
    const Segmentation seg = segment_file(kData + "/uw-scenes/table_1/table_1_" + std::to_string(frame) + "_depth.png",
                                          FrameOptions(), NormalOptions(), SegmentParams());
    const SupportScene s = classify_support(seg.cloud, seg.regions);
    REQUIRE(s.has_support);
    const double tilt = angle_deg(s.up.cast<double>(), Eigen::Vector3d(0, -1, 0));
    CHECK(tilt > 15);
    CHECK(tilt < 45);
    // The seed is the largest near-horizontal region: the desk top.
    std::size_t largest = 0;
    for (std::size_t j = 0; j < seg.regions.size(); ++j) {
      Eigen::Vector3d n = seg.regions[j].normal.cast<double>();
      if (n.dot(seg.regions[j].mass.cast<double>()) > 0) n = -n;  // the side the camera sees
      if (angle_deg(n, {0, -1, 0}) < 50 &&
          seg.regions[j].size() > seg.regions[largest].size())
        largest = j;
    }
    CHECK(s.support_seed == int(largest));
    CHECK(s.roles[largest] == RegionRole::support);
    CHECK(seg.regions[largest].size() > 30000);
    // Regions lying wholly inside an annotated object's box (the box's
    // pixels, 1-based inclusive) are the object's or the desk's seen
    // around it: none is background, and the object's stand above the
    // desk, within 0.35 m.
    std::size_t inside = 0;
    const std::vector<ObjectBox> boxes = object_boxes(frame);
    for (const ObjectBox& box : boxes) {
      for (std::size_t j = 0; j < seg.regions.size(); ++j) {
        if (!inside_box(seg.regions[j], seg.cloud.width, box)) continue;
        CAPTURE(box.category);
        CAPTURE(j);
        CHECK(s.roles[j] != RegionRole::background);
        if (s.roles[j] == RegionRole::object) {
          ++inside;
          CHECK(s.mass_height[j] > 0.0);
          CHECK(s.mass_height[j] < 0.35);
        }
      }
    }
    if (!boxes.empty()) CHECK(inside >= 1);
  }
}

TEST_CASE("Support/OsdTableIsTheSupport") {
  // The labelled OSD scenes (labels 1-9: the table, 10 and up: objects):
  // the support holds the table and little else, and the objects stay
  // objects. Measured on all 29 scenes: precision 0.999, recall 0.991,
  // object points kept 0.992; the boxes (learn0) and cylinders (learn33).
  for (const char* scene : {"learn0", "learn33"}) {
    CAPTURE(scene);
    const std::string path = kData + "/osd/learn/" + scene + ".pcd";
    SegmentParams params;
    params.min_region_size_base = 20;  // as the osd_kfold experiment
    const Segmentation seg = segment_file(path, FrameOptions(), NormalOptions(), params);
    const LabelGrid labels = read_point_labels(path);
    REQUIRE(labels.labels.size() == seg.cloud.points.size());
    const SupportScene s = classify_support(seg.cloud, seg.regions);
    REQUIRE(s.has_support);
    std::size_t support = 0, support_table = 0, table = 0, object = 0, object_kept = 0;
    for (std::size_t j = 0; j < seg.regions.size(); ++j)
      for (int i : seg.regions[j].indices) {
        const auto l = labels.labels[std::size_t(i)];
        const bool is_table = l >= 1 && l <= 9, is_object = l >= 10;
        table += is_table;
        object += is_object;
        if (s.roles[j] == RegionRole::support) ++support, support_table += is_table;
        if (is_object && s.roles[j] == RegionRole::object) ++object_kept;
      }
    REQUIRE(support > 0);
    CHECK(double(support_table) / double(support) > 0.98);
    CHECK(double(support_table) / double(table) > 0.95);
    CHECK(double(object_kept) / double(object) > 0.98);
  }
}
