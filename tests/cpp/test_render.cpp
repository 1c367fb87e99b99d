// Label pictures (report Figure 4.2, legend of Figure 8.5): size, colours of
// region, background and invalid pixels, the legend, and PNG writing.
#include "errors.hpp"
#include "render.hpp"

#include <doctest/doctest.h>
#include <opencv2/imgcodecs.hpp>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

using namespace plocrl;
namespace fs = std::filesystem;

namespace {

// A w x h grid, all valid except the bottom row; region 1 is the left block
// of columns [0, w/3), region 2 the block [w/3, 2w/3) above the bottom row.
OrganizedCloud test_cloud(int w, int h, std::vector<Region>& regions) {
  OrganizedCloud cloud(w, h);
  regions.assign(2, Region{});
  for (int row = 0; row + 1 < h; ++row)
    for (int col = 0; col < w; ++col) {
      cloud.at(col, row) = Point(0.001f * col, 0.001f * row, 1.0f);
      if (col < w / 3) regions[0].indices.push_back(cloud.index(col, row));
      else if (col < 2 * w / 3) regions[1].indices.push_back(cloud.index(col, row));
    }
  return cloud;
}

double rgb_distance(const cv::Vec3b& a, const cv::Vec3b& b) {
  double d = 0;
  for (int k = 0; k < 3; ++k) d += (double(a[k]) - b[k]) * (double(a[k]) - b[k]);
  return std::sqrt(d);
}

}  // namespace

TEST_CASE("Render/LegendHasThirtyClearlyDistinctColours") {
  const auto& colours = legend_colours();
  std::set<std::tuple<int, int, int>> distinct;
  double closest = 1e9;
  for (std::size_t i = 0; i < colours.size(); ++i) {
    distinct.insert({colours[i][0], colours[i][1], colours[i][2]});
    closest = std::min({closest, rgb_distance(colours[i], unassigned_colour), rgb_distance(colours[i], invalid_colour)});
    for (std::size_t j = i + 1; j < colours.size(); ++j) closest = std::min(closest, rgb_distance(colours[i], colours[j]));
  }
  CHECK(distinct.size() == 30);
  CHECK(closest >= 50.0);  // render.hpp documents 51
  CHECK(region_colour(1) == colours[0]);
  CHECK(region_colour(30) == colours[29]);
  CHECK(region_colour(31) == colours[0]);  // (N - 1) mod 30
  CHECK(region_colour(47) == colours[16]);
  CHECK_THROWS_AS(region_colour(0), std::invalid_argument);
}

TEST_CASE("Render/FullFramePictureHasGridSizePlusLegend") {
  std::vector<Region> regions;
  const OrganizedCloud cloud = test_cloud(640, 480, regions);
  const cv::Mat picture = render_label_picture(cloud, regions);
  CHECK(picture.type() == CV_8UC3);
  CHECK(picture.cols == 640);
  CHECK(picture.rows == 480 + 40);
  CHECK(label_picture_scale(640) == 1);

  // Away from the written numbers: region colours, background, invalid row.
  CHECK(picture.at<cv::Vec3b>(10, 5) == region_colour(1));
  CHECK(picture.at<cv::Vec3b>(470, 300) == region_colour(2));
  CHECK(picture.at<cv::Vec3b>(100, 600) == unassigned_colour);
  CHECK(picture.at<cv::Vec3b>(479, 100) == invalid_colour);

  // The region's number is written at its centroid (col ~106, row ~239).
  int changed = 0;
  for (int row = 229; row < 250; ++row)
    for (int col = 96; col < 117; ++col) changed += picture.at<cv::Vec3b>(row, col) != region_colour(1);
  CHECK(changed > 10);

  // Legend cells, sampled in a corner clear of their digits.
  for (int i = 0; i < 30; ++i) {
    const int x = (i % 15) * 25 + 2, y = 480 + (i / 15) * 20 + 2;
    CHECK(picture.at<cv::Vec3b>(y, x) == legend_colours()[std::size_t(i)]);
  }
  CHECK(picture.at<cv::Vec3b>(485, 500) == invalid_colour);  // right of the legend
}

namespace {

// Columns of legend cell i in which some pixel differs from the cell's
// colour: the width of the number written in it.
int legend_ink_width(const cv::Mat& picture, int legend_top, int i) {
  const cv::Vec3b colour = legend_colours()[std::size_t(i)];
  const int x0 = (i % 15) * 25, y0 = legend_top + (i / 15) * 20;
  int first = 25, last = -1;
  for (int dx = 0; dx < 25; ++dx)
    for (int dy = 0; dy < 20; ++dy)
      if (picture.at<cv::Vec3b>(y0 + dy, x0 + dx) != colour) {
        first = std::min(first, dx);
        last = std::max(last, dx);
      }
  return last < first ? 0 : last - first + 1;
}

}  // namespace

