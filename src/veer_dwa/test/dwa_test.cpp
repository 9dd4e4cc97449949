#include "veer_dwa/dwa.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "../src/arc_trace.hpp"
#include "test_maps.hpp"

namespace veer::dwa {
namespace {

using testing::TestMap;

const core::Footprint kPaperFootprint =
    core::Footprint::polygon({{0.25, 0.2}, {-0.25, 0.2}, {-0.25, -0.2}, {0.25, -0.2}});

// The paper's DWA: the paper's robot and case 1 of Table 1 are the defaults; the movers'
// prediction off, 4 s ahead with neither margin nor growth unless a test sets them.
DwaConfig paper_config() {
  DwaConfig c;
  c.planner = DwaConfig::Planner::kDwa;
  c.predict_moving_obstacles = false;
  c.prediction_time = 4.0;
  c.moving_margin = 0.0;
  c.moving_growth = 0.0;
  return c;
}

TEST(Window, MatchesEquationTwo) {
  const Dwa dwa(paper_config(), kPaperFootprint);
  // dt 0.05 s: v moves 0.015 m/s, w 0.05 rad/s.
  auto w = dwa.window(0.3, 0.2);
  EXPECT_DOUBLE_EQ(w.v_lo, 0.285);
  EXPECT_DOUBLE_EQ(w.v_hi, 0.315);
  EXPECT_DOUBLE_EQ(w.w_lo, 0.15);
  EXPECT_DOUBLE_EQ(w.w_hi, 0.25);
  // At the limits the window is cut by V_s.
  w = dwa.window(0.6, 1.0);
  EXPECT_DOUBLE_EQ(w.v_hi, 0.6);
  EXPECT_DOUBLE_EQ(w.w_hi, 1.0);
  w = dwa.window(0.0, 0.0);
  EXPECT_DOUBLE_EQ(w.v_lo, 0.0) << "min_v 0: no reversing";
}

TEST(FootprintDiscs, CoverThePolygon) {
  const FootprintDiscs d = FootprintDiscs::cover(kPaperFootprint);
  ASSERT_EQ(d.centres.size(), 3u);
  // Every point of the rectangle lies in some disc.
  for (double x = -0.25; x <= 0.25 + 1e-9; x += 0.01) {
    for (double y = -0.2; y <= 0.2 + 1e-9; y += 0.01) {
      bool covered = false;
      for (size_t i = 0; i < d.centres.size(); ++i) {
        covered |= (Eigen::Vector2d(x, y) - d.centres[i]).norm() <= d.radii[i] + 1e-12;
      }
      ASSERT_TRUE(covered) << x << ", " << y;
    }
  }
  // And not much more: the sides bulge by under 10 % of the half width.
  EXPECT_LT(d.radii[0], 0.22);
  const FootprintDiscs round = FootprintDiscs::cover(core::Footprint::circle(0.3));
  ASSERT_EQ(round.centres.size(), 1u);
  EXPECT_DOUBLE_EQ(round.radii[0], 0.3);
}

TEST(Dwa, AdmissibilityIsEquationOne) {
  // The paper's eq. 1 exactly (reaction_time 0, the default), and with braking one control
  // period late: the room to stop in is then dist less v * reaction_time.
  for (const double reaction : {0.0, 0.05}) {
    DwaConfig c = paper_config();
    c.v_samples = 11;
    c.w_samples = 1;  // straight only
    c.reaction_time = reaction;
    c.acc_v = 20.0;  // the window spans [0, max_v]
    const Dwa dwa(c, kPaperFootprint);
    TestMap map(200, 100, 0.05, -2.0, -2.5);
    map.box(0.8, -2.5, 1.2, 2.5);  // a wall across, its near face at about x = 0.775
    const DistanceField field(map.view(), dwa.field_max_distance(0.05));
    std::vector<Candidate> all;
    dwa.compute({0.0, 0.0, 0.0}, 0.3, 0.0, {3.0, 0.0}, field, {}, std::nullopt, &all);
    ASSERT_EQ(all.size(), 11u);
    // The first lethal cell centre is at x = 0.825; the front disc touches it (centre to
    // centre, as the field measures) when its centre is a radius short of it.
    const auto& discs = dwa.discs();
    const double expected = 0.825 - discs.radii.back() - discs.centres.back().x();
    int admissible = 0;
    for (const Candidate& k : all) {
      admissible += k.admissible;
      // The slowest arcs do not reach the wall within their horizon (3 sim_time at most).
      if (k.v * 3.0 * c.sim_time < expected + 0.1) continue;
      ASSERT_TRUE(k.collides) << "the curve meets the wall within dist_cap";
      // The collision distance is the free part of the arc, to a step and a cell.
      EXPECT_NEAR(k.collision_distance, expected, 0.6 * 0.05 + 0.05);
      EXPECT_EQ(k.dist, k.collision_distance);
      EXPECT_EQ(k.admissible,
                k.v <= std::sqrt(2.0 * std::max(0.0, k.collision_distance - reaction * k.v) * c.dec_v));
    }
    EXPECT_GT(admissible, 0);
    EXPECT_LT(admissible, 11) << "the wall is near enough that the fastest arcs are out";
  }
}

TEST(Dwa, TheScoreIsEquationFourNormalized) {
  DwaConfig c = paper_config();
  c.v_samples = 7;
  c.w_samples = 9;
  const Dwa dwa(c, kPaperFootprint);
  TestMap map(100, 100, 0.05, -2.5, -2.5);
  map.box(1.0, 0.3, 1.5, 0.8);
  const DistanceField field(map.view(), dwa.field_max_distance(0.05));
  std::vector<Candidate> all;
  const DwaResult r = dwa.compute({0.0, 0.0, 0.0}, 0.3, 0.0, {2.0, 1.0}, field, {}, std::nullopt, &all);
  ASSERT_TRUE(r.found);
  double max_h = 0, max_d = 0, max_v = 0;
  for (const auto& k : all) {
    if (!k.admissible) continue;
    max_h = std::max(max_h, k.heading);
    max_d = std::max(max_d, k.dist);
    max_v = std::max(max_v, k.v);
  }
  const Candidate* best = nullptr;
  for (const auto& k : all) {
    if (!k.admissible) continue;
    const double g = c.alpha * k.heading / max_h + c.beta * k.dist / max_d + c.gamma * k.v / max_v;
    EXPECT_NEAR(k.score, g, 1e-12);
    EXPECT_GE(k.heading, 0.0);
    EXPECT_LE(k.heading, 1.0);
    EXPECT_LE(k.dist, c.dist_cap);
    if (!best || k.score > best->score) best = &k;
  }
  EXPECT_EQ(r.v, best->v);
  EXPECT_EQ(r.w, best->w);
}

TEST(Dwa, HeadingTermPointsAtTheTarget) {
  DwaConfig c = paper_config();
  c.alpha = 1.0;
  c.beta = 0.0;
  c.gamma = 0.0;
  const Dwa dwa(c, kPaperFootprint);
  TestMap map(100, 100, 0.05, -2.5, -2.5);
  const DistanceField field(map.view(), dwa.field_max_distance(0.05));
  // Target to the left: the best arc turns left as hard as the window allows.
  const DwaResult left = dwa.compute({0.0, 0.0, 0.0}, 0.3, 0.0, {0.0, 2.0}, field);
  EXPECT_DOUBLE_EQ(left.w, 0.05);
  const DwaResult ahead = dwa.compute({0.0, 0.0, 0.0}, 0.3, 0.0, {2.0, 0.0}, field);
  EXPECT_DOUBLE_EQ(ahead.w, 0.0);
  EXPECT_NEAR(ahead.best.heading, 1.0, 1e-12);
}

// Drives the robot in closed loop: it follows each command exactly (the command stays in the
// window), for up to `seconds`; returns the final pose and whether it ever touched lethal.
struct Drive {
  Pose2 pose;
  double v{0}, w{0};
  bool collided{false};
  double min_clearance{1e9};
};

Drive drive(const Dwa& dwa, const TestMap& map, Pose2 start, Eigen::Vector2d target, double seconds) {
  const DistanceField field(map.view(), dwa.field_max_distance(map.geometry.resolution));
  Drive d;
  d.pose = start;
  const double dt = dwa.config().control_period;
  for (int i = 0; i < static_cast<int>(seconds / dt); ++i) {
    const double dist = (target - Eigen::Vector2d(d.pose.x, d.pose.y)).norm();
    if (dist < 0.25) break;
    const DwaResult r = dwa.compute(d.pose, d.v, d.w, target, field, {},
                                    std::sqrt(2.0 * dwa.config().dec_v * dist));
    const auto w = dwa.window(d.v, d.w);
    EXPECT_GE(r.v, w.v_lo - 1e-12);
    EXPECT_LE(r.v, w.v_hi + 1e-12);
    EXPECT_GE(r.w, w.w_lo - 1e-12);
    EXPECT_LE(r.w, w.w_hi + 1e-12);
    d.v = r.v;
    d.w = r.w;
    d.pose = dwa.rollout(d.pose, d.v, d.w)[1];  // one sim_dt = control period
    // The true footprint (the rectangle, not the discs) against the lethal cells.
    for (int my = 0; my < map.geometry.size_y; ++my) {
      for (int mx = 0; mx < map.geometry.size_x; ++mx) {
        if (map.costs[map.geometry.index(mx, my)] != core::kLethalObstacle) continue;
        const Eigen::Vector2d p = map.geometry.map_to_world(mx, my);
        const double c = std::cos(d.pose.yaw), s = std::sin(d.pose.yaw);
        const double lx = c * (p.x() - d.pose.x) + s * (p.y() - d.pose.y);
        const double ly = -s * (p.x() - d.pose.x) + c * (p.y() - d.pose.y);
        const double ex = std::max(0.0, std::abs(lx) - 0.25), ey = std::max(0.0, std::abs(ly) - 0.2);
        const double gap = std::hypot(ex, ey) - map.geometry.resolution / 2;
        d.min_clearance = std::min(d.min_clearance, gap);
        if (gap <= 0.0) d.collided = true;
      }
    }
  }
  return d;
}

TEST(Dwa, AWallAheadStopsTheRobotBeforeIt) {
  const Dwa dwa(paper_config(), kPaperFootprint);
  TestMap map(160, 100, 0.05, -1.0, -2.5);
  map.box(3.0, -2.5, 3.2, 2.5);  // a wall across the whole map; the target behind it
  const Drive d = drive(dwa, map, {0.0, 0.0, 0.0}, {5.0, 0.0}, 30.0);
  EXPECT_FALSE(d.collided) << "clearance " << d.min_clearance;
  EXPECT_LT(d.pose.x, 3.0 - 0.25);
  // It creeps ever slower (eq. 1 allows v <= sqrt(2 dist a) as dist shrinks), never touching.
  EXPECT_LT(d.v, 0.01) << "it has all but stopped before the wall";
}

class Gap : public ::testing::TestWithParam<std::pair<double, bool>> {};

TEST_P(Gap, IsTakenWhenWiderThanTheFootprint) {
  const auto [gap, passes] = GetParam();
  DwaConfig c = paper_config();
  c.alpha = 0.6;
  c.beta = 0.3;
  const Dwa dwa(c, kPaperFootprint);
  TestMap map(140, 100, 0.025, -0.5, -1.25);
  // A wall across at x = 1.5 with a gap of `gap` metres centred on y = 0.
  map.box(1.5, -1.25, 1.6, -gap / 2);
  map.box(1.5, gap / 2, 1.6, 1.25);
  const Drive d = drive(dwa, map, {0.0, 0.0, 0.0}, {2.8, 0.0}, 30.0);
  EXPECT_FALSE(d.collided) << "gap " << gap << " clearance " << d.min_clearance;
  EXPECT_EQ(d.pose.x > 1.6, passes) << "gap " << gap << " ended at " << d.pose.x;
}

// The footprint is 0.4 m wide.
INSTANTIATE_TEST_SUITE_P(Widths, Gap,
                         ::testing::Values(std::make_pair(0.55, true), std::make_pair(0.35, false)));

TEST(Dwa, NothingAdmissibleBrakesAtTheLimit) {
  const Dwa dwa(paper_config(), kPaperFootprint);
  TestMap map(100, 100, 0.05, -2.5, -2.5);
  map.box(0.3, -2.5, 0.5, 2.5);  // right against the front, at speed
  const DistanceField field(map.view(), dwa.field_max_distance(0.05));
  const DwaResult r = dwa.compute({0.0, 0.0, 0.0}, 0.6, 0.0, {2.0, 0.0}, field);
  EXPECT_FALSE(r.found);
  EXPECT_EQ(r.admissible, 0);
  EXPECT_DOUBLE_EQ(r.v, 0.6 - 0.3 * 0.05);
  EXPECT_FALSE(r.stop_reason.empty());
}

TEST(Dwa, CommandsStayInTheWindowAndTheLimits) {
  DwaConfig c = paper_config();
  c.min_v = -0.2;
  const Dwa dwa(c, kPaperFootprint);
  TestMap map(100, 100, 0.05, -2.5, -2.5);
  std::mt19937 rng(5);
  std::bernoulli_distribution obstacle(0.01);
  for (auto& cost : map.costs) cost = obstacle(rng) ? core::kLethalObstacle : 0;
  const DistanceField field(map.view(), dwa.field_max_distance(0.05));
  std::uniform_real_distribution<double> v(-0.2, 0.6), w(-1.0, 1.0), a(-3.0, 3.0);
  for (int i = 0; i < 200; ++i) {
    const double v0 = v(rng), w0 = w(rng);
    const DwaResult r = dwa.compute({0.0, 0.0, a(rng)}, v0, w0, {a(rng), a(rng)}, field);
    EXPECT_LE(r.v, std::min(c.max_v, v0 + c.acc_v * c.control_period) + 1e-12);
    EXPECT_GE(r.v, std::max(c.min_v, v0 - c.dec_v * c.control_period) - 1e-12);
    EXPECT_LE(std::abs(r.w), c.max_w + 1e-12);
    EXPECT_LE(std::abs(r.w - w0), c.acc_w * c.control_period + 1e-12);
  }
}

TEST(Dwa, TheFieldGivesTheSameResultAsTheStraightforwardSearch) {
  DwaConfig c = paper_config();
  c.v_samples = 6;
  c.w_samples = 11;
  const Dwa dwa(c, kPaperFootprint);
  std::mt19937 rng(9);
  for (int trial = 0; trial < 5; ++trial) {
    TestMap map(100, 100, 0.05, -2.5, -2.5);
    std::bernoulli_distribution obstacle(0.003 * (trial + 1));
    for (auto& cost : map.costs) cost = obstacle(rng) ? core::kLethalObstacle : 0;
    map.costs[map.geometry.index(50, 50)] = 0;
    const DistanceField field(map.view(), dwa.field_max_distance(0.05));
    std::vector<Candidate> fast, slow;
    const DwaResult a = dwa.compute({0.0, 0.0, 0.3 * trial}, 0.4, 0.1, {2.0, 1.0}, field, {},
                                    std::nullopt, &fast);
    const DwaResult b = dwa.compute_reference({0.0, 0.0, 0.3 * trial}, 0.4, 0.1, {2.0, 1.0},
                                              map.view(), {}, std::nullopt, &slow);
    ASSERT_EQ(fast.size(), slow.size());
    for (size_t i = 0; i < fast.size(); ++i) {
      EXPECT_EQ(fast[i].admissible, slow[i].admissible);
      EXPECT_EQ(fast[i].dist, slow[i].dist);
      EXPECT_EQ(fast[i].collides, slow[i].collides);
      EXPECT_EQ(fast[i].score, slow[i].score);
    }
    EXPECT_EQ(a.v, b.v);
    EXPECT_EQ(a.w, b.w);
    EXPECT_EQ(a.admissible, b.admissible);
  }
}

// Every candidate of the fast search (each kind of SIMD lanes the CPU has, and the scalar
// loop) equals the straightforward search's, bit for bit.
void expect_same_as_reference(const Dwa& dwa, const TestMap& map, const Pose2& pose, double v0,
                              double w0, const Eigen::Vector2d& target, const std::string& what) {
  const DistanceField field(map.view(), dwa.field_max_distance(map.geometry.resolution));
  std::vector<Candidate> slow;
  const DwaResult b = dwa.compute_reference(pose, v0, w0, target, map.view(), {}, std::nullopt, &slow);
  for (const int lanes : {2, 1, 0}) {  // the best lanes, AVX2's, none
    detail::set_trace_arcs(lanes);
    std::vector<Candidate> fast;
    const DwaResult a = dwa.compute(pose, v0, w0, target, field, {}, std::nullopt, &fast);
    detail::set_trace_arcs(2);
    ASSERT_EQ(fast.size(), slow.size()) << what;
    for (size_t i = 0; i < fast.size(); ++i) {
      const Candidate &f = fast[i], &s = slow[i];
      EXPECT_EQ(f.admissible, s.admissible) << what << " lanes " << lanes << " v " << f.v << " w " << f.w;
      EXPECT_EQ(f.collides, s.collides) << what << " lanes " << lanes << " v " << f.v << " w " << f.w;
      EXPECT_EQ(f.collision_distance, s.collision_distance) << what << " lanes " << lanes << " v " << f.v << " w " << f.w;
      EXPECT_EQ(f.dist, s.dist) << what << " lanes " << lanes;
      EXPECT_EQ(f.heading, s.heading) << what << " lanes " << lanes;
      EXPECT_EQ(f.score, s.score) << what << " lanes " << lanes;
      EXPECT_EQ(f.end.x, s.end.x) << what << " lanes " << lanes;
      EXPECT_EQ(f.end.y, s.end.y) << what << " lanes " << lanes;
    }
    EXPECT_EQ(a.found, b.found) << what;
    EXPECT_EQ(a.v, b.v) << what;
    EXPECT_EQ(a.w, b.w) << what;
    EXPECT_EQ(a.admissible, b.admissible) << what;
  }
}

TEST(Dwa, TheFastSearchEqualsTheStraightforwardOneOnRandomScenes) {
  // Small maps, so that many arcs leave the grid (and some come back), poses anywhere on and
  // off it, round and polygonal footprints (1, 3 and 4 discs), reversing, windows that hold
  // w = 0 or not.
  const std::vector<core::Footprint> footprints{
      core::Footprint::circle(0.18), kPaperFootprint,
      core::Footprint::polygon({{0.45, 0.15}, {-0.35, 0.15}, {-0.35, -0.15}, {0.45, -0.15}})};
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 24; ++trial) {
    DwaConfig c = paper_config();
    c.v_samples = 5 + trial % 4;
    c.w_samples = 7 + trial % 5;
    c.dist_cap = 1.0;  // a small field cap keeps the brute force quick
    c.acc_v = 3.0;
    c.acc_w = 6.0;
    if (trial % 3 == 0) c.min_v = -0.3;
    const Dwa dwa(c, footprints[trial % footprints.size()]);
    TestMap map(50 + trial, 40 + 2 * trial, 0.05, -1.0 + 0.01 * trial, -1.0);
    std::bernoulli_distribution obstacle(0.002 + 0.002 * (trial % 6));
    for (auto& cost : map.costs) cost = obstacle(rng) ? core::kLethalObstacle : 0;
    const double size_x = map.geometry.size_x * 0.05, size_y = map.geometry.size_y * 0.05;
    const Pose2 pose{map.geometry.origin.x() - 0.3 + (size_x + 0.6) * unit(rng),
                     map.geometry.origin.y() - 0.3 + (size_y + 0.6) * unit(rng),
                     -3.0 + 6.0 * unit(rng)};
    const double v0 = c.min_v + (c.max_v - c.min_v) * unit(rng), w0 = -1.0 + 2.0 * unit(rng);
    expect_same_as_reference(dwa, map, pose, v0, w0, {pose.x + 2.0, pose.y + 1.0},
                             "trial " + std::to_string(trial));
  }
}

TEST(Dwa, AnArcThatLeavesTheGridAndComesBackIsCheckedWhereItComesBack) {
  // Off the grid the field reads max_distance, free, but that says nothing of the cells the
  // arc comes back to: a tight circle out over the east edge of the map and back into a post.
  DwaConfig c = paper_config();
  c.v_samples = 1;
  c.w_samples = 1;
  c.dist_cap = 1.5;
  const Dwa dwa(c, core::Footprint::circle(0.08));
  TestMap map(40, 40, 0.05, 0.0, 0.0);
  map.box(1.65, 1.55, 1.75, 1.65);  // where the circle of radius 0.3 round (1.9, 1.3) comes back
  const Pose2 pose{1.9, 1.0, 0.0};
  expect_same_as_reference(dwa, map, pose, 0.3, 1.0, {0.0, 2.0}, "out and back");
  std::vector<Candidate> all;
  const DistanceField field(map.view(), dwa.field_max_distance(0.05));
  dwa.compute(pose, 0.3, 1.0, {0.0, 2.0}, field, {}, std::nullopt, &all);
  ASSERT_EQ(all.size(), 1u);
  EXPECT_TRUE(all[0].collides) << "the post where the arc comes back onto the grid";
}

TEST(Dwa, PosesOnCellBordersReadTheCellsTheCostmapDoes) {
  // Points on cell borders, where (x - origin) * (1 / resolution) and (x - origin) /
  // resolution may truncate to different cells (0.15 / 0.05 is 2.9999999999999996): the fast
  // search reads the cell the costmap's world_to_map gives, as the brute force does.
  DwaConfig c = paper_config();
  c.v_samples = 4;
  c.w_samples = 5;
  c.dist_cap = 1.0;
  const Dwa dwa(c, kPaperFootprint);
  std::mt19937 rng(4);
  for (int trial = 0; trial < 6; ++trial) {
    TestMap map(60, 60, 0.05, 0.0, 0.0);
    std::bernoulli_distribution obstacle(0.03);
    for (auto& cost : map.costs) cost = obstacle(rng) ? core::kLethalObstacle : 0;
    const Pose2 pose{0.15 * (trial + 5), 0.15 * (trial + 4), trial % 2 ? 0.0 : 1.5707963267948966};
    expect_same_as_reference(dwa, map, pose, 0.3, 0.0, {2.5, 2.5}, "border " + std::to_string(trial));
  }
}

TEST(Dwa, TheLanesReadTheCellOfAPointOnACellBorderAsTheCostmapDoes) {
  // A disc centre exactly on a cell border, x = 0.15 with the origin at 0: world_to_map
  // divides, 0.15 / 0.05 = 2.9999999999999996, cell 2, which is within the disc's radius of
  // the obstacle in cell 1 (0.05 m); a product with 1 / 0.05 would give cell 3 (0.1 m): clear.
  TestMap map(10, 10, 0.05, 0.0, 0.0);
  map.costs[map.geometry.index(1, 2)] = core::kLethalObstacle;
  const DistanceField field(map.view(), 1.0);
  if (!detail::trace_arcs_available(field)) GTEST_SKIP() << "no SIMD lanes on this CPU";
  int ix, iy;
  ASSERT_TRUE(map.geometry.world_to_map(0.15, 0.125, ix, iy));
  ASSERT_EQ(ix, 2);
  ASSERT_EQ(static_cast<int>(0.15 * (1.0 / 0.05)), 3);
  // A turn table that does not turn, so every step is the pose itself.
  const std::vector<double> rot_c(4, 1.0), rot_s(4, 0.0);
  const double v = 0.1, w = 1.0, x = 0.0, y = 0.0, r = 0.07, norm = 0.0;
  const int horizon = 3;
  detail::ArcBatch b;
  b.n_v = b.n_w = 1;
  b.v = &v;
  b.w = &w;
  b.horizon = &horizon;
  b.rot_c = rot_c.data();
  b.rot_s = rot_s.data();
  b.stride = 4;
  b.x = 0.15;
  b.y = 0.125;
  b.sim_dt = 0.05;
  b.n_discs = 1;
  b.disc_x = &x;
  b.disc_y = &y;
  b.disc_r = &r;
  b.disc_norm = &norm;
  b.cell_slack = 0.05 * std::sqrt(2.0);
  for (const int lanes : {2, 1}) {
    detail::set_trace_arcs(lanes);
    detail::ArcTrace t;
    detail::trace_arcs(b, field, &t);
    detail::set_trace_arcs(2);
    EXPECT_TRUE(t.collided) << "lanes " << lanes;
    EXPECT_EQ(t.free_steps, 0) << "lanes " << lanes;
  }
  EXPECT_LE(field.at(0.15, 0.125) - r, 0.0) << "the brute force's cell, as the lanes read it";
}

TEST(Dwa, ALongCycleOfTheLanesEqualsTheReference) {
  // More arcs than lanes, for many w, over a dense field (the benchmark's kind of scene).
  DwaConfig c = paper_config();
  c.v_samples = 30;
  c.w_samples = 31;
  c.dist_cap = 1.2;
  c.acc_v = 3.0;
  c.acc_w = 6.0;
  const Dwa dwa(c, kPaperFootprint);
  TestMap map(80, 80, 0.05, -2.0, -2.0);
  std::mt19937 rng(21);
  std::bernoulli_distribution obstacle(0.01);
  for (auto& cost : map.costs) cost = obstacle(rng) ? core::kLethalObstacle : 0;
  for (int my = 36; my < 44; ++my)
    for (int mx = 36; mx < 44; ++mx) map.costs[map.geometry.index(mx, my)] = 0;
  expect_same_as_reference(dwa, map, {0.0, 0.0, 0.4}, 0.5, 0.0, {1.5, 1.0}, "long cycle");
}

TEST(Dwa, PredictionSeesWhereAMovingObstacleWillBe) {
  DwaConfig c = paper_config();
  c.w_samples = 1;
  c.v_samples = 1;
  TestMap map(100, 100, 0.05, -2.5, -2.5);
  const DistanceField field(map.view(), 2.0);
  // A disc crossing the robot's path from the left, now 1.5 m to the side of it.
  const std::vector<MovingObstacle> crossing{{{1.0, 1.5}, {0.0, -1.0}, 0.2}};
  std::vector<Candidate> plain, predicted;
  Dwa(c, kPaperFootprint).compute({0, 0, 0}, 0.5, 0.0, {3.0, 0.0}, field, crossing, std::nullopt, &plain);
  c.predict_moving_obstacles = true;
  Dwa(c, kPaperFootprint).compute({0, 0, 0}, 0.5, 0.0, {3.0, 0.0}, field, crossing, std::nullopt,
                                  &predicted);
  EXPECT_FALSE(plain[0].collides) << "plain DWA ignores the obstacle's motion";
  EXPECT_TRUE(predicted[0].collides) << "it reaches the path when the robot does";
}

TEST(Dwa, ItGetsOutOfTheWayOfAMoverThatEveryArcMeets) {
  DwaConfig c = paper_config();
  c.predict_moving_obstacles = true;
  TestMap map(100, 100, 0.05, -2.5, -2.5);
  const DistanceField field(map.view(), 4.0);
  // A disc rushing at the robot head-on: whatever it does in this window, they meet within
  // moving_safety_time.
  const std::vector<MovingObstacle> rushing{{{1.2, 0.0}, {-1.5, 0.0}, 0.3}};
  std::vector<Candidate> all;
  const DwaResult r = Dwa(c, kPaperFootprint)
                          .compute({0, 0, 0}, 0.3, 0.0, {3.0, 0.0}, field, rushing, std::nullopt, &all);
  EXPECT_FALSE(r.found);
  ASSERT_TRUE(r.evading) << r.stop_reason;
  for (const auto& k : all) {
    EXPECT_FALSE(k.admissible);
    EXPECT_LE(k.mover_collision_time, r.best.mover_collision_time);
  }
  EXPECT_NE(r.stop_reason.find("evading"), std::string::npos);
  // Without prediction the same window has admissible arcs (the mover is not in the costmap).
  c.predict_moving_obstacles = false;
  EXPECT_TRUE(Dwa(c, kPaperFootprint).compute({0, 0, 0}, 0.3, 0.0, {3.0, 0.0}, field, rushing).found);
}

TEST(Dwa, EveryDiscOfTheFootprintMeetsAMover) {
  // The paper's footprint is covered by several discs along its length; a mover that only the
  // front disc reaches (it crosses just ahead of the nose as the robot stands) is a collision.
  DwaConfig c = paper_config();
  c.predict_moving_obstacles = true;
  c.v_samples = 1;
  c.w_samples = 1;
  const Dwa dwa(c, kPaperFootprint);
  ASSERT_GT(dwa.discs().centres.size(), 1u);
  TestMap map(100, 100, 0.05, -2.5, -2.5);
  const DistanceField field(map.view(), 2.0);
  const double front = dwa.discs().centres.front().x() > dwa.discs().centres.back().x()
                           ? dwa.discs().centres.front().x()
                           : dwa.discs().centres.back().x();
  // Standing still; a small disc passes across x = front, 1 m to the left and closing at 0.5 m/s.
  const std::vector<MovingObstacle> crossing{{{front, 1.0}, {0.0, -0.5}, 0.05}};
  std::vector<Candidate> all;
  dwa.compute({0, 0, 0}, 0.0, 0.0, {3.0, 0.0}, field, crossing, 0.0, &all);
  ASSERT_EQ(all.size(), 1u);
  EXPECT_TRUE(std::isfinite(all[0].mover_collision_time));
  EXPECT_NEAR(all[0].mover_collision_time, 1.5, 0.25);
}

TEST(Dwa, AnArcClearOfEveryMoverIsPreferred) {
  // A mover crosses the robot's line 2 m ahead, reaching it in about 2.5 s: driving on at
  // speed meets it later than moving_safety_time (admissible), but slower arcs keep clear of
  // it for the whole prediction, and are taken instead of the faster, better-heading one.
  DwaConfig c = paper_config();
  c.predict_moving_obstacles = true;
  c.moving_continuations = false;  // the older rule
  c.acc_v = 20.0;  // a window that spans every velocity: slow and turning arcs are offered
  c.acc_w = 40.0;
  TestMap map(200, 200, 0.05, -5.0, -5.0);
  const DistanceField field(map.view(), 4.0);
  const std::vector<MovingObstacle> crossing{{{1.6, 1.2}, {0.0, -0.5}, 0.25}};
  std::vector<Candidate> all;
  const DwaResult r = Dwa(c, kPaperFootprint)
                          .compute({0, 0, 0}, 0.5, 0.0, {4.0, 0.0}, field, crossing, std::nullopt, &all);
  ASSERT_TRUE(r.found);
  EXPECT_FALSE(std::isfinite(r.best.mover_collision_time)) << "the chosen arc meets the mover";
  int deferred = 0;
  for (const auto& k : all) {
    if (k.deferred) {
      ++deferred;
      EXPECT_FALSE(k.admissible);
      EXPECT_TRUE(std::isfinite(k.mover_collision_time));
      EXPECT_GE(k.mover_collision_time, c.moving_safety_time);
    }
  }
  EXPECT_GT(deferred, 0) << "some admissible arcs do meet the mover: the test sees nothing";
  // Without the mover, the robot keeps its speed and line.
  const DwaResult free = Dwa(c, kPaperFootprint).compute({0, 0, 0}, 0.5, 0.0, {4.0, 0.0}, field);
  EXPECT_GT(free.v, r.v);
}

TEST(Dwa, StandingInAMoversWayIsSafeOnlyWhileTheRobotCanStillLeave) {
  // The robot stands; a disc comes at it from the left at 0.4 m/s. Standing (and braking,
  // which is the same) meets it; speeding up gets the robot out of its way in time while the
  // disc is 2 m off, and no longer when it is 0.9 m off: then the robot evades.
  DwaConfig c = paper_config();
  c.predict_moving_obstacles = true;
  c.moving_continuations = true;
  TestMap map(200, 200, 0.05, -5.0, -5.0);
  const DistanceField field(map.view(), 4.0);
  const auto standing = [](const std::vector<Candidate>& all) {
    for (const Candidate& k : all) {
      if (k.v == 0.0 && k.w == 0.0) return k;
    }
    ADD_FAILURE() << "no standing candidate";
    return Candidate{};
  };
  std::vector<Candidate> all;
  const std::vector<MovingObstacle> far{{{0.0, 2.0}, {0.0, -0.4}, 0.25}};
  DwaResult r = Dwa(c, kPaperFootprint)
                    .compute({0, 0, 0}, 0.0, 0.0, {4.0, 0.0}, field, far, std::nullopt, &all);
  ASSERT_TRUE(r.found) << r.stop_reason;
  Candidate k = standing(all);
  EXPECT_TRUE(std::isfinite(k.mover_collision_time)) << "standing, it meets the disc";
  EXPECT_TRUE(k.admissible);
  EXPECT_EQ(k.continuation, Candidate::Continuation::kSpeedUp);
  for (const Candidate& a : all) {
    if (a.admissible) {
      EXPECT_FALSE(std::isfinite(a.escape_time)) << a.v << ", " << a.w;
    }
  }
  const std::vector<MovingObstacle> near{{{0.0, 0.9}, {0.0, -0.4}, 0.25}};
  r = Dwa(c, kPaperFootprint).compute({0, 0, 0}, 0.0, 0.0, {4.0, 0.0}, field, near, std::nullopt, &all);
  EXPECT_FALSE(r.found);
  EXPECT_TRUE(r.evading) << r.stop_reason;
  k = standing(all);
  EXPECT_FALSE(k.admissible);
  EXPECT_TRUE(std::isfinite(k.escape_time));
  // The evasion is the way out that meets the disc latest.
  for (const Candidate& a : all) EXPECT_LE(a.escape_time, r.best.escape_time);
}

// The robot driven by the DWA in closed loop, with perfect knowledge of movers that keep
// their velocity (and unicycle kinematics at the commanded velocity), on an empty map: the
// closest distance between the footprint's discs and a mover over `seconds`, and where the
// robot got to.
struct ClosedLoop {
  double closest{std::numeric_limits<double>::infinity()};
  Pose2 end;
};
ClosedLoop drive_among_movers(const DwaConfig& c, std::vector<MovingObstacle> movers,
                              Eigen::Vector2d target, double seconds,
                              Pose2 pose = {0.0, 0.0, 0.0}, double v = 0.0) {
  TestMap map(400, 200, 0.05, -5.0, -5.0);
  const DistanceField field(map.view(), 4.0);
  const Dwa dwa(c, kPaperFootprint);
  ClosedLoop out;
  double w = 0.0;
  const double dt = c.control_period;
  for (double t = 0.0; t < seconds; t += dt) {
    const DwaResult r = dwa.compute(pose, v, w, target, field, movers);
    v = r.v;
    w = r.w;
    pose.x += v * std::cos(pose.yaw) * dt;
    pose.y += v * std::sin(pose.yaw) * dt;
    pose.yaw += w * dt;
    for (MovingObstacle& m : movers) {
      m.position += m.velocity * dt;
      for (size_t i = 0; i < dwa.discs().centres.size(); ++i) {
        const Eigen::Vector2d& o = dwa.discs().centres[i];
        const Eigen::Vector2d p(pose.x + std::cos(pose.yaw) * o.x() - std::sin(pose.yaw) * o.y(),
                                pose.y + std::sin(pose.yaw) * o.x() + std::cos(pose.yaw) * o.y());
        out.closest = std::min(out.closest, (p - m.position).norm() - dwa.discs().radii[i] - m.radius);
      }
    }
  }
  out.end = pose;
  return out;
}

TEST(Dwa, ItWaitsBeforeACrossingLaneAndNotInIt) {
  // From a standstill towards (6, 0), while a box-sized disc crosses the robot's line 2.4 m
  // ahead, from the left at 0.4 m/s: the robot, accelerating at 0.3 m/s^2, reaches the lane
  // just as the disc does. It must not be there then, and must cross once the disc has gone.
  DwaConfig c = paper_config();
  c.predict_moving_obstacles = true;
  c.moving_continuations = true;
  // (The check is exact, so the robot passes as close as the margin lets it: the kinematics
  // here are stepped, the check's curves are not; a margin of 5 cm covers that.)
  c.moving_margin = 0.05;
  const std::vector<MovingObstacle> crossing{{{2.4, 2.2}, {0.0, -0.4}, 0.25}};
  const ClosedLoop with = drive_among_movers(c, crossing, {6.0, 0.0}, 16.0);
  EXPECT_GT(with.closest, 0.0) << "the robot touched the mover";
  EXPECT_GT(with.end.x, 4.0) << "the robot did not cross the lane after the mover had passed";
}

TEST(Dwa, ItGetsOutOfAMoversWayFromAStandstill) {
  // The robot stands in a disc's way (coming from the left at 0.35 m/s, 2.2 m off): it must
  // drive out of the lane before the disc arrives, although its target lies in the lane.
  DwaConfig c = paper_config();
  c.predict_moving_obstacles = true;
  c.moving_continuations = true;
  // Its target is just ahead, inside the lane, so that nothing but the mover makes it go.
  c.moving_margin = 0.05;
  const std::vector<MovingObstacle> coming{{{0.0, 2.2}, {0.0, -0.35}, 0.25}};
  const ClosedLoop with = drive_among_movers(c, coming, {0.6, 0.0}, 12.0);
  EXPECT_GT(with.closest, 0.0) << "the robot touched the mover";
}

TEST(Dwa, WithGrowthTheEvasionKeepsClearOfWhereTheMoversWillBe) {
  // moving_solid/moving_03 at 16.5 s, seed 0, where params/moving_obstacles.yaml collided: the
  // robot, backing at 0.18 m/s, stands in a disc's lane; the disc has turned back at the
  // lane's end and comes up it at 0.39 m/s, 1.7 m off, while a box crosses 1 m ahead. With
  // the discs growing 0.15 m/s every arc meets one within 5 s, and the arc that meets the
  // grown discs latest backs away slowly: the disc catches the robot before it is out of the
  // lane. The evasion must first keep clear of where the movers are predicted to be (edging
  // forward behind the box, out of the lane), and the robot must not touch either.
  DwaConfig c = paper_config();
  c.predict_moving_obstacles = true;
  c.moving_continuations = true;
  c.prediction_time = 5.0;
  c.moving_growth = 0.15;
  c.min_v = -0.2;
  c.moving_margin = 0.05;
  const std::vector<MovingObstacle> movers{{{-0.05, -1.70}, {0.0, 0.39}, 0.30},
                                           {{1.05, -0.06}, {0.08, -0.41}, 0.29}};
  const Pose2 start{0.0, 0.0, 0.01};
  TestMap map(200, 200, 0.05, -5.0, -5.0);
  const DistanceField field(map.view(), 4.0);
  std::vector<Candidate> all;
  const DwaResult r =
      Dwa(c, kPaperFootprint).compute(start, -0.18, 0.0, {2.7, 0.17}, field, movers, std::nullopt, &all);
  ASSERT_TRUE(r.evading) << "every arc meets a grown disc";
  // Which arcs keep clear of the movers' predicted discs (no growth), held, braked or sped up:
  DwaConfig mean = c;
  mean.moving_growth = 0.0;
  std::vector<Candidate> all_mean;
  const DwaResult rm = Dwa(mean, kPaperFootprint)
                           .compute(start, -0.18, 0.0, {2.7, 0.17}, field, movers, std::nullopt, &all_mean);
  ASSERT_TRUE(rm.found) << "some arc keeps clear of the predicted discs";
  bool chosen_clear = false;
  for (const Candidate& k : all_mean) {
    if (k.v == r.v && k.w == r.w) chosen_clear = k.admissible;
  }
  EXPECT_TRUE(chosen_clear) << "the evasion (" << r.v << ", " << r.w
                            << ") meets a predicted disc";
  const ClosedLoop loop = drive_among_movers(c, movers, {2.7, 0.17}, 8.0, start, -0.18);
  EXPECT_GT(loop.closest, 0.0) << "the robot touched a mover";
}

TEST(WithoutMovingObstacles, FreesTheCellsAMoverExplainsAndNoOthers) {
  TestMap map(100, 100, 0.05, -2.5, -2.5);
  map.box(0.9, -0.1, 1.1, 0.1);    // the mover's cells now
  map.box(0.5, -0.1, 0.7, 0.1);    // the trail of where it was 0.5 s ago (moving +x at 0.8 m/s)
  map.box(-1.1, -0.1, -0.9, 0.1);  // a static post
  const size_t lethal_before =
      std::count(map.costs.begin(), map.costs.end(), core::kLethalObstacle);
  map.costs[map.geometry.index(99, 99)] = core::kNoInformation;
  const std::vector<MovingObstacle> moving{{{1.0, 0.0}, {0.8, 0.0}, 0.15}};
  std::vector<uint8_t> buffer;
  const core::CostmapView v = without_moving_obstacles(map.view(), moving, 0.5, 0.05, buffer);
  ASSERT_EQ(v.geometry(), map.geometry);
  EXPECT_EQ(v.cost_at(1.0, 0.0), core::kFreeSpace);
  EXPECT_EQ(v.cost_at(0.6, 0.0), core::kFreeSpace) << "the trail";
  EXPECT_EQ(v.cost_at(-1.0, 0.0), core::kLethalObstacle) << "the static post";
  EXPECT_EQ(v.cost(99, 99), core::kNoInformation);
  EXPECT_EQ(map.view().cost_at(1.0, 0.0), core::kLethalObstacle) << "the input is not touched";
  size_t lethal_after = 0;
  for (int my = 0; my < v.size_y(); ++my)
    for (int mx = 0; mx < v.size_x(); ++mx) lethal_after += v.cost(mx, my) == core::kLethalObstacle;
  EXPECT_LT(lethal_after, lethal_before);
  EXPECT_GT(lethal_after, 0u);
  // No movers: the same view back, no copy.
  EXPECT_EQ(without_moving_obstacles(map.view(), {}, 0.5, 0.05, buffer).data(), map.costs.data());
  // A mover far off the grid frees nothing.
  const std::vector<MovingObstacle> far{{{50.0, 50.0}, {1.0, 0.0}, 0.2}};
  const core::CostmapView f = without_moving_obstacles(map.view(), far, 0.5, 0.05, buffer);
  EXPECT_EQ(f.cost_at(1.0, 0.0), core::kLethalObstacle);
}

TEST(WithoutMovingObstacles, KeepsTheCellsTheStaticMapHoldsBesideAMover) {
  // A disc passes right beside a post: the post's near edge is within the mask's margin of
  // it. Without a map the edge opens; with the static map's test it stays.
  TestMap map(100, 100, 0.05, -2.5, -2.5);
  map.box(0.9, -0.1, 1.1, 0.1);    // the mover's cells now
  map.box(1.3, -0.1, 1.5, 0.1);    // a post, its near edge 0.05 m from the mover's disc
  const std::vector<MovingObstacle> moving{{{1.0, 0.0}, {0.0, 0.4}, 0.2}};
  const auto post = [](const Eigen::Vector2d& p) {
    return p.x() >= 1.25 && p.x() <= 1.55 && std::abs(p.y()) <= 0.15;
  };
  std::vector<uint8_t> buffer;
  const core::CostmapView open = without_moving_obstacles(map.view(), moving, 0.5, 0.15, buffer);
  EXPECT_EQ(open.cost_at(1.32, 0.0), core::kFreeSpace) << "the test sees no overlap";
  const core::CostmapView kept =
      without_moving_obstacles(map.view(), moving, 0.5, 0.15, buffer, post);
  EXPECT_EQ(kept.cost_at(1.32, 0.0), core::kLethalObstacle);
  EXPECT_EQ(kept.cost_at(1.0, 0.0), core::kFreeSpace) << "the mover's own cells still open";
}

TEST(TurnBackAtObstacles, AMoverHeadingForAWallTurnsBackThereAndNoOtherDoes) {
  TestMap map(100, 100, 0.05, -2.5, -2.5);
  map.box(1.5, -2.5, 1.7, 2.5);  // a wall across x = 1.5
  const DistanceField field(map.view(), 4.0);
  std::vector<MovingObstacle> moving{
      {{0.0, 0.0}, {0.5, 0.0}, 0.2},    // at the wall: its disc touches the wall's cells
      {{1.2, -1.0}, {0.0, 0.5}, 0.2},   // along the wall, 0.3 m off it
      {{0.0, 0.5}, {-0.3, 0.0}, 0.2},   // away from it
      {{0.0, -0.5}, {0.0, 1.0}, 0.2},   // off the grid (nothing known there) after 3 s
      {{0.5, 0.5}, {0.0, 0.0}, 0.2},    // standing
  };
  turn_back_at_obstacles(moving, field, 5.0, 0.05);
  // The disc's edge meets the cells (centres from x = 1.525) after (1.525 - 0.2) / 0.5 s.
  EXPECT_NEAR(moving[0].turn_back, 2.65, 0.06);
  for (size_t i = 1; i < moving.size(); ++i) EXPECT_TRUE(std::isinf(moving[i].turn_back)) << i;
  // Then back the way it came, at its speed.
  const double tb = moving[0].turn_back;
  EXPECT_LT((moving[0].at(tb + 1.0) - moving[0].at(tb - 1.0)).norm(), 1e-9);
  EXPECT_LT(moving[0].at(tb).x(), 1.525 - 0.2 + 1e-9);
  EXPECT_NEAR(moving[0].at(tb + 2.0).x(), moving[0].at(tb).x() - 1.0, 1e-9);
  // With a clearance it turns back that much short of the wall: 0.3 m at 0.5 m/s, 0.6 s
  // sooner; the mover beside the wall (0.3 m off it, within the clearance) still slides on.
  std::vector<MovingObstacle> short_of = moving;
  turn_back_at_obstacles(short_of, field, 5.0, 0.05, 0.3);
  EXPECT_NEAR(short_of[0].turn_back, tb - 0.6, 0.06);
  for (size_t i = 1; i < short_of.size(); ++i) EXPECT_TRUE(std::isinf(short_of[i].turn_back)) << i;
  // Told what the static map holds, only its obstacles turn a mover back: a wall the map
  // does not hold (say another mover's cells) does not, one the map holds does.
  std::vector<MovingObstacle> unmapped = moving, mapped = moving;
  turn_back_at_obstacles(unmapped, field, 5.0, 0.05, 0.3, [](const Eigen::Vector2d&) { return false; });
  EXPECT_TRUE(std::isinf(unmapped[0].turn_back));
  turn_back_at_obstacles(mapped, field, 5.0, 0.05, 0.3,
                         [](const Eigen::Vector2d& p) { return p.x() >= 1.5 && p.x() <= 1.7; });
  EXPECT_NEAR(mapped[0].turn_back, short_of[0].turn_back, 1e-9);
  EXPECT_THROW(turn_back_at_obstacles(moving, field, 5.0, 0.05, -0.1), std::invalid_argument);
  EXPECT_THROW(turn_back_at_obstacles(moving, field, 5.0, 0.05, std::nan("")), std::invalid_argument);
  EXPECT_THROW(turn_back_at_obstacles(moving, field, 5.0, 0.0), std::invalid_argument);
  EXPECT_THROW(turn_back_at_obstacles(moving, field, std::nan(""), 0.05), std::invalid_argument);
}

TEST(Dwa, DiscPaddingKeepsTheRobotThatMuchFurtherFromObstacles) {
  // A wall 1.5 m ahead: with 0.1 m of padding the straight arc meets it 0.1 m sooner (to
  // within the field's 5 cm cells and a step's travel), and a turn on the spot beside a post
  // that the footprint's cover clears by less than the padding is out.
  TestMap map(100, 100, 0.05, -2.5, -2.5);
  map.box(1.5, -2.5, 2.5, 2.5);
  const DistanceField field(map.view(), 4.0);
  TestMap posts(100, 100, 0.05, -2.5, -2.5);
  posts.box(-0.05, 0.26, 0.05, 0.40);  // beside the robot's left flank, 6 cm off the cover
  const DistanceField beside(posts.view(), 4.0);
  DwaConfig c = paper_config();
  const auto straight = [&](double padding) {
    c.disc_padding = padding;
    std::vector<Candidate> all;
    Dwa(c, kPaperFootprint).compute({0, 0, 0}, 0.3, 0.0, {3.0, 0.0}, field, {}, std::nullopt, &all);
    const Candidate* best = nullptr;
    for (const Candidate& k : all) {
      if (std::abs(k.w) < 1e-9 && (!best || k.v > best->v)) best = &k;
    }
    EXPECT_NE(best, nullptr);
    return best ? *best : Candidate{};
  };
  const Candidate bare = straight(0.0), padded = straight(0.1);
  ASSERT_TRUE(std::isfinite(bare.collision_distance));
  EXPECT_NEAR(bare.collision_distance - padded.collision_distance, 0.1, 0.05 + 0.3 * c.sim_dt);
  const auto turn_collides = [&](double padding) {
    c.disc_padding = padding;
    std::vector<Candidate> all;
    Dwa(c, kPaperFootprint).compute({0, 0, 0}, 0.0, 0.0, {3.0, 0.0}, beside, {}, std::nullopt, &all);
    bool collides = false;
    for (const Candidate& k : all) {
      if (k.v == 0.0 && k.w > 0.0) collides = collides || k.collides;
    }
    return collides;
  };
  EXPECT_FALSE(turn_collides(0.0));
  EXPECT_TRUE(turn_collides(0.1));
}

TEST(DwaConfig, RejectsBadValuesByName) {
  auto expect_bad = [](DwaConfig c, const char* field) {
    try {
      c.validate();
      ADD_FAILURE() << "accepted bad " << field;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  DwaConfig c;
  c.max_v = 0.0;
  expect_bad(c, "max_v");
  c = DwaConfig{};
  c.v_samples = 0;
  expect_bad(c, "v_samples");
  c = DwaConfig{};
  c.sim_time = 0.01;
  expect_bad(c, "sim_time");
  c = DwaConfig{};
  c.alpha = c.beta = c.gamma = 0.0;
  expect_bad(c, "alpha");
  c = DwaConfig{};
  c.dec_v = std::nan("");
  expect_bad(c, "dec_v");
  c = DwaConfig{};
  c.disc_padding = -0.01;
  expect_bad(c, "disc_padding");
  c.disc_padding = std::numeric_limits<double>::infinity();
  expect_bad(c, "disc_padding");
}

}  // namespace
}  // namespace veer::dwa
