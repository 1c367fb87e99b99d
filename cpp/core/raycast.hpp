#pragma once
// Ray-casting a SceneModel through a CameraModel: per pixel the
// depth of the nearest surface along the pixel's ray, which object and
// surface it is, the angle of incidence, and whether a structured-light
// projector beside the camera lights that point.
//
// A pixel's ray is CameraModel::back_project(col, row, 1): through the
// pixel centre with z = 1, so the ray parameter of a hit is its depth z.

#include "camera.hpp"
#include "scene_model.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace plocrl {

struct RaycastOptions {
  // Cast a second ray from the projector to every hit and mark the hits it
  // does not reach (Kinect shadows).
  bool projector_shadows = false;
  // Kinect: the IR projector sits 7.5 cm from the IR camera along the
  // baseline (Khoshelham & Elberink 2012, Sensors 12(2):1437, section 2), to
  // the camera's right seen from behind, so shadows fall on the left of
  // foreground objects as in real Kinect frames. Camera frame, metres.
  Eigen::Vector3d projector_position = Eigen::Vector3d(0.075, 0, 0);
};

struct RaycastImage {
  int width = 0, height = 0;
  // Row-major, one entry per pixel; no hit: depth 0, ids 0.
  std::vector<double> depth;  // z of the hit, metres
  std::vector<std::uint16_t> object_id, surface_id;
  std::vector<float> incidence_deg;    // angle between the ray and the surface normal, 0..90
  std::vector<std::uint8_t> shadowed;  // 1: the projector does not light the hit (only with projector_shadows)
  std::size_t index(int col, int row) const { return std::size_t(row) * std::size_t(width) + std::size_t(col); }
};

// Ground-truth label of a pixel in the simulator's 16-bit label images:
// object_id * 1000 + surface_id; 0 = no surface (nothing hit, or a mixed
// pixel). Throws std::invalid_argument unless 0 <= object_id <= 65 and
// 0 <= surface_id <= 999.
std::uint16_t encode_label(int object_id, int surface_id);
inline int label_object(std::uint16_t label) { return label / 1000; }
inline int label_surface(std::uint16_t label) { return label % 1000; }

// Throws std::invalid_argument for a camera without pixels.
RaycastImage raycast(const SceneModel& scene, const CameraModel& camera, const RaycastOptions& options = RaycastOptions());

}  // namespace plocrl
