#include "curved_summary.hpp"

#include "curved_surfaces.hpp"

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <utility>

namespace plocrl::foreign {

namespace {

template <class T>
void put(std::string& out, const T& value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}

void put_vector(std::string& out, const Eigen::Vector3d& v) {
  for (int k = 0; k < 3; ++k) put(out, v[k]);
}

void put_flag(std::string& out, bool flag) { put(out, std::uint8_t(flag ? 1 : 0)); }

// A bounds-checked reader over bytes[pos, end).
struct Reader {
  const std::string& bytes;
  std::size_t& pos;
  std::size_t end;
  template <class T>
  bool get(T& value) {
    if (pos > end || end - pos < sizeof value) return false;
    std::memcpy(&value, bytes.data() + pos, sizeof value);
    pos += sizeof value;
    return true;
  }
  bool get_vector(Eigen::Vector3d& v) { return get(v[0]) && get(v[1]) && get(v[2]); }
  bool get_flag(bool& flag) {
    std::uint8_t b = 0;
    if (!get(b) || b > 1) return false;
    flag = b == 1;
    return true;
  }
};

bool read_fit(Reader& r, SurfaceFit& f) {
  std::uint8_t kind = 0;
  if (!r.get(kind) || kind > std::uint8_t(SurfaceKind::sphere)) return false;
  f.kind = SurfaceKind(kind);
  bool has = false;
  if (!r.get_vector(f.plane.centroid) || !r.get_vector(f.plane.normal) || !r.get(f.plane.rms)) return false;
  if (!r.get_flag(has)) return false;
  if (has) {
    SphereFit s;
    if (!r.get_vector(s.centre) || !r.get(s.radius) || !r.get(s.rms) || !r.get(s.coverage_deg) ||
        !r.get(s.normal_deviation_deg))
      return false;
    f.sphere = s;
  }
  if (!r.get_flag(has)) return false;
  if (has) {
    CylinderFit c;
    if (!r.get_vector(c.axis) || !r.get_vector(c.point) || !r.get(c.radius) || !r.get(c.rms) ||
        !r.get(c.coverage_deg) || !r.get(c.length) || !r.get(c.normal_flatness) ||
        !r.get(c.normal_deviation_deg))
      return false;
    f.cylinder = c;
  }
  return r.get(f.noise) && r.get(f.cylinder_inliers) && r.get(f.sphere_inliers);
}

}  // namespace

CurvedSummary curved_summary(const OrganizedCloud& cloud, const std::vector<Point>& normals,
                             const std::vector<Region>& regions, double delta) {
  CurvedScene scene = curved_scene(cloud, normals, regions, delta);
  CurvedSummary out;
  out.fits.reserve(scene.surfaces.size());
  for (CurvedSurface& s : scene.surfaces) out.fits.push_back(std::move(s.fit));
  out.region_surface = std::move(scene.region_surface);
  out.region_normals.reserve(regions.size());
  for (const Region& r : regions) out.region_normals.push_back(r.normal);
  return out;
}

CurvedSummary curved_summary_lazy(std::shared_ptr<const OrganizedCloud> cloud,
                                  std::shared_ptr<const std::vector<Point>> normals, std::vector<Region> regions,
                                  double delta) {
  CurvedSummary out;
  out.region_normals.reserve(regions.size());
  for (const Region& r : regions) out.region_normals.push_back(r.normal);
  out.lazy = std::make_shared<LazyCurvedScene>(std::move(cloud), std::move(normals), std::move(regions), delta);
  return out;
}

void append_curved_summary(std::string& out, const CurvedSummary& summary) {
  if (summary.lazy) throw std::logic_error("append_curved_summary: a lazy summary's fits are not all made");
  put(out, std::uint64_t(summary.fits.size()));
  for (const SurfaceFit& f : summary.fits) {
    put(out, std::uint8_t(f.kind));
    put_vector(out, f.plane.centroid);
    put_vector(out, f.plane.normal);
    put(out, f.plane.rms);
    put_flag(out, f.sphere.has_value());
    if (f.sphere) {
      put_vector(out, f.sphere->centre);
      put(out, f.sphere->radius);
      put(out, f.sphere->rms);
      put(out, f.sphere->coverage_deg);
      put(out, f.sphere->normal_deviation_deg);
    }
    put_flag(out, f.cylinder.has_value());
    if (f.cylinder) {
      put_vector(out, f.cylinder->axis);
      put_vector(out, f.cylinder->point);
      put(out, f.cylinder->radius);
      put(out, f.cylinder->rms);
      put(out, f.cylinder->coverage_deg);
      put(out, f.cylinder->length);
      put(out, f.cylinder->normal_flatness);
      put(out, f.cylinder->normal_deviation_deg);
    }
    put(out, f.noise);
    put(out, f.cylinder_inliers);
    put(out, f.sphere_inliers);
  }
  put(out, std::uint64_t(summary.region_surface.size()));
  for (int s : summary.region_surface) put(out, std::int32_t(s));
  for (const Point& n : summary.region_normals)
    for (int k = 0; k < 3; ++k) put(out, n[k]);
}

bool read_curved_summary(const std::string& bytes, std::size_t& pos, std::size_t end, std::size_t region_count,
                         CurvedSummary& out) {
  if (end > bytes.size()) return false;
  Reader r{bytes, pos, end};
  std::uint64_t fits = 0, regions = 0;
  // the smallest fit takes 83 bytes: a count past what is left is bad
  if (!r.get(fits) || fits > (end - pos) / 83) return false;
  CurvedSummary s;
  s.fits.resize(std::size_t(fits));
  for (SurfaceFit& f : s.fits)
    if (!read_fit(r, f)) return false;
  if (!r.get(regions) || regions != region_count) return false;
  s.region_surface.resize(region_count);
  for (int& surface : s.region_surface) {
    std::int32_t v = 0;
    if (!r.get(v) || v < -1 || (v >= 0 && std::uint64_t(v) >= fits)) return false;
    surface = v;
  }
  s.region_normals.resize(region_count);
  for (Point& n : s.region_normals)
    if (!r.get(n[0]) || !r.get(n[1]) || !r.get(n[2])) return false;
  out = std::move(s);
  return true;
}

}  // namespace plocrl::foreign
