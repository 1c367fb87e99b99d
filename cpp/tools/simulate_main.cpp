// plocrl-simulate: synthetic depth frames of the rescue domain with ground
// truth (./plocrl simulate). Layout and files: cpp/core/simulate.hpp.
//
// usage: plocrl-simulate --class stairs|pitch_ramp|roll_ramp|box|wall|floor|all
//          --count N --seed S --camera kinect|xtion|sr3000 --out DIR
//          [--frames-per-instance F] [--min-distance M] [--max-distance M] [--no-noise]
// Prints one line per class (frames, instance sets, files). Exit status 0 on
// success, 1 when writing fails (files already written are whole, the one
// being written is not left behind), 2 on a usage error.

#include "camera.hpp"
#include "cli_usage.hpp"
#include "errors.hpp"
#include "scene_model.hpp"
#include "simulate.hpp"

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <string>

namespace {

using namespace plocrl;

void print_usage(std::ostream& out) {
  out << "usage: ./plocrl simulate --class stairs|pitch_ramp|roll_ramp|box|wall|floor|all --count N --seed S\n"
         "         --camera kinect|xtion|sr3000 --out DIR [--frames-per-instance F]\n"
         "         [--min-distance METRES] [--max-distance METRES] [--no-noise]\n"
         "\n"
         "Ray-casts synthetic depth frames with ground truth into DIR in the real data's\n"
         "layout (DIR/class/class_k/...); the same seed gives the same files. The stairs\n"
         "experiments read DIR = out/sim/rescue of the checkout (experiments/stairs.pl).\n"
         "  --help, -h  this text\n";
}

const ToolUsage usage("simulate", print_usage);

long parse_integer(const std::string& option, const std::string& text, long lo, long hi) {
  const double v = usage.number(option, text);
  if (v != double(long(v)) || v < double(lo) || v > double(hi))
    usage.error(option + " needs an integer in " + std::to_string(lo) + ".." + std::to_string(hi) + ", not '" + text + "'");
  return long(v);
}

DatasetOptions parse_arguments(int argc, char** argv) {
  DatasetOptions o;
  bool have_class = false, have_count = false, have_seed = false, have_out = false;
  usage.exit_on_help(argc, argv);
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&] { return usage.value(argc, argv, i); };
    if (arg == "--class") {
      const std::string c = value();
      if (c == "all") {
        o.classes = scene_classes();
      } else {
        bool known = false;
        for (const std::string& k : scene_classes()) known = known || k == c;
        if (!known) usage.error("unknown class '" + c + "' (valid: stairs, pitch_ramp, roll_ramp, box, wall, floor, all)");
        o.classes = {c};
      }
      have_class = true;
    } else if (arg == "--count") {
      o.count = int(parse_integer(arg, value(), 1, 1000000));
      have_count = true;
    } else if (arg == "--seed") {
      o.seed = std::uint32_t(parse_integer(arg, value(), 0, 4294967295L));
      have_seed = true;
    } else if (arg == "--camera") {
      try {
        o.camera = camera_by_name(value());
      } catch (const std::invalid_argument& e) {
        usage.error(e.what());
      }
    } else if (arg == "--out") {
      o.out_dir = value();
      have_out = !o.out_dir.empty();
    } else if (arg == "--frames-per-instance") {
      o.frames_per_instance = int(parse_integer(arg, value(), 1, 1000000));
    } else if (arg == "--min-distance") {
      o.simulation.placement.min_distance = usage.number(arg, value());
    } else if (arg == "--max-distance") {
      o.simulation.placement.max_distance = usage.number(arg, value());
    } else if (arg == "--no-noise") {
      o.simulation.noise = false;
    } else if (arg.rfind("-", 0) == 0) {
      usage.error("unknown option " + arg);
    } else {
      usage.error("unexpected argument " + arg);
    }
  }
  if (!have_class) usage.error("--class is required");
  if (!have_count) usage.error("--count is required");
  if (!have_seed) usage.error("--seed is required");
  if (!have_out) usage.error("--out is required");
  const Placement& p = o.simulation.placement;
  if (!(p.min_distance > 0 && p.max_distance >= p.min_distance))
    usage.error("need 0 < --min-distance <= --max-distance");
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  const DatasetOptions options = parse_arguments(argc, argv);
  std::printf("%-12s %7s %9s %7s\n", "class", "frames", "instances", "files");
  std::size_t total = 0;
  try {
    for (const std::string& c : options.classes) {
      DatasetOptions one = options;
      one.classes = {c};
      const std::size_t files = write_dataset(one).size();
      total += files;
      std::printf("%-12s %7d %9d %7zu\n", c.c_str(), one.count,
                  (one.count + one.frames_per_instance - 1) / one.frames_per_instance, files);
      std::fflush(stdout);
    }
  } catch (const InputError& e) {
    std::cerr << "plocrl simulate: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "plocrl simulate: " << e.what() << "\n";
    return 1;
  }
  std::printf("%zu files in %s (camera %s, seed %u)\n", total, options.out_dir.c_str(), options.camera.name.c_str(),
              options.seed);
  return 0;
}
