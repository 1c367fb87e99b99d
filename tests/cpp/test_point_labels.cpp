// Regions assigned to annotated objects: point labels of
// the modified OSD scenes and the bounding boxes of UW RGB-D Scenes'
// table_1, on hand-made regions and on real segmentations.
#include "errors.hpp"
#include "pipeline.hpp"
#include "point_labels.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace plocrl;

namespace {

std::string shared(const std::string& rel) { return std::string(PLOCRL_SHARED_DATA) + "/" + rel; }

Region region_of(std::vector<int> indices) {
  Region r;
  r.indices = std::move(indices);
  return r;
}

// The boxes of one frame of bboxes.csv, in file order.
std::vector<PixelBox> frame_boxes(int frame, std::vector<std::string>* names = nullptr) {
  std::ifstream in(shared("uw-scenes/table_1/bboxes.csv"));
  std::string line;
  std::getline(in, line);  // header
  std::vector<PixelBox> out;
  while (std::getline(in, line)) {
    std::stringstream s(line);
    std::string f, cat, inst, top, bottom, left, right;
    std::getline(s, f, ',');
    std::getline(s, cat, ',');
    std::getline(s, inst, ',');
    std::getline(s, top, ',');
    std::getline(s, bottom, ',');
    std::getline(s, left, ',');
    std::getline(s, right, ',');
    if (std::stoi(f) != frame) continue;
    out.push_back({std::stoi(top), std::stoi(bottom), std::stoi(left), std::stoi(right)});
    if (names) names->push_back(cat + "_" + inst);
  }
  return out;
}

}  // namespace

TEST_CASE("PointLabels/MajorityOnHandMadeGrid") {
  LabelGrid g{4, 2, {21, 22, 35, 0, 3, 0, 0, 0}};
  const std::vector<Region> regions = {region_of({0, 1, 2}), region_of({2, 4}), region_of({3, 5})};
  const std::vector<int> objects = region_majority_objects(regions, 4, g);
  CHECK(objects == std::vector<int>{2, 0, -1});  // {2,2,3}; tie 3 vs 0 -> 0; only "no reading"
  // Sub-sampled grid: a 2x1 grid at step 2 reads columns 0 and 2.
  GridPlacement step2;
  step2.xstep = 2;
  CHECK(region_majority_objects({region_of({0, 1})}, 2, g, step2) == std::vector<int>{2});  // 21, 35 tie -> 2
  CHECK_THROWS_AS(region_majority_objects({region_of({9})}, 4, g), std::invalid_argument);
  CHECK_THROWS_AS(region_majority_objects(regions, 4, g, GridPlacement(), 0), std::invalid_argument);
}

TEST_CASE("PointLabels/BoxesOnHandMadeGrid") {
  // A 10x10 grid; box A covers (1-based) columns 1..5, box B 7..10, B and
  // C overlap (C: columns 6..10).
  const std::vector<PixelBox> boxes = {{1, 10, 1, 5}, {1, 10, 7, 10}, {2, 2, 6, 10}};
  auto row_run = [](int row, int c0, int c1) {
    std::vector<int> out;
    for (int c = c0; c <= c1; ++c) out.push_back(row * 10 + c);
    return out;
  };
  const std::vector<Region> regions = {region_of(row_run(0, 0, 3)),   // inside A only
                                       region_of(row_run(1, 5, 9)),   // B 4 of 5, C 5 of 5: C
                                       region_of(row_run(2, 2, 7))};  // A 3 of 6, B 2, C none: no majority
  CHECK(region_majority_boxes(regions, 10, boxes) == std::vector<int>{0, 2, -1});
  CHECK(region_majority_boxes(regions, 10, {boxes[0], boxes[1]}) == std::vector<int>{0, 1, -1});
  CHECK(region_majority_boxes(regions, 10, {}) == std::vector<int>{-1, -1, -1});
  CHECK_THROWS_AS(region_majority_boxes(regions, 10, {{5, 4, 1, 2}}), std::invalid_argument);
}

