#pragma once
// The segmentation defaults that fit the kind of input a frame is, decided
// from its name and companions before it is loaded (report 3.2.2 and 7.1).
//
//  - A crop (a depth image placed in the full frame by a crop location: an
//    explicit loc, or the `_loc.txt` companion of an `X_depthcrop` image,
//    as load_frame finds it) shows one small household object: minimum
//    region base 10, the report's value for objects (7.1). With the planar
//    base 175 a UW crop of a ball keeps no region at all.
//  - Anything else (a full depth frame, a PCD cloud) keeps the planar
//    default, SegmentParams' base (175, report 3.2.2).
//
// The preset is not chosen from the frame. The defaults were measured on
// real Kinect frames within 1.5 m and kinect_far on simulated frames at
// 1-3 m (segment_presets.hpp). A rule such as "median valid depth past
// 1.5 m" never fires on the real full frames we have (table_1: medians
// 0.69-1.21 m). Frame 60, whose wall (median 1.39 m) the defaults cut into
// strips and kinect_far keeps whole, has its median at 1.17 m and 12
// percent of its points past 1.5 m; a rule that fired there has no real
// ground truth to set its threshold on, and it would change desk frames
// the published support and contact figures were measured on. So
// kinect_far stays asked for by name (--preset, preset(kinect_far)).

#include "frame.hpp"

#include <string>

namespace plocrl {

enum class InputKind { crop, full_frame, point_cloud };

constexpr double object_min_region_base = 10;  // report 7.1: household objects

// What path is under options (the same companion rule as load_frame; the
// file itself is not read).
InputKind input_kind(const std::string& path, const FrameOptions& options = FrameOptions());

// The minimum region base that fits the kind.
double default_min_region_base(InputKind kind);

// "UW crop", "full frame", "point cloud".
const char* input_kind_name(InputKind kind);

}  // namespace plocrl
