// The lanes of arc_trace.cpp, compiled there twice: for AVX2, and for AVX2 with AVX-512's
// encodings (the same 256-bit operations, with 32 registers: faster where the CPU has them).
// VEER_DWA_LANES_TARGET is the target attribute of each; included inside a namespace, after
// <immintrin.h>, arc_trace.hpp, <algorithm>, <climits>, <cmath>, <cstdint> and <vector>.

// Four arcs to a register (doubles in AVX2), and four registers traced in step: the rounds
// of one group wait on their loads (a gather's latency, a division's), and the others' fill
// the wait.
constexpr int kWidth = 4;
constexpr int kGroups = 4;
constexpr int kLanes = kWidth * kGroups;

// A gather of four doubles (the masked form, whose every lane is written: no undefined start).
VEER_DWA_LANES_TARGET inline __m256d gather(const double* base, __m128i index) {
  const __m256d all = _mm256_castsi256_pd(_mm256_set1_epi64x(-1));
  return _mm256_mask_i32gather_pd(_mm256_setzero_pd(), base, index, all, 8);
}

// The grid as the lanes see it.
struct Grid {
  __m256d origin_x, origin_y, resolution, inv_resolution, size_x, size_y, off_grid;
  const double* cells;
};

// The cell coordinate (w - origin) / resolution of four points, as world_to_map divides: by
// a multiplication with 1 / resolution, which is within 4e-16 |q| of the quotient q (three
// roundings), so that both truncate alike unless q lies that close to a whole number (below
// 1e-9 for |q| < 2^20, the largest grid the lanes take; beyond it both are off the grid).
// Four lanes with one so close (a point on a cell border: rare but for the start) divide.
VEER_DWA_LANES_TARGET inline void cell_coordinates(const Grid& g, __m256d x, __m256d y,
                                                             __m256d& gx, __m256d& gy) {
  const __m256d ux = _mm256_sub_pd(x, g.origin_x), uy = _mm256_sub_pd(y, g.origin_y);
  gx = _mm256_mul_pd(ux, g.inv_resolution);
  gy = _mm256_mul_pd(uy, g.inv_resolution);
  const __m256d fx = _mm256_sub_pd(gx, _mm256_floor_pd(gx));
  const __m256d fy = _mm256_sub_pd(gy, _mm256_floor_pd(gy));
  const __m256d lo = _mm256_set1_pd(1e-9), hi = _mm256_set1_pd(1.0 - 1e-9);
  const __m256d near = _mm256_or_pd(
      _mm256_or_pd(_mm256_cmp_pd(fx, lo, _CMP_LT_OQ), _mm256_cmp_pd(fx, hi, _CMP_GT_OQ)),
      _mm256_or_pd(_mm256_cmp_pd(fy, lo, _CMP_LT_OQ), _mm256_cmp_pd(fy, hi, _CMP_GT_OQ)));
  if (__builtin_expect(_mm256_movemask_pd(near) != 0, 0)) {
    gx = _mm256_div_pd(ux, g.resolution);
    gy = _mm256_div_pd(uy, g.resolution);
  }
}

// The field's value at four points: the value of the cell that GridGeometry::world_to_map
// gives ((w - origin) / resolution, truncated, when on the grid: the very arithmetic of
// distance_brute_force), or max_distance (the cell after the grid's) off the grid or at NaN.
// `on_grid` receives which points are on the grid.
VEER_DWA_LANES_TARGET inline __m256d lookup(const Grid& g, __m256d x, __m256d y,
                                                      __m256d& on_grid) {
  __m256d gx, gy;
  cell_coordinates(g, x, y, gx, gy);
  const __m256d zero = _mm256_setzero_pd();
  // Ordered comparisons: false for NaN, as world_to_map's.
  on_grid = _mm256_and_pd(
      _mm256_and_pd(_mm256_cmp_pd(gx, zero, _CMP_GE_OQ), _mm256_cmp_pd(gx, g.size_x, _CMP_LT_OQ)),
      _mm256_and_pd(_mm256_cmp_pd(gy, zero, _CMP_GE_OQ), _mm256_cmp_pd(gy, g.size_y, _CMP_LT_OQ)));
  constexpr int kTruncate = _MM_FROUND_TO_ZERO | _MM_FROUND_NO_EXC;
  // my * size_x + mx, whole numbers below 2^31: exact in double.
  const __m256d index = _mm256_add_pd(_mm256_mul_pd(_mm256_round_pd(gy, kTruncate), g.size_x),
                                      _mm256_round_pd(gx, kTruncate));
  return gather(g.cells, _mm256_cvttpd_epi32(_mm256_blendv_pd(g.off_grid, index, on_grid)));
}

