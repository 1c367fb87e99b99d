// The defaults that fit the input kind (cpp/core/input_defaults.hpp), on
// real files of the shared data: which frames are crops, and their base.

#include "input_defaults.hpp"

#include <doctest/doctest.h>

#include <filesystem>
#include <string>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

const std::string kData = PLOCRL_SHARED_DATA;
const std::string kCrop = kData + "/uw-objects/ball/ball_1/ball_1_1_10";

// A copy of the ball crop without its _loc.txt, removed at scope exit.
struct LonelyCrop {
  fs::path dir = fs::temp_directory_path() / ("plocrl_kind_" + std::to_string(::getpid()));
  fs::path depth = dir / "ball_1_1_10_depthcrop.png";
  LonelyCrop() {
    fs::create_directories(dir);
    fs::copy_file(kCrop + "_depthcrop.png", depth, fs::copy_options::overwrite_existing);
  }
  ~LonelyCrop() { fs::remove_all(dir); }
};

}  // namespace

TEST_CASE("InputDefaults/AUwCropWithItsLocIsACropWithTheObjectBase") {
  const plocrl::InputKind kind = plocrl::input_kind(kCrop + "_depthcrop.png");
  CHECK(kind == plocrl::InputKind::crop);
  CHECK(plocrl::default_min_region_base(kind) == 10);
  CHECK(std::string(plocrl::input_kind_name(kind)) == "UW crop");
}

TEST_CASE("InputDefaults/AFullFrameAndACloudKeepThePlanarBase") {
  const plocrl::InputKind frame = plocrl::input_kind(kData + "/uw-scenes/table_1/table_1_60_depth.png");
  CHECK(frame == plocrl::InputKind::full_frame);
  CHECK(plocrl::default_min_region_base(frame) == 175);
  const plocrl::InputKind cloud = plocrl::input_kind(kData + "/osd/learn/learn0.pcd");
  CHECK(cloud == plocrl::InputKind::point_cloud);
  CHECK(plocrl::default_min_region_base(cloud) == 175);
}

// The crop location decides, as in load_frame: the name alone does not
// make a crop, an explicit loc makes any image one, and without companion
// search the _loc.txt beside it is not looked for.
TEST_CASE("InputDefaults/TheCropLocationDecides") {
  const LonelyCrop lonely;
  CHECK(plocrl::input_kind(lonely.depth.string()) == plocrl::InputKind::full_frame);
  plocrl::FrameOptions with_loc;
  with_loc.loc_path = kCrop + "_loc.txt";
  CHECK(plocrl::input_kind(lonely.depth.string(), with_loc) == plocrl::InputKind::crop);
  plocrl::FrameOptions no_companions;
  no_companions.find_companions = false;
  CHECK(plocrl::input_kind(kCrop + "_depthcrop.png", no_companions) == plocrl::InputKind::full_frame);
}
