#include "scene_spec.hpp"

#include "camera.hpp"
#include "segment_presets.hpp"

#include <iomanip>
#include <sstream>

namespace plocrl::foreign {

bool SceneOptions::operator==(const SceneOptions& o) const {
  return camera == o.camera && xstep == o.xstep && ystep == o.ystep && loc == o.loc && mask == o.mask &&
         max_range == o.max_range && angle == o.angle && distance_threshold == o.distance_threshold &&
         min_region_base == o.min_region_base && smoothing == o.smoothing && preset == o.preset &&
         normal_radius == o.normal_radius && distance_factor == o.distance_factor;
}

CoreOptions core_options(const SceneSpec& spec) {
  const SceneOptions& o = spec.options;
  CoreOptions c;
  if (o.camera) c.frame.camera = camera_by_name(*o.camera);
  if (o.xstep) c.frame.xstep = *o.xstep;
  if (o.ystep) c.frame.ystep = *o.ystep;
  if (o.loc) c.frame.loc_path = *o.loc;
  if (o.mask) c.frame.mask_path = *o.mask;
  if (o.max_range) c.frame.max_range = *o.max_range;
  if (o.angle) c.params.angle_threshold_deg = *o.angle;
  if (o.distance_threshold) c.params.use_distance_threshold = *o.distance_threshold;
  c.kind = input_kind(spec.file, c.frame);
  c.params.min_region_size_base = o.min_region_base ? *o.min_region_base : default_min_region_base(c.kind);
  if (o.smoothing) c.normals.smoothing = *o.smoothing;
  // As the segment tool: the preset needs the camera, explicit values win.
  if (o.preset) {
    const SegmentationSettings preset = segmentation_preset(*o.preset, c.frame.camera);
    c.normals.radius = preset.normals.radius;
    c.params.distance_factor = preset.params.distance_factor;
    c.params.fill_passes = preset.params.fill_passes;
    c.params.fill_distance = preset.params.fill_distance;
    c.params.fill_distance_z2 = preset.params.fill_distance_z2;
  }
  if (o.normal_radius) c.normals.radius = *o.normal_radius;
  if (o.distance_factor) c.params.distance_factor = *o.distance_factor;
  // segment_file takes these from the frame options; set them here too so
  // that the key text shows what is used.
  c.params.camera_density = c.frame.camera.density;
  c.params.xstep = c.frame.xstep;
  c.params.ystep = c.frame.ystep;
  return c;
}

std::string parameter_text(const CoreOptions& c) {
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out << std::setprecision(17);
  const CameraModel& cam = c.frame.camera;
  out << "camera " << cam.name << ' ' << cam.width << ' ' << cam.height << ' ' << cam.fx << ' ' << cam.fy << ' '
      << cam.cx << ' ' << cam.cy << ' ' << cam.density << '\n';
  out << "frame loc=" << c.frame.loc_path << " mask=" << c.frame.mask_path << " companions=" << c.frame.find_companions
      << " max_range=" << c.frame.max_range << " step=" << c.frame.xstep << ',' << c.frame.ystep << '\n';
  out << "normals " << c.normals.radius << ' ' << c.normals.min_valid_neighbours << ' '
      << c.normals.depth_change_factor << ' ' << c.normals.smoothing << '\n';
  const SegmentParams& p = c.params;
  out << "segment " << p.min_neighbour_num << ' ' << p.base_update_step << ' ' << p.num_initial_points << ' '
      << p.angle_threshold_deg << ' ' << p.angle_mf << ' ' << p.use_distance_threshold << ' ' << p.distance_factor
      << ' ' << p.distance_threshold << ' ' << p.min_region_size_base << ' ' << p.camera_density << ' ' << p.xstep
      << ',' << p.ystep << '\n';
  if (p.fill_passes > 0)  // only a preset turns the back-fill on; default keys stay as they were
    out << "fill " << p.fill_passes << ' ' << p.fill_distance << ' ' << p.fill_distance_z2 << '\n';
  return out.str();
}

}  // namespace plocrl::foreign
