#include "baseline/nbv_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "map/view_quality.h"
#include "plan/obstacle_clearance.h"
#include "topo/free_space.h"

namespace ts {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kArrived = 0.01;  // m, rule 5: at the edge's end
constexpr double kMinEdge = 0.01;  // m, rule 2: shorter edges are dropped
}  // namespace

NbvPlanner::NbvPlanner(const NbvPlannerOptions& options,
                       const PlannerSettings& settings)
    : o_(options), settings_(settings), rng_(settings.seed) {
  if (!(settings_.camera.max_range > settings_.camera.min_range))
    throw Error("--camera", "nbv needs a camera with a valid depth range");
  if (o_.nodes < 1 || o_.max_nodes < o_.nodes || !(o_.extension > 0.0) ||
      !(o_.lambda >= 0.0) || o_.max_samples_per_node < 1)
    throw Error("--planner", "invalid nbv options");
}

NbvPlanner::~NbvPlanner() = default;

double NbvPlanner::uniform() {
  return static_cast<double>(rng_() >> 11) * (1.0 / 9007199254740992.0);
}

// Rule 1.
void NbvPlanner::rebuild_maps(const PlannerInput& in) {
  blocked_.reset();  // refers to blocked_space_
  blocked_map_ = maps_.view();
  for (std::int8_t& v : blocked_map_.cells.data())
    if (v == kCellUnknown) v = kCellOccupied;
  blocked_space_ = std::make_unique<FreeSpace>(blocked_map_);
  blocked_ = std::make_unique<Obstacles>(*blocked_space_);
  // The targets of rule 2: the reachable cells (the free view cells when
  // the robot reaches none, e.g. it stands too near a wall).
  const Grid2D<std::int8_t>& c = maps_.view().cells;
  cell_ = c.resolution();
  targets_.clear();
  for (int pass = 0; pass < 2 && targets_.empty(); ++pass)
    for (int j = 0; j < c.height(); ++j)
      for (int i = 0; i < c.width(); ++i) {
        if (c.at(i, j) != kCellFree) continue;
        const Eigen::Vector2d p = c.cell_center(i, j);
        if (pass == 1 || (in.reach && in.reach->reachable(p)))
          targets_.push_back(p);
      }
  volume_.reset();
  if (in.tree) {
    ViewQualityOptions vo;
    vo.floor_z = in.floor_z;
    vo.robot_height = in.robot_height;
    vo.ray_columns = o_.ray_columns;
    vo.ray_rows = o_.ray_rows;
    vo.unknown_only = true;
    volume_ = std::make_unique<EntropyVolume>(*in.tree, vo);
  }
}

// Rule 2 for one target.
bool NbvPlanner::extend(const Eigen::Vector2d& q, double yaw, bool seeded) {
  int parent = 0;
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < tree_.size(); ++k) {
    const double d = (tree_[k].position - q).norm();
    if (d < nearest) nearest = d, parent = static_cast<int>(k);
  }
  if (!(nearest >= kMinEdge)) return false;
  const Eigen::Vector2d& p = tree_[static_cast<std::size_t>(parent)].position;
  const Eigen::Vector2d n = p + std::min(1.0, o_.extension / nearest) * (q - p);
  const double need =
      parent == 0 ? std::min(radius_, root_clearance_) : radius_;
  if (blocked_->clearance(p, n, radius_) < need - 1e-9) return false;
  NbvNode node;
  node.position = n;
  node.yaw = yaw;
  node.parent = parent;
  node.cost = tree_[static_cast<std::size_t>(parent)].cost + (n - p).norm();
  node.seeded = seeded;
  tree_.push_back(node);
  return true;
}

void NbvPlanner::grow(int wanted) {
  if (targets_.empty()) return;
  const std::size_t goal = tree_.size() + static_cast<std::size_t>(wanted);
  const long draws = static_cast<long>(o_.max_samples_per_node) * wanted;
  for (long k = 0; k < draws && tree_.size() < goal; ++k) {
    const std::size_t cell =
        std::min(targets_.size() - 1,
                 static_cast<std::size_t>(
                     uniform() * static_cast<double>(targets_.size())));
    const Eigen::Vector2d q =
        targets_[cell] +
        cell_ * Eigen::Vector2d(uniform() - 0.5, uniform() - 0.5);
    // The yaw is drawn before the test, so that the k-th draw's numbers
    // do not depend on earlier outcomes beyond the tree itself.
    const double yaw = 2.0 * kPi * uniform() - kPi;
    extend(q, yaw, false);
  }
}

