// End-to-end tests of the segment tool (./plocrl segment): real files in,
// files and exit status out; bad input gets a message naming the file and the
// reason, a non-zero exit status and no output file.

#include "scene_id.hpp"
#include "segfile.hpp"

#include <doctest/doctest.h>
#include <opencv2/imgcodecs.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

const std::string kData = PLOCRL_SHARED_DATA;
const std::string kCrop = kData + "/uw-objects/ball/ball_1/ball_1_1_10";

struct RunResult {
  int status = -1;
  std::string output;  // stdout and stderr together
};

std::string quote(const std::string& s) { return "'" + s + "'"; }

RunResult run_tool(const std::string& arguments) {
  RunResult result;
  const std::string command = std::string(PLOCRL_SEGMENT_TOOL) + " " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.output.append(buffer.data(), n);
  const int raw = pclose(pipe);
  result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return result;
}

// A fresh empty folder under the system temp folder, removed at scope exit.
struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("plocrl_tool_" + std::to_string(::getpid()) + "_" + std::to_string(counter()++));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  static int& counter() {
    static int n = 0;
    return n;
  }
  std::size_t file_count() const {
    std::size_t n = 0;
    for (auto it = fs::recursive_directory_iterator(path); it != fs::recursive_directory_iterator(); ++it)
      n += it->is_regular_file();
    return n;
  }
};

void copy_file_to(const std::string& from, const fs::path& to) { fs::copy_file(from, to, fs::copy_options::overwrite_existing); }

// Checks the contract for one bad input: non-zero status, the file and the
// reason in the message, nothing written into the output folder.
void check_rejected(const fs::path& input, const std::string& reason_word, const std::string& extra = "") {
  TempDir out;
  const RunResult r = run_tool(quote(input.string()) + " " + extra + " --out " + quote(out.path.string()));
  CAPTURE(r.output);
  CHECK(r.status != 0);
  CHECK(r.output.find(input.filename().string()) != std::string::npos);
  CHECK(r.output.find(reason_word) != std::string::npos);
  CHECK(out.file_count() == 0);
}

}  // namespace

TEST_CASE("SegmentTool/WritesSegFileAndPictureForARealCrop") {
  TempDir out;
  const RunResult r = run_tool(quote(kCrop + "_depthcrop.png") + " --min-region-base 10 --out " + quote(out.path.string()));
  CAPTURE(r.output);
  REQUIRE(r.status == 0);
  const std::string id = plocrl::scene_id_from_path(kCrop + "_depthcrop.png");
  CHECK(id == "ball_1_1_10");
  REQUIRE(fs::exists(out.path / (id + ".seg")));
  REQUIRE(fs::exists(out.path / (id + "_labels.png")));

  // The printed line names the id and the region count the file holds.
  const plocrl::SegmentationFile seg = plocrl::read_segmentation_file((out.path / (id + ".seg")).string());
  CHECK(seg.object_name == id);
  std::istringstream lines(r.output);
  std::string line, printed_id;
  std::size_t points = 0, regions = 0;
  std::getline(lines, line);  // header
  std::getline(lines, line);
  std::istringstream(line) >> printed_id >> points >> regions;
  CHECK(printed_id == id);
  CHECK(points > 1000);
  CHECK(regions == seg.regions.size());
  CHECK(regions >= 1);

  const cv::Mat picture = cv::imread((out.path / (id + "_labels.png")).string(), cv::IMREAD_COLOR);
  CHECK_FALSE(picture.empty());
}

TEST_CASE("SegmentTool/PcdRegionsOnRequest") {
  TempDir out;
  const RunResult r = run_tool(quote(kData + "/uw-scenes/table_1/table_1_60_depth.png") + " --step 2 --pcd --out " +
                               quote(out.path.string()));
  CAPTURE(r.output);
  REQUIRE(r.status == 0);
  const plocrl::SegmentationFile seg = plocrl::read_segmentation_file((out.path / "table_1_60.seg").string());
  REQUIRE(seg.regions.size() >= 2);
  for (std::size_t i = 1; i <= seg.regions.size(); ++i)
    CHECK(fs::exists(out.path / ("table_1_60_region_" + std::to_string(i) + ".pcd")));
}

namespace {
std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}
}  // namespace

