// Named segmentation parameter sets (cpp/core/segment_presets.hpp).
#include "frame.hpp"
#include "pipeline.hpp"
#include "raycast.hpp"
#include "scene_model.hpp"
#include "segment_presets.hpp"
#include "sensor_noise.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <stdexcept>

using namespace plocrl;

namespace {

// The largest region's share of the valid points of a noisy Kinect view of
// a wall facing the camera at distance d, filling the frame.
double largest_share(double d, const SegmentationSettings& s) {
  SceneModel wall;
  wall.polygons = place(build_wall(12, 9, 2), 0, {0, d, 0});
  wall.camera_from_world = camera_pose({0, 0, 4.5}, 0, 0);
  const CameraModel kinect = camera_by_name("kinect");
  const SensorFrame f = apply_kinect_noise(raycast(wall, kinect), KinectNoiseModel(), 7);
  const Segmentation seg = segment_cloud(depth_to_cloud(f.depth_mm, kinect, nullptr, "wall"), s.normals, s.params);
  std::size_t valid = 0, largest = 0;
  for (std::size_t i = 0; i < seg.cloud.size(); ++i) valid += seg.cloud.valid(i);
  for (const Region& r : seg.regions) largest = std::max(largest, r.size());
  return valid ? double(largest) / double(valid) : 0.0;
}

}  // namespace

TEST_CASE("SegmentPresets/DefaultIsTheDefaultSegmentation") {
  const SegmentationSettings d = segmentation_preset("default", camera_by_name("sr3000"));
  CHECK(d.normals.radius == NormalOptions().radius);
  CHECK(d.normals.depth_change_factor == NormalOptions().depth_change_factor);
  CHECK(d.params.distance_factor == SegmentParams().distance_factor);
  CHECK(d.params.use_distance_threshold);
  CHECK(d.params.angle_threshold_deg == SegmentParams().angle_threshold_deg);
  CHECK(d.params.camera_density == doctest::Approx(3.5));
  const SegmentationSettings far = segmentation_preset("kinect_far", camera_by_name("xtion"));
  CHECK(far.normals.radius == 7);
  CHECK(far.params.distance_factor == 12);
  CHECK(far.params.use_distance_threshold);
  CHECK(far.params.angle_threshold_deg == 20);
  CHECK(far.params.camera_density == doctest::Approx(10));
  CHECK(far.params.fill_passes == 8);
  CHECK(far.params.fill_distance == doctest::Approx(0.005));
  CHECK(far.params.fill_distance_z2 == doctest::Approx(0.0025));
  CHECK(d.params.fill_passes == 0);  // the default segmentation has no back-fill
  CHECK(segmentation_preset_names() == std::vector<std::string>{"default", "kinect_far"});
  CHECK_THROWS_AS(segmentation_preset("kinect_far", camera_by_name("sr3000")), std::invalid_argument);
  CHECK_THROWS_AS(segmentation_preset("fast", camera_by_name("kinect")), std::invalid_argument);
}

TEST_CASE("SegmentPresets/KinectFarKeepsANoisyWallWhole") {
  // A frame-filling wall facing the camera. At 2.8 m the disparity steps
  // (2.3 cm) exceed delta = 4 s, so the defaults cut the wall along its
  // terraces (measured: largest region 23 % of the points; at 1.8 m 55 %,
  // at 1.2 m 74 %, the rest lost to normals spread past the threshold);
  // kinect_far keeps 88 %, 99 % and 99.9 %.
  const CameraModel kinect = camera_by_name("kinect");
  const SegmentationSettings defaults = segmentation_preset("default", kinect), far = segmentation_preset("kinect_far", kinect);
  CHECK(largest_share(2.8, defaults) < 0.5);
  CHECK(largest_share(2.8, far) > 0.8);
  CHECK(largest_share(1.8, defaults) < 0.7);
  CHECK(largest_share(1.8, far) > 0.95);
  CHECK(largest_share(1.2, far) > 0.99);
}
