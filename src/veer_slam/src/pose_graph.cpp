#include "veer_slam/pose_graph.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace veer::slam {

RobustLoss parse_robust_loss(const std::string& name) {
  if (name == "none") return RobustLoss::kNone;
  if (name == "huber") return RobustLoss::kHuber;
  if (name == "cauchy") return RobustLoss::kCauchy;
  if (name == "huber_cauchy") return RobustLoss::kHuberThenCauchy;
  throw std::invalid_argument("robust loss '" + name + "': expected none, huber, cauchy or huber_cauchy");
}

const char* to_string(RobustLoss loss) {
  switch (loss) {
    case RobustLoss::kNone: return "none";
    case RobustLoss::kHuber: return "huber";
    case RobustLoss::kCauchy: return "cauchy";
    case RobustLoss::kHuberThenCauchy: return "huber_cauchy";
  }
  return "?";
}

namespace {

// The weighted difference between the pose of `to` in the frame of `from` (both global,
// x y theta) and the measured relative pose.
struct RelativePoseError {
  RelativePoseError(const Pose2D& measured, double translation_weight, double rotation_weight)
      : measured_(measured), wt_(translation_weight), wr_(rotation_weight) {}

  template <typename T>
  bool operator()(const T* const from, const T* const to, T* residual) const {
    const T c = ceres::cos(from[2]), s = ceres::sin(from[2]);
    const T dx = to[0] - from[0], dy = to[1] - from[1];
    const T rx = c * dx + s * dy, ry = -s * dx + c * dy;
    const T dtheta = to[2] - from[2] - T(measured_.theta);
    residual[0] = T(wt_) * (rx - T(measured_.x));
    residual[1] = T(wt_) * (ry - T(measured_.y));
    residual[2] = T(wr_) * ceres::atan2(ceres::sin(dtheta), ceres::cos(dtheta));
    return true;
  }

  static ceres::CostFunction* create(const PoseConstraint& c) {
    return new ceres::AutoDiffCostFunction<RelativePoseError, 3, 3, 3>(
        new RelativePoseError(c.relative, c.translation_weight, c.rotation_weight));
  }

 private:
  Pose2D measured_;
  double wt_, wr_;
};

ceres::LossFunction* make_loss(RobustLoss loss, double scale) {
  switch (loss) {
    case RobustLoss::kNone: return nullptr;
    case RobustLoss::kHuber: return new ceres::HuberLoss(scale);
    case RobustLoss::kCauchy: return new ceres::CauchyLoss(scale);
    case RobustLoss::kHuberThenCauchy: break;  // two solves, see PoseGraph::optimize
  }
  return nullptr;
}

}  // namespace

PoseGraph::PoseGraph(const PoseGraphConfig& config) : config_(config) {
  if (!(config_.loop_closure_loss_scale > 0.0)) {
    throw std::invalid_argument("PoseGraphConfig: loop_closure_loss_scale must be positive");
  }
  if (config_.max_iterations < 1) throw std::invalid_argument("PoseGraphConfig: max_iterations must be positive");
}

int PoseGraph::add_node(const Pose2D& global_pose) {
  nodes_.push_back(global_pose);
  return static_cast<int>(nodes_.size()) - 1;
}

int PoseGraph::add_submap(const Pose2D& global_pose) {
  submaps_.push_back(global_pose);
  return static_cast<int>(submaps_.size()) - 1;
}

void PoseGraph::add_constraint(const PoseConstraint& c) {
  const bool from_node = c.kind == PoseConstraint::Kind::kOdometry;
  const std::size_t from_count = from_node ? nodes_.size() : submaps_.size();
  if (c.from < 0 || static_cast<std::size_t>(c.from) >= from_count || c.to < 0 ||
      static_cast<std::size_t>(c.to) >= nodes_.size()) {
    throw std::out_of_range("PoseGraph::add_constraint: no such node or submap");
  }
  constraints_.push_back(c);
}

Pose2D PoseGraph::error(const PoseConstraint& c) const {
  const Pose2D& from = c.kind == PoseConstraint::Kind::kOdometry ? nodes_.at(c.from) : submaps_.at(c.from);
  return c.relative.between(from.between(nodes_.at(c.to)));
}

