#include "veer_dwa/tracker.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace veer::dwa {
namespace {

// The points a 0.25 m disc at `c` shows a laser at the origin: its near half, every ~0.02 m.
std::vector<Eigen::Vector2d> disc_points(const Eigen::Vector2d& c, double r, std::mt19937& rng,
                                         double noise = 0.01) {
  std::normal_distribution<double> n(0.0, noise);
  std::vector<Eigen::Vector2d> pts;
  const double facing = std::atan2(-c.y(), -c.x());
  for (double a = facing - M_PI / 2; a <= facing + M_PI / 2; a += 0.08) {
    pts.push_back(c + r * Eigen::Vector2d(std::cos(a), std::sin(a)) + Eigen::Vector2d(n(rng), n(rng)));
  }
  return pts;
}

TEST(Clusters, SplitAtGapsAndDropLargeOnes) {
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < 5; ++i) pts.emplace_back(1.0 + 0.02 * i, 0.0);   // a small one
  for (int i = 0; i < 5; ++i) pts.emplace_back(2.0 + 0.02 * i, 0.0);   // another, 0.9 m on
  for (int i = 0; i < 100; ++i) pts.emplace_back(4.0, -1.0 + 0.02 * i);  // a wall, 2 m long
  pts.emplace_back(6.0, 0.0);                                           // a lone point
  const auto c = cluster_points(pts, 0.15, 3, 0.6);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_NEAR(c[0].centroid.x(), 1.04, 1e-12);
  EXPECT_NEAR(c[1].centroid.x(), 2.04, 1e-12);
  EXPECT_EQ(c[0].points, 5);
}

TEST(Tracker, FindsTheVelocityOfAMovingClusterWithinASecond) {
  Tracker tracker(TrackerConfig{});
  std::mt19937 rng(4);
  const Eigen::Vector2d v(-0.3, 0.2);
  for (int k = 0; k <= 25; ++k) {  // 1 s of scans at 25 Hz
    const double t = k * 0.04;
    tracker.update(t, disc_points(Eigen::Vector2d(3.0, -1.0) + v * t, 0.25, rng));
  }
  const auto moving = tracker.moving(1.0);
  ASSERT_EQ(moving.size(), 1u);
  EXPECT_LT((moving[0].velocity - v).norm(), 0.1) << moving[0].velocity.transpose();
  EXPECT_NEAR(moving[0].radius, 0.25, 0.1);
}

TEST(Tracker, AStandingClusterIsNotMovingAndTheStaticMapHidesItsCells) {
  Tracker tracker(TrackerConfig{});
  std::mt19937 rng(5);
  for (int k = 0; k <= 25; ++k) tracker.update(k * 0.04, disc_points({2.0, 1.0}, 0.2, rng));
  EXPECT_EQ(tracker.tracks().size(), 1u);
  EXPECT_TRUE(tracker.moving(1.0).empty());
  Tracker mapped(TrackerConfig{});
  const auto on_map = [](const Eigen::Vector2d& p) { return (p - Eigen::Vector2d(2.0, 1.0)).norm() < 0.4; };
  for (int k = 0; k <= 25; ++k) mapped.update(k * 0.04, disc_points({2.0, 1.0}, 0.2, rng), on_map);
  EXPECT_TRUE(mapped.tracks().empty());
}

TEST(Tracker, TwoCrossingMoversKeepTheirTracksAndLostOnesExpire) {
  Tracker tracker(TrackerConfig{});
  std::mt19937 rng(6);
  for (int k = 0; k <= 50; ++k) {
    const double t = k * 0.04;
    auto a = disc_points(Eigen::Vector2d(2.0, -1.5) + Eigen::Vector2d(0.0, 0.4) * t, 0.2, rng);
    const auto b = disc_points(Eigen::Vector2d(4.0, 1.5) + Eigen::Vector2d(0.0, -0.3) * t, 0.2, rng);
    a.insert(a.end(), b.begin(), b.end());
    tracker.update(t, a);
  }
  auto moving = tracker.moving(2.0);
  ASSERT_EQ(moving.size(), 2u);
  std::sort(moving.begin(), moving.end(),
            [](const Track& x, const Track& y) { return x.position.x() < y.position.x(); });
  EXPECT_NEAR(moving[0].velocity.y(), 0.4, 0.1);
  EXPECT_NEAR(moving[1].velocity.y(), -0.3, 0.1);
  // Both vanish from view: after the lifetime nothing is left.
  tracker.update(2.5, {});
  tracker.update(3.1, {});
  EXPECT_TRUE(tracker.tracks().empty());
}

