#include "convexity.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace plocrl {

namespace {

constexpr double kDegrees = 180.0 / 3.14159265358979323846;

double elevation_deg(const Eigen::Vector3d& from, const Eigen::Vector3d& facing, const Eigen::Vector3d& to) {
  const Eigen::Vector3d d = (to - from).normalized();
  return std::asin(std::clamp(facing.dot(d), -1.0, 1.0)) * kDegrees;
}

}  // namespace

const char* edge_kind_name(EdgeKind kind) {
  switch (kind) {
    case EdgeKind::convex: return "convex";
    case EdgeKind::concave: return "concave";
    case EdgeKind::neither: break;
  }
  return "neither";
}

Eigen::Vector3d camera_facing(const Eigen::Vector3d& normal, const Eigen::Vector3d& mass) {
  const Eigen::Vector3d n = normal.normalized();
  return n.dot(mass) > 0 ? Eigen::Vector3d(-n) : n;
}

EdgeShape edge_shape(const Eigen::Vector3d& mass_a, const Eigen::Vector3d& normal_a, const Eigen::Vector3d& mass_b,
                     const Eigen::Vector3d& normal_b, const ConvexityParams& params) {
  if (!mass_a.allFinite() || !normal_a.allFinite() || !mass_b.allFinite() || !normal_b.allFinite())
    throw std::invalid_argument("edge_shape: a mass or normal is not finite");
  if (normal_a.norm() == 0 || normal_b.norm() == 0) throw std::invalid_argument("edge_shape: a normal is zero");
  if ((mass_b - mass_a).norm() == 0) throw std::invalid_argument("edge_shape: the two masses coincide");
  if (!(params.parallel_deg >= 0) || !(params.margin_deg >= 0))
    throw std::invalid_argument("edge_shape: parallel_deg and margin_deg must be non-negative");
  const Eigen::Vector3d na = camera_facing(normal_a, mass_a), nb = camera_facing(normal_b, mass_b);
  EdgeShape out;
  out.angle = std::acos(std::clamp(na.dot(nb), -1.0, 1.0)) * kDegrees;
  out.elevation_ab = elevation_deg(mass_a, na, mass_b);
  out.elevation_ba = elevation_deg(mass_b, nb, mass_a);
  if (out.angle < params.parallel_deg) return out;
  const double m = params.margin_deg, ab = out.elevation_ab, ba = out.elevation_ba;
  if (ab < m && ba < m && ab + ba < -2 * m) out.kind = EdgeKind::convex;
  else if (ab > -m && ba > -m && ab + ba > 2 * m) out.kind = EdgeKind::concave;
  return out;
}

}  // namespace plocrl
