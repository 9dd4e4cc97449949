#include "arc_trace.hpp"

#include <algorithm>
#include <atomic>
#include <climits>
#include <cmath>
#include <cstdint>
#include <vector>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define VEER_DWA_AVX2 1
#endif

namespace veer::dwa::detail {

#ifdef VEER_DWA_AVX2

// Each namespace holds the whole of the lanes for its target; the results are the same bit
// for bit (the same IEEE operations, and no contraction into fused multiply-adds: the
// library is built with -ffp-contract=off).
namespace avx2 {
namespace {
#define VEER_DWA_LANES_TARGET __attribute__((target("avx2")))
#include "arc_trace_lanes.inc"
#undef VEER_DWA_LANES_TARGET
}  // namespace
}  // namespace avx2

namespace avx512 {
namespace {
#define VEER_DWA_LANES_TARGET __attribute__((target("avx2,avx512f,avx512vl,avx512dq")))
#include "arc_trace_lanes.inc"
#undef VEER_DWA_LANES_TARGET
}  // namespace
}  // namespace avx512

namespace {
std::atomic<int> allowed{2};  // 0: none, 1: AVX2, 2: the best the CPU has
}  // namespace

void set_trace_arcs(int lanes) { allowed = lanes; }

bool trace_arcs_available(const DistanceField& field) {
  static const bool avx2 = __builtin_cpu_supports("avx2");
  const core::GridGeometry& g = field.geometry();
  return allowed > 0 && avx2 && g.cell_count() < (static_cast<size_t>(1) << 31) - 1 &&
         g.size_x < (1 << 20) && g.size_y < (1 << 20);
}

void trace_arcs(const ArcBatch& batch, const DistanceField& field, ArcTrace* out) {
  static const bool avx512 = __builtin_cpu_supports("avx512f") &&
                             __builtin_cpu_supports("avx512vl") &&
                             __builtin_cpu_supports("avx512dq");
  if (avx512 && allowed > 1) {
    avx512::trace(batch, field, out);
  } else {
    avx2::trace(batch, field, out);
  }
}

#else  // not x86-64: the scalar loop of Dwa::search does it all

void set_trace_arcs(int) {}
bool trace_arcs_available(const DistanceField&) { return false; }
void trace_arcs(const ArcBatch&, const DistanceField&, ArcTrace*) {}

#endif

}  // namespace veer::dwa::detail
