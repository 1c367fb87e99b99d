// plocrl-segment: depth frames to planar regions (./plocrl segment).
//
// For each FILE writes OUT/ID.seg (report Figure 8.6) and OUT/ID_labels.png,
// optionally one PCD per region, and prints one line per frame:
// id, points, regions, milliseconds. Without --min-region-base one line on
// stderr per file says the base its kind got (input_defaults.hpp); a frame
// left with no region is written, with a warning. A file that fails prints
// its error and leaves no output behind; the exit status is 1 when any file
// failed, 2 on a usage error.

#include "camera.hpp"
#include "cli_usage.hpp"
#include "errors.hpp"
#include "input_defaults.hpp"
#include "pipeline.hpp"
#include "region_pcd.hpp"
#include "region_summary.hpp"
#include "render.hpp"
#include "scene_id.hpp"
#include "segfile.hpp"
#include "segment_presets.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace plocrl;

struct Arguments {
  std::vector<std::string> files;
  FrameOptions frame;
  NormalOptions normals;
  SegmentParams params;
  std::string out_dir = ".";
  bool write_pcd = false;
  // A named parameter set (segment_presets.hpp: normal radius, distance
  // factor, back-fill) is applied once the camera is known; explicit
  // --normal-radius / --distance-factor win over it.
  std::string preset = "default";
  int normal_radius = 0;         // 0 = the preset's
  double distance_factor = 0;    // 0 = the preset's
  // Without --min-region-base each file gets the base that fits its kind
  // (input_defaults.hpp: 10 for a crop, 175 otherwise).
  bool min_region_base_given = false;
};

void print_usage(std::ostream& out) {
  out << "usage: ./plocrl segment FILE... [--camera kinect|sr3000|xtion] [--angle DEG]\n"
         "         [--no-distance-threshold] [--min-region-base N] [--step N]\n"
         "         [--max-range METRES] [--smooth] [--loc FILE] [--mask FILE] [--pcd] [--out DIR]\n"
         "         [--preset default|kinect_far] [--normal-radius N] [--distance-factor F]\n"
         "\n"
         "Segments depth frames (16-bit PNG or PGM in mm, organized PCD) into planar regions:\n"
         "OUT/ID.seg and OUT/ID_labels.png per frame (OUT default: the current folder);\n"
         "prints id, points, regions and milliseconds per frame.\n"
         "  --help, -h  this text\n";
}

const ToolUsage usage("segment", print_usage);

Arguments parse_arguments(int argc, char** argv) {
  Arguments args;
  usage.exit_on_help(argc, argv);
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&] { return usage.value(argc, argv, i); };
    if (arg == "--camera") {
      try {
        args.frame.camera = camera_by_name(value());
      } catch (const std::invalid_argument& e) {
        usage.error(e.what());
      }
    } else if (arg == "--angle") {
      args.params.angle_threshold_deg = usage.number(arg, value());
      if (!(args.params.angle_threshold_deg > 0 && args.params.angle_threshold_deg < 180))
        usage.error("--angle must lie in (0, 180) degrees");
    } else if (arg == "--no-distance-threshold") {
      args.params.use_distance_threshold = false;
    } else if (arg == "--min-region-base") {
      args.params.min_region_size_base = usage.number(arg, value());
      args.min_region_base_given = true;
      if (args.params.min_region_size_base < 0) usage.error("--min-region-base must not be negative");
    } else if (arg == "--step") {
      const double step = usage.number(arg, value());
      if (step < 1 || step != int(step)) usage.error("--step must be a positive integer");
      args.frame.xstep = args.frame.ystep = int(step);
    } else if (arg == "--max-range") {
      args.frame.max_range = usage.number(arg, value());
      if (!(args.frame.max_range > 0)) usage.error("--max-range must be positive");
    } else if (arg == "--smooth") {
      args.normals.smoothing = true;
    } else if (arg == "--loc") {
      args.frame.loc_path = value();
    } else if (arg == "--mask") {
      args.frame.mask_path = value();
    } else if (arg == "--preset") {
      args.preset = value();
    } else if (arg == "--normal-radius") {
      const double r = usage.number(arg, value());
      if (r < 1 || r > 15 || r != int(r)) usage.error("--normal-radius must be an integer in 1..15");
      args.normal_radius = int(r);
    } else if (arg == "--distance-factor") {
      args.distance_factor = usage.number(arg, value());
      if (!(args.distance_factor > 0)) usage.error("--distance-factor must be positive");
    } else if (arg == "--pcd") {
      args.write_pcd = true;
    } else if (arg == "--out") {
      args.out_dir = value();
    } else if (arg.rfind("--", 0) == 0) {
      usage.error("unknown option " + arg);
    } else {
      args.files.push_back(arg);
    }
  }
  if (args.files.empty()) usage.error("no input file");
  try {
    const SegmentationSettings preset = segmentation_preset(args.preset, args.frame.camera);
    args.normals.radius = preset.normals.radius;
    args.params.distance_factor = preset.params.distance_factor;
    args.params.fill_passes = preset.params.fill_passes;
    args.params.fill_distance = preset.params.fill_distance;
    args.params.fill_distance_z2 = preset.params.fill_distance_z2;
  } catch (const std::invalid_argument& e) {
    usage.error(e.what());
  }
  if (args.normal_radius) args.normals.radius = args.normal_radius;
  if (args.distance_factor > 0) args.params.distance_factor = args.distance_factor;
  if (args.files.size() > 1 && (!args.frame.loc_path.empty() || !args.frame.mask_path.empty()))
    usage.error("--loc and --mask apply to a single file");
  return args;
}

