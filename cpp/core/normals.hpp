#pragma once
// Per-point normals of an organized cloud (report 3.2: "each point's normal
// vector is calculated and used to segment the point cloud").
//
// Method (ours: tangents from means, not a per-point covariance fit). On the
// same table_1 frame bench_segment measured PCL's integral-image covariance
// normals (a 3x3 eigen problem per point, 7x7 window) at about 2.5 times our
// CPU time, and its average-3-D-gradient normals at about 1.6 times. For the point
// at grid (c, r) and a window of half-size radius, the horizontal tangent is
// mean(right half: columns c+1..c+radius) - mean(left half: c-radius..c-1),
// each half spanning rows r-radius..r+radius, and the vertical tangent is
// the same with rows; the normal is their cross product. Any difference of
// means of points of one plane lies in that plane, so a plane's normals are
// exact up to noise, holes or not. The sums come from separable box sums
// (row sums, then column sums) of x, y, z and the valid count, in flat
// float loops that the compiler vectorises.
//
// Creases (two planes meeting without a depth jump): when the two one-sided
// chords (centre line to each half mean) differ by more than 45 degrees and
// one side is clearly straighter, that side's chord is the tangent, so the
// rows next to a crease keep their plane's normal. At the grid's border or
// a hole's, an empty half is replaced by the centre line.
//
// Depth edges: a neighbour q joins the window of p only while
// |z_q - z_p| <= depth_change_factor * z_p * max(|dc|, |dr|), a per-grid-step
// jump bound relative to depth (a surface up to atan(f * factor), about 88
// degrees for the Kinect, from the image plane passes; a step between
// objects does not). Windows without such a jump between neighbours take the
// fast path; the others (about 9 % of a table_1 frame) are summed point by
// point with the gate, 4 (8 with AVX2) adjacent pixels at a time (one
// vector lane each, every lane the one-pixel loop's operations in their
// order).
//
// Cost: only the window's 2R+1 padded rows (channels and row sums) are
// kept, in a ring of about 160 KB for 640 columns, so the sums run in the
// L2 cache; the cloud is read once and the normals written once. The
// kernel (normals_kernel.hpp) is compiled three times, for the baseline
// (SSE2), for AVX2 (8-float row loops; "avx2" only, not "fma", so every
// operation rounds as in the baseline) and for AVX-512 (16 floats,
// contraction off), and picked at run time: the same normals bit for bit. The crease path (about 36 000 pixels of table_1_60,
// one to three per group of 8) runs kLanes queued pixels at once, one per
// vector lane, its branches as selects; one pixel at a time it was about
// 300 cycles a pixel, mostly its 57 divisions. table_1_60 (640x480),
// callgrind instructions per frame: 140 M before the two builds, 74.9 M
// AVX2 before the crease lanes, now 65.8 M. CPU (AVX2, shared 2-core VM,
// load 2-3, one other engineer's job on the other core), in-process
// alternating A/B of 41 runs against commit be8c943: 8.6-8.9 -> 7.0-7.3
// ms (paired ratio 0.81-0.83). Tried and dropped: an AVX-512 build (16
// lanes, fp-contract off: bit-identical, but only 1 % faster on this Zen
// 4, which splits 512-bit operations), the gated path's normal in double
// vectors for the whole 8-pixel group (bit-identical, no measurable gain).
// Sliding (running) box sums were not made: the float sums would then
// round differently (the regions would need the all-frames check) and the
// box sums are only about 1.2-1.8 ms of the 7 (rdtsc phase timers).
// Next round (table_1_60): of the 81 800 special pixels 18 000 have no
// point, 36 200 take the crease lanes (4735 flushes, 7.6 of 8 lanes
// used), 25 200 the gated path (4570 groups of 8, 5.5 gated pixels each,
// so a group is computed once for several), 2300 the one-pixel crease
// code. Minimum TSC cycles (rdtsc phase timers): gated groups 2.2 M
// (about 475 a group), gated pixels 1.8 M, crease lanes 1.1 M, and the
// loop itself (a test per pixel of the frame, the lane fill, the one-pixel
// pixels) 4.7 M, more than any of its arithmetic; and the first version
// of the work flags below ran scalar (1.4 M: its bound w, captured by
// reference, might alias its byte stores). Now the per-pixel loop visits
// only the pixels with work (a byte each from a flat vectorised loop, 8
// idle ones skipped at a time). callgrind normals 65.8 -> 62.2 M; CPU,
// in-process alternating A/B of 41 runs against commit 2a73fe0 (loaded
// VM, load 2.9): 9.45-9.63 -> 8.74-8.96 ms, paired ratio 0.93 (the
// steps: 0.96, then 0.94). Tried and dropped: vgatherdps for the crease
// lanes' line sums (5 % slower: the lane fill is not the store-forwarding
// stall it looked like), the gate's bounds tol * steps made once per step
// count (1-2 % slower). fill_row's channel loop did not vectorise either
// (its stride-3 point loads: 1.0 M cycles, 3.3 a pixel): now kLanes points
// at a time from three loads and two shuffles per channel, paired ratio
// 0.965-0.968 against a16bb52.
// Round seg6 (table_1_60; in-process A/B of 400 alternating runs on one
// core of this 2-core AMD EPYC, Zen 5; same normals bit for bit on all 2207
// frames of ../shared/data at radius 1, 3, 5 and 7 and with smoothing, in
// every build): the gated path's normals for a whole group at once in
// double vectors (gated_normals; one pixel at a time its 15 double
// divisions and 3 square roots were about a tenth of the time: 0.93), the
// valid and jump channels' column sums sliding (whole numbers, exact in any
// order: 0.985), no NaN fill of the output before the kernel writes it
// (0.985), and a third build for AVX-512 (16 lanes; contraction off, as
// AVX-512F has fused multiply-adds: 0.88 on these full-width 512-bit
// units). bench_segment normals 5.09 -> 4.13 ms. Tried and dropped: the
// row loop's six reciprocals from a table of 1/n by lane permutes (1.04:
// the row loop is not bound by its divisions), the special pixels' loop
// split by kind (1.00), skipping the bends of a direction straight in all
// crease lanes (1.01), the output interleaved 8 points at a time (1.01:
// its cost is the output's cache misses), the left/right counts as one
// shifted sum (1.06).
//
// Measured defaults (tests/cpp/test_segment.cpp staircase at 0.5 mm z^2
// noise, and table_1 frames 10, 30, 60, 90, 120 with SegmentParams()):
// radius 2 / 3 / 4 keep >= 82.7 / 95.8 / 97.6 % of every stair plane in one
// region and cover 34-54 / 47-69 / 58-77 % of a table frame's points with
// kept regions; 4 costs about a quarter more time, so 3 is the default.
// depth_change_factor 0.02, 0.05 and 0.1 differ by under 2 points of
// coverage; 0.05 separates a surface from itself only beyond 88 degrees
// from the image plane (0.02: beyond 85), while the 5 cm and larger steps
// between objects and desk or wall at 1 m still cut.
//
// Orientation: every normal points toward the camera, n . p < 0. Points
// with z < 0 (behind the camera, not a depth reading) get no normal: the
// depth gate is relative to z.

