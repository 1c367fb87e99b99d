#pragma once
// Named parameter sets of the segmentation (normals.hpp, segment.hpp) for
// frames whose noise the defaults were not measured on. The defaults stay
// what every real frame is segmented with; a preset is asked for by name.
//
// "default": NormalOptions() and SegmentParams() with the camera's
// density. Measured on real Kinect frames within 1.5 m (the table_1 desk
// and the uw-objects crops, normals.hpp and segment.hpp).
//
// "kinect_far": Kinect / Xtion frames with planes out to 3 m: normals
// radius 7, delta = 12 s, and the back-fill of SegmentParams (8 rounds,
// 5 mm + 2.5 mm z^2). Two things
// of the sensor break planes there with the defaults (bench_segquality,
// simulated frames whose noise matches real table_1 planes to within
// about 20 percent in spread, see sensor_noise.hpp):
//  - the disparity is quantized in 1/8 pixel (real table_1 frames show
//    depth levels exactly z^2 / (8 f b) apart), so a plane becomes terraces
//    whose steps (2.6 cm at 3 m) exceed delta = 4 s (1.4-2 cm) beyond about
//    2.4 m: every terrace edge cuts. delta = distance_factor * s with
//    distance_factor 12 keeps steps inside a plane up to about 3 m, and
//    still cuts the 10 cm and larger jumps between a box and the floor
//    behind it;
//  - sigma_z grows as z^2 (7 mm at 2 m, 14 mm at 3 m, Nguyen et al.
//    2012): with radius 3 the normals of a plane at 3 m spread past the
//    20 degree angle threshold. Radius `kinect_far_radius` averages over
//    a window of (2 r + 1)^2 points, at the cost of the r pixels next to a
//    crease or a border.
// Measured (bench_segquality, 30 simulated Kinect frames of the six
// classes, objects 1-3 m away, Hoover T = 0.8, truth planes larger than the
// minimum region size within 3 m; seed 1 / seed 2), planes correctly
// detected:
//   defaults (radius 3, delta 4 s)            25.0 / 24.1 %
//   defaults, no distance threshold           43.8 / 47.1 %
//   radius 5, delta 8 s                       79.2 / 70.1 %
//   radius 7, delta 8 / 12 / 16 s             88.5 / 86.2, 88.5 / 85.1, 87.5 / 86.2 %
//   radius 7, no distance threshold           80.2 / 82.8 %
//   radius 9, delta 8 / 12 s                  89.6 / 83.9, 89.6 / 82.8 %
//   radius 7, delta 12 s, back-fill (SegmentParams::fill_passes) of
//     8 rounds, tolerance 5 mm + 5 / 2.5 / 1.5 mm z^2   93.8 / 92.0 % (all three)
//     4 rounds, 5 mm + 2.5 mm z^2                       93.8 / 92.0 %
//   held out, seed 3 (measured after the choice): the preset 93.4 %,
//     without the fill 85.7 %, 4 rounds 92.3 %
// Radius 7 and 12 s: the middle of the plateau of both seeds. Theta 15
// or 12 degrees (with angle_mf 1) did no better: the normals at 3 m still
// spread that far. Without back-fill, narrow risers (12-22 cm, 30-40 px at
// 3 m) lose the r pixels next to each crease, whose normals the window
// blurs, and fall below Hoover's T = 0.8; their points still lie on the
// riser's plane, and back-fill gives them back (seed 1: missed 8 -> 3,
// noise 27 -> 22). The fill's figures do not move over the tolerances
// measured; 8 rounds (radius + 1) cover the whole blurred band, and
// 2.5 mm z^2 + 5 mm (2.75 cm at 3 m) is about one disparity step (2.6
// cm) there. What is left is mostly the method's: ramps shallower than
// about 15 degrees (theta * angle_mf) merge with the floor. On SR3000
// frames (no quantization steps, 176x144) the defaults are better
// (66.7 %, radius 7 and 12 s 56.2 %), hence Kinect only.
// The preset is applied field by field where it is used (cpp/tools/
// segment_main.cpp, cpp/foreign/scene_spec.cpp): the fill fields reach
// those only when they copy them too.
// Throws std::invalid_argument for an unknown name, or "kinect_far" for a
// camera that is not a Kinect or an Xtion.

#include "camera.hpp"
#include "normals.hpp"
#include "segment.hpp"

#include <string>
#include <vector>

namespace plocrl {

struct SegmentationSettings {
  NormalOptions normals;
  SegmentParams params;
};

constexpr int kinect_far_radius = 7;
constexpr double kinect_far_distance_factor = 12;
constexpr int kinect_far_fill_passes = 8;              // radius + 1
constexpr double kinect_far_fill_distance = 0.005;     // metres
constexpr double kinect_far_fill_distance_z2 = 0.0025; // metres per m^2

SegmentationSettings segmentation_preset(const std::string& name, const CameraModel& camera);
const std::vector<std::string>& segmentation_preset_names();

}  // namespace plocrl
