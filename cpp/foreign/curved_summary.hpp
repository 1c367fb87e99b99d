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

#include <cstddef>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace plocrl::foreign {

// A summary's fits made on first use: each component's sample kept until
// its fit is asked for, then fitted once (std::call_once: the predicates
// run on many threads) and dropped.
class LazyFits {
 public:
  LazyFits(std::vector<ComponentSample> samples, const CurvedParams& params);
  const SurfaceFit& get(std::size_t s);
  std::size_t size() const { return fits_.size(); }

 private:
  std::vector<ComponentSample> samples_;
  CurvedParams params_;
  std::vector<SurfaceFit> fits_;
  std::unique_ptr<std::once_flag[]> once_;
};

struct CurvedSummary {
  std::vector<SurfaceFit> fits;     // empty in a lazy summary
  std::vector<int> region_surface;  // per region, index into the fits or -1
  std::vector<Point> region_normals;
  std::shared_ptr<LazyFits> lazy;   // set in a lazy summary

  // Fit s (s < the fit count), made now in a lazy summary if not yet.
  const SurfaceFit& fit(std::size_t s) const { return lazy ? lazy->get(s) : fits[s]; }
};

// The summary of curved_scene(cloud, normals, regions, delta) with its
// default parameters.
CurvedSummary curved_summary(const OrganizedCloud& cloud, const std::vector<Point>& normals,
                             const std::vector<Region>& regions, double delta);

// The same summary with its fits made as they are asked for: a scene that
// lives for one frame (a classifier's, with the disk cache off) fits the
// components under the regions its theory asks about, not every smooth
// component of the frame (on a full desk frame, most of the whole
// summary's 45-72 ms). Each fit equals curved_summary's bit for bit.
CurvedSummary curved_summary_lazy(const OrganizedCloud& cloud, const std::vector<Point>& normals,
                                  const std::vector<Region>& regions, double delta);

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
