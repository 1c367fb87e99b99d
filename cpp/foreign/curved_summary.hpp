#pragma once
// What library(plocrl/curved) keeps of a scene's curved surfaces
// (curved_surfaces.hpp): the fits, which fit each region lies on, and the
// regions' normals; the components' grid indices are dropped (a crop's
// largest component holds up to 40 000 of them).
//
// It is stored in the scene's disk cache file beside the segmentation
// (disk_cache.hpp), so that a warm run reads it instead of loading the
// frame again, estimating its normals and fitting (about 3.2 ms CPU a
// uw-objects crop, `./plocrl bench curved`). Doubles and floats are stored
// bit for bit: a summary read back equals the one computed, field by field.
//
// Encoding (native byte order, appended to the cache file's bytes):
//   u64 fit count, then per fit:
//     u8 kind, f64 x 3 plane centroid, f64 x 3 plane normal, f64 plane rms,
//     u8 has sphere [f64 x 3 centre, f64 radius, rms, coverage,
//                   normal_deviation],
//     u8 has cylinder [f64 x 3 axis, f64 x 3 point, f64 radius, rms,
//                      coverage, length, normal_flatness, normal_deviation],
//     f64 noise, cylinder_inliers, sphere_inliers
//   u64 region count, i32 surface per region (-1 or < fit count),
//   f32 x 3 normal per region

#include "cloud.hpp"
#include "curved_fit.hpp"
#include "region.hpp"

#include "curved_surfaces.hpp"
#include "lazy_curved_scene.hpp"

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace plocrl::foreign {

struct CurvedSummary {
  std::vector<SurfaceFit> fits;     // empty in a lazy summary
  std::vector<int> region_surface;  // per region, index into the fits or -1; empty in a lazy summary
  std::vector<Point> region_normals;
  std::shared_ptr<LazyCurvedScene> lazy;  // set in a lazy summary

  std::size_t region_count() const { return region_normals.size(); }
  // The surface region i lies on, -1 when none (in a lazy summary, found
  // now if not yet, numbered in the order found): two regions lie on the
  // same surface exactly when these are equal.
  int surface_of(std::size_t i) const { return lazy ? lazy->region_surface(i) : region_surface.at(i); }
  // Fit s (a surface_of value, not -1), made now in a lazy summary if not yet.
  const SurfaceFit& fit(std::size_t s) const { return lazy ? lazy->fit(s) : fits[s]; }
  // The fit region i lies on, nullptr when none.
  const SurfaceFit* region_fit(std::size_t i) const {
    const int s = surface_of(i);
    return s < 0 ? nullptr : &fit(std::size_t(s));
  }
};

// The summary of curved_scene(cloud, normals, regions, delta) with its
// default parameters.
CurvedSummary curved_summary(const OrganizedCloud& cloud, const std::vector<Point>& normals,
                             const std::vector<Region>& regions, double delta);

// The same summary made region by region as it is asked about
// (lazy_curved_scene.hpp): a scene that lives for one frame (a
// classifier's, with the disk cache off) searches, splits and fits the
// components under the regions its theory asks about, not every smooth
// component of the frame. Every answer equals curved_summary's bit for
// bit; its surfaces are numbered in the order found. Keeps cloud and
// normals.
CurvedSummary curved_summary_lazy(std::shared_ptr<const OrganizedCloud> cloud,
                                  std::shared_ptr<const std::vector<Point>> normals, std::vector<Region> regions,
                                  double delta);

// Appends the encoding above to out. Throws std::logic_error for a lazy
// summary (its fits are not all made).
void append_curved_summary(std::string& out, const CurvedSummary& summary);

// Decodes a summary from bytes[pos, end) into out and advances pos; false
// (out and pos unspecified) for truncated bytes, a kind out of range, a
// flag other than 0 or 1, a region count other than region_count or a
// surface index out of range. Never throws for bad bytes.
bool read_curved_summary(const std::string& bytes, std::size_t& pos, std::size_t end, std::size_t region_count,
                         CurvedSummary& out);

}  // namespace plocrl::foreign
