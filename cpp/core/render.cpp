#include "render.hpp"

#include "atomic_file.hpp"
#include "errors.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <cmath>
#include <stdexcept>

namespace plocrl {

namespace {

// RGB, as chosen by the rule documented in render.hpp.
constexpr unsigned char legend_rgb[legend_size][3] = {
    {0, 255, 0},     {153, 0, 255},   {255, 0, 0},     {255, 204, 0},   {0, 255, 255},
    {255, 0, 153},   {0, 153, 255},   {51, 153, 51},   {255, 204, 204}, {153, 102, 0},
    {255, 153, 255}, {204, 255, 102}, {255, 102, 102}, {102, 102, 255}, {0, 255, 153},
    {204, 255, 204}, {51, 153, 153},  {153, 102, 153}, {153, 153, 102}, {204, 0, 204},
    {153, 204, 255}, {0, 102, 153},   {51, 204, 153},  {153, 153, 0},   {255, 153, 51},
    {153, 51, 153},  {0, 204, 51},    {255, 255, 153}, {255, 255, 0},   {153, 102, 102},
};

// Text centred on `centre`: white with a black outline, readable on any colour.
void put_label(cv::Mat& image, const std::string& text, cv::Point2d centre, double scale) {
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, font, scale, 1, &baseline);
  const cv::Point origin(int(centre.x - size.width / 2.0), int(centre.y + size.height / 2.0));
  cv::putText(image, text, origin, font, scale, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
  cv::putText(image, text, origin, font, scale, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
}

void draw_legend(cv::Mat& strip) {
  strip.setTo(cv::Scalar(0, 0, 0));
  for (int i = 0; i < legend_size; ++i) {
    const cv::Rect cell((i % legend_columns) * legend_cell_width, (i / legend_columns) * legend_cell_height,
                        legend_cell_width, legend_cell_height);
    const cv::Vec3b c = legend_colours()[std::size_t(i)];
    strip(cell).setTo(cv::Scalar(c[0], c[1], c[2]));
    // Dark digits on light cells, light on dark ones (Rec. 601 luma).
    const double luma = 0.114 * c[0] + 0.587 * c[1] + 0.299 * c[2];
    const cv::Scalar ink = luma > 128 ? cv::Scalar(0, 0, 0) : cv::Scalar(255, 255, 255);
    const std::string text = legend_cell_text(i);
    int baseline = 0;
    const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, 0.35, 1, &baseline);
    cv::putText(strip, text,
                cv::Point(cell.x + (cell.width - size.width) / 2, cell.y + (cell.height + size.height) / 2),
                cv::FONT_HERSHEY_SIMPLEX, 0.35, ink, 1, cv::LINE_AA);
  }
}

}  // namespace

const std::array<cv::Vec3b, legend_size>& legend_colours() {
  static const std::array<cv::Vec3b, legend_size> colours = [] {
    std::array<cv::Vec3b, legend_size> out;
    for (int i = 0; i < legend_size; ++i)
      out[std::size_t(i)] = cv::Vec3b(legend_rgb[i][2], legend_rgb[i][1], legend_rgb[i][0]);
    return out;
  }();
  return colours;
}

std::string legend_cell_text(int cell) {
  if (cell < 0 || cell >= legend_size)
    throw std::invalid_argument("legend_cell_text: cell " + std::to_string(cell) + " outside 0.." +
                                std::to_string(legend_size - 1));
  return std::to_string(cell + 1);
}

cv::Vec3b region_colour(int number) {
  if (number < 1) throw std::invalid_argument("region_colour: region numbers start at 1, got " + std::to_string(number));
  return legend_colours()[std::size_t((number - 1) % legend_size)];
}

int label_picture_scale(int grid_width) {
  if (grid_width < 1) throw std::invalid_argument("label_picture_scale: width must be positive");
  const int legend_width = legend_columns * legend_cell_width;
  return grid_width >= legend_width ? 1 : (legend_width + grid_width - 1) / grid_width;
}

cv::Mat render_label_picture(const OrganizedCloud& cloud, const std::vector<Region>& regions) {
  if (cloud.width < 1 || cloud.height < 1 || cloud.points.size() != std::size_t(cloud.width) * cloud.height)
    throw std::invalid_argument("render_label_picture: empty or inconsistent cloud");

  cv::Mat grid(cloud.height, cloud.width, CV_8UC3);
  for (int row = 0; row < cloud.height; ++row)
    for (int col = 0; col < cloud.width; ++col)
      grid.at<cv::Vec3b>(row, col) = is_valid(cloud.at(col, row)) ? unassigned_colour : invalid_colour;

  std::vector<cv::Point2d> centroids(regions.size());
  for (std::size_t r = 0; r < regions.size(); ++r) {
    const cv::Vec3b colour = region_colour(int(r) + 1);
    double sum_col = 0, sum_row = 0;
    for (int i : regions[r].indices) {
      if (i < 0 || std::size_t(i) >= cloud.size())
        throw std::invalid_argument("render_label_picture: region " + std::to_string(r + 1) + " has index " +
                                    std::to_string(i) + " outside the grid");
      const int col = i % cloud.width, row = i / cloud.width;
      grid.at<cv::Vec3b>(row, col) = colour;
      sum_col += col;
      sum_row += row;
    }
    const double n = double(std::max<std::size_t>(1, regions[r].indices.size()));
    centroids[r] = cv::Point2d(sum_col / n, sum_row / n);
  }

  const int s = label_picture_scale(cloud.width);
  const int legend_height = legend_rows * legend_cell_height;
  cv::Mat picture(cloud.height * s + legend_height, cloud.width * s, CV_8UC3);
  cv::Mat image = picture(cv::Rect(0, 0, cloud.width * s, cloud.height * s));
  cv::resize(grid, image, image.size(), 0, 0, cv::INTER_NEAREST);
  for (std::size_t r = 0; r < regions.size(); ++r) {
    if (regions[r].indices.empty()) continue;
    // Centre of the grid pixel's s x s block.
    put_label(image, std::to_string(r + 1), (centroids[r] + cv::Point2d(0.5, 0.5)) * s, 0.4);
  }
  cv::Mat strip = picture(cv::Rect(0, cloud.height * s, cloud.width * s, legend_height));
  draw_legend(strip);
  return picture;
}

cv::Mat shrink_to_width(const cv::Mat& picture, int max_width) {
  if (picture.empty()) throw std::invalid_argument("shrink_to_width: empty picture");
  if (max_width < 0) throw std::invalid_argument("shrink_to_width: negative width " + std::to_string(max_width));
  if (max_width == 0 || picture.cols <= max_width) return picture.clone();
  const int height = std::max(1, int(std::lround(double(picture.rows) * max_width / picture.cols)));
  cv::Mat out;
  cv::resize(picture, out, cv::Size(max_width, height), 0, 0, cv::INTER_AREA);
  return out;
}

void write_png(const std::string& path, const cv::Mat& image) {
  if (image.empty()) throw std::invalid_argument("write_png: empty image");
  // Encoded in memory: cv::imwrite would pick the format from the temporary
  // name's extension (".tmp.<pid>") and fail.
  std::vector<unsigned char> bytes;
  try {
    // zlib level 3: a report holds hundreds of these pictures. Measured on
    // table_1_60's label picture (640x520): OpenCV's default 595 kB in
    // 12 ms, level 3 289 kB in 29 ms, level 9 277 kB in 198 ms.
    if (!cv::imencode(".png", image, bytes, {cv::IMWRITE_PNG_COMPRESSION, 3}))
      throw InputError(path, "PNG encoding failed");
  } catch (const cv::Exception& e) {
    throw InputError(path, std::string("PNG encoding failed: ") + e.what());
  }
  write_stream_atomically(path, [&](std::ostream& out) {
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  });
}

}  // namespace plocrl