TEST_CASE("PointLabels/OsdLearn0RegionsToObjects") {
  const std::string path = shared("osd/learn/learn0.pcd");
  const LabelGrid labels = read_point_labels(path);
  REQUIRE(labels.width == 640);
  REQUIRE(labels.height == 480);
  const Segmentation seg = segment_file(path, FrameOptions(), NormalOptions(), SegmentParams());
  REQUIRE(seg.cloud.width == 640);
  REQUIRE(seg.regions.size() >= 2);
  const std::vector<int> objects = region_majority_objects(seg.regions, seg.cloud.width, labels);
  REQUIRE(objects.size() == seg.regions.size());

  // The largest region is the table (labels 1..9: object 0).
  std::size_t largest = 0;
  for (std::size_t i = 0; i < seg.regions.size(); ++i)
    if (seg.regions[i].size() > seg.regions[largest].size()) largest = i;
  CHECK(objects[largest] == 0);

  // Checked against the raw labels: each region's object holds more points
  // than any other object, and the box objects (2, 3, ...) all appear.
  std::map<int, int> regions_per_object;
  for (std::size_t i = 0; i < seg.regions.size(); ++i) {
    std::map<int, int> count;
    for (int k : seg.regions[i].indices)
      if (labels.labels[std::size_t(k)] > 0) ++count[int(labels.labels[std::size_t(k)] / 10)];
    for (const auto& [object, n] : count)
      if (object != objects[i]) CHECK(n <= count[objects[i]]);
    ++regions_per_object[objects[i]];
  }
  std::map<int, int> points_per_object;
  for (auto l : labels.labels)
    if (l > 0) ++points_per_object[int(l / 10)];
  for (const auto& [object, n] : points_per_object)
    if (object >= 2 && n > 2000) CHECK_MESSAGE(regions_per_object[object] >= 1, "object " << object);
  CHECK(regions_per_object.count(-1) == 0);  // every region point has a label
}

TEST_CASE("PointLabels/PcdWithoutLabelField") {
  const std::string path = shared("pcl/table_scene_mug_stereo_textured.pcd");
  try {
    read_point_labels(path);
    FAIL("no exception");
  } catch (const InputError& e) {
    CHECK(e.file() == path);
    CHECK(e.reason().find("no 'label' field") != std::string::npos);
  }
  CHECK_THROWS_AS(read_point_labels(shared("osd/learn/no_such.pcd")), InputError);
}

TEST_CASE("PointLabels/Table1FrameRegionsToBoxes") {
  std::vector<std::string> names;
  const std::vector<PixelBox> boxes = frame_boxes(60, &names);
  REQUIRE(boxes.size() == 7);
  const Segmentation seg = segment_file(shared("uw-scenes/table_1/table_1_60_depth.png"), FrameOptions(),
                                        NormalOptions(), SegmentParams());
  const std::vector<int> owner = region_majority_boxes(seg.regions, seg.cloud.width, boxes);
  REQUIRE(owner.size() == seg.regions.size());
  // The desk and the wall (the two largest regions) belong to no box.
  std::vector<std::size_t> order(seg.regions.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return seg.regions[a].size() > seg.regions[b].size(); });
  CHECK(owner[order[0]] == -1);
  CHECK(owner[order[1]] == -1);
  // Some regions fall in boxes; each holds more than half of them.
  int in_boxes = 0;
  for (std::size_t i = 0; i < owner.size(); ++i) {
    if (owner[i] < 0) continue;
    ++in_boxes;
    const PixelBox& b = boxes[std::size_t(owner[i])];
    std::size_t inside = 0;
    for (int k : seg.regions[i].indices) {
      const int u = k % 640 + 1, v = k / 640 + 1;
      inside += u >= b.left && u <= b.right && v >= b.top && v <= b.bottom;
    }
    CHECK(inside * 2 > seg.regions[i].size());
  }
  CHECK(in_boxes >= 3);
  MESSAGE("table_1_60: " << seg.regions.size() << " regions, " << in_boxes << " in boxes");
}