#include "cloud.hpp"

#include <vector>

namespace plocrl {

struct NormalOptions {
  int radius = 3;                  // window (2 radius + 1)^2, 1..15; measured, see above
  int min_valid_neighbours = 8;    // valid gated neighbours needed in the window (ours: a 3x3 ring's worth)
  double depth_change_factor = 0.05;  // per grid step, relative to depth; see above
  bool smoothing = false;          // average normals over the 3x3 neighbourhood (report's "normal smoothing")
};

// One normal per grid point (unit length, toward the camera), NaN where the
// point is invalid or has too few valid neighbours (fewer than
// min_valid_neighbours in the window, or an empty half window).
// Throws std::invalid_argument for radius outside 1..15, min_valid_neighbours
// < 2 or depth_change_factor <= 0. Uses a per-thread scratch workspace
// (about 0.3 MB for 640 columns), kept between calls.
std::vector<Point> estimate_normals(const OrganizedCloud& cloud, const NormalOptions& options = NormalOptions());

namespace detail {
// The kernel builds (normals_kernel.hpp): estimate_normals picks AVX-512
// (F, DQ, BW, VL), else AVX2, when the CPU has it; all give the same
// normals bit for bit (tests compare).
enum class NormalsKernel { automatic, baseline, avx2, avx512 };
bool normals_avx2_available();
bool normals_avx512_available();
// Throws std::invalid_argument for avx2 or avx512 on a CPU without it.
std::vector<Point> estimate_normals_with(const OrganizedCloud& cloud, const NormalOptions& options, NormalsKernel kernel);
}  // namespace detail

}  // namespace plocrl