// --preset kinect_far is normal radius 7, distance factor 12 and the
// back-fill (segment_presets.hpp): the same regions as the two parameters
// alone, with points given back, and other regions than the defaults on a
// real desk frame.
TEST_CASE("SegmentTool/PresetIsItsParameters") {
  const std::string frame = quote(kData + "/uw-scenes/table_1/table_1_60_depth.png");
  TempDir by_name, by_values, plain;
  REQUIRE(run_tool(frame + " --preset kinect_far --out " + quote(by_name.path.string())).status == 0);
  REQUIRE(run_tool(frame + " --normal-radius 7 --distance-factor 12 --out " + quote(by_values.path.string())).status == 0);
  REQUIRE(run_tool(frame + " --out " + quote(plain.path.string())).status == 0);
  const std::string a = read_text(by_name.path / "table_1_60.seg");
  const std::string b = read_text(by_values.path / "table_1_60.seg");
  const std::string c = read_text(plain.path / "table_1_60.seg");
  REQUIRE_FALSE(a.empty());
  CHECK(a != b);
  CHECK(a != c);
  const auto far = plocrl::read_segmentation_file((by_name.path / "table_1_60.seg").string());
  const auto r7f12 = plocrl::read_segmentation_file((by_values.path / "table_1_60.seg").string());
  const auto def = plocrl::read_segmentation_file((plain.path / "table_1_60.seg").string());
  CHECK(far.regions.size() == r7f12.regions.size());
  CHECK(far.regions.size() != def.regions.size());
}

TEST_CASE("SegmentTool/PresetUsageErrors") {
  const std::string crop = quote(kCrop + "_depthcrop.png");
  const RunResult unknown = run_tool(crop + " --preset nearby");
  CHECK(unknown.status == 2);
  CHECK(unknown.output.find("unknown segmentation preset 'nearby'") != std::string::npos);
  const RunResult sr = run_tool(crop + " --camera sr3000 --preset kinect_far");
  CHECK(sr.status == 2);
  CHECK(sr.output.find("kinect or xtion") != std::string::npos);
  CHECK(run_tool(crop + " --normal-radius 0").status == 2);
  CHECK(run_tool(crop + " --normal-radius 2.5").status == 2);
  CHECK(run_tool(crop + " --distance-factor -1").status == 2);
}

TEST_CASE("SegmentTool/MissingFile") {
  check_rejected(fs::path(kData) / "uw-objects/ball/ball_1/no_such_frame_depthcrop.png", "no such file");
}

TEST_CASE("SegmentTool/TruncatedPng") {
  TempDir in;
  const fs::path broken = in.path / "broken_depth.png";
  {
    std::ifstream src(kData + "/uw-scenes/table_1/table_1_60_depth.png", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(src)), std::istreambuf_iterator<char>());
    REQUIRE(bytes.size() > 1000);
    std::ofstream(broken, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size() / 3));
  }
  TempDir out;
  const RunResult r = run_tool(quote(broken.string()) + " --out " + quote(out.path.string()));
  CAPTURE(r.output);
  CHECK(r.status != 0);
  CHECK(r.output.find("broken_depth.png") != std::string::npos);
  CHECK(out.file_count() == 0);
}

TEST_CASE("SegmentTool/ColourPngGivenAsDepth") {
  TempDir in;
  const fs::path colour = in.path / "colour_depthcrop.png";
  copy_file_to(kCrop + "_crop.png", colour);
  check_rejected(colour, "16-bit");
}

TEST_CASE("SegmentTool/GarbageLocFile") {
  TempDir in;
  const fs::path depth = in.path / "x_1_1_1_depthcrop.png";
  copy_file_to(kCrop + "_depthcrop.png", depth);
  std::ofstream(in.path / "x_1_1_1_loc.txt") << "not,a number\n";
  TempDir out;
  const RunResult r = run_tool(quote(depth.string()) + " --out " + quote(out.path.string()));
  CAPTURE(r.output);
  CHECK(r.status != 0);
  CHECK(r.output.find("x_1_1_1_loc.txt") != std::string::npos);
  CHECK(out.file_count() == 0);
}

TEST_CASE("SegmentTool/CropWhollyOutsideTheCameraFrame") {
  TempDir in;
  const fs::path depth = in.path / "y_1_1_1_depthcrop.png";
  copy_file_to(kCrop + "_depthcrop.png", depth);
  std::ofstream(in.path / "y_1_1_1_loc.txt") << "650,470\n";
  TempDir out;
  const RunResult r = run_tool(quote(depth.string()) + " --out " + quote(out.path.string()));
  CAPTURE(r.output);
  CHECK(r.status != 0);
  CHECK(r.output.find("y_1_1_1") != std::string::npos);
  CHECK(r.output.find("wholly outside") != std::string::npos);
  CHECK(out.file_count() == 0);
}

TEST_CASE("SegmentTool/CropPastTheFrameEdgeIsSegmented") {
  // The 73x56 ball crop at 630,470 runs 62 columns and 45 rows past the frame.
  TempDir in;
  const fs::path depth = in.path / "z_1_1_1_depthcrop.png";
  copy_file_to(kCrop + "_depthcrop.png", depth);
  std::ofstream(in.path / "z_1_1_1_loc.txt") << "630,470\n";
  TempDir out;
  const RunResult r = run_tool(quote(depth.string()) + " --out " + quote(out.path.string()));
  CAPTURE(r.output);
  CHECK(r.status == 0);
  CHECK(fs::exists(out.path / "z_1_1_1.seg"));
}