void write_outputs(const Segmentation& seg, const std::string& id, const std::filesystem::path& out,
                   const Arguments& args, std::vector<std::string>& written) {
  SegmentationFile result;
  result.object_name = id;
  for (std::size_t i = 0; i < seg.regions.size(); ++i)
    result.regions.push_back(summarise_region(seg.cloud, seg.regions[i], int(i) + 1));
  const std::string seg_path = (out / (id + ".seg")).string();
  write_segmentation_file(seg_path, result);
  written.push_back(seg_path);
  const std::string png_path = (out / (id + "_labels.png")).string();
  write_png(png_path, render_label_picture(seg.cloud, seg.regions));
  written.push_back(png_path);
  if (args.write_pcd)
    for (std::size_t i = 0; i < seg.regions.size(); ++i) {
      const std::string pcd_path = (out / (id + "_region_" + std::to_string(i + 1) + ".pcd")).string();
      write_region_pcd(pcd_path, seg.cloud, seg.regions[i]);
      written.push_back(pcd_path);
    }
}

// Segments one file and writes its outputs. Each output is written
// atomically; when a later one fails the earlier ones of this frame are
// removed, so a failed frame leaves nothing behind.
void segment_one(const std::string& file, const Arguments& args) {
  SegmentParams params = args.params;
  const InputKind kind = input_kind(file, args.frame);
  if (!args.min_region_base_given) params.min_region_size_base = default_min_region_base(kind);
  const Segmentation seg = segment_file(file, args.frame, args.normals, params);
  if (!args.min_region_base_given)  // the default is chosen here, per file, and said once
    std::cerr << "plocrl segment: " << std::filesystem::path(file).filename().string() << " is a "
              << input_kind_name(kind) << ": min region base " << params.min_region_size_base
              << (kind == InputKind::crop ? " (object default)" : " (planar default)") << "\n";
  const std::string id = scene_id_from_path(file);
  const std::filesystem::path out(args.out_dir);
  std::vector<std::string> written;
  try {
    write_outputs(seg, id, out, args, written);
  } catch (...) {
    for (const std::string& path : written) std::remove(path.c_str());
    throw;
  }
  if (seg.regions.empty())  // an empty result is written (it is one) but never silently
    std::cerr << "plocrl segment: warning: " << file << ": no regions (" << seg.cloud.valid_count()
              << " points, min region base " << params.min_region_size_base << ")\n";
  std::printf("%-28s %8zu %5zu %9.2f\n", id.c_str(), seg.cloud.valid_count(), seg.regions.size(),
              seg.load_ms + seg.normals_ms + seg.grow_ms);
  std::fflush(stdout);
}


}  // namespace

// Two input files whose scene id is the same would write the same output
// files: that is an error before anything is written.
bool ids_unique(const std::vector<std::string>& files) {
  std::map<std::string, std::string> first;
  bool ok = true;
  for (const std::string& f : files) {
    const std::string id = scene_id_from_path(f);
    const auto [it, fresh] = first.emplace(id, f);
    if (!fresh && std::filesystem::weakly_canonical(it->second) != std::filesystem::weakly_canonical(f)) {
      std::cerr << "plocrl segment: " << it->second << " and " << f << " have the same scene id '" << id
                << "' (their outputs would overwrite each other); segment them into different --out folders\n";
      ok = false;
    }
  }
  return ok;
}

int main(int argc, char** argv) {
  const Arguments args = parse_arguments(argc, argv);
  if (!ids_unique(args.files)) return 2;
  std::error_code ec;
  std::filesystem::create_directories(args.out_dir, ec);
  if (!std::filesystem::is_directory(args.out_dir)) {
    std::cerr << "plocrl segment: " << args.out_dir << ": cannot create the output folder\n";
    return 1;
  }
  std::printf("%-28s %8s %5s %9s\n", "id", "points", "regs", "ms");
  int failures = 0;
  for (const std::string& file : args.files) {
    try {
      segment_one(file, args);
    } catch (const InputError& e) {
      std::cerr << "plocrl segment: " << e.what() << "\n";
      ++failures;
    } catch (const std::exception& e) {
      std::cerr << "plocrl segment: " << file << ": " << e.what() << "\n";
      ++failures;
    }
  }
  return failures == 0 ? 0 : 1;
}
