#include "pipeline.hpp"

#include <chrono>

namespace plocrl {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

}  // namespace

Segmentation segment_cloud(OrganizedCloud cloud, const NormalOptions& normal_options, const SegmentParams& params) {
  Segmentation out;
  out.cloud = std::move(cloud);
  auto t = Clock::now();
  out.normals = estimate_normals(out.cloud, normal_options);
  out.normals_ms = ms_since(t);
  t = Clock::now();
  out.regions = grow_regions(out.cloud, out.normals, params, &out.delta);
  out.grow_ms = ms_since(t);
  return out;
}

Segmentation segment_file(const std::string& path, const FrameOptions& frame, const NormalOptions& normal_options,
                          SegmentParams params) {
  params.camera_density = frame.camera.density;
  params.xstep = frame.xstep;
  params.ystep = frame.ystep;
  const auto t = Clock::now();
  OrganizedCloud cloud = load_frame(path, frame);
  const double load_ms = ms_since(t);
  Segmentation out = segment_cloud(std::move(cloud), normal_options, params);
  out.load_ms = load_ms;
  return out;
}

}  // namespace plocrl