TEST_CASE("SegmentTool/PcdWithoutXyz") {
  TempDir in;
  const fs::path pcd = in.path / "no_xyz.pcd";
  std::ofstream(pcd) << "# .PCD v0.7\nVERSION 0.7\nFIELDS intensity\nSIZE 4\nTYPE F\nCOUNT 1\n"
                        "WIDTH 2\nHEIGHT 2\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 4\nDATA ascii\n1\n2\n3\n4\n";
  check_rejected(pcd, "field");
}

TEST_CASE("SegmentTool/UsageErrors") {
  CHECK(run_tool("").status == 2);
  CHECK(run_tool(quote(kCrop + "_depthcrop.png") + " --camera pinhole").status == 2);
  CHECK(run_tool(quote(kCrop + "_depthcrop.png") + " --step zero").status == 2);
}

TEST_CASE("SegmentTool/OneBadFileDoesNotStopTheOthers") {
  TempDir out;
  const RunResult r = run_tool(quote(kData + "/no_such.png") + " " + quote(kCrop + "_depthcrop.png") +
                               " --min-region-base 10 --out " + quote(out.path.string()));
  CAPTURE(r.output);
  CHECK(r.status == 1);
  CHECK(fs::exists(out.path / "ball_1_1_10.seg"));
  CHECK(r.output.find("no_such.png") != std::string::npos);
}

// The minimum region base fits the input kind when --min-region-base is not
// given (input_defaults.hpp), and the tool says which it chose, once per file.
TEST_CASE("SegmentTool/CropGetsTheObjectDefault") {
  TempDir out;
  const RunResult r = run_tool(quote(kCrop + "_depthcrop.png") + " --out " + quote(out.path.string()));
  CAPTURE(r.output);
  REQUIRE(r.status == 0);
  CHECK(r.output.find("plocrl segment: ball_1_1_10_depthcrop.png is a UW crop: min region base 10 (object default)") !=
        std::string::npos);
  const plocrl::SegmentationFile seg = plocrl::read_segmentation_file((out.path / "ball_1_1_10.seg").string());
  CHECK(seg.regions.size() == 21);  // as with --min-region-base 10; 0 with the planar 175
  CHECK(r.output.find("warning") == std::string::npos);
}

TEST_CASE("SegmentTool/FullFrameKeepsThePlanarDefault") {
  TempDir out;
  const std::string frame = kData + "/uw-scenes/table_1/table_1_60_depth.png";
  const RunResult r = run_tool(quote(frame) + " --out " + quote(out.path.string()));
  CAPTURE(r.output);
  REQUIRE(r.status == 0);
  CHECK(r.output.find("plocrl segment: table_1_60_depth.png is a full frame: min region base 175 (planar default)") !=
        std::string::npos);
  const plocrl::SegmentationFile seg = plocrl::read_segmentation_file((out.path / "table_1_60.seg").string());
  CHECK(seg.regions.size() == 34);
}

// An explicit option wins and no default is said; a frame left with no
// region is written (it is the result) with a warning.
TEST_CASE("SegmentTool/ExplicitBaseWinsAndAnEmptyResultWarns") {
  TempDir out;
  const RunResult r = run_tool(quote(kCrop + "_depthcrop.png") + " --min-region-base 175 --out " + quote(out.path.string()));
  CAPTURE(r.output);
  REQUIRE(r.status == 0);
  CHECK(r.output.find(" default)") == std::string::npos);
  CHECK(r.output.find("warning: " + kCrop + "_depthcrop.png: no regions (2453 points, min region base 175)") !=
        std::string::npos);
  const plocrl::SegmentationFile seg = plocrl::read_segmentation_file((out.path / "ball_1_1_10.seg").string());
  CHECK(seg.regions.empty());
}

// Two inputs with one scene id would overwrite each other's .seg and
// picture: refused before anything is written.
TEST_CASE("SegmentTool/SameSceneIdTwiceIsRefused") {
  TempDir in, out;
  fs::create_directories(in.path / "a");
  fs::create_directories(in.path / "b");
  for (const char* sub : {"a", "b"}) {
    fs::copy_file(kCrop + "_depthcrop.png", in.path / sub / "ball_1_1_10_depthcrop.png");
    fs::copy_file(kCrop + "_loc.txt", in.path / sub / "ball_1_1_10_loc.txt");
  }
  const fs::path target = out.path / "o";
  const RunResult r = run_tool(quote((in.path / "a" / "ball_1_1_10_depthcrop.png").string()) + " " +
                               quote((in.path / "b" / "ball_1_1_10_depthcrop.png").string()) + " --out " +
                               quote(target.string()));
  CAPTURE(r.output);
  CHECK(r.status == 2);
  CHECK(r.output.find("have the same scene id 'ball_1_1_10'") != std::string::npos);
  CHECK(!fs::exists(target));
}