TEST(Tracker, PlacesADiscsCentreBehindTheSideTheLaserSees) {
  // A 0.3 m disc 2.5 m from the laser: the centroid of its visible half lies about 2r/pi
  // (0.19 m) in front of its centre; moved back, the centre is within a few cm.
  std::mt19937 rng(7);
  const Eigen::Vector2d centre(2.0, 1.5);
  const auto pts = disc_points(centre, 0.3, rng, 0.005);
  const auto clusters = cluster_points(pts, 0.15, 3, 0.6);
  ASSERT_EQ(clusters.size(), 1u);
  EXPECT_GT((clusters[0].centroid - centre).norm(), 0.15) << "the test sees no bias";
  const Cluster c = behind_the_visible_side(clusters[0], pts, {0.0, 0.0});
  EXPECT_LT((c.centroid - centre).norm(), 0.04) << c.centroid.transpose();
  EXPECT_NEAR(c.radius, 0.3, 0.05);
  for (const auto& p : pts) EXPECT_LE((p - c.centroid).norm(), c.radius + 1e-12);
  // And the tracker does the same when told where the laser is.
  Tracker tracker(TrackerConfig{});
  for (int k = 0; k <= 25; ++k) {
    tracker.update(k * 0.04, disc_points(centre, 0.3, rng, 0.005), {}, Eigen::Vector2d(0.0, 0.0));
  }
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_LT((tracker.tracks()[0].position - centre).norm(), 0.04);
}

// A scan from a laser at the origin (0.25 degree beams, all round) of discs (centre, radius):
// each beam's nearest hit, with noise, in scan order; beams that hit nothing are left out.
std::vector<Eigen::Vector2d> scan_of_discs(const std::vector<std::pair<Eigen::Vector2d, double>>& discs,
                                           std::mt19937& rng, double noise = 0.01) {
  std::normal_distribution<double> n(0.0, noise);
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < 1440; ++i) {
    const double a = -M_PI + i * (M_PI / 720.0);
    const Eigen::Vector2d u(std::cos(a), std::sin(a));
    double best = std::numeric_limits<double>::infinity();
    for (const auto& [c, r] : discs) {
      const double b = u.dot(c), disc = b * b - (c.squaredNorm() - r * r);
      if (disc >= 0.0 && b - std::sqrt(disc) > 0.0) best = std::min(best, b - std::sqrt(disc));
    }
    if (std::isfinite(best)) pts.push_back(u * (best + n(rng)));
  }
  return pts;
}

// Two discs in lanes 0.44 m apart along the line of sight pass each other side by side; the
// largest error of each one's tracked velocity while they are within 1 m of each other.
std::pair<double, double> passing_side_by_side(bool split) {
  TrackerConfig config;
  config.split_merged = split;
  Tracker tracker(config);
  std::mt19937 rng(8);
  const Eigen::Vector2d va(0.3, 0.0), vb(-0.3, 0.0);
  double worst_a = 0.0, worst_b = 0.0;
  for (int k = 0; k <= 200; ++k) {  // 8 s at 25 Hz
    const double t = k * 0.04;
    const Eigen::Vector2d a = Eigen::Vector2d(1.8, -0.22) + va * t;
    const Eigen::Vector2d b = Eigen::Vector2d(4.2, 0.22) + vb * t;
    tracker.update(t, scan_of_discs({{a, 0.2}, {b, 0.2}}, rng), {}, Eigen::Vector2d(0.0, 0.0));
    if ((a - b).norm() > 1.0 || t < 1.0) continue;
    // Each disc's error is that of the track nearest it (the whole speed when none is near).
    const auto moving = tracker.moving(t);
    const auto error = [&](const Eigen::Vector2d& at, const Eigen::Vector2d& v) {
      double d = 0.5, e = v.norm();
      for (const Track& tr : moving) {
        if ((tr.position - at).norm() < d) {
          d = (tr.position - at).norm();
          e = (tr.velocity - v).norm();
        }
      }
      return e;
    };
    worst_a = std::max(worst_a, error(a, va));
    worst_b = std::max(worst_b, error(b, vb));
  }
  return {worst_a, worst_b};
}