// How many steps a disc `s` metres clear of every obstacle is provably still clear for:
// (s - slack) * steps_per_metre, truncated, capped at 10^6; none when s <= slack, and none
// from a point off the grid (its max_distance says nothing about the cells the arc may come
// back to). The scalar loop's rule.
VEER_DWA_LANES_TARGET inline __m128i clear_steps(__m256d s, __m256d slack,
                                                           __m256d steps_per_metre,
                                                           __m256d on_grid) {
  const __m256d valid = _mm256_and_pd(on_grid, _mm256_cmp_pd(s, slack, _CMP_GT_OQ));
  const __m256d steps = _mm256_min_pd(_mm256_mul_pd(_mm256_sub_pd(s, slack), steps_per_metre),
                                      _mm256_set1_pd(1e6));
  return _mm256_cvttpd_epi32(_mm256_and_pd(valid, steps));
}

// The lanes: which arc each traces (vi < 0: none left), its step k (the next one to check)
// and its constants; skip_until[i] is the last step disc i is known clear to, as in the
// scalar loop. Arrays by lane, so that a group of four loads as a register.
struct Lanes {
  int vi[kLanes], wi[kLanes];
  alignas(32) double radius[kLanes], slack[kLanes], steps_per_metre[kMaxDiscs][kLanes];
  alignas(16) int32_t k[kLanes], turn[kLanes], horizon[kLanes], live[kLanes];
  alignas(16) int32_t skip_until[kMaxDiscs][kLanes];
};

