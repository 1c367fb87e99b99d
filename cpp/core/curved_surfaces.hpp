#pragma once
// Curved surfaces of a segmented frame (lever 3 of the ablation): which point sets
// the curved fits (curved_fit.hpp) are given, and which planar region lies
// on which fitted surface.
//
// Measured (ours, uw-objects crops, data/): a single region of a ball, mug or
// bottle is a narrow strip of 30 to 800 points, 20-50 degrees of arc, whose
// plane RMS (0.4-1.1 mm) is already under the sensor noise: no fit can tell
// it from a plane, and over 36 ball frames not one region was named a
// sphere. So the fits are given smooth components instead: the points joined
// through 8-grid neighbours within the segmentation's distance threshold
// whose normals turn by at most max_step_deg per step. A curved face stays
// one component (its normals turn a few degrees per pixel), a box's faces
// part at the edge, and an object parts from its support at the contact
// (normals jump). Each region is then assigned to the component holding most
// of its points. Share of frames with at least one component named
// (embedded uw-objects, 29-36 frames per class, min 200 points per
// component; the 5 and 8 rows before the trimmed refits of CurvedParams,
// the last row with them):
//
//   max_step_deg    class:   ball  cereal_box coffee_mug spray trash_box water_bottle
//   5   cylinder             0.08  0.03       0.75       0.28  0.63      0.55
//       sphere               0.89  0.00       0.06       0.31  0.20      0.07
//   8   cylinder             0.00  0.03       0.86       0.00  0.54      0.66
//       sphere               1.00  0.00       0.14       0.03  0.23      0.34
//   8, trimmed refits
//       cylinder             0.00  0.03       0.89       0.03  0.71      0.69
//       sphere               1.00  0.00       0.14       0.08  0.26      0.41
//
// Spray cans are missed: at 8 degrees a can's component takes in its cap
// or the table and fits nothing (plane RMS 5-8 mm, cylinder RMS 3-4 mm).
// 8 is our default: balls are spheres in every frame, mugs and bottles
// cylinders in most, cereal boxes neither in 35 of 36.
//
// Cost: a full 640x480 frame has 15 000-25 000 components, nearly all of a
// few points. Whether two neighbours join is decided once per pair, four
// pairs at a time (SSE2, the float tests of a point-by-point search in
// Eigen's order), into a byte of neighbour bits per point; one
// breadth-first search over the bits then lays the components out in one
// buffer (a point taken clears the bits that point to it, so the search
// follows every bit left without a test), and only the components of
// min_component_points are copied out. The components and their order are
// the point-by-point search's (tests/cpp/test_curved_fit.cpp compares
// them); about 7 ms CPU a table_1 frame.

#include "cloud.hpp"
#include "curved_fit.hpp"
#include "region.hpp"

#include <vector>

namespace plocrl {

struct CurvedSceneParams {
  double max_step_deg = 8;           // normal turn between grid neighbours in one component
  std::size_t min_component_points = 200;  // smaller components are not fitted
  // A larger component is fitted on every k-th of its points (k the
  // smallest step that leaves at most this many), in breadth-first order,
  // so a full frame's table or wall costs what a crop's object does.
  std::size_t max_fit_points = 4000;
  CurvedParams fit;
};

struct CurvedSurface {
  std::vector<int> indices;  // grid indices of the component's points
  SurfaceFit fit;
};

struct CurvedScene {
  std::vector<CurvedSurface> surfaces;  // the fitted components, largest first
  // Per region (segmentation order): the index into surfaces of the
  // component holding most of its points, -1 when that is no fitted one.
  std::vector<int> region_surface;

  // The fitted surface of region i, nullptr when none.
  const CurvedSurface* of_region(std::size_t i) const {
    const int s = region_surface.at(i);
    return s < 0 ? nullptr : &surfaces[std::size_t(s)];
  }
};

// The smooth components (see above) of the points with a valid point and
// normal; each component's indices in breadth-first order from its first
// point in row order. delta: the neighbour distance threshold (metres,
// +infinity for none). Throws std::invalid_argument when normals.size() !=
// cloud.size() or max_step_deg is not in (0, 180).
std::vector<std::vector<int>> smooth_components(const OrganizedCloud& cloud, const std::vector<Point>& normals,
                                                double delta, double max_step_deg);

// The components of at least min_component_points, largest first, and the
// region assignment, without fits; delta as for smooth_components.
CurvedScene curved_components(const OrganizedCloud& cloud, const std::vector<Point>& normals,
                              const std::vector<Region>& regions, double delta,
                              const CurvedSceneParams& params = CurvedSceneParams());

// The points a component is fitted on: every k-th of its members, k the
// smallest step that leaves at most max_fit_points, with their normals.
struct ComponentSample {
  std::vector<Point> points, normals;
};
ComponentSample component_sample(const OrganizedCloud& cloud, const std::vector<Point>& normals,
                                 const std::vector<int>& members, const CurvedSceneParams& params);

// curved_components with every surface fitted on its component_sample
// (fit_surface); delta as for smooth_components.
CurvedScene curved_scene(const OrganizedCloud& cloud, const std::vector<Point>& normals,
                         const std::vector<Region>& regions, double delta,
                         const CurvedSceneParams& params = CurvedSceneParams());

}  // namespace plocrl