TEST(Tracker, TwoMoversPassingSideBySideKeepTheirVelocities) {
  // Run together, the two discs are one cluster between their tracks; cut in two, each keeps
  // its own velocity within 0.1 m/s.
  const auto [merged_a, merged_b] = passing_side_by_side(false);
  EXPECT_GT(std::max(merged_a, merged_b), 0.2) << "the clusters did not merge: the test sees nothing";
  const auto [split_a, split_b] = passing_side_by_side(true);
  EXPECT_LT(split_a, 0.1);
  EXPECT_LT(split_b, 0.1);
}

// A disc that stands 2 s and then walks off at 0.5 m/s, or walks and turns back: the velocity
// `after` seconds past the change, tracked with `config`.
Eigen::Vector2d velocity_after_a_change(const TrackerConfig& config, bool turn_back, double after) {
  Tracker tracker(config);
  std::mt19937 rng(9);
  const Eigen::Vector2d start(3.0, -1.0), v(0.0, 0.5);
  Eigen::Vector2d c = start;
  const double change = 2.0, dt = 0.04;
  for (int k = 0; k * dt <= change + after + 1e-9; ++k) {
    const double t = k * dt;
    const Eigen::Vector2d vt = t < change ? (turn_back ? v : Eigen::Vector2d::Zero()) : (turn_back ? -v : v);
    if (k > 0) c += vt * dt;
    tracker.update(t, disc_points(c, 0.25, rng));
  }
  EXPECT_EQ(tracker.tracks().size(), 1u);
  return tracker.tracks().empty() ? Eigen::Vector2d::Zero() : tracker.tracks()[0].velocity;
}

TEST(Tracker, TheManoeuvringModelFollowsAStartAndATurnWithinAFewScans) {
  TrackerConfig steady_only;
  steady_only.maneuver_noise = 0.0;
  const Eigen::Vector2d v(0.0, 0.5);
  // 0.4 s (ten scans) after it starts, the IMM has the new velocity to 0.1 m/s; the steady
  // filter alone has half of it.
  const Eigen::Vector2d imm_start = velocity_after_a_change(TrackerConfig{}, false, 0.4);
  const Eigen::Vector2d kf_start = velocity_after_a_change(steady_only, false, 0.4);
  EXPECT_LT((imm_start - v).norm(), 0.1) << imm_start.transpose();
  EXPECT_GT((kf_start - v).norm(), 0.2) << kf_start.transpose();
  // Turning back is a change of 1 m/s: 0.3 s after it the IMM is within 0.1 m/s, while the
  // steady filter still has the mover coming on.
  const Eigen::Vector2d imm_turn = velocity_after_a_change(TrackerConfig{}, true, 0.3);
  const Eigen::Vector2d kf_turn = velocity_after_a_change(steady_only, true, 0.3);
  EXPECT_LT((imm_turn + v).norm(), 0.1) << imm_turn.transpose();
  EXPECT_GT(kf_turn.dot(v), 0.0) << kf_turn.transpose();
}

TEST(Tracker, TheManoeuvringModelAddsLittleNoiseToASteadyMover) {
  // A standing disc with the laser's noise: the IMM's velocity stays under the moving speed
  // over 4 s of scans, so a standing mover is not taken for a moving one.
  Tracker tracker(TrackerConfig{});
  std::mt19937 rng(10);
  double worst = 0.0;
  for (int k = 0; k <= 100; ++k) {
    tracker.update(k * 0.04, disc_points({2.5, 0.5}, 0.2, rng, 0.012));
    if (k > 25) worst = std::max(worst, tracker.tracks().at(0).velocity.norm());
  }
  EXPECT_LT(worst, TrackerConfig{}.moving_speed);
  EXPECT_TRUE(tracker.moving(4.0).empty());
  const auto& models = tracker.tracks().at(0).models;
  EXPECT_GT(models[0].probability, models[1].probability);
  EXPECT_NEAR(models[0].probability + models[1].probability, 1.0, 1e-12);
}

TEST(TrackerConfig, RejectsBadValues) {
  TrackerConfig c;
  c.gate = 0.0;
  EXPECT_THROW(Tracker{c}, std::invalid_argument);
  c = TrackerConfig{};
  c.confirm_hits = 0;
  EXPECT_THROW(Tracker{c}, std::invalid_argument);
  c = TrackerConfig{};
  c.maneuver_noise = -1.0;
  EXPECT_THROW(Tracker{c}, std::invalid_argument);
  c = TrackerConfig{};
  c.maneuver_rate = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(Tracker{c}, std::invalid_argument);
}

}  // namespace
}  // namespace veer::dwa
