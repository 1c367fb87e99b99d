#pragma once
// Region growing plane segmentation: the report's Algorithm 1 (section 3.2)
// with the decisions of METHOD.md section 2.
//
// Decisions where the algorithm leaves room (ours, each documented):
// - Grid order: points are scanned row by row; a point is skipped as a seed
//   when it is visited (accepted by an earlier region, kept or not) or
//   "rejected", which we read as "has no usable normal" (invalid point or
//   NaN normal); it is never set otherwise.
// - A usable neighbour of p is one of its 8 grid neighbours with a valid
//   point and normal, not visited, and (when use_distance_threshold) within
//   delta of p in 3-D. A seed needs >= min_neighbour_num of them.
// - The seed is marked visited (line 8 leaves it implicit) so that it is
//   never a candidate of its own region.
// - candidates is a FIFO set: a point enters it at most once per region
//   (line 27's union); a candidate that fails the angle test stays
//   unvisited, may seed or join a later region, but is not retried by this
//   one.
// - Points of a region too small to keep stay visited, as in the algorithm:
//   they neither seed nor join later regions.
// - Line 12 (refresh the base normal while the region is small or its size
//   is a multiple of base_update_step) uses a running sum of the normals, so
//   each refresh is O(1).
//
// Deterministic: same cloud, normals and parameters give the same regions in
// the same order, each with its indices in acceptance order.
//
// Cost: one byte per point precomputed once (the bit mask of its near
// usable neighbours) and one bit of state ("busy": a candidate of the
// current region, or visited), so the growing loop's scattered reads stay
// in the L2 cache; s and the masks come from one distance pass over the
// cloud (the spacing pass keeps the frame's squared forward distances, 4
// floats a point, for the mask pass; without a computed delta the mask
// pass computes them itself); no allocation per point; scratch buffers are
// kept per thread between calls. An accepted point's new candidates are
// its near neighbours that are not busy, a mask from three 3-bit reads of
// the busy bits; their bits are set in three writes and their indices
// written from a table per mask, without a branch; a kept region's double
// sums (normal, mass) are taken as its members are accepted, in the same
// order as a pass afterwards (history below: up to round seg5 the state
// was a byte per point and the new candidates a loop over the mask). The passes are compiled for the baseline and for AVX2
// ("avx2" only, not "fma": the same roundings), picked at run time: the
// same regions bit for bit. table_1_60 (640x480), callgrind instructions
// per frame: 105 M before the two builds, 65.0 M AVX2 before the one
// distance pass, now 65.9 M (the sums run for every region, kept or not).
// CPU: minimum TSC cycles (2.6 GHz) per part over 41 in-process alternating
// runs against commit be8c943 (shared VM, load 2-3): spacing 3.0-3.4
// -> 3.2-3.5 M (the kept distances' stores cost what the 2- or 4-wide
// square roots saved), masks 2.0-2.2 -> 1.3-1.5 M, final sums 1.5-1.6 ->
// 0.3 M, growing loop 15.0-15.6 -> 15.7-16.3 M; grow_regions CPU paired
// ratio 0.97. The growing loop (about 6 ms) is the rest: on table_1_60
// 364 000 candidates, 276 000 accepted, in 6230 regions of which 34 are
// kept (half the accepted points are in the small ones, where every
// accept refreshes the base normal on the loop's critical path). Tried and
// dropped: a branch-free candidate step (accept/reject and the push as
// masks, 8 state bytes rewritten: 30-37 % slower, as the state stores then
// carry data the next step's loads wait for), prefetching a pushed
// candidate's normal, normalized() with one 4-lane division, the mass sum
// back in a pass after growing (no gain or slower, same regions).
// Next round: the double sums only from the accept that makes a region
// large enough to keep (a catch-up over its members so far, in acceptance
// order), the base refresh right after an accept instead of tested before
// every candidate, and only the rejected candidates' states cleared at a
// region's end. callgrind grow_regions 69.8 -> 64.4 M (one frame, with
// valgrind's byte-counted memsets); CPU, in-process alternating A/B of 41
// runs against commit 2a73fe0 (loaded VM, load 2.9): 13.6-14.2 -> 12.4-
// 12.8 ms, paired ratio 0.90-0.91; at load 1.8: 9.45-10.26 -> 8.96-9.88
// ms, 0.94-0.95 (the steps: 0.96, 0.98-0.99, 0.97). Tried and dropped: the push of new candidates branch-free (all 8
// bits, or up to 3 with a sink byte for unused slots: 2-5 % and 23 %
// slower; the cmov'd store addresses hold up the next accept's state
// loads), the loop's data pointers hoisted into locals (no change).
// Round seg5: each accept prefetches the normals and the points two rows
// below it (the region grows mostly downward from its seed; the
// candidates' normal loads had missed the L2 cache, and a mispredicted
// accept waits for its test: perf's samples sat on that load), and the
// spacing pass takes its square roots in the loop of the sum's serial
// adds, so they run beside that chain instead of taking turns with it.
// Same regions bit for bit on all 2176 frames. In-process A/B, the order
// alternated within each pair (the earlier tools always ran the old build
// first, which favours the second: the same code against itself gave
// 0.84-0.86 for the spacing pass that way), loaded VM (load 3.8-8.5),
// CPU: mean_neighbour_spacing 1.02 -> 0.90 ms (paired ratio 0.83),
// grow_regions against 5985b44 9.52-9.75 -> 8.51-8.72 ms (0.90-0.91, three
// runs of 41; the normals prefetch alone 0.95, the points' 0.97-0.98,
// same code against itself 0.99-1.00). Tried and dropped: prefetching
// one or three rows ahead (0.965, 0.974 against two's 0.95), the state
// and mask bytes too (no change), the kept sums in six scalar doubles
// (the Eigen vectors live on the stack: no measurable change), an inline
// popcount for the seed test (this baseline build calls libgcc's: no
// measurable change). Still serial: the growing loop is most of the 8.5 ms.
// Round seg6 (same regions bit for bit on all 2207 frames of ../shared/data
// with the defaults, without delta, at normal radius 1, 5 and 7, with the
// kinect_far preset, and in both builds; in-process A/B of 400 alternating
// runs on one core of this 2-core AMD EPYC, Zen 5): the state as bits
// (above), the next seed found by a word scan of usable & ~busy instead of
// a test per point (0.955), accept() forced inline (GCC had made it an
// out-of-line call, every capture a load or store through the closure:
// 0.86), the 8 candidate indices written by two 4-lane stores (0.956), the
// kept sums as an x, y vector and z (0.987), the base normal's three
// divisions as one 4-lane division (0.975; dropped in an earlier round,
// when the loop was slower elsewhere). bench_segment "planes
// (distance threshold on)" 6.84 -> 5.24 ms. Tried and dropped: both words
// of a straddling 3-bit read always read and written (1.065), the spacing
// pass's minima in one gather-form loop and the masks each byte at once
// (0.99), its four distances in one loop (1.10), the usable flags 4 points
// at a time (1.016), AVX-512 builds of the passes (1.01), the loop built
// for AVX2 with BMI (1.00 once accept was inline), the catch-up of the
// kept sums out of line (1.04), no prefetch of the points (1.00).