// One round of the four lanes from `l0`: checks each lane's step k, moves k on to the next
// step due; returns the lanes that hit (bits 0-3) and those whose next step is past their
// horizon (bits 4-7).
VEER_DWA_LANES_TARGET inline int round4(const ArcBatch& b, const Grid& g, Lanes& s,
                                                  int l0) {
  const __m128i kv = _mm_load_si128(reinterpret_cast<const __m128i*>(s.k + l0));
  const __m128i turn = _mm_add_epi32(kv, _mm_load_si128(reinterpret_cast<const __m128i*>(s.turn + l0)));
  // The pose after k steps: the scalar loop's expressions, operation for operation. (The
  // turn tables by plain loads: faster here than two gathers.)
  const __m256d c0 = _mm256_set1_pd(b.c0), s0 = _mm256_set1_pd(b.s0);
  __m256d rc, rs;
  {
    alignas(16) int32_t t[kWidth];
    _mm_store_si128(reinterpret_cast<__m128i*>(t), turn);
    const __m128d c01 = _mm_loadh_pd(_mm_load_sd(b.rot_c + t[0]), b.rot_c + t[1]);
    const __m128d c23 = _mm_loadh_pd(_mm_load_sd(b.rot_c + t[2]), b.rot_c + t[3]);
    const __m128d s01 = _mm_loadh_pd(_mm_load_sd(b.rot_s + t[0]), b.rot_s + t[1]);
    const __m128d s23 = _mm_loadh_pd(_mm_load_sd(b.rot_s + t[2]), b.rot_s + t[3]);
    rc = _mm256_insertf128_pd(_mm256_castpd128_pd256(c01), c23, 1);
    rs = _mm256_insertf128_pd(_mm256_castpd128_pd256(s01), s23, 1);
  }
  const __m256d ch = _mm256_sub_pd(_mm256_mul_pd(c0, rc), _mm256_mul_pd(s0, rs));
  const __m256d sh = _mm256_add_pd(_mm256_mul_pd(s0, rc), _mm256_mul_pd(c0, rs));
  const __m256d r = _mm256_load_pd(s.radius + l0);
  const __m256d x = _mm256_add_pd(_mm256_set1_pd(b.x), _mm256_mul_pd(r, _mm256_sub_pd(sh, s0)));
  const __m256d y = _mm256_sub_pd(_mm256_set1_pd(b.y), _mm256_mul_pd(r, _mm256_sub_pd(ch, c0)));
  const __m256d slack = _mm256_load_pd(s.slack + l0);
  // (Unlike the scalar loop, no lookup at base_link for all the discs at once: the lanes
  // look every disc up anyway, and its bound is hardly ever the better one.)
  __m256d on_grid;
  __m256d hit = _mm256_setzero_pd();
  __m128i due = _mm_set1_epi32(INT_MAX);
  for (int i = 0; i < b.n_discs; ++i) {
    const __m256d ox = _mm256_set1_pd(b.disc_x[i]), oy = _mm256_set1_pd(b.disc_y[i]);
    const __m256d dx = _mm256_sub_pd(_mm256_add_pd(x, _mm256_mul_pd(ch, ox)), _mm256_mul_pd(sh, oy));
    const __m256d dy = _mm256_add_pd(_mm256_add_pd(y, _mm256_mul_pd(sh, ox)), _mm256_mul_pd(ch, oy));
    const __m256d clear = _mm256_sub_pd(lookup(g, dx, dy, on_grid), _mm256_set1_pd(b.disc_r[i]));
    hit = _mm256_or_pd(hit, _mm256_cmp_pd(clear, _mm256_setzero_pd(), _CMP_LE_OQ));
    __m128i* until_i = reinterpret_cast<__m128i*>(s.skip_until[i] + l0);
    const __m128i until = _mm_max_epi32(
        _mm_load_si128(until_i),
        _mm_add_epi32(kv, clear_steps(clear, slack, _mm256_load_pd(s.steps_per_metre[i] + l0), on_grid)));
    _mm_store_si128(until_i, until);
    due = _mm_min_epi32(due, until);
  }
  // The next step due: the first that some disc is not known clear at (an idle lane stays
  // at 0). Every step before it is checked or provably clear.
  const __m128i one = _mm_set1_epi32(1);
  const __m128i next = _mm_and_si128(_mm_max_epi32(_mm_add_epi32(kv, one), _mm_add_epi32(due, one)),
                                     _mm_load_si128(reinterpret_cast<const __m128i*>(s.live + l0)));
  _mm_store_si128(reinterpret_cast<__m128i*>(s.k + l0), next);
  const int ends = _mm_movemask_ps(_mm_castsi128_ps(
      _mm_cmpgt_epi32(next, _mm_load_si128(reinterpret_cast<const __m128i*>(s.horizon + l0)))));
  return _mm256_movemask_pd(hit) | ends << kWidth;
}

// The constants of the arcs (v, w) for every v of turning w index wi: radius v / w, slack
// and steps per metre of each disc (by disc, then v), four v at a time; the same operations
// as the scalar steps_per_metre() and skip_slack().
VEER_DWA_LANES_TARGET void prepare_arcs(const ArcBatch& b, int wi, double* radius,
                                                  double* slack, double* per_metre) {
  const double w = b.w[wi];
  const __m256d wv = _mm256_set1_pd(w), abs_w = _mm256_set1_pd(std::abs(w));
  const __m256d sign = _mm256_set1_pd(-0.0);
  const __m256d dt = _mm256_set1_pd(b.sim_dt), inflate = _mm256_set1_pd(1.0 + 1e-9);
  const __m256d drift = _mm256_set1_pd(1e-14), room = _mm256_set1_pd(1e-12);
  const __m256d zero = _mm256_setzero_pd(), one = _mm256_set1_pd(1.0), none = _mm256_set1_pd(1e9);
  int vi = 0;
  for (; vi + kWidth <= b.n_v; vi += kWidth) {
    const __m256d v = _mm256_loadu_pd(b.v + vi);
    const __m256d r = _mm256_div_pd(v, wv);
    const __m256d abs_r = _mm256_andnot_pd(sign, r), speed = _mm256_andnot_pd(sign, v);
    _mm256_storeu_pd(radius + vi, r);
    _mm256_storeu_pd(slack + vi, _mm256_add_pd(_mm256_set1_pd(b.cell_slack), _mm256_mul_pd(room, abs_r)));
    for (int i = 0; i < b.n_discs; ++i) {
      const __m256d per_step = _mm256_add_pd(
          _mm256_mul_pd(_mm256_mul_pd(_mm256_add_pd(speed, _mm256_mul_pd(abs_w, _mm256_set1_pd(b.disc_norm[i]))), dt),
                        inflate),
          _mm256_mul_pd(drift, abs_r));
      const __m256d inverse = _mm256_div_pd(one, per_step);
      _mm256_storeu_pd(per_metre + i * b.n_v + vi,
                       _mm256_blendv_pd(none, inverse, _mm256_cmp_pd(per_step, zero, _CMP_GT_OQ)));
    }
  }
  for (; vi < b.n_v; ++vi) {
    radius[vi] = b.v[vi] / w;
    slack[vi] = skip_slack(b.cell_slack, radius[vi]);
    for (int i = 0; i < b.n_discs; ++i) {
      per_metre[i * b.n_v + vi] = steps_per_metre(std::abs(b.v[vi]), w, radius[vi], b.disc_norm[i], b.sim_dt);
    }
  }
}