// The legend numbers its cells as the .seg file numbers regions: cell 0
// shows "1", the number of the region painted in its colour.
TEST_CASE("Render/LegendNumbersRegionsFromOne") {
  CHECK(legend_cell_text(0) == "1");
  CHECK(legend_cell_text(8) == "9");
  CHECK(legend_cell_text(9) == "10");
  CHECK(legend_cell_text(29) == "30");
  for (int i = 0; i < legend_size; ++i)
    CHECK(region_colour(std::stoi(legend_cell_text(i))) == legend_colours()[std::size_t(i)]);
  CHECK_THROWS_AS(legend_cell_text(-1), std::invalid_argument);
  CHECK_THROWS_AS(legend_cell_text(30), std::invalid_argument);

  // In the picture: cell 8 holds one digit ("9"), cell 9 two ("10"); with
  // colour indices they would be "8" and "9", as wide as each other.
  std::vector<Region> regions;
  const OrganizedCloud cloud = test_cloud(640, 480, regions);
  const cv::Mat picture = render_label_picture(cloud, regions);
  const int one_digit = legend_ink_width(picture, 480, 8);
  const int two_digits = legend_ink_width(picture, 480, 9);
  REQUIRE(one_digit > 0);
  CHECK(two_digits > one_digit + 3);
  CHECK(legend_ink_width(picture, 480, 0) < legend_ink_width(picture, 480, 29));  // "1" against "30"
}

TEST_CASE("Render/NarrowCropIsEnlargedToFitTheLegend") {
  std::vector<Region> regions;
  const OrganizedCloud cloud = test_cloud(100, 60, regions);
  REQUIRE(label_picture_scale(100) == 4);
  CHECK(label_picture_scale(374) == 2);
  CHECK(label_picture_scale(375) == 1);
  const cv::Mat picture = render_label_picture(cloud, regions);
  CHECK(picture.cols == 400);
  CHECK(picture.rows == 240 + 40);
  // Grid pixel (col 2, row 3) fills the 4 x 4 block at (8, 12).
  for (int dy = 0; dy < 4; ++dy)
    for (int dx = 0; dx < 4; ++dx) CHECK(picture.at<cv::Vec3b>(12 + dy, 8 + dx) == region_colour(1));
  CHECK(picture.at<cv::Vec3b>(4 * 59 + 1, 4 * 50 + 1) == invalid_colour);
  CHECK(picture.at<cv::Vec3b>(4 * 2 + 1, 4 * 90 + 1) == unassigned_colour);
  CHECK(picture.at<cv::Vec3b>(240 + 20 + 2, 14 * 25 + 2) == legend_colours()[29]);
}

TEST_CASE("Render/BadInputIsRefused") {
  std::vector<Region> regions;
  const OrganizedCloud cloud = test_cloud(20, 10, regions);
  regions[1].indices.push_back(200);
  CHECK_THROWS_AS(render_label_picture(cloud, regions), std::invalid_argument);
  CHECK_THROWS_AS(render_label_picture(OrganizedCloud(), {}), std::invalid_argument);
}

TEST_CASE("Render/WritePngRoundTripAndFailure") {
  const fs::path folder = fs::temp_directory_path() / ("plocrl_geom_png_" + std::to_string(::getpid()));
  fs::remove_all(folder);
  fs::create_directories(folder);
  std::vector<Region> regions;
  const cv::Mat picture = render_label_picture(test_cloud(120, 90, regions), regions);
  const std::string path = (folder / "labels.png").string();
  write_png(path, picture);
  const cv::Mat back = cv::imread(path, cv::IMREAD_UNCHANGED);
  REQUIRE(back.size() == picture.size());
  CHECK(back.type() == CV_8UC3);
  CHECK(cv::norm(back, picture, cv::NORM_INF) == 0.0);  // PNG is lossless

  CHECK_THROWS_AS(write_png((folder / "missing" / "x.png").string(), picture), InputError);
  CHECK_THROWS_AS(write_png(path, cv::Mat()), std::invalid_argument);
  CHECK(std::distance(fs::directory_iterator(folder), fs::directory_iterator()) == 1);
  fs::remove_all(folder);
}

TEST_CASE("Render/ShrinkToWidthKeepsAspect") {
  const cv::Mat picture(280, 400, CV_8UC3, cv::Scalar(10, 20, 30));
  const cv::Mat small = shrink_to_width(picture, 200);
  CHECK(small.cols == 200);
  CHECK(small.rows == 140);
  CHECK(small.at<cv::Vec3b>(70, 100) == cv::Vec3b(10, 20, 30));  // area averaging of one colour
  CHECK(shrink_to_width(picture, 400).size() == picture.size());  // not wider: unchanged
  CHECK(shrink_to_width(picture, 0).size() == picture.size());    // 0: no limit
  CHECK_THROWS_AS(shrink_to_width(picture, -1), std::invalid_argument);
  CHECK_THROWS_AS(shrink_to_width(cv::Mat(), 10), std::invalid_argument);
}
