#pragma once
// What a scene is: its id, its frame file and the options it is segmented
// under (library(plocrl) scene options). Unset options keep the core's
// defaults (FrameOptions, NormalOptions, SegmentParams), so the defaults live
// in one place.

#include "frame.hpp"
#include "input_defaults.hpp"
#include "normals.hpp"
#include "segment.hpp"

#include <optional>
#include <string>

namespace plocrl::foreign {

struct SceneOptions {
  std::optional<std::string> camera;  // "kinect", "xtion", "sr3000"
  std::optional<int> xstep, ystep;
  std::optional<std::string> loc, mask;  // absolute paths
  std::optional<double> max_range;       // metres
  std::optional<double> angle;           // degrees
  std::optional<bool> distance_threshold;
  std::optional<double> min_region_base;
  std::optional<bool> smoothing;
  // A named parameter set (segment_presets.hpp), applied once the camera is
  // known; normal_radius / distance_factor, when set, win over it.
  std::optional<std::string> preset;  // "default", "kinect_far"
  std::optional<int> normal_radius;
  std::optional<double> distance_factor;

  bool operator==(const SceneOptions& o) const;
  bool operator!=(const SceneOptions& o) const { return !(*this == o); }
};

struct SceneSpec {
  std::string id;
  std::string file;  // absolute path
  SceneOptions options;

  bool same_source(const SceneSpec& o) const { return file == o.file && options == o.options; }
};

// The core's option structs for a scene (throws std::invalid_argument for an
// unknown camera, an unknown preset or a preset the camera does not take).
// Without min_region_base the scene gets the base that fits its input kind
// (input_defaults.hpp: 10 for a crop, 175 otherwise), as the segment tool
// does, so a crop segments the same however it is reached.
struct CoreOptions {
  FrameOptions frame;
  NormalOptions normals;
  SegmentParams params;
  InputKind kind = InputKind::full_frame;
};
CoreOptions core_options(const SceneSpec& spec);

// Every parameter that changes a segmentation, as canonical text (numbers
// with 17 significant digits), for the disk cache key.
std::string parameter_text(const CoreOptions& options);

}  // namespace plocrl::foreign
