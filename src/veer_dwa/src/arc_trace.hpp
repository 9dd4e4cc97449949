// The fast search's inner loop, many arcs at once (internal to veer_dwa): the first step at
// which some footprint disc of an arc meets an obstacle of the distance field, for the
// turning arcs of a cycle, traced side by side in the lanes of SIMD registers. Each lane does
// what the scalar loop of Dwa::search does for one arc (the same poses, bit for bit, the same
// lookups of the same cells, the same decision `distance - radius <= 0`, skips of steps that
// are provably clear), so the first collision it finds is the straightforward search's.
#pragma once

#include <cmath>

#include "veer_dwa/distance_field.hpp"

namespace veer::dwa::detail {

constexpr int kMaxDiscs = 8;

/// The skip bounds of an arc, shared by the scalar loop and the lanes: for a disc whose
/// centre is `norm` from base_link, how many steps a metre of its clearance buys (the inverse
/// of the most the centre moves in a step, (|v| + |w| norm) sim_dt); and the slack to take
/// off a clearance first (a cell diagonal, `cell_slack`). The margins cover the rounding of
/// the computed poses (a few ulps) and the drift of the tabled turn (~1e-16 a step, magnified
/// by the radius |v / w|), and are far too small to change a skip in practice.
inline double steps_per_metre(double speed, double w, double radius, double norm, double sim_dt) {
  const double per_step =
      (speed + std::abs(w) * norm) * sim_dt * (1.0 + 1e-9) + 1e-14 * std::abs(radius);
  return per_step > 0.0 ? 1.0 / per_step : 1e9;
}
inline double skip_slack(double cell_slack, double radius) {
  return cell_slack + 1e-12 * std::abs(radius);
}

/// The arcs (v, w) of a cycle for every v and every turning w (|w| > 1e-9) from one pose.
struct ArcBatch {
  int n_v{0}, n_w{0};
  const double* v{nullptr};
  const double* w{nullptr};
  const int* horizon{nullptr};  ///< by v
  /// The turn after k steps, cos and sin of w k sim_dt, for w index wi at [wi * stride + k].
  const double* rot_c{nullptr};
  const double* rot_s{nullptr};
  int stride{0};
  double x{0.0}, y{0.0}, c0{1.0}, s0{0.0};  ///< the pose
  double sim_dt{0.0};
  // The footprint discs: centres in base_link, radii, |centre|.
  int n_discs{0};
  const double* disc_x{nullptr};
  const double* disc_y{nullptr};
  const double* disc_r{nullptr};
  const double* disc_norm{nullptr};
  double cell_slack{0.0};
};

/// What the trace of one arc finds: the steps before the first collision (all of its horizon
/// when there is none), and whether there is one.
struct ArcTrace {
  int free_steps{0};
  bool collided{false};
};

/// Whether trace_arcs() can run here: on a CPU with AVX2 (and allowed), for a field of fewer than 2^31
/// cells (the lanes index it with 32-bit integers) and fewer than 2^20 a side (see lookup()).
bool trace_arcs_available(const DistanceField& field);

/// Lets the tests choose the lanes, to check each: 0 none (the scalar loop), 1 AVX2 only,
/// 2 (the default) the best the CPU has (AVX2 with AVX-512's encodings, or AVX2).
void set_trace_arcs(int lanes);

/// Traces the batch's turning arcs into out[vi * n_w + wi] (the straight ones are left).
void trace_arcs(const ArcBatch& batch, const DistanceField& field, ArcTrace* out);

}  // namespace veer::dwa::detail
