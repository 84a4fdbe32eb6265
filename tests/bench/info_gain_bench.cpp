// info-gain on a generated `medium` scene (scene-gen preset, seed 3): a
// partial OctoMap from the ground truth (the half of the floor map with
// x below its middle is observed: free cells as free voxel columns up to
// the robot height, occupied cells as occupied columns, the floor layer
// below z = 0 occupied; the rest never observed) and a graph of 50 m of
// straight edges between random free cells whose segment stays in free
// space (2-4 m each, the last one cut to make 50 m).
//
//  - BM_InfoGainGraph/<robot>/<map>: compute_info_gain over the whole graph
//    on the half-observed map (0) or on the fully observed one (1, every
//    cell of the floor map; only the space outside the building unknown),
//    (0.5 m samples; fetch: 8 yaws x 1 height x 3 pitches, turtlebot: 8
//    yaws; 16 x 12 rays per view). Goal: <= 50 ms.
//  - BM_EntropyVolume: the dense copy of the tree (once per map).
//  - BM_Views/<0|1>: the same 96 views (4 points x fetch's 24) scored by
//    the dense voxel march (1) and by a reference doing the same work with
//    OctoMap's own ray keys (OcTree::computeRayKeys per ray, then
//    OcTree::search per key and per neighbour of the hit; 0); the counter
//    mean_abs_diff compares the two qualities.
//
//   build-gain/bench/bench_info_gain

#include <benchmark/benchmark.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <random>

#include "core/log.h"
#include "io/robot_profile.h"
#include "map/info_gain.h"
#include "sim/scene_gen.h"

