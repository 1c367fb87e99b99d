#include "size_features.hpp"

#include "hull.hpp"
#include "obb.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace plocrl {

namespace {

constexpr std::array<double, 11> kEdgesCm = {1, 2, 4, 6, 8, 12, 16, 24, 32, 48, 64};

std::string edge_text(double e) { return std::to_string(long(e)); }

std::vector<std::string> bin_names(const char* unit, bool squared) {
  std::vector<std::string> out;
  double lo = 0;
  for (double e : kEdgesCm) {
    const double hi = squared ? e * e : e;
    out.push_back(edge_text(lo) + "-" + edge_text(hi) + unit);
    lo = hi;
  }
  out.push_back(edge_text(lo) + unit + "+");
  return out;
}

std::size_t bin_of(double value_cm_units, bool squared) {
  if (!std::isfinite(value_cm_units) || value_cm_units < 0)
    throw std::invalid_argument("size bin of a negative or non-finite value");
  std::size_t k = 0;
  while (k < kEdgesCm.size() && value_cm_units >= (squared ? kEdgesCm[k] * kEdgesCm[k] : kEdgesCm[k])) ++k;
  return k;
}

Eigen::Vector3d extents_of(const OrientedBox& box) { return box.extents.cast<double>(); }

}  // namespace

double polygon_area(const std::vector<Eigen::Vector2d>& polygon) {
  const std::size_t n = polygon.size();
  if (n < 3) return 0;
  double twice = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % n];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return twice / 2;
}

RegionSize region_size(const std::vector<Point>& points) {
  const OrientedBox box = fit_obb(points);
  RegionSize out;
  out.extents = extents_of(box);
  out.area = polygon_area(region_hull(points, box).points2d);
  return out;
}

SetSize set_size(const std::vector<const std::vector<Point>*>& parts, const std::vector<RegionSize>& sizes) {
  if (parts.empty()) throw std::invalid_argument("set_size of an empty region set");
  if (parts.size() != sizes.size()) throw std::invalid_argument("set_size: one size per region is needed");
  std::size_t total = 0;
  for (const auto* p : parts) {
    if (!p) throw std::invalid_argument("set_size: null region");
    total += p->size();
  }
  std::vector<Point> all;
  all.reserve(total);
  for (const auto* p : parts) all.insert(all.end(), p->begin(), p->end());
  SetSize out;
  out.extents = extents_of(fit_obb(all));
  for (const RegionSize& s : sizes) out.area += s.area;
  out.regions = parts.size();
  return out;
}

SetSize set_size(const std::vector<const std::vector<Point>*>& parts) {
  std::vector<RegionSize> sizes;
  sizes.reserve(parts.size());
  for (const auto* p : parts) {
    if (!p) throw std::invalid_argument("set_size: null region");
    sizes.push_back(region_size(*p));
  }
  return set_size(parts, sizes);
}

const std::vector<std::string>& length_bin_names() {
  static const std::vector<std::string> names = bin_names("cm", false);
  return names;
}

const std::vector<std::string>& area_bin_names() {
  static const std::vector<std::string> names = bin_names("cm2", true);
  return names;
}

std::size_t length_bin(double metres) { return bin_of(metres * 100.0, false); }
std::size_t area_bin(double square_metres) { return bin_of(square_metres * 1e4, true); }

}  // namespace plocrl
