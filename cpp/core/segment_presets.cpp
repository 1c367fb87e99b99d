#include "segment_presets.hpp"

#include <stdexcept>

namespace plocrl {

const std::vector<std::string>& segmentation_preset_names() {
  static const std::vector<std::string> names{"default", "kinect_far"};
  return names;
}

SegmentationSettings segmentation_preset(const std::string& name, const CameraModel& camera) {
  SegmentationSettings s;
  s.params.camera_density = camera.density;
  if (name == "default") return s;
  if (name == "kinect_far") {
    if (camera.name != "kinect" && camera.name != "xtion")
      throw std::invalid_argument("segmentation preset 'kinect_far' is for kinect or xtion frames, not '" + camera.name + "'");
    s.normals.radius = kinect_far_radius;
    s.params.distance_factor = kinect_far_distance_factor;
    s.params.fill_passes = kinect_far_fill_passes;
    s.params.fill_distance = kinect_far_fill_distance;
    s.params.fill_distance_z2 = kinect_far_fill_distance_z2;
    return s;
  }
  throw std::invalid_argument("unknown segmentation preset '" + name + "' (valid: default, kinect_far)");
}

}  // namespace plocrl
