#include "input_defaults.hpp"

#include "input_file.hpp"
#include "segment.hpp"

#include <filesystem>

namespace plocrl {

InputKind input_kind(const std::string& path, const FrameOptions& options) {
  const std::string ext = lower_extension(path);
  if (ext == ".pcd") return InputKind::point_cloud;
  if (!options.loc_path.empty()) return InputKind::crop;
  if (options.find_companions) {
    const std::string loc = companion_paths(path).loc;
    std::error_code ec;
    if (!loc.empty() && std::filesystem::exists(loc, ec)) return InputKind::crop;
  }
  return InputKind::full_frame;
}

double default_min_region_base(InputKind kind) {
  return kind == InputKind::crop ? object_min_region_base : SegmentParams().min_region_size_base;
}

const char* input_kind_name(InputKind kind) {
  switch (kind) {
    case InputKind::crop: return "UW crop";
    case InputKind::full_frame: return "full frame";
    case InputKind::point_cloud: return "point cloud";
  }
  return "frame";
}

}  // namespace plocrl