VEER_DWA_LANES_TARGET void trace(const ArcBatch& b, const DistanceField& field,
                                                ArcTrace* out) {
  const core::GridGeometry& geo = field.geometry();
  const Grid g{_mm256_set1_pd(geo.origin.x()),
               _mm256_set1_pd(geo.origin.y()),
               _mm256_set1_pd(geo.resolution),
               _mm256_set1_pd(1.0 / geo.resolution),
               _mm256_set1_pd(geo.size_x),
               _mm256_set1_pd(geo.size_y),
               _mm256_set1_pd(static_cast<double>(geo.cell_count())),
               field.cells()};
  Lanes s;
  // The arcs in turn, w by w (the lanes then share the turn's table), the straight ones left.
  // The constants of the arcs of a w are computed together, four at a time: what
  // steps_per_metre() and skip_slack() compute, operation for operation.
  std::vector<double> radius(b.n_v), slack(b.n_v), per_metre(static_cast<size_t>(b.n_discs) * b.n_v);
  const auto prepare = [&](int wi) { prepare_arcs(b, wi, radius.data(), slack.data(), per_metre.data()); };
  int next_v = 0, next_w = 0, active = 0;
  const auto start = [&](int l) {
    if (next_v == 0) {
      while (next_w < b.n_w && !(std::abs(b.w[next_w]) > 1e-9)) ++next_w;
      if (next_w < b.n_w) prepare(next_w);
    }
    if (next_w >= b.n_w) {  // idle: the lane computes the pose itself, harmlessly, unread
      s.vi[l] = -1;
      s.radius[l] = s.slack[l] = 0.0;
      for (int i = 0; i < b.n_discs; ++i) s.steps_per_metre[i][l] = 0.0;
      s.k[l] = s.turn[l] = s.live[l] = 0;
      s.horizon[l] = INT_MAX;
      return;
    }
    const int vi = next_v, wi = next_w;
    if (++next_v == b.n_v) {
      next_v = 0;
      ++next_w;
    }
    s.vi[l] = vi;
    s.wi[l] = wi;
    s.radius[l] = radius[vi];
    s.slack[l] = slack[vi];
    for (int i = 0; i < b.n_discs; ++i) s.steps_per_metre[i][l] = per_metre[i * b.n_v + vi];
    s.k[l] = 1;
    s.turn[l] = wi * b.stride;
    s.horizon[l] = b.horizon[vi];
    s.live[l] = -1;
    for (int i = 0; i < b.n_discs; ++i) s.skip_until[i][l] = 0;
    ++active;
  };
  for (int l = 0; l < kLanes; ++l) start(l);

  while (active > 0) {
    int32_t checked[kLanes];
    std::copy(s.k, s.k + kLanes, checked);
    unsigned hits = 0, ends = 0;
    for (int group = 0; group < kGroups; ++group) {
      const int r = round4(b, g, s, group * kWidth);
      hits |= static_cast<unsigned>(r & 0xf) << (group * kWidth);
      ends |= static_cast<unsigned>(r >> kWidth) << (group * kWidth);
    }
    for (unsigned done = hits | ends; done != 0; done &= done - 1) {
      const int l = __builtin_ctz(done);
      if (s.vi[l] < 0) continue;
      ArcTrace& t = out[static_cast<size_t>(s.vi[l]) * b.n_w + s.wi[l]];
      t.collided = (hits >> l) & 1;
      t.free_steps = t.collided ? checked[l] - 1 : s.horizon[l];
      --active;
      start(l);
    }
  }
}

