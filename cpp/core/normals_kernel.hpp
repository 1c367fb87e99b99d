// The normals kernel of normals.cpp, included there once per instruction
// set (inside a namespace of its own, after the standard headers, the
// Workspace and jump()), so that one source gives a baseline (SSE2), an
// AVX2 and an AVX-512 build with the same operations in the same order: the
// same normals bit for bit, chosen at run time. No include guard on purpose.

// The mean of one half window's sums (x, y, z, count) at output column c.
inline Point half_mean(const std::vector<float> (&side)[4], int c) {
  const std::size_t i = std::size_t(c);
  const float inv = 1.0f / side[3][i];
  return Point(side[0][i] * inv, side[1][i] * inv, side[2][i] * inv);
}

// Mean of the window column at padded column C (this row's column sums).
inline bool column_mean(const std::vector<float> (&vert)[5], int C, Point& m) {
  const float n = vert[3][std::size_t(C)];
  if (n == 0) return false;
  m = Point(vert[0][std::size_t(C)], vert[1][std::size_t(C)], vert[2][std::size_t(C)]) / n;
  return true;
}

// Mean of the window row at padded row R0, output column c (row sums).
inline bool row_mean(const std::vector<float> (&horz)[4], int w, int slots, int R0, int c, Point& m) {
  const std::size_t i = std::size_t(R0 % slots) * std::size_t(w) + std::size_t(c);
  const float n = horz[3][i];
  if (n == 0) return false;
  m = Point(horz[0][i], horz[1][i], horz[2][i]) / n;
  return true;
}

// Eigen's cross(), squaredNorm(), dot() and normalized() on 3-vectors of
// floats, written out with the same operations in the same order (a sum of
// three is x + (y + z)), so that they inline into this build of the kernel
// (Eigen's copies were out-of-line calls: about 16 % of the time).
inline float sum3(float a, float b, float c) { return a + (b + c); }
inline float dot3(const Point& a, const Point& b) { return sum3(a[0] * b[0], a[1] * b[1], a[2] * b[2]); }
inline float squared_norm3(const Point& a) { return dot3(a, a); }
inline Point cross3(const Point& a, const Point& b) {
  return Point(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]);
}
inline Point normalized3(const Point& a) {
  const float z = squared_norm3(a);
  if (!(z > 0)) return a;
  const float s = std::sqrt(z);
  return Point(a[0] / s, a[1] / s, a[2] / s);
}

// Squared distances of a side's inner line means from the chord joining the
// centre line and the side's outer line: 0 for a straight side.
template <class LineMean>
float bend(const Point& centre, int sign, int R, LineMean line_mean) {
  Point outer;
  if (!line_mean(sign * R, outer)) return std::numeric_limits<float>::infinity();
  const Point dir = normalized3(outer - centre);
  float sum = 0;
  for (int k = 1; k < R; ++k) {
    Point m;
    if (line_mean(sign * k, m)) sum += squared_norm3(cross3(m - centre, dir));
  }
  return sum;
}

// The tangent along one grid direction: the chord between the two half
// means, unless the two one-sided chords (centre line to each half mean)
// disagree by more than 45 degrees and one side is clearly straighter (its
// inner line means lie kRatio times closer to its chord): then that side's
// one-sided chord.
template <class LineMean>
Point straight_chord(const Point& centre, const Point& before, const Point& after, LineMean line_mean, int R) {
  const Point a = centre - before, b = after - centre;
  // The thresholds were measured: see estimate_normals.
  constexpr float kCosBend = 0.70710678f;  // 45 degrees
  constexpr float kRatio = 4.0f;
  const float ab = dot3(a, b);
  if (ab > 0 && ab * ab >= kCosBend * kCosBend * squared_norm3(a) * squared_norm3(b)) return after - before;
  if (R < 2) return after - before;
  const float before_bend = bend(centre, -1, R, line_mean), after_bend = bend(centre, +1, R, line_mean);
  if (before_bend * kRatio < after_bend) return a;
  if (after_bend * kRatio < before_bend) return b;
  return after - before;
}

// Four floats, with GCC's vector extensions (portable: SSE on x86-64,
// NEON elsewhere, plain code otherwise).
typedef float Float4 __attribute__((vector_size(16)));
typedef std::int32_t Int4 __attribute__((vector_size(16)));

