// The pose graph on a synthetic loop: local SLAM's drift is taken out by loop closures to
// within a centimetre, and a planted wrong closure does not move the closed graph (the
// robust loss), where without a robust loss it drags the graph by metres.
#include <gtest/gtest.h>

#include <cmath>

#include "veer_slam/pose_graph.hpp"

namespace veer::slam {
namespace {

constexpr int kLoop = 80;             // nodes round the circle
constexpr int kNodes = kLoop + 10;    // the last 10 revisit the first 10
constexpr int kPerSubmap = 10;

Pose2D truth(int i) {
  const double phi = 2.0 * M_PI * i / kLoop, r = 6.0;
  return {r * std::sin(phi), r * (1.0 - std::cos(phi)), phi};
}

// Local SLAM's poses: exact but for steps 30 to 50, each 1 % long and turned 0.003 rad too
// far (0.06 rad, and over half a metre of drift by the loop's end).
std::vector<Pose2D> drifted() {
  std::vector<Pose2D> out{truth(0)};
  for (int i = 1; i < kNodes; ++i) {
    const Pose2D step = truth(i - 1).between(truth(i));
    const bool drifting = i > 30 && i <= 50;
    out.push_back(out.back() * (drifting ? Pose2D{step.x * 1.01, step.y, step.theta + 0.003} : step));
  }
  return out;
}

struct Loop {
  PoseGraph graph;
  std::vector<Pose2D> local = drifted();

  explicit Loop(const PoseGraphConfig& config) : graph(config) {
    const int submaps = (kNodes + kPerSubmap - 1) / kPerSubmap;
    for (int j = 0; j < submaps; ++j) graph.add_submap(local[j * kPerSubmap]);
    for (int i = 0; i < kNodes; ++i) {
      graph.add_node(local[i]);
      if (i > 0) add(PoseConstraint::Kind::kOdometry, i - 1, i, local[i - 1].between(local[i]));
      // Node i went into the submap it starts or fills and the one before (half overlap).
      for (int j = i / kPerSubmap - 1; j <= i / kPerSubmap; ++j) {
        if (j >= 0) add(PoseConstraint::Kind::kIntraSubmap, j, i, local[j * kPerSubmap].between(local[i]));
      }
    }
    // The revisit: the last 10 nodes matched in submap 0 where they truly are.
    for (int i = kLoop; i < kNodes; ++i) {
      add(PoseConstraint::Kind::kLoopClosure, 0, i, truth(0).between(truth(i)));
    }
  }

  void add(PoseConstraint::Kind kind, int from, int to, const Pose2D& relative) {
    PoseConstraint c;
    c.kind = kind;
    c.from = from;
    c.to = to;
    c.relative = relative;
    c.translation_weight = 20.0;
    c.rotation_weight = 50.0;
    graph.add_constraint(c);
  }

  double worst_error() const {
    double worst = 0.0;
    for (int i = 0; i < kNodes; ++i) worst = std::max(worst, graph.node_pose(i).between(truth(i)).norm());
    return worst;
  }
};

TEST(PoseGraph, ClosesALoopWithKnownDriftToWithinACentimetre) {
  for (RobustLoss loss : {RobustLoss::kNone, RobustLoss::kHuber, RobustLoss::kHuberThenCauchy}) {
    PoseGraphConfig c;
    c.loop_closure_loss = loss;
    Loop loop(c);
    // Before: the loop's end is half a metre from where it truly is.
    EXPECT_GT(loop.graph.node_pose(kNodes - 1).between(truth(kNodes - 1)).norm(), 0.4);
    const PoseGraphSummary s = loop.graph.optimize();
    EXPECT_GT(s.iterations, 0);
    // The first submap is the fixed frame.
    EXPECT_EQ(loop.graph.submap_pose(0).x, truth(0).x);
    // Every revisiting node is where it truly is in submap 0's frame, within a centimetre.
    for (int i = kLoop; i < kNodes; ++i) {
      const Pose2D e = truth(0).between(truth(i)).between(loop.graph.submap_pose(0).between(loop.graph.node_pose(i)));
      EXPECT_LT(e.norm(), 0.01) << to_string(loss) << " node " << i;
      EXPECT_LT(std::abs(e.theta), 0.005) << to_string(loss) << " node " << i;
    }
    // And the drift spread over the loop leaves no node far off.
    EXPECT_LT(loop.worst_error(), 0.3) << to_string(loss);
  }
}

TEST(PoseGraph, APlantedWrongClosureDoesNotMoveTheGraph) {
  PoseGraphConfig c;
  Loop closed(c);
  closed.graph.optimize();
  for (RobustLoss loss : {RobustLoss::kHuberThenCauchy, RobustLoss::kNone}) {
    c.loop_closure_loss = loss;
    Loop loop(c);
    // Node 45, across the circle, "matched" in submap 0 as if it were node 5: 12 m off.
    loop.add(PoseConstraint::Kind::kLoopClosure, 0, 45, truth(0).between(truth(5)));
    loop.graph.optimize();
    double moved = 0.0;
    for (int i = 0; i < kNodes; ++i) {
      moved = std::max(moved, loop.graph.node_pose(i).between(closed.graph.node_pose(i)).norm());
    }
    if (loss == RobustLoss::kNone) {
      EXPECT_GT(moved, 1.0);  // without a robust loss the wrong closure drags the graph
    } else {
      EXPECT_LT(moved, 0.01) << to_string(loss);
    }
  }
}

TEST(PoseGraph, DeactivatedClosuresAreLeftOut) {
  PoseGraphConfig c;
  c.loop_closure_loss = RobustLoss::kNone;
  Loop loop(c);
  loop.add(PoseConstraint::Kind::kLoopClosure, 0, 45, truth(0).between(truth(5)));
  loop.graph.optimize();
  // The wrong closure is the one left far off; dropping it and solving again closes the loop.
  EXPECT_GE(loop.graph.deactivate_loop_closures(0.5, 0.2), 1u);
  EXPECT_FALSE(loop.graph.constraints().back().active);
  loop.graph.optimize();
  for (int i = kLoop; i < kNodes; ++i) {
    EXPECT_LT(loop.graph.node_pose(i).between(truth(i)).norm(), 0.02);
  }
}

TEST(PoseGraph, RejectsUnknownIndicesAndLosses) {
  PoseGraph g;
  g.add_submap({});
  g.add_node({});
  PoseConstraint c;
  c.from = 1;
  EXPECT_THROW(g.add_constraint(c), std::out_of_range);
  EXPECT_THROW(parse_robust_loss("tukey"), std::invalid_argument);
  EXPECT_EQ(parse_robust_loss("huber_cauchy"), RobustLoss::kHuberThenCauchy);
}

}  // namespace
}  // namespace veer::slam