namespace {

constexpr double kRes = 0.05;
constexpr double kHeight = 1.5;

struct Setup {
  ts::Scene scene;
  std::unique_ptr<octomap::OcTree> tree;
  std::unique_ptr<octomap::OcTree> full;  // the whole floor map observed
  ts::TopologyGraph graph;
  double edge_length = 0.0;
};

bool free_at(const ts::FloorMap& m, const Eigen::Vector2d& p) {
  const Eigen::Vector2i c = m.cells.world_to_cell(p);
  return m.cells.inside(c.x(), c.y()) && m.cells.at(c.x(), c.y()) == 0;
}

const Setup& setup() {
  static const Setup s = [] {
    ts::set_log_level(ts::LogLevel::kError);
    Setup s;
    ts::SceneOptions so;
    so.seed = 3;
    s.scene = ts::generate_scene(ts::ScenePreset::kMedium, so);
    const ts::FloorMap& m = s.scene.floor_map;
    const double mid =
        m.cells.origin().x() + 0.5 * m.cells.width() * m.cells.resolution();
    const auto observe = [&](double x_max) {
      auto tree = std::make_unique<octomap::OcTree>(kRes);
      octomap::OcTree& t = *tree;
      const float free = t.getClampingThresMinLog(),
                  occ = t.getClampingThresMaxLog();
      for (int j = 0; j < m.cells.height(); ++j)
        for (int i = 0; i < m.cells.width(); ++i) {
          const Eigen::Vector2d c = m.cells.cell_center(i, j);
          const int v = m.cells.at(i, j);
          if (c.x() > x_max || v < 0) continue;
          t.setNodeValue(octomap::point3d(c.x(), c.y(), -0.5 * kRes), occ,
                         true);
          for (double z = 0.5 * kRes; z < kHeight; z += kRes)
            t.setNodeValue(octomap::point3d(c.x(), c.y(), z),
                           v == 0 ? free : occ, true);
        }
      t.updateInnerOccupancy();
      return tree;
    };
    s.tree = observe(mid);
    s.full = observe(1e9);
    // 50 m of straight free edges.
    std::mt19937 rng(7);
    std::vector<Eigen::Vector2d> free_cells;
    for (int j = 0; j < m.cells.height(); ++j)
      for (int i = 0; i < m.cells.width(); ++i)
        if (m.cells.at(i, j) == 0)
          free_cells.push_back(m.cells.cell_center(i, j));
    std::uniform_int_distribution<std::size_t> pick(0, free_cells.size() - 1);
    s.graph.grid = m.cells.geometry();
    while (s.edge_length < 50.0 - 1e-9) {
      const Eigen::Vector2d a = free_cells[pick(rng)],
                            b = free_cells[pick(rng)];
      double l = (b - a).norm();
      if (l < 2.0 || l > 4.0) continue;
      bool ok = true;
      for (double u = 0; u <= l && ok; u += 0.025)
        ok = free_at(m, a + (b - a) * (u / l));
      if (!ok) continue;
      const double keep = std::min(l, 50.0 - s.edge_length);
      const Eigen::Vector2d end = a + (b - a) * (keep / l);
      const int id = static_cast<int>(s.graph.points.size());
      for (const Eigen::Vector2d& p : {a, end}) {
        ts::DegeneratePoint d;
        d.id = static_cast<int>(s.graph.points.size());
        d.position = p;
        d.winding = 1;
        s.graph.points.push_back(d);
      }
      ts::TopoEdge e;
      e.id = static_cast<int>(s.graph.edges.size());
      e.from = id;
      e.to = id + 1;
      e.end = ts::EdgeEnd::kDegeneratePoint;
      e.polyline = {a, end};
      e.length = keep;
      s.graph.edges.push_back(e);
      s.edge_length += keep;
    }
    return s;
  }();
  return s;
}

ts::CameraIntrinsics kinect() {
  ts::CameraIntrinsics c;
  c.min_range = 0.5;
  c.max_range = 4.0;
  return c;
}

ts::InfoGainOptions gain_options() {
  ts::InfoGainOptions o;
  o.view.robot_height = kHeight;
  return o;
}

void BM_EntropyVolume(benchmark::State& state) {
  const Setup& s = setup();
  const ts::InfoGainOptions o = gain_options();
  for (auto _ : state) {
    ts::EntropyVolume v(*s.tree, o.view);
    benchmark::DoNotOptimize(v.resolution());
  }
  const ts::EntropyVolume v(*s.tree, o.view);
  state.counters["voxels"] = static_cast<double>(v.size().prod());
  state.counters["leaves"] = static_cast<double>(s.tree->getNumLeafNodes());
}
BENCHMARK(BM_EntropyVolume)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_InfoGainGraph(benchmark::State& state) {
  const Setup& s = setup();
  const ts::InfoGainOptions o = gain_options();
  const bool full = state.range(1) == 1;
  const ts::EntropyVolume volume(full ? *s.full : *s.tree, o.view);
  const ts::RobotProfile robot =
      ts::load_robot_profile(state.range(0) ? "fetch" : "turtlebot");
  const std::vector<ts::GainView> views = ts::candidate_views(robot, o);
  ts::InfoGainSummary summary;
  for (auto _ : state) {
    ts::TopologyGraph g = s.graph;
    summary =
        ts::compute_info_gain(volume, kinect(), views, o.sample_spacing, &g);
    benchmark::DoNotOptimize(g.edges.data());
  }
  state.SetLabel(robot.name + (full ? ", fully observed" : ", half observed"));
  state.counters["edge_m"] = s.edge_length;
  state.counters["points"] = summary.unique_points;
  state.counters["views"] =
      static_cast<double>(summary.unique_points) * summary.views_per_point;
  state.counters["mean_gain"] = summary.mean_gain;
}
BENCHMARK(BM_InfoGainGraph)
    ->Args({1, 0})
    ->Args({0, 0})
    ->Args({1, 1})
    ->Args({0, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// ----- the reference: OctoMap's ray keys and node search -----

double reference_quality(const octomap::OcTree& t, const ts::EntropyVolume& v,
                         const ts::CameraIntrinsics& cam,
                         const ts::ViewQualityOptions& o,
                         const ts::Pose3D& pose) {
  const double pmin = t.getClampingThresMin(), pmax = t.getClampingThresMax();
  const Eigen::Matrix3d R = pose.rotation.toRotationMatrix();
  const Eigen::Vector3d& c = pose.translation;
  const auto entropy_of = [&](const octomap::OcTreeKey& k, bool* occ) {
    const octomap::OcTreeNode* n = t.search(k);
    *occ = n && t.isNodeOccupied(n);
    return n ? ts::rescaled_entropy(n->getOccupancy(), pmin, pmax) : 1.0;
  };
  double seen = 0.0, ref = 0.0;
  octomap::KeyRay keys;
  for (int j = 0; j < o.ray_rows; ++j)
    for (int i = 0; i < o.ray_columns; ++i) {
      const double u = (i + 0.5) * cam.width / o.ray_columns - 0.5;
      const double w = (j + 0.5) * cam.height / o.ray_rows - 0.5;
      const Eigen::Vector3d d =
          R * Eigen::Vector3d((u - cam.cx) / cam.fx, (w - cam.cy) / cam.fy, 1)
                  .normalized();
      double end = cam.max_range;
      if (d.z() < 0) end = std::min(end, (v.band_min_z() - c.z()) / d.z());
      if (d.z() > 0) end = std::min(end, (v.band_max_z() - c.z()) / d.z());
      if (!(end > 0)) continue;
      const Eigen::Vector3d e = c + end * d;
      t.computeRayKeys(octomap::point3d(c.x(), c.y(), c.z()),
                       octomap::point3d(e.x(), e.y(), e.z()), keys);
      double s = 0.0;
      for (const octomap::OcTreeKey& k : keys) {
        const octomap::point3d p = t.keyToCoord(k);
        const double r = (Eigen::Vector3d(p.x(), p.y(), p.z()) - c).norm();
        const double wd = ts::distance_weight(r, cam.min_range, cam.max_range);
        ref += wd * kRes;
        bool occ = false;
        s += entropy_of(k, &occ) * wd * kRes;
        if (!occ) continue;
        Eigen::Vector3d n = Eigen::Vector3d::Zero();
        for (int dz = -1; dz <= 1; ++dz)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              if (!(dx || dy || dz)) continue;
              octomap::OcTreeKey q = k;
              q[0] += dx;
              q[1] += dy;
              q[2] += dz;
              bool o2 = false;
              entropy_of(q, &o2);
              if (o2) n -= Eigen::Vector3d(dx, dy, dz);
            }
        if (n.squaredNorm() > 0) s *= std::abs(d.dot(n.normalized()));
        break;
      }
      seen += s;
    }
  return ref > 0 ? seen / ref : 0.0;
}

void BM_Views(benchmark::State& state) {
  const Setup& s = setup();
  const ts::InfoGainOptions o = gain_options();
  const ts::EntropyVolume volume(*s.tree, o.view);
  const std::vector<ts::GainView> views =
      ts::candidate_views(ts::load_robot_profile("fetch"), o);
  std::vector<ts::Pose3D> poses;
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d p = s.graph.edges[k].polyline.front();
    for (const ts::GainView& cv : views)
      poses.push_back(
          ts::optical_pose({p.x(), p.y(), cv.height}, cv.yaw, cv.pitch));
  }
  const ts::CameraIntrinsics cam = kinect();
  const bool dense = state.range(0) == 1;
  // Both single-threaded, view after view: the per-ray cost compared.
  for (auto _ : state)
    for (const ts::Pose3D& p : poses)
      benchmark::DoNotOptimize(
          dense ? ts::view_quality(volume, cam, p)
                : reference_quality(*s.tree, volume, cam, o.view, p));
  double diff = 0.0;
  for (const ts::Pose3D& p : poses)
    diff += std::abs(ts::view_quality(volume, cam, p) -
                     reference_quality(*s.tree, volume, cam, o.view, p));
  state.SetLabel(dense ? "dense voxel march" : "octomap keys + search");
  state.counters["views"] = static_cast<double>(poses.size());
  state.counters["mean_abs_diff"] = diff / poses.size();
}
BENCHMARK(BM_Views)
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
