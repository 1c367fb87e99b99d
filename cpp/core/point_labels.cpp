#include "point_labels.hpp"

#include "errors.hpp"
#include "pcd_header.hpp"

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <stdexcept>

namespace plocrl {

namespace {

std::int64_t label_at(const std::uint8_t* p, std::uint8_t datatype) {
  using F = pcl::PCLPointField;
  switch (datatype) {
    case F::INT8: { std::int8_t v; std::memcpy(&v, p, 1); return v; }
    case F::UINT8: { std::uint8_t v; std::memcpy(&v, p, 1); return v; }
    case F::INT16: { std::int16_t v; std::memcpy(&v, p, 2); return v; }
    case F::UINT16: { std::uint16_t v; std::memcpy(&v, p, 2); return v; }
    case F::INT32: { std::int32_t v; std::memcpy(&v, p, 4); return v; }
    case F::UINT32: { std::uint32_t v; std::memcpy(&v, p, 4); return v; }
    case F::FLOAT32: { float v; std::memcpy(&v, p, 4); return std::isfinite(v) ? std::int64_t(v) : 0; }
    case F::FLOAT64: { double v; std::memcpy(&v, p, 8); return std::isfinite(v) ? std::int64_t(v) : 0; }
    default: return 0;
  }
}

int field_size(std::uint8_t datatype) {
  using F = pcl::PCLPointField;
  switch (datatype) {
    case F::INT8: case F::UINT8: return 1;
    case F::INT16: case F::UINT16: return 2;
    case F::INT32: case F::UINT32: case F::FLOAT32: return 4;
    case F::FLOAT64: return 8;
    default: return 0;
  }
}

// The full-frame pixel (0-based column, row) of grid index i.
void pixel_of(int i, int grid_width, const GridPlacement& g, int& col, int& row) {
  col = (i % grid_width) * g.xstep + g.col_offset;
  row = (i / grid_width) * g.ystep + g.row_offset;
}

void check_placement(int grid_width, const GridPlacement& g) {
  if (grid_width < 1) throw std::invalid_argument("region labels: grid width must be at least 1");
  if (g.xstep < 1 || g.ystep < 1) throw std::invalid_argument("region labels: steps must be at least 1");
}

}  // namespace

LabelGrid read_point_labels(const std::string& path) {
  check_pcd_layout(path);  // a regular file whose header adds up: PCL trusts it
  pcl::PCDReader reader;
  pcl::PCLPointCloud2 blob;
  if (reader.read(path, blob) < 0) throw InputError(path, "not a readable PCD file");
  if (blob.height <= 1)
    throw InputError(path, "unorganized PCD (HEIGHT " + std::to_string(blob.height) + "); an organized cloud is required");
  const pcl::PCLPointField* field = nullptr;
  for (const auto& f : blob.fields)
    if (f.name == "label") field = &f;
  if (!field) throw InputError(path, "PCD has no 'label' field (a labelled cloud is required)");
  if (field->count != 1 || field_size(field->datatype) == 0)
    throw InputError(path, "PCD field 'label' is not a single number");
  const std::size_t n = std::size_t(blob.width) * blob.height;
  if (blob.data.size() < n * blob.point_step || field->offset + std::size_t(field_size(field->datatype)) > blob.point_step)
    throw InputError(path, "PCD data does not match its WIDTH x HEIGHT");
  LabelGrid grid;
  grid.width = int(blob.width);
  grid.height = int(blob.height);
  grid.labels.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    grid.labels[i] = label_at(blob.data.data() + i * blob.point_step + field->offset, field->datatype);
  return grid;
}

std::vector<int> region_majority_objects(const std::vector<Region>& regions, int grid_width, const LabelGrid& labels,
                                         const GridPlacement& placement, int divisor) {
  check_placement(grid_width, placement);
  if (divisor < 1) throw std::invalid_argument("region labels: the object label divisor must be at least 1");
  std::vector<int> out;
  out.reserve(regions.size());
  for (const Region& region : regions) {
    std::map<std::int64_t, std::size_t> votes;  // ordered: a tie keeps the smaller object
    for (int i : region.indices) {
      int col, row;
      pixel_of(i, grid_width, placement, col, row);
      if (col < 0 || row < 0 || col >= labels.width || row >= labels.height)
        throw std::invalid_argument("region labels: region point at pixel (" + std::to_string(col) + ", " +
                                    std::to_string(row) + ") outside the " + std::to_string(labels.width) + "x" +
                                    std::to_string(labels.height) + " label grid");
      const std::int64_t label = labels.labels[std::size_t(row) * std::size_t(labels.width) + std::size_t(col)];
      if (label > 0) ++votes[label / divisor];
    }
    int best = -1;
    std::size_t best_count = 0;
    for (const auto& [object, count] : votes)
      if (count > best_count) {
        best = int(object);
        best_count = count;
      }
    out.push_back(best);
  }
  return out;
}

std::vector<int> region_majority_boxes(const std::vector<Region>& regions, int grid_width,
                                       const std::vector<PixelBox>& boxes, const GridPlacement& placement) {
  check_placement(grid_width, placement);
  for (const PixelBox& b : boxes)
    if (b.top > b.bottom || b.left > b.right)
      throw std::invalid_argument("region boxes: a box with top > bottom or left > right");
  std::vector<int> out;
  out.reserve(regions.size());
  std::vector<std::size_t> inside(boxes.size());
  for (const Region& region : regions) {
    std::fill(inside.begin(), inside.end(), 0);
    for (int i : region.indices) {
      int col, row;
      pixel_of(i, grid_width, placement, col, row);
      const int u = col + 1, v = row + 1;  // bboxes.csv is 1-based
      for (std::size_t b = 0; b < boxes.size(); ++b)
        inside[b] += u >= boxes[b].left && u <= boxes[b].right && v >= boxes[b].top && v <= boxes[b].bottom;
    }
    int best = -1;
    std::size_t best_count = 0;
    for (std::size_t b = 0; b < boxes.size(); ++b)
      if (inside[b] > best_count) {
        best = int(b);
        best_count = inside[b];
      }
    out.push_back(best_count * 2 > region.size() ? best : -1);
  }
  return out;
}

}  // namespace plocrl
