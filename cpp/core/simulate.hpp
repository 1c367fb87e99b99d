#pragma once
// The scene simulator: random rescue-domain scenes (scene_model),
// ray-cast (raycast) through a camera with its sensor's noise
// (sensor_noise), with per-pixel and per-plane ground truth, one frame in
// memory or a whole dataset on disk.
//
// Dataset layout: the real data's (UW RGB-D, shared/data/README.md), one
// folder per class and one sub-folder per instance set (PDIS):
//   OUT/<class>/<class>_<k>/<class>_<k>_1_<frame>_depth.png    16-bit, mm, 0 = no reading
//   OUT/<class>/<class>_<k>/<class>_<k>_1_<frame>_labels.png   16-bit, object * 1000 + surface
//   OUT/<class>/<class>_<k>/<class>_<k>_1_<frame>_truth.txt    one line per surface (below)
// k and frame count from 1; the video number is always 1. Every frame of
// instance k shows the same physical object from a different view. Depth
// images are full frames of the camera, so load_frame reads them unchanged
// (scene id "<class>_<k>_1_<frame>").
//
// Deterministic: the same seed, classes, counts, camera and options give
// byte-identical files. Each (class, instance, frame) draws from its own
// stream (derive_seed), so a frame does not change when other classes or
// counts are asked for.

#include "camera.hpp"
#include "raycast.hpp"
#include "scene_model.hpp"
#include "sensor_noise.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace plocrl {

// One planar surface of a frame's ground truth.
struct SurfaceTruth {
  int object_id = 0, surface_id = 0;
  std::string role;  // ScenePolygon::role
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // camera frame, unit, toward the camera
  double offset = 0;        // the plane normal . x = offset, camera frame, metres (< 0)
  std::size_t pixels = 0;   // pixels with a reading and this label
  double mean_depth = 0;    // mean z of those pixels, metres (0 when none)
  std::uint16_t label() const { return encode_label(object_id, surface_id); }
};

struct SimulationOptions {
  Placement placement;
  KinectNoiseModel kinect;  // used for kinect and xtion
  Sr3000NoiseModel sr3000;
  bool noise = true;  // false: the ideal frame (every hit, exact depth in whole mm)
};

struct SimulatedFrame {
  SceneModel scene;
  SensorFrame sensor;                 // depth_mm and labels
  std::vector<SurfaceTruth> surfaces; // every surface of the scene, seen or not, in scene order
};

// Frame `frame` of instance `instance` (both from 1) of a class. Throws
// std::invalid_argument for an unknown class or camera, or indices < 1.
SimulatedFrame simulate_frame(const std::string& class_name, const CameraModel& camera, std::uint32_t seed,
                              int instance, int frame, const SimulationOptions& options = SimulationOptions());

// The ground truth of a scene as seen in a frame's label image.
std::vector<SurfaceTruth> surface_truth(const SceneModel& scene, const SensorFrame& frame);

// The ground truth of the pixels with a reading, row-major: the label
// (encode_label) where depth_mm > 0, else 0; for hoover_compare.
std::vector<int> reading_labels(const SensorFrame& frame);

struct DatasetOptions {
  std::vector<std::string> classes;  // from scene_classes()
  int count = 10;                    // frames per class
  int frames_per_instance = 5;       // frames per instance set: ceil(count / this) sets per class
  std::uint32_t seed = 1;
  CameraModel camera = camera_by_name("kinect");
  std::string out_dir;
  SimulationOptions simulation;
};

// Writes the dataset (layout above), every file atomically; returns the
// files written, in order. Throws std::invalid_argument for bad options and
// InputError(path, reason) when a folder or file cannot be written.
std::vector<std::string> write_dataset(const DatasetOptions& options);

// The three file names of one frame, inside out_dir.
struct FramePaths {
  std::string depth, labels, truth;
};
FramePaths frame_paths(const std::string& out_dir, const std::string& class_name, int instance, int frame);

}  // namespace plocrl
