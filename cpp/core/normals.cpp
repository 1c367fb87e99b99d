#include "normals.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

namespace plocrl {

namespace {

constexpr int kMaxRadius = 15;

inline bool jump(float za, float zb, double factor) {
  return std::abs(double(za) - double(zb)) > factor * double(std::min(za, zb));
}
void smooth_normals(const OrganizedCloud& cloud, std::vector<Point>& normals, double factor) {
  const int w = cloud.width, h = cloud.height;
  std::vector<Point> out(normals.size(), invalid_point());
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      const std::size_t i = std::size_t(r) * w + c;
      if (!is_valid(normals[i])) continue;
      const float zp = cloud.points[i].z();
      Eigen::Vector3f sum = Eigen::Vector3f::Zero();
      for (int dr = -1; dr <= 1; ++dr) {
        const int rr = r + dr;
        if (rr < 0 || rr >= h) continue;
        for (int dc = -1; dc <= 1; ++dc) {
          const int cc = c + dc;
          if (cc < 0 || cc >= w) continue;
          const std::size_t j = std::size_t(rr) * w + cc;
          if (!is_valid(normals[j]) || jump(zp, cloud.points[j].z(), factor)) continue;
          sum += normals[j];
        }
      }
      out[i] = sum.normalized();
    }
  }
  normals.swap(out);
}
// Scratch buffers, kept per thread between calls: allocating ~20 MB afresh
// for every 640x480 frame cost about as much in page faults as the sums.
struct Workspace {
  std::vector<float> grid[5], horz[4], vert[5], half[4][4];
  std::vector<float> count, jumps, scratch_left, scratch_right, z_here, z_below;
  // Per row, from the vectorised pass: the central normal (unnormalised)
  // and whether the pixel needs the scalar path.
  std::vector<float> nx, ny, nz, length;
  std::vector<float> special;  // float, like the rest of the loop, so it vectorises
  std::vector<std::uint8_t> todo;  // 1 where the per-pixel loop has work (8 zero bytes past the row)
};

Workspace& workspace() {
  static thread_local Workspace ws;
  return ws;
}

// The kernel, once per instruction set (normals_kernel.hpp): the same
// operations in the same order, so the same normals bit for bit; AVX2 does
// the flat row loops 8 floats at a time instead of 4. Only "avx2" is
// enabled for the second copy, not "fma": a fused multiply-add would round
// differently.
namespace baseline {
constexpr int kLanes = 4;
#if defined(__SSE2__)
#define PLOCRL_KERNEL_SQRT __builtin_ia32_sqrtps
#define PLOCRL_KERNEL_SQRT_D __builtin_ia32_sqrtpd
#endif
#include "normals_kernel.hpp"
#undef PLOCRL_KERNEL_SQRT
#undef PLOCRL_KERNEL_SQRT_D
}  // namespace baseline

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__)) && !defined(__AVX2__)
#define PLOCRL_NORMALS_AVX2 1
#pragma GCC push_options
#pragma GCC target("avx2")
namespace avx2 {
constexpr int kLanes = 8;
#define PLOCRL_KERNEL_SQRT __builtin_ia32_sqrtps256
#define PLOCRL_KERNEL_SQRT_D __builtin_ia32_sqrtpd256
#include "normals_kernel.hpp"
#undef PLOCRL_KERNEL_SQRT
#undef PLOCRL_KERNEL_SQRT_D
}  // namespace avx2
#pragma GCC pop_options

// A third copy for AVX-512 (16 floats a vector). AVX-512F brings fused
// multiply-adds, so contraction is switched off: every operation rounds as
// in the other two copies, the same normals bit for bit (tests compare). On
// this project's AMD EPYC (Zen 5, full-width 512-bit units) the normals
// took 0.88 of the AVX2 copy's time (in-process A/B, table_1_60); a Zen 4,
// which splits 512-bit operations, had gained 1 %.
#define PLOCRL_NORMALS_AVX512 1
#pragma GCC push_options
#pragma GCC target("avx512f,avx512dq,avx512bw,avx512vl")
#pragma GCC optimize("fp-contract=off")
namespace avx512 {
constexpr int kLanes = 16;
// All lanes (mask -1), the current rounding mode (4: _MM_FROUND_CUR_DIRECTION).
#define PLOCRL_KERNEL_SQRT(x) __builtin_ia32_sqrtps512_mask((x), (x), (unsigned short)-1, 4)
#define PLOCRL_KERNEL_SQRT_D(x) __builtin_ia32_sqrtpd512_mask((x), (x), (unsigned char)-1, 4)
#include "normals_kernel.hpp"
#undef PLOCRL_KERNEL_SQRT
#undef PLOCRL_KERNEL_SQRT_D
}  // namespace avx512
#pragma GCC pop_options
#endif

bool cpu_has_avx2() {
#ifdef PLOCRL_NORMALS_AVX2
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
#else
  return false;
#endif
}

bool cpu_has_avx512() {
#ifdef PLOCRL_NORMALS_AVX512
  static const bool has = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
                          __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl");
  return has;
#else
  return false;
#endif
}

}  // namespace

namespace detail {

bool normals_avx2_available() { return cpu_has_avx2(); }
bool normals_avx512_available() { return cpu_has_avx512(); }

std::vector<Point> estimate_normals_with(const OrganizedCloud& cloud, const NormalOptions& options, NormalsKernel kernel) {
  if (options.radius < 1 || options.radius > kMaxRadius)
    throw std::invalid_argument("normal radius must be in 1.." + std::to_string(kMaxRadius));
  if (options.min_valid_neighbours < 2) throw std::invalid_argument("min_valid_neighbours must be >= 2");
  if (!(options.depth_change_factor > 0)) throw std::invalid_argument("depth_change_factor must be > 0");
  if (kernel == NormalsKernel::avx2 && !cpu_has_avx2()) throw std::invalid_argument("the AVX2 normals kernel needs an AVX2 CPU");
  if (kernel == NormalsKernel::avx512 && !cpu_has_avx512())
    throw std::invalid_argument("the AVX-512 normals kernel needs a CPU with AVX-512 F, DQ, BW and VL");
  const double factor = options.depth_change_factor;
  // Not filled here: the kernel writes every point's normal, row by row
  // (a 3.7 MB NaN fill of a 640x480 frame first cost about 1 % of the time).
  std::vector<Point> normals(cloud.size());
  if (cloud.width == 0 || cloud.height == 0) return normals;
  Workspace& ws = workspace();
  if (kernel == NormalsKernel::automatic)
    kernel = cpu_has_avx512() ? NormalsKernel::avx512 : cpu_has_avx2() ? NormalsKernel::avx2 : NormalsKernel::baseline;
#ifdef PLOCRL_NORMALS_AVX2
  if (kernel == NormalsKernel::avx512)
    avx512::compute(cloud, options, ws, normals);
  else if (kernel == NormalsKernel::avx2)
    avx2::compute(cloud, options, ws, normals);
  else
#endif
    baseline::compute(cloud, options, ws, normals);
  if (options.smoothing) smooth_normals(cloud, normals, factor);
  return normals;
}

}  // namespace detail

std::vector<Point> estimate_normals(const OrganizedCloud& cloud, const NormalOptions& options) {
  return detail::estimate_normals_with(cloud, options, detail::NormalsKernel::automatic);
}

}  // namespace plocrl