#include "cloud.hpp"
#include "region.hpp"

#include <vector>

namespace plocrl {

struct SegmentParams {
  int min_neighbour_num = 4;     // report 3.2
  int base_update_step = 8;      // report 3.2
  int num_initial_points = 16;   // report 3.2
  double angle_threshold_deg = 20;  // theta, report 3.2 (15-20)
  // angle_mf < 1: after num_initial_points the threshold is theta * angle_mf.
  // Not given in the paper; our measured choice (theta 20, default normals):
  //   angle_mf                     0.5   0.6   0.75  0.9   1.0
  //   largest region of a sphere   3.4   5.3   8.3   12.4  15.5  % of its points
  //   table_1 coverage by regions  25-50 34-58 47-69 57-76 64-80 % of valid points
  //   worst stair plane in one     93.1  94.1  95.8  96.9  97.2  % (0.5 mm noise)
  // 0.75 is the largest value that keeps a sphere (r 0.3 m at 1.5 m) from
  // yielding a cap of 10 % of its points as one "plane", while keeping every
  // stair plane >= 95 % whole; more tolerance covers more of the noisy
  // real desk but merges curved surfaces.
  double angle_mf = 0.75;
  bool use_distance_threshold = true;  // report 3.2.1
  double distance_factor = 4;          // delta = distance_factor * s (3.2.1: 4 s)
  double distance_threshold = 0;       // metres; 0 = compute distance_factor * s
  double min_region_size_base = 175;   // 3.2.2: 175 planar scenes, 10 household objects (7.1)
  double camera_density = 10;          // 3.2.2: 3.5 SR3000, 10 Kinect / Xtion
  int xstep = 1, ystep = 1;            // the frame's sub-sampling
  // Back-fill (ours, off by default; not in the report): after Algorithm 1,
  // fill_passes rounds give each valid point in no kept region to the kept
  // region next to it (8-grid, within delta in 3-D) whose plane (its mean
  // normal through its mass) is nearest, when that distance is at most
  // fill_distance + fill_distance_z2 * z^2 (the Kinect's noise and 1/8 px
  // disparity steps both grow as z^2). Why: a normal window of radius r
  // blurs the normals of the r pixels next to a crease, so narrow faces
  // (stair risers at 3 m) lose too large a share of their pixels; their
  // points still lie on the plane. Each round sees the labels of the round
  // before (deterministic, independent of scan direction); filled points
  // are appended to their region's indices in grid order, round by round,
  // and the region's mass becomes the mean of all its points; its normal
  // stays the grown members' (the filled points' normals are the blurred
  // ones). 0 = off: Algorithm 1's regions unchanged.
  int fill_passes = 0;
  double fill_distance = 0.005;    // metres
  double fill_distance_z2 = 0.0025; // metres per m^2 of depth (kinect_far's)