// Rule 3.
void NbvPlanner::score(std::size_t from) {
  if (from >= tree_.size()) return;
  std::vector<double> g(tree_.size() - from, 0.0);
  if (volume_) {
    std::vector<Pose3D> views;
    views.reserve(g.size());
    for (std::size_t k = from; k < tree_.size(); ++k)
      views.push_back(camera_to_world(
          Pose2D{tree_[k].position.x(), tree_[k].position.y(), tree_[k].yaw},
          settings_.mount));
    g = view_qualities(*volume_, settings_.camera, views);
    // A camera in an occupied or unmapped voxel sees nothing (the arm
    // would hold it through a wall, out of the building).
    for (std::size_t k = 0; k < views.size(); ++k) {
      const Eigen::Vector3d& c = views[k].translation;
      if (volume_->occupied(c) || volume_->entropy(c) > 0.0) g[k] = 0.0;
    }
  }
  for (std::size_t k = from; k < tree_.size(); ++k) {
    NbvNode& n = tree_[k];
    n.view_gain = g[k - from];
    n.branch_gain = tree_[static_cast<std::size_t>(n.parent)].branch_gain +
                    n.view_gain * std::exp(-o_.lambda * n.cost);
  }
}

void NbvPlanner::choose_best() {
  best_ = 0;
  for (std::size_t k = 1; k < tree_.size(); ++k)
    if (tree_[k].branch_gain >
        tree_[static_cast<std::size_t>(best_)].branch_gain)
      best_ = static_cast<int>(k);
}

PlannerStep NbvPlanner::plan(const PlannerInput& in) {
  PlannerStep out;
  out.mode = MotionMode::kFrontier;
  radius_ = in.transit.robot_radius;
  const bool fresh = maps_.update(in);
  if (fresh || !blocked_) rebuild_maps(in);
  const Eigen::Vector2d robot = in.pose.position();
  std::vector<Eigen::Vector2d> points{robot};
  auto segment_to = [&](const Eigen::Vector2d& end) {
    const double length = (end - robot).norm();
    const int n = static_cast<int>(std::ceil(length / in.transit.step));
    for (int k = 1; k <= n; ++k)
      points.push_back(robot + (end - robot) * (static_cast<double>(k) / n));
  };
  // Rule 5: drive on along the current edge.
  if (!fresh && !in.first_sub_step && has_edge_ &&
      (robot - edge_end_).norm() > kArrived) {
    segment_to(edge_end_);
    out.path = timed_path(points, in.pose, in.start_time, in.sub_step_length,
                          in.sub_step, in.transit);
    return out;
  }
  // Rules 2-4: a new tree.
  tree_.clear();
  NbvNode root;
  root.position = robot;
  root.yaw = in.pose.yaw;
  tree_.push_back(root);
  const double c0 = blocked_->clearance(robot, robot, radius_);
  root_clearance_ = std::isfinite(c0) ? c0 : radius_;
  const std::vector<NbvNode> seed = std::move(seed_);
  seed_.clear();
  for (const NbvNode& s : seed) extend(s.position, s.yaw, true);
  const int seeded = static_cast<int>(tree_.size()) - 1;
  grow(std::max(0, o_.nodes - seeded));
  score(1);
  choose_best();
  while (tree_[static_cast<std::size_t>(best_)].branch_gain < o_.g_zero &&
         static_cast<int>(tree_.size()) - 1 < o_.max_nodes) {
    const std::size_t from = tree_.size();
    grow(std::min(o_.nodes, o_.max_nodes - static_cast<int>(from - 1)));
    if (tree_.size() == from) break;
    ++extensions_;
    score(from);
    choose_best();
  }
  ++trees_;
  nodes_ += static_cast<int>(tree_.size()) - 1;
  const NbvNode& best = tree_[static_cast<std::size_t>(best_)];
  if (best_ == 0 || best.branch_gain < o_.g_zero) {
    out.done = true;
    has_edge_ = false;
    for (const FrontierCluster& c : maps_.clusters(in, {}, 0.0, 1))
      if (std::isfinite(c.distance)) out.given_up_left = true;
    out.note = "nbv: best branch gain " + std::to_string(best.branch_gain) +
               " < g_zero over " + std::to_string(tree_.size() - 1) + " nodes" +
               (out.given_up_left ? " (reachable frontier left)" : "");
    return out;
  }
  // The best branch, root excluded, in order from the root.
  std::vector<int> branch;
  for (int k = best_; k > 0; k = tree_[static_cast<std::size_t>(k)].parent)
    branch.push_back(k);
  std::reverse(branch.begin(), branch.end());
  for (int k : branch) seed_.push_back(tree_[static_cast<std::size_t>(k)]);
  has_edge_ = true;
  edge_end_ = seed_.front().position;
  segment_to(edge_end_);
  out.path = timed_path(points, in.pose, in.start_time, in.sub_step_length,
                        in.sub_step, in.transit);
  out.note = "nbv: tree of " + std::to_string(tree_.size() - 1) + " nodes (" +
             std::to_string(seeded) + " seeded), best gain " +
             std::to_string(best.branch_gain) + " at (" +
             std::to_string(best.position.x()) + ", " +
             std::to_string(best.position.y()) + "), " +
             std::to_string(branch.size()) + " edges; first edge to (" +
             std::to_string(edge_end_.x()) + ", " +
             std::to_string(edge_end_.y()) + ")";
  return out;
}

std::vector<std::pair<std::string, int>> NbvPlanner::counters() const {
  return {{"trees", trees_}, {"nodes", nodes_}, {"extensions", extensions_}};
}

}  // namespace ts
