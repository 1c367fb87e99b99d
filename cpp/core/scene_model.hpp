#pragma once
// Scene descriptions for the simulator: the urban search and
// rescue objects of the report (stairs, pitch and roll ramps, boxes, walls,
// floors) as sets of oriented planar convex polygons, each tagged with an
// object id and a surface id, and a camera pose.
//
// World frame (ours, right-handed): X right, Y forward (horizontal), Z up,
// metres; the floor is Z = 0. An object is built in its own frame with the
// same axes, its footprint's front edge on Y = 0 centred on X = 0, then
// placed by a yaw about Z and a translation on the floor.
//
// Ids: object 1 is the floor when the scene has one; the class object(s)
// follow (2, 3). Surface ids count from 1 inside an object; one planar face
// is one surface id even when it is made of several convex polygons (the
// stepped side of a staircase). Different planes never share a surface id,
// and the builders never make two surfaces of one scene coplanar and
// touching, so every surface is one plane a segmentation can find.

#include "camera.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <string>
#include <vector>

namespace plocrl {

struct ScenePolygon {
  std::vector<Eigen::Vector3d> vertices;  // convex, coplanar, in order around the boundary
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // unit, outward (right-hand rule on vertices)
  int object_id = 0;
  int surface_id = 0;
  std::string role;  // "floor", "tread", "riser", "side", "back", "slope", "top", "front", "wall", ...
};

struct SceneModel {
  std::string class_name;  // stairs, pitch_ramp, roll_ramp, box, wall, floor
  std::vector<ScenePolygon> polygons;  // world frame
  // Maps world points into the camera's optical frame (x right, y down, z forward).
  Eigen::Isometry3d camera_from_world = Eigen::Isometry3d::Identity();
};

// A polygon from its vertices; the normal follows the right-hand rule
// (Newell's method). Throws std::invalid_argument for fewer than 3
// vertices or a degenerate polygon.
ScenePolygon make_polygon(std::vector<Eigen::Vector3d> vertices, int object_id, int surface_id, std::string role);

// ---- Object builders (object frame, see above) ------------------------------

struct StairsShape {
  int steps = 4;        // 3..7 in random scenes
  double rise = 0.18;   // riser height, metres
  double tread = 0.28;  // tread depth, metres
  double width = 1.0;
};
// Risers face -Y, treads face +Z. Surface ids: riser k = 2k - 1, tread k = 2k
// (k = 1 is the lowest step), then left side, right side, back.
std::vector<ScenePolygon> build_stairs(const StairsShape& shape, int object_id);

struct RampShape {
  double length = 1.5;  // along Y (pitch ramp) or the run across X (roll ramp)
  double width = 1.0;   // across the slope
  double angle_deg = 15;  // slope
};
// Pitch ramp: a wedge rising away from the viewer (+Y). Surfaces: slope 1,
// left side 2, right side 3, back 4.
std::vector<ScenePolygon> build_pitch_ramp(const RampShape& shape, int object_id);
// Roll ramp: a wedge whose slope rises toward +X (or -X when rising_right is
// false), length along Y. Surfaces: slope 1, front 2, back 3, high side 4.
std::vector<ScenePolygon> build_roll_ramp(const RampShape& shape, bool rising_right, int object_id);

// A box of size (sx, sy, sz) on the plane Z = base, centre (cx, cy) and yaw
// about Z. Surfaces: top 1, front 2 (-Y before the yaw), back 3, left 4,
// right 5, bottom 6.
std::vector<ScenePolygon> build_box(const Eigen::Vector3d& size, const Eigen::Vector2d& centre, double base,
                                    double yaw_deg, int object_id);

// A wall facing -Y on Y = 0, over X in [-width/2, width/2], Z in [0, height]: surface 1.
std::vector<ScenePolygon> build_wall(double width, double height, int object_id);

// The floor Z = 0 over X in [x0, x1], Y in [y0, y1]: surface 1.
std::vector<ScenePolygon> build_floor(double x0, double x1, double y0, double y1, int object_id);

// Moves object-frame polygons into the world: yaw about Z, then translation.
std::vector<ScenePolygon> place(std::vector<ScenePolygon> polygons, double yaw_deg, const Eigen::Vector3d& at);

// ---- Camera -----------------------------------------------------------------

// A camera at `position` (world), heading `pan_deg` (rotation about Z from
// +Y toward -X, i.e. counter-clockwise seen from above), pitched down by
// `tilt_deg`, no roll.
Eigen::Isometry3d camera_pose(const Eigen::Vector3d& position, double pan_deg, double tilt_deg);

// ---- Random scenes ----------------------------------------------------------

// The classes of the report's rescue domain, in a fixed order.
const std::vector<std::string>& scene_classes();

// Where random scenes put the camera (ours; chosen so the object fills a
// good part of a Kinect or SR3000 frame, as a robot's camera would see it).
struct Placement {
  double min_distance = 1.0, max_distance = 3.0;  // horizontal, camera to the object's reference point, metres
  double min_height = 0.5, max_height = 1.5;      // camera above the floor (a rescue robot's mast, a person's hand)
  double max_pan_offset_deg = 10;   // camera heading off the object's direction
  double max_tilt_offset_deg = 6;   // camera pitch off the line to the object's middle
  double max_object_yaw_deg = 30;   // object turned about Z from facing the camera
};

// The object of one instance set: its shape drawn from instance_seed alone
// (so every frame of the instance shows the same physical object), its view
// drawn from view_seed: distance, pan, tilt, camera height, object yaw.
// Throws std::invalid_argument for an unknown class or a bad placement.
SceneModel random_scene(const std::string& class_name, std::uint32_t instance_seed, std::uint32_t view_seed,
                        const Placement& placement = Placement());

}  // namespace plocrl