std::size_t PoseGraph::deactivate_loop_closures(double max_translation, double max_rotation) {
  std::size_t n = 0;
  for (auto& c : constraints_) {
    if (!c.active || c.kind != PoseConstraint::Kind::kLoopClosure) continue;
    const Pose2D e = error(c);
    if (e.norm() > max_translation || std::abs(e.theta) > max_rotation) {
      c.active = false;
      ++n;
    }
  }
  return n;
}

PoseGraphSummary PoseGraph::optimize() {
  if (config_.loop_closure_loss != RobustLoss::kHuberThenCauchy) return solve(config_.loop_closure_loss);
  const PoseGraphSummary huber = solve(RobustLoss::kHuber);
  PoseGraphSummary out = solve(RobustLoss::kCauchy);
  out.iterations += huber.iterations;
  return out;
}

void PoseGraph::freeze(std::size_t submaps, std::size_t nodes) {
  frozen_submaps_ = std::min(submaps, submaps_.size());
  frozen_nodes_ = std::min(nodes, nodes_.size());
}

std::size_t PoseGraph::loop_closures_to_frozen() const {
  std::size_t n = 0;
  for (const auto& c : constraints_) {
    n += c.kind == PoseConstraint::Kind::kLoopClosure && c.active &&
         static_cast<std::size_t>(c.from) < frozen_submaps_ && static_cast<std::size_t>(c.to) >= frozen_nodes_;
  }
  return n;
}

PoseGraphSummary PoseGraph::solve(RobustLoss loss_kind) {
  PoseGraphSummary out;
  if (submaps_.empty() || nodes_.empty()) return out;
  std::vector<std::array<double, 3>> nodes(nodes_.size()), submaps(submaps_.size());
  for (std::size_t i = 0; i < nodes_.size(); ++i) nodes[i] = {nodes_[i].x, nodes_[i].y, nodes_[i].theta};
  for (std::size_t i = 0; i < submaps_.size(); ++i) {
    submaps[i] = {submaps_[i].x, submaps_[i].y, submaps_[i].theta};
  }
  ceres::Problem problem;
  auto frozen_from = [this](const PoseConstraint& c) {
    return c.kind == PoseConstraint::Kind::kOdometry ? static_cast<std::size_t>(c.from) < frozen_nodes_
                                                      : static_cast<std::size_t>(c.from) < frozen_submaps_;
  };
  for (const auto& c : constraints_) {
    if (!c.active) continue;
    if (frozen_from(c) && static_cast<std::size_t>(c.to) < frozen_nodes_) continue;
    double* from = c.kind == PoseConstraint::Kind::kOdometry ? nodes[c.from].data()
                                                              : submaps[c.from].data();
    ceres::LossFunction* loss = c.kind == PoseConstraint::Kind::kLoopClosure
                                    ? make_loss(loss_kind, config_.loop_closure_loss_scale)
                                    : nullptr;
    problem.AddResidualBlock(RelativePoseError::create(c), loss, from, nodes[c.to].data());
  }
  // Fix the first submap: the map frame. (A graph without constraints has no blocks.)
  if (problem.HasParameterBlock(submaps[0].data())) problem.SetParameterBlockConstant(submaps[0].data());
  for (std::size_t i = 0; i < frozen_submaps_; ++i) {
    if (problem.HasParameterBlock(submaps[i].data())) problem.SetParameterBlockConstant(submaps[i].data());
  }
  for (std::size_t i = 0; i < frozen_nodes_; ++i) {
    if (problem.HasParameterBlock(nodes[i].data())) problem.SetParameterBlockConstant(nodes[i].data());
  }
  if (problem.NumResidualBlocks() == 0) return out;
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  if (!ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::SUITE_SPARSE)) {
    options.sparse_linear_algebra_library_type = ceres::EIGEN_SPARSE;
  }
  options.num_threads = 1;
  options.max_num_iterations = config_.max_iterations;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  out.iterations = static_cast<int>(summary.iterations.size());
  out.initial_cost = summary.initial_cost;
  out.final_cost = summary.final_cost;
  out.converged = summary.termination_type == ceres::CONVERGENCE;
  auto back = [](const std::array<double, 3>& p) {
    return Pose2D{p[0], p[1], veer::localization::normalize_angle(p[2])};
  };
  for (std::size_t i = frozen_nodes_; i < nodes_.size(); ++i) nodes_[i] = back(nodes[i]);
  for (std::size_t i = frozen_submaps_; i < submaps_.size(); ++i) submaps_[i] = back(submaps[i]);
  return out;
}

}  // namespace veer::slam