  // 3.2.2: min_region_size_base * (camera_density / 3.5) / (xstep * ystep).
  // A region is kept when its size is strictly greater (Algorithm 1, line 30).
  double min_region_size() const { return min_region_size_base * (camera_density / 3.5) / (double(xstep) * ystep); }
};

// s of report 3.2.1: the mean, over valid points with at least one valid 8-grid
// neighbour, of the point's smallest 3-D distance to its valid 8-grid
// neighbours. 0 when no point has a valid neighbour.
double mean_neighbour_spacing(const OrganizedCloud& cloud);

// delta as grow_regions uses it: distance_threshold when set, else
// distance_factor * mean_neighbour_spacing(cloud); +infinity when
// use_distance_threshold is off.
double effective_distance_threshold(const OrganizedCloud& cloud, const SegmentParams& params);

// Algorithm 1. normals has one entry per grid point (NaN = none), as
// estimate_normals gives. Throws std::invalid_argument for a size mismatch
// or out-of-range parameters.
std::vector<Region> grow_regions(const OrganizedCloud& cloud, const std::vector<Point>& normals,
                                 const SegmentParams& params = SegmentParams());

namespace detail {
// The builds of the two passes over the cloud (spacing, neighbour masks):
// grow_regions picks AVX2 when the CPU has it; both give the same regions
// bit for bit (tests compare).
enum class SegmentKernel { automatic, baseline, avx2 };
bool segment_avx2_available();
// Throws std::invalid_argument for avx2 on a CPU without it.
std::vector<Region> grow_regions_with(const OrganizedCloud& cloud, const std::vector<Point>& normals,
                                      const SegmentParams& params, SegmentKernel kernel);
}  // namespace detail

}  // namespace plocrl