inline Float4 load4(const float* p) {
  Float4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

// kLanes floats (4, or 8 in the AVX2 build): the width of the flat row loops.
typedef float FloatV __attribute__((vector_size(4 * kLanes)));
typedef std::int32_t IntV __attribute__((vector_size(4 * kLanes)));

inline FloatV loadv(const float* p) {
  FloatV v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

// The x and y of kLanes consecutive points (x, y, z interleaved from p):
// three vector loads and two two-source shuffles each (data movement only).
inline void load_xy(const float* p, FloatV& x, FloatV& y) {
  const FloatV a0 = loadv(p), a1 = loadv(p + kLanes), a2 = loadv(p + 2 * kLanes);
  IntV first[2], second[2];  // [x, y]: picks from a0|a1, then from that|a2
  for (int j = 0; j < 2; ++j)
    for (int l = 0; l < kLanes; ++l) {
      const int k = 3 * l + j;  // the float's index in a0|a1|a2
      first[j][l] = k < 2 * kLanes ? k : 0;
      second[j][l] = k < 2 * kLanes ? l : kLanes + k - 2 * kLanes;
    }
  x = __builtin_shuffle(__builtin_shuffle(a0, a1, first[0]), a2, second[0]);
  y = __builtin_shuffle(__builtin_shuffle(a0, a1, first[1]), a2, second[1]);
}

// v[c] = sqrt(v[c]) for c in 0..n-1 (correctly rounded, as std::sqrt).
inline void sqrt_row(float* v, int n) {
  int c = 0;
#if defined(PLOCRL_KERNEL_SQRT)
  for (; c + kLanes <= n; c += kLanes) {
    FloatV x = loadv(v + c);
    x = PLOCRL_KERNEL_SQRT(x);
    std::memcpy(v + c, &x, sizeof x);
  }
#endif
  for (; c < n; ++c) v[c] = std::sqrt(v[c]);
}

// out[c] = ((in[0][c] + in[1][c]) + in[2][c]) + ... over `terms` rows,
// for c in 0..n-1: each output kept in a register over its terms (one
// store instead of one per term), summed in the same order as term-by-term
// passes would, so the sums are the same bit for bit.
// kTerms > 0 fixes the count at compile time (the loop over terms unrolls).
template <int kTerms>
inline void sum_rows_n(const float* const* in, int terms, float* __restrict out, int n) {
  const int t = kTerms > 0 ? kTerms : terms;
  const float* row[2 * kMaxRadius + 1];
  for (int k = 0; k < t; ++k) row[k] = in[k];
  int c = 0;
  for (; c + kLanes <= n; c += kLanes) {
    FloatV acc = loadv(row[0] + c);
    for (int k = 1; k < t; ++k) acc += loadv(row[k] + c);
    std::memcpy(out + c, &acc, sizeof acc);
  }
  for (; c < n; ++c) {
    float acc = row[0][c];
    for (int k = 1; k < t; ++k) acc += row[k][c];
    out[c] = acc;
  }
}

// The default radius 3 sums 7 (window) and 3 (half window) terms.
inline void sum_rows(const float* const* in, int terms, float* __restrict out, int n) {
  if (terms == 7)
    sum_rows_n<7>(in, terms, out, n);
  else if (terms == 3)
    sum_rows_n<3>(in, terms, out, n);
  else
    sum_rows_n<0>(in, terms, out, n);
}

// out[c] = sum over k = 0..terms-1 of in[c + k * step], in that order.
inline void sum_shifted(const float* in, int step, int terms, float* __restrict out, int n) {
  const float* rows[2 * kMaxRadius + 1];
  for (int k = 0; k < terms; ++k) rows[k] = in + std::ptrdiff_t(k) * step;
  sum_rows(rows, terms, out, n);
}

// The gated sums of the windows of kLanes (4 or 8) adjacent pixels near a depth edge
// (lane l: pixel column + l): a neighbour q joins p's window only while
// |z_q - z_p| <= tol_p * steps(q) (steps from a table), summed per window
// row into left part, centre column and right part. Each lane does exactly
// the operations of a one-pixel loop, in the same order, so the sums are
// the same bit for bit; kLanes pixels at once cost about what one did.
// kR > 0 fixes the radius at compile time (the loops unroll); 0 = radius.
struct GatedWindow {
  const float* const* rows[4];  // per channel (x, y, z, valid): padded row r + dr, index dr + R
  const float* gate_steps;
  std::size_t column;  // padded column of lane 0's pixel
  FloatV zp, tol;
};

struct GatedSums {
  FloatV sums[3][4];                    // [left, centre, right][x, y, z, n]
  FloatV sx[2 * kMaxRadius + 1][3], sn[2 * kMaxRadius + 1];  // per window row: all columns
};

template <int kR>
inline void gated_window(const GatedWindow& g, int radius, GatedSums& out) {
  const int R = kR > 0 ? kR : radius;
  const IntV abs_mask = IntV{} + 0x7fffffff;
  const IntV one_bits = IntV{} + 0x3f800000;  // 1.0f
  const FloatV zero = FloatV{};
  FloatV lx = zero, ly = zero, lz = zero, ln = zero, rx = zero, ry = zero, rz = zero, rn = zero, cx = zero, cy = zero,
         cz = zero, cn = zero;
  for (int dr = -R; dr <= R; ++dr) {
    const float* gx = g.rows[0][dr + R] + g.column;
    const float* gy = g.rows[1][dr + R] + g.column;
    const float* gz = g.rows[2][dr + R] + g.column;
    const float* gn = g.rows[3][dr + R] + g.column;
    const float* tol_row = g.gate_steps + std::size_t(dr + R) * std::size_t(2 * R + 1) + R;  // index dc
    FloatV px[3][4];  // [left, centre, right][x, y, z, n]
    for (int side = 0; side < 3; ++side) {
      const int d0 = side == 0 ? -R : side == 1 ? 0 : 1, d1 = side == 0 ? -1 : side == 1 ? 0 : R;
      FloatV ax = zero, ay = zero, az = zero, an = zero;
      for (int dc = d0; dc <= d1; ++dc) {
        const FloatV z = loadv(gz + dc);
        const FloatV diff = (FloatV)((IntV)(z - g.zp) & abs_mask);  // |z_q - z_p|
        const FloatV pass = (FloatV)((diff <= g.tol * tol_row[dc]) & one_bits);  // 1.0f or 0.0f
        const FloatV q = loadv(gn + dc) * pass;
        ax += q * loadv(gx + dc), ay += q * loadv(gy + dc), az += q * z, an += q;
      }
      px[side][0] = ax, px[side][1] = ay, px[side][2] = az, px[side][3] = an;
    }
    lx += px[0][0], ly += px[0][1], lz += px[0][2], ln += px[0][3];
    cx += px[1][0], cy += px[1][1], cz += px[1][2], cn += px[1][3];
    rx += px[2][0], ry += px[2][1], rz += px[2][2], rn += px[2][3];
    for (int k = 0; k < 3; ++k) out.sx[dr + R][k] = px[0][k] + px[1][k] + px[2][k];
    out.sn[dr + R] = px[0][3] + px[1][3] + px[2][3];
  }
  out.sums[0][0] = lx, out.sums[0][1] = ly, out.sums[0][2] = lz, out.sums[0][3] = ln;
  out.sums[1][0] = cx, out.sums[1][1] = cy, out.sums[1][2] = cz, out.sums[1][3] = cn;
  out.sums[2][0] = rx, out.sums[2][1] = ry, out.sums[2][2] = rz, out.sums[2][3] = rn;
}

// The normals of the kLanes pixels of a gated group (lane l: pixel column
// + l) from their gated sums, in double: per direction the tangent is the
// difference of the two half means, an empty half replaced by the centre
// line; no normal when both halves of a direction are empty, when the
// tangents are (nearly) parallel (a degenerate hole pattern, or a surface
// seen exactly edge-on: |tu x tv| <= 1e-6 |tu| |tv|), or when fewer than
// min_valid neighbours pass the gate (the centre point always passes its
// own, so the centre lines are never empty). Every lane does the
// operations of a one-pixel loop in its order (Eigen's Vector3d: a sum of
// three is (x + y) + z), its branches as selects, kLanes / 2 doubles a
// vector. One pixel at a time, with Eigen's Vector3d, its 15 double
// divisions and 3 square roots were about a tenth of the normals' time
// (table_1_60: 25 000 gated pixels, 4570 groups of 8); the same normals
// bit for bit on all 2207 frames of ../shared/data at radius 1, 3, 5 and 7.
typedef double DoubleV __attribute__((vector_size(4 * kLanes)));  // kLanes / 2 doubles
typedef std::int64_t LongV __attribute__((vector_size(4 * kLanes)));
typedef float HalfV __attribute__((vector_size(2 * kLanes)));  // kLanes / 2 floats
struct D3 {
  DoubleV x, y, z;
};
inline DoubleV half_to_double(const FloatV& v, int h) {
  HalfV part;
  std::memcpy(&part, reinterpret_cast<const float*>(&v) + h * (kLanes / 2), sizeof part);
  return __builtin_convertvector(part, DoubleV);
}
inline D3 operator-(const D3& a, const D3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline DoubleV dot_d(const D3& a, const D3& b) { return (a.x * b.x + a.y * b.y) + a.z * b.z; }  // as Eigen's Vector3d
inline D3 select_d(LongV m, const D3& a, const D3& b) {
  return {m ? a.x : b.x, m ? a.y : b.y, m ? a.z : b.z};
}
inline DoubleV sqrt_d(DoubleV v) {
#if defined(PLOCRL_KERNEL_SQRT_D)
  return PLOCRL_KERNEL_SQRT_D(v);
#else
  for (int l = 0; l < kLanes / 2; ++l) v[l] = std::sqrt(v[l]);
  return v;
#endif
}

struct GatedNormals {
  FloatV n[3];  // the normal per lane
  IntV ok;      // all ones: the lane's pixel has a normal
};

inline void gated_normals(const GatedSums& g, int R, const FloatV (&point)[3], float min_valid, GatedNormals& out) {
  for (int h = 0; h < 2; ++h) {
    auto sums = [&](int side) {  // left, centre column, right
      return D3{half_to_double(g.sums[side][0], h), half_to_double(g.sums[side][1], h), half_to_double(g.sums[side][2], h)};
    };
    const D3 left = sums(0), centre_col = sums(1), right = sums(2);
    const DoubleV ln = half_to_double(g.sums[0][3], h), cn = half_to_double(g.sums[1][3], h),
                  rn = half_to_double(g.sums[2][3], h);
    const D3 centre_row{half_to_double(g.sx[R][0], h), half_to_double(g.sx[R][1], h), half_to_double(g.sx[R][2], h)};
    const DoubleV crn = half_to_double(g.sn[R], h);
    D3 up{DoubleV{}, DoubleV{}, DoubleV{}}, down = up;
    FloatV un = FloatV{}, dn = FloatV{};
    for (int k = 0; k < R; ++k) {
      up.x += half_to_double(g.sx[k][0], h), up.y += half_to_double(g.sx[k][1], h), up.z += half_to_double(g.sx[k][2], h);
      down.x += half_to_double(g.sx[R + 1 + k][0], h), down.y += half_to_double(g.sx[R + 1 + k][1], h),
          down.z += half_to_double(g.sx[R + 1 + k][2], h);
      un += g.sn[k], dn += g.sn[R + 1 + k];
    }
    const DoubleV und = half_to_double(un, h), dnd = half_to_double(dn, h);
    auto mean = [](const D3& s, DoubleV n) { return D3{s.x / n, s.y / n, s.z / n}; };
    const LongV has_l = ln != 0, has_r = rn != 0, has_u = und != 0, has_d = dnd != 0;
    // The sums picked before dividing (an empty half: the centre line's),
    // four means instead of six.
    auto picked_mean = [&](LongV has, const D3& half, DoubleV half_n, const D3& line, DoubleV line_n) {
      return mean(select_d(has, half, line), has ? half_n : line_n);
    };
    const D3 tu = picked_mean(has_r, right, rn, centre_col, cn) - picked_mean(has_l, left, ln, centre_col, cn);
    const D3 tv = picked_mean(has_d, down, dnd, centre_row, crn) - picked_mean(has_u, up, und, centre_row, crn);
    D3 n{tu.y * tv.z - tu.z * tv.y, tu.z * tv.x - tu.x * tv.z, tu.x * tv.y - tu.y * tv.x};
    const DoubleV len = sqrt_d(dot_d(n, n));
    const LongV ok = ~((~has_l & ~has_r) | (~has_u & ~has_d)) & (len > 1e-6 * sqrt_d(dot_d(tu, tu)) * sqrt_d(dot_d(tv, tv))) &
                     (len != 0) & (ln + rn + cn - 1 >= double(min_valid));
    n = D3{n.x / len, n.y / len, n.z / len};
    const D3 p{half_to_double(point[0], h), half_to_double(point[1], h), half_to_double(point[2], h)};
    const LongV flip = dot_d(n, p) > 0;
    n = select_d(flip, D3{-n.x, -n.y, -n.z}, n);
    const HalfV fx = __builtin_convertvector(n.x, HalfV), fy = __builtin_convertvector(n.y, HalfV),
                fz = __builtin_convertvector(n.z, HalfV);
    const int base = h * (kLanes / 2);
    for (int l = 0; l < kLanes / 2; ++l)
      out.n[0][base + l] = fx[l], out.n[1][base + l] = fy[l], out.n[2][base + l] = fz[l], out.ok[base + l] = ok[l] ? -1 : 0;
  }
}

// The normals of `cloud` into `normals` (every point written: NaN where it
// has none), before smoothing.
// The crease path (straight_chord, bend, normalized3, cross3 above) for
// kLanes pixels at once whose four half windows are all non-empty, one
// pixel per vector lane: each lane does the one-pixel code's operations in
// its order, its branches become selects (both sides computed, no side
// effects), so the normals are the same bit for bit. Divisions and square
// roots stay divisions and square roots (a reciprocal would round
// differently); kLanes at a time is what makes them cheap: this path was
// about 40 % of the normals' time with one pixel at a time (table_1_60:
// about 38 000 pixels, ~300 cycles each).
struct V3 {
  FloatV x, y, z;
};
inline V3 operator-(const V3& a, const V3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline FloatV dotv(const V3& a, const V3& b) { return a.x * b.x + (a.y * b.y + a.z * b.z); }  // as dot3
inline V3 crossv(const V3& a, const V3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline FloatV selectv(IntV m, FloatV a, FloatV b) { return (FloatV)(((IntV)a & m) | ((IntV)b & ~m)); }
inline V3 selectv(IntV m, const V3& a, const V3& b) { return {selectv(m, a.x, b.x), selectv(m, a.y, b.y), selectv(m, a.z, b.z)}; }
inline FloatV sqrtv(FloatV x) {
#if defined(PLOCRL_KERNEL_SQRT)
  return PLOCRL_KERNEL_SQRT(x);
#else
  for (int l = 0; l < kLanes; ++l) x[l] = std::sqrt(x[l]);
  return x;
#endif
}
// The line means' sums (x, y, z, count) at offsets k = -R..R (index k + R)
// from the centre line, per lane.
typedef FloatV LineSums[2 * kMaxRadius + 1][4];
inline V3 line_mean_v(const FloatV (&l)[4]) { return {l[0] / l[3], l[1] / l[3], l[2] / l[3]}; }  // Point / n

// bend() per lane (an absent outer line: infinity; absent inner lines add nothing).
inline FloatV bend_v(const V3& centre, int sign, int R, const LineSums& lines) {
  const FloatV(&o)[4] = lines[R + sign * R];
  const IntV has_outer = o[3] != 0.0f;
  const V3 d = line_mean_v(o) - centre;
  const FloatV z = dotv(d, d);
  const FloatV s = sqrtv(z);
  const V3 dir = selectv(z > 0.0f, V3{d.x / s, d.y / s, d.z / s}, d);  // normalized3
  FloatV sum = FloatV{};
  for (int k = 1; k < R; ++k) {
    const FloatV(&l)[4] = lines[R + sign * k];
    const V3 e = crossv(line_mean_v(l) - centre, dir);
    sum += selectv(l[3] != 0.0f, dotv(e, e), FloatV{});  // x + 0 = x: as skipping
  }
  return selectv(has_outer, sum, FloatV{} + std::numeric_limits<float>::infinity());
}

// straight_chord() per lane.
inline V3 straight_chord_v(const V3& centre, const V3& before, const V3& after, const LineSums& lines, int R) {
  const V3 a = centre - before, b = after - centre, chord = after - before;
  constexpr float kCosBend = 0.70710678f;  // as straight_chord
  constexpr float kRatio = 4.0f;
  constexpr float kCos2 = kCosBend * kCosBend;
  const FloatV ab = dotv(a, b);
  const IntV straight = (ab > 0.0f) & (ab * ab >= kCos2 * dotv(a, a) * dotv(b, b));
  if (R < 2) return chord;
  const FloatV before_bend = bend_v(centre, -1, R, lines), after_bend = bend_v(centre, +1, R, lines);
  const IntV take_a = ~straight & (before_bend * kRatio < after_bend);
  const IntV take_b = ~straight & ~take_a & (after_bend * kRatio < before_bend);
  return selectv(take_a, a, selectv(take_b, b, chord));
}

struct CreaseLanes {
  LineSums cols, rows;  // column sums at c + k, row sums at r + k
  FloatV p[3];          // the point
  FloatV out[3];        // its normal
  IntV ok;              // all ones: it has one
};

// half_mean() of the half window on one side (sign -1: left or up, +1:
// right or down), its sums taken from the line sums in the order of the
// row passes (sum_shifted, sum_rows: lines 1, 2, .. R from the centre),
// so the same sums bit for bit.
inline V3 half_mean_v(const LineSums& lines, int sign, int R) {
  FloatV s[4];
  for (int ch = 0; ch < 4; ++ch) {
    FloatV acc = lines[R + sign][ch];
    for (int k = 2; k <= R; ++k) acc += lines[R + sign * k][ch];
    s[ch] = acc;
  }
  const FloatV inv = 1.0f / s[3];
  return {s[0] * inv, s[1] * inv, s[2] * inv};
}

inline void crease_normals(CreaseLanes& in, int R) {
  const FloatV ic = 1.0f / in.cols[R][3], irow = 1.0f / in.rows[R][3];
  const V3 centre_col{in.cols[R][0] * ic, in.cols[R][1] * ic, in.cols[R][2] * ic};
  const V3 centre_row{in.rows[R][0] * irow, in.rows[R][1] * irow, in.rows[R][2] * irow};
  const V3 tu = straight_chord_v(centre_col, half_mean_v(in.cols, -1, R), half_mean_v(in.cols, +1, R), in.cols, R);
  const V3 tv = straight_chord_v(centre_row, half_mean_v(in.rows, -1, R), half_mean_v(in.rows, +1, R), in.rows, R);
  const V3 t = crossv(tu, tv);
  const FloatV len = sqrtv(dotv(t, t));
  in.ok = len > 1e-12f;
  const V3 n{t.x / len, t.y / len, t.z / len};
  const IntV flip = (dotv(n, V3{in.p[0], in.p[1], in.p[2]}) > 0.0f) & (IntV{} + std::int32_t(0x80000000u));
  in.out[0] = (FloatV)((IntV)n.x ^ flip), in.out[1] = (FloatV)((IntV)n.y ^ flip), in.out[2] = (FloatV)((IntV)n.z ^ flip);
}

void compute(const OrganizedCloud& cloud, const NormalOptions& options, Workspace& ws, std::vector<Point>& normals) {
  const int w = cloud.width, h = cloud.height, R = options.radius;
  const double factor = options.depth_change_factor;

  // Channels on a grid padded by R on every side (zeros = no point), so the
  // box sums below need no bounds checks: x, y, z, valid (1/0), and jump (1
  // where the point has a gated depth jump to its right or lower neighbour).
  // Only the 2R+1 padded rows of the current window are kept, in a ring
  // (slot = padded row mod 2R+1), with their row sums over the window's
  // 2R+1 columns (x, y, z, valid): about 160 KB for 640 columns, so the
  // window's data stay in the L2 cache instead of streaming 11 MB of full-
  // frame buffers through memory.
  const int W = w + 2 * R, H = h + 2 * R, S = 2 * R + 1;
  enum { X, Y, Z, N, J, kChannels };
  auto& grid = ws.grid;
  auto& horz = ws.horz;
  // Grid rows have kLanes more zero cells, read by the kLanes-pixel gated groups at
  // the row's end (their lanes past the grid are discarded).
  const int Wp = W + kLanes;
  for (auto& g : grid) g.resize(std::size_t(Wp) * S);
  for (auto& hz : horz) hz.resize(std::size_t(w) * S);
  ws.z_here.resize(std::size_t(w) + 1);
  ws.z_below.resize(std::size_t(w) + 1);
  int z_below_row = -1;  // the grid row whose depths z_below holds
  // Row rr's depths, NaN where not finite, in bits so that the loop
  // vectorises (the isfinite() select did not).
  auto finite_depths = [&](int rr, float* __restrict z) {
    const float* __restrict P = cloud.points[std::size_t(rr) * std::size_t(w)].data();
    const std::int32_t nan_bits = __builtin_bit_cast(std::int32_t, std::numeric_limits<float>::quiet_NaN());
    for (int c = 0; c < w; ++c) {
      const std::int32_t b = __builtin_bit_cast(std::int32_t, P[3 * c + 2]);
      const std::int32_t finite = -std::int32_t((b & 0x7f800000) != 0x7f800000);
      z[c] = __builtin_bit_cast(float, (b & finite) | (nan_bits & ~finite));
    }
  };
  // Padded row R0 into its slot, then its row sums. Separable sums of at
  // most 49 floats each: exact enough (the sums stay below a few hundred)
  // and flat loops the compiler vectorises.
  auto fill_row = [&](int R0) {
    const std::size_t slot = std::size_t(R0 % S);
    float* g[kChannels];
    for (int ch = 0; ch < kChannels; ++ch) g[ch] = grid[ch].data() + slot * std::size_t(Wp);
    const int r = R0 - R;
    if (r < 0 || r >= h) {
      for (int ch = 0; ch < kChannels; ++ch) std::fill(g[ch], g[ch] + Wp, 0.0f);
    } else {
      const Point* row = &cloud.points[std::size_t(r) * w];
      const Point* below = r + 1 < h ? row + w : nullptr;
      for (int ch = 0; ch < kChannels; ++ch) {
        std::fill(g[ch], g[ch] + R, 0.0f);
        std::fill(g[ch] + R + w, g[ch] + Wp, 0.0f);
      }
      // Branch-free flat loops (they vectorise): depths as NaN where there
      // is no point (jump() is false with a NaN on either side), then the
      // channels, then the jump flags.
      const float nan = std::numeric_limits<float>::quiet_NaN();
      // This row's depths are the previous row's z_below (rows come in order).
      if (z_below_row == r)
        ws.z_here.swap(ws.z_below);
      else
        finite_depths(r, ws.z_here.data());
      float* __restrict z_here = ws.z_here.data();
      float* __restrict z_below = ws.z_below.data();
      z_here[w] = nan;
      if (below)
        finite_depths(r + 1, z_below);
      else
        std::fill(z_below, z_below + w, nan);
      z_below_row = r + 1;
      float* __restrict gx = g[X] + R;
      float* __restrict gy = g[Y] + R;
      float* __restrict gz = g[Z] + R;
      float* __restrict gn = g[N] + R;
      float* __restrict gj = g[J] + R;
      const float* __restrict P = row->data();
      int c0 = 0;
      // kLanes points at a time (the one-point loop below did not vectorise:
      // its stride-3 loads), the same bits.
      for (; c0 + kLanes <= w; c0 += kLanes) {
        FloatV x, y;
        load_xy(P + 3 * c0, x, y);
        const FloatV z = loadv(z_here + c0);
        const IntV valid = z == z;
        const FloatV vx = (FloatV)((IntV)x & valid), vy = (FloatV)((IntV)y & valid), vz = (FloatV)((IntV)z & valid);
        const FloatV vn = (FloatV)((IntV{} + 0x3f800000) & valid);
        std::memcpy(gx + c0, &vx, sizeof vx);
        std::memcpy(gy + c0, &vy, sizeof vy);
        std::memcpy(gz + c0, &vz, sizeof vz);
        std::memcpy(gn + c0, &vn, sizeof vn);
      }
      for (int c = c0; c < w; ++c) {
        // All ones where the depth is not NaN (finite), else 0: the
        // channels are the point or +0.0, and 1.0f or 0.0f.
        const std::int32_t valid = -std::int32_t(z_here[c] == z_here[c]);
        gx[c] = __builtin_bit_cast(float, __builtin_bit_cast(std::int32_t, P[3 * c]) & valid);
        gy[c] = __builtin_bit_cast(float, __builtin_bit_cast(std::int32_t, P[3 * c + 1]) & valid);
        gz[c] = __builtin_bit_cast(float, __builtin_bit_cast(std::int32_t, z_here[c]) & valid);
        gn[c] = __builtin_bit_cast(float, 0x3f800000 & valid);
      }
      for (int c = 0; c < w; ++c)
        gj[c] = (int(jump(z_here[c], z_here[c + 1], factor)) | int(jump(z_here[c], z_below[c], factor))) ? 1.0f : 0.0f;
    }
    for (int ch = 0; ch < 4; ++ch) {
      float* __restrict out = horz[ch].data() + slot * std::size_t(w);
      const float* __restrict in = g[ch];
      sum_shifted(in, 1, 2 * R + 1, out, w);
    }
  };
  auto grid_row = [&](int ch, int R0) { return grid[ch].data() + std::size_t(R0 % S) * std::size_t(Wp); };
  auto horz_row = [&](int ch, int R0) { return horz[ch].data() + std::size_t(R0 % S) * std::size_t(w); };
  for (int R0 = 0; R0 < 2 * R; ++R0) fill_row(R0);
  (void)H;

  auto& vert = ws.vert;  // this row's column sums, padded width
  for (auto& v : vert) v.resize(std::size_t(W));
  auto& half = ws.half;  // this row's half-window sums: [left, right, up, down][x, y, z, valid]
  const std::size_t row_size = std::size_t(w);
  for (auto& side : half)
    for (auto& ch : side) ch.resize(row_size);
  for (auto* v : {&ws.count, &ws.jumps, &ws.scratch_left, &ws.scratch_right, &ws.nx, &ws.ny, &ws.nz, &ws.length}) v->resize(row_size);
  ws.special.resize(row_size);
  ws.todo.assign(row_size + 8, 0);
  const float min_count = float(options.min_valid_neighbours + 1);  // the window counts p itself
  // Measured on the synthetic staircase (tests/cpp/test_segment.cpp) with
  // 0, 0.5 and 1 mm z^2 depth noise: a 10 degree trigger or a ratio of 2
  // let noise pick the shorter, noisier chord on flat parts and lost up to
  // 15 % of the far planes; 45 degrees (and ratio 4 in straight_chord) only
  // fire at creases and raised the far wall from 91 % to 96 % (0.5 mm) and
  // 62 % to 76 % (1 mm) of its points in one region.
  const float cos2_bend = 0.5f;  // cos^2(45 degrees)
  // Grid steps of each window cell from the centre, max(|dc|, |dr|), for
  // the depth gate of the exact path.
  std::vector<float> gate_steps(std::size_t(2 * R + 1) * std::size_t(2 * R + 1));
  for (int dr = -R; dr <= R; ++dr)
    for (int dc = -R; dc <= R; ++dc)
      gate_steps[std::size_t(dr + R) * std::size_t(2 * R + 1) + std::size_t(dc + R)] =
          float(std::max(std::abs(dc), std::abs(dr)));

  const float* window_rows[4][2 * kMaxRadius + 1];
  const float* window_horz[4][2 * kMaxRadius + 1];  // the row sums of padded rows r .. r + 2R
  GatedSums gated;  // the gated path's rows: padded r + dr, index dr + R
  GatedNormals gated_out;  // and their normals
  CreaseLanes lanes;  // the crease path's queued pixels
  int crease_cols[kLanes];
  for (int r = 0; r < h; ++r) {
    // The valid and jump channels hold 0 or 1, so their column sums are
    // small integers, exact in any order: they slide (the row leaving the
    // window out before its slot is refilled, the new row in after), two
    // passes instead of 2R + 1 terms; the x, y, z sums, whose rounding
    // depends on the order, are summed afresh.
    if (r > 0)
      for (int ch : {int(N), int(J)}) {
        float* __restrict v = vert[ch].data();
        const float* __restrict leaving = grid_row(ch, r - 1);
        for (int c = 0; c < W; ++c) v[c] -= leaving[c];
      }
    fill_row(r + 2 * R);  // the window's last padded row; rows r .. r + 2R are now in the ring
    int gated_group = -1;  // first column of the kLanes-pixel group in `gated`
    for (int ch = 0; ch < 4; ++ch)
      for (int k = 0; k <= 2 * R; ++k) window_rows[ch][k] = grid_row(ch, r + k), window_horz[ch][k] = horz_row(ch, r + k);
    for (int ch = 0; ch < kChannels; ++ch) {
      float* __restrict out = vert[ch].data();
      if (r > 0 && (ch == N || ch == J)) {
        const float* __restrict entering = grid_row(ch, r + 2 * R);
        for (int c = 0; c < W; ++c) out[c] += entering[c];
        continue;
      }
      const float* rows[2 * kMaxRadius + 1];
      for (int k = 0; k <= 2 * R; ++k) rows[k] = grid_row(ch, r + k);
      sum_rows(rows, 2 * R + 1, out, W);
    }
    for (int ch = 0; ch < kChannels; ++ch) {
      const float* __restrict v = vert[ch].data() + R;  // index c = output column c
      float* __restrict left = ch < 4 ? half[0][ch].data() : ws.scratch_left.data();  // the jump channel only needs the total
      float* __restrict right = ch < 4 ? half[1][ch].data() : ws.scratch_right.data();
      sum_shifted(v - 1, -1, R, left, w);
      sum_shifted(v + 1, +1, R, right, w);
      if (ch == N)
        for (int c = 0; c < w; ++c) ws.count[std::size_t(c)] = left[c] + right[c] + v[c];
      if (ch == J)
        for (int c = 0; c < w; ++c) ws.jumps[std::size_t(c)] = left[c] + right[c] + v[c];
    }
    for (int ch = 0; ch < 4; ++ch) {
      float* __restrict up = half[2][ch].data();
      float* __restrict down = half[3][ch].data();
      const float* above[kMaxRadius];
      const float* beneath[kMaxRadius];
      for (int k = 1; k <= R; ++k) {
        above[k - 1] = horz_row(ch, r + R - k);
        beneath[k - 1] = horz_row(ch, r + R + k);
      }
      sum_rows(above, R, up, w);
      sum_rows(beneath, R, down, w);
    }
    // The common case for the whole row at once, branch-free so that it
    // vectorises: half and centre-line means, the two chords per direction,
    // the crease test, and the central normal. Empty halves give inf/NaN
    // here and are sent to the scalar path below.
    {
      const float *lx = half[0][X].data(), *ly = half[0][Y].data(), *lz = half[0][Z].data(), *ln = half[0][N].data();
      const float *rx = half[1][X].data(), *ry = half[1][Y].data(), *rz = half[1][Z].data(), *rn = half[1][N].data();
      const float *ux = half[2][X].data(), *uy = half[2][Y].data(), *uz = half[2][Z].data(), *un = half[2][N].data();
      const float *dx = half[3][X].data(), *dy = half[3][Y].data(), *dz = half[3][Z].data(), *dn = half[3][N].data();
      const float *cx = vert[X].data() + R, *cy = vert[Y].data() + R, *cz = vert[Z].data() + R, *cn = vert[N].data() + R;
      const float *hx = horz_row(X, r + R), *hy = horz_row(Y, r + R), *hz = horz_row(Z, r + R), *hn = horz_row(N, r + R);
      const float* jumps = ws.jumps.data();
      const float* count = ws.count.data();
      float *nx = ws.nx.data(), *ny = ws.ny.data(), *nz = ws.nz.data();
      float* special = ws.special.data();
      float* length = ws.length.data();
      // The row buffers are distinct arrays: tell the compiler so.
#pragma GCC ivdep
      for (int c = 0; c < w; ++c) {
        const float il = 1.0f / ln[c], ir = 1.0f / rn[c], iu = 1.0f / un[c], id = 1.0f / dn[c];
        const float icc = 1.0f / cn[c], icr = 1.0f / hn[c];
        // Horizontal: left mean L, centre column C, right mean Rt.
        const float Lx = lx[c] * il, Ly = ly[c] * il, Lz = lz[c] * il;
        const float Rx = rx[c] * ir, Ry = ry[c] * ir, Rz = rz[c] * ir;
        const float Cx = cx[c] * icc, Cy = cy[c] * icc, Cz = cz[c] * icc;
        const float ax = Cx - Lx, ay = Cy - Ly, az = Cz - Lz, bx = Rx - Cx, by = Ry - Cy, bz = Rz - Cz;
        const float ab = ax * bx + ay * by + az * bz;
        // "&", not "&&": no branch, so the loop vectorises.
        const int straight_u = (ab > 0) & (ab * ab >= cos2_bend * (ax * ax + ay * ay + az * az) * (bx * bx + by * by + bz * bz));
        // Vertical: up mean U, centre row M, down mean D.
        const float Ux = ux[c] * iu, Uy = uy[c] * iu, Uz = uz[c] * iu;
        const float Dx = dx[c] * id, Dy = dy[c] * id, Dz = dz[c] * id;
        const float Mx = hx[c] * icr, My = hy[c] * icr, Mz = hz[c] * icr;
        const float ex = Mx - Ux, ey = My - Uy, ez = Mz - Uz, fx = Dx - Mx, fy = Dy - My, fz = Dz - Mz;
        const float ef = ex * fx + ey * fy + ez * fz;
        const int straight_v = (ef > 0) & (ef * ef >= cos2_bend * (ex * ex + ey * ey + ez * ez) * (fx * fx + fy * fy + fz * fz));
        const float tux = Rx - Lx, tuy = Ry - Ly, tuz = Rz - Lz;
        const float tvx = Dx - Ux, tvy = Dy - Uy, tvz = Dz - Uz;
        const float n0 = tuy * tvz - tuz * tvy, n1 = tuz * tvx - tux * tvz, n2 = tux * tvy - tuy * tvx;
        // Scalar path: near a depth jump, an empty half, or a crease. (A
        // NaN from an empty half also fails the tests above, so straight_*
        // is 0 then.)
        const int is_special = (1 - (straight_u & straight_v)) | int(jumps[c] != 0.0f) | int(count[c] < min_count);
        special[c] = float(is_special);
        nx[c] = n0, ny[c] = n1, nz[c] = n2;
        length[c] = n0 * n0 + (n1 * n1 + n2 * n2);  // squared, for now
      }
    }
    {
      // The common case's unit normal toward the camera, with the
      // operations of Eigen's norm(), /= and dot() on a 3-vector in their
      // order (a sum of three is x + (y + z)); NaN where the scalar path
      // decides, the point is invalid or the tangents are parallel.
      // Branch-free and in bits, so that the loop vectorises (the square
      // roots are taken apart: std::sqrt's errno branch would stop it).
      float* __restrict length = ws.length.data();
      sqrt_row(length, w);
      float* __restrict nx = ws.nx.data();
      float* __restrict ny = ws.ny.data();
      float* __restrict nz = ws.nz.data();
      const float* __restrict special = ws.special.data();
      const float *px = window_rows[X][R] + R, *py = window_rows[Y][R] + R, *pz = window_rows[Z][R] + R,
                  *pn = window_rows[N][R] + R;  // the centre point (x, y, z, valid): padded row r + R
      const std::int32_t nan_bits = __builtin_bit_cast(std::int32_t, std::numeric_limits<float>::quiet_NaN());
#pragma GCC ivdep
      for (int c = 0; c < w; ++c) {
        const float len = length[c];
        const float u0 = nx[c] / len, u1 = ny[c] / len, u2 = nz[c] / len;
        const float toward = u0 * px[c] + (u1 * py[c] + u2 * pz[c]);
        const std::int32_t keep = -(int(special[c] == 0.0f) & int(pn[c] != 0.0f) & int(len > 1e-12f));  // all ones or 0
        const std::int32_t flip = std::int32_t(std::uint32_t(toward > 0) << 31);  // negation: the sign bit
        nx[c] = __builtin_bit_cast(float, ((__builtin_bit_cast(std::int32_t, u0) ^ flip) & keep) | (nan_bits & ~keep));
        ny[c] = __builtin_bit_cast(float, ((__builtin_bit_cast(std::int32_t, u1) ^ flip) & keep) | (nan_bits & ~keep));
        nz[c] = __builtin_bit_cast(float, ((__builtin_bit_cast(std::int32_t, u2) ^ flip) & keep) | (nan_bits & ~keep));
      }
    }
    {
      // Interleave the row's common-case normals into the output (the
      // special pixels get NaN here, then their normal below, if any).
      Point* out = normals.data() + std::size_t(r) * std::size_t(w);
      const float *nx = ws.nx.data(), *ny = ws.ny.data(), *nz = ws.nz.data();
      for (int c = 0; c < w; ++c) out[c] = Point(nx[c], ny[c], nz[c]);
    }
    int n_crease = 0;  // pixels queued in `lanes`
    auto flush_crease = [&] {
      if (n_crease == 0) return;
      for (int l = n_crease; l < kLanes; ++l) crease_cols[l] = crease_cols[0];  // unused lanes: lane 0 again, discarded
      // The lanes' line sums, one field at a time (column sums at c + k,
      // row sums of padded row r + k), and the points.
      IntV cols;
      for (int l = 0; l < kLanes; ++l) cols[l] = crease_cols[l];
      for (int ch = 0; ch < 4; ++ch)
        for (int k = 0; k <= 2 * R; ++k) {
          const float* v = vert[ch].data() + k;
          const float* hz = window_horz[ch][k];
          FloatV a, b;
          for (int l = 0; l < kLanes; ++l) a[l] = v[cols[l]], b[l] = hz[cols[l]];
          lanes.cols[k][ch] = a, lanes.rows[k][ch] = b;
        }
      const Point* row_points = cloud.points.data() + std::size_t(r) * std::size_t(w);
      for (int j = 0; j < 3; ++j)
        for (int l = 0; l < kLanes; ++l) lanes.p[j][l] = row_points[cols[l]][j];
      crease_normals(lanes, R);
      for (int l = 0; l < n_crease; ++l)
        if (lanes.ok[l]) normals[std::size_t(r) * w + std::size_t(crease_cols[l])] = Point(lanes.out[0][l], lanes.out[1][l], lanes.out[2][l]);
      n_crease = 0;
    };
    {
      // The pixels the loop below has work for, in a flat loop (it
      // vectorises): special, a point (valid flag), and a gated window or
      // enough neighbours. The loop then skips 8 idle pixels at a time
      // instead of testing each of the row's pixels (a quarter are special,
      // a fifth of those without a point).
      const float* __restrict special = ws.special.data();
      const float* __restrict jumps = ws.jumps.data();
      const float* __restrict count = ws.count.data();
      const float* __restrict pn = window_rows[N][R] + R;
      std::uint8_t* __restrict todo = ws.todo.data();
      // The bound in a fresh local: a byte store may alias anything, and w
      // is captured by reference (in memory), so with w as the bound the
      // loop's trip count was unknown and it did not vectorise.
      const int n = w;
      for (int c = 0; c < n; ++c)
        todo[c] = std::uint8_t(int(special[c] != 0.0f) & int(pn[c] != 0.0f) & (int(jumps[c] != 0.0f) | int(count[c] >= min_count)));
    }
    for (int c8 = 0; c8 < w; c8 += 8) {
      std::uint64_t todo8;  // one byte (0 or 1) a pixel
      std::memcpy(&todo8, ws.todo.data() + c8, 8);
      while (todo8) {
        const int c = c8 + (__builtin_ctzll(todo8) >> 3);
        todo8 &= todo8 - 1;
        const std::size_t i = std::size_t(r) * w + c;
        const Point& p = cloud.points[i];
        if (!is_valid(p)) continue;
        if (ws.jumps[std::size_t(c)] == 0.0f) {
          if (ws.count[std::size_t(c)] < min_count) continue;
          if (half[0][N][std::size_t(c)] > 0 && half[1][N][std::size_t(c)] > 0 && half[2][N][std::size_t(c)] > 0 &&
              half[3][N][std::size_t(c)] > 0) {
            // All four halves: queued for the kLanes-pixel crease path.
            crease_cols[n_crease++] = c;
            if (n_crease == kLanes) flush_crease();
            continue;
          }
          // Near a crease (two planes meeting without a depth jump) one half
          // window reaches over it and bends the central tangent; there the
          // one-sided chord of the straighter side is used instead (ours:
          // keeps normals of a plane's last rows before a crease). At the
          // grid's border or a hole's, an empty half is replaced by the centre
          // line, giving a one-sided chord.
          const float ic = 1.0f / vert[N][std::size_t(c + R)], irow = 1.0f / horz_row(N, r + R)[c];
          const Point centre_col(vert[X][std::size_t(c + R)] * ic, vert[Y][std::size_t(c + R)] * ic,
                                 vert[Z][std::size_t(c + R)] * ic);
          const Point centre_row(horz_row(X, r + R)[c] * irow, horz_row(Y, r + R)[c] * irow, horz_row(Z, r + R)[c] * irow);
          const bool has[4] = {half[0][N][std::size_t(c)] > 0, half[1][N][std::size_t(c)] > 0,
                               half[2][N][std::size_t(c)] > 0, half[3][N][std::size_t(c)] > 0};
          if ((!has[0] && !has[1]) || (!has[2] && !has[3])) continue;
          const Point tu = has[0] && has[1]
                               ? straight_chord(
                                     centre_col, half_mean(half[0], c), half_mean(half[1], c),
                                     [&](int k, Point& m) { return column_mean(vert, c + R + k, m); }, R)
                               : Point((has[1] ? half_mean(half[1], c) : centre_col) -
                                       (has[0] ? half_mean(half[0], c) : centre_col));
          const Point tv = has[2] && has[3]
                               ? straight_chord(
                                     centre_row, half_mean(half[2], c), half_mean(half[3], c),
                                     [&](int k, Point& m) { return row_mean(horz, w, S, r + R + k, c, m); }, R)
                               : Point((has[3] ? half_mean(half[3], c) : centre_row) -
                                       (has[2] ? half_mean(half[2], c) : centre_row));
          const Point t = cross3(tu, tv);
          const float len = std::sqrt(squared_norm3(t));
          if (!(len > 1e-12f)) continue;  // parallel tangents: no normal
          const Point n(t[0] / len, t[1] / len, t[2] / len);
          normals[i] = dot3(n, p) > 0 ? Point(-n) : n;
          continue;
        }
        // Exact path near depth edges: gate each neighbour against p, on the
        // padded grid (no bounds checks; padding and holes have N = 0). Sums
        // per window row, branch-free, then split into halves.
        // The kLanes-pixel group of column c, computed once for its pixels.
        const int lane = c & (kLanes - 1);
        if (gated_group != c - lane) {
          gated_group = c - lane;
          FloatV tol, pts[3];  // pts[2]: the depths
          for (int l = 0; l < kLanes; ++l) {
            const int cl = std::min(gated_group + l, w - 1);  // lanes past the grid: discarded
            const Point& q = cloud.points[std::size_t(r) * w + std::size_t(cl)];
            pts[0][l] = q.x(), pts[1][l] = q.y(), pts[2][l] = q.z();
            tol[l] = float(factor) * q.z();
          }
          const GatedWindow win{{window_rows[0], window_rows[1], window_rows[2], window_rows[3]}, gate_steps.data(),
                                std::size_t(gated_group + R), pts[2], tol};
          if (R == 3)  // the default, with loops the compiler unrolls
            gated_window<3>(win, 3, gated);
          else
            gated_window<0>(win, R, gated);
          gated_normals(gated, R, pts, float(options.min_valid_neighbours), gated_out);
        }
        if (gated_out.ok[lane]) normals[i] = Point(gated_out.n[0][lane], gated_out.n[1][lane], gated_out.n[2][lane]);
      }
    }
    flush_crease();
  }
}
