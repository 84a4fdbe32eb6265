#include "map/scan_insertion.h"

#include <gtest/gtest.h>

#include <map>

#include "io/scan_log.h"
#include "support/test_support.h"

namespace ts {
namespace {

// One real ICL-NUIM frame (every 3rd pixel) as a cloud in the camera frame,
// moved 1 m along x so that rays are not axis-aligned from the origin.
octomap::Pointcloud icl_cloud() {
  CameraIntrinsics cam;
  cam.fx = 481.2;
  cam.fy = -480.0;
  ScanLogOptions options;
  options.intrinsics = cam;
  const ScanLog log =
      ScanLog::open(testing::data_path("real/icl_nuim_5"), options);
  octomap::Pointcloud cloud;
  for (const Eigen::Vector3f& p : log.load_points(2, 3))
    cloud.push_back(p.x() + 1.0f, p.y(), p.z());
  return cloud;
}

std::map<octomap::OcTreeKey, float,
         bool (*)(const octomap::OcTreeKey&, const octomap::OcTreeKey&)>
leaves(const octomap::OcTree& tree) {
  auto less = [](const octomap::OcTreeKey& a, const octomap::OcTreeKey& b) {
    return std::make_tuple(a[0], a[1], a[2]) <
           std::make_tuple(b[0], b[1], b[2]);
  };
  std::map<octomap::OcTreeKey, float,
           bool (*)(const octomap::OcTreeKey&, const octomap::OcTreeKey&)>
      out(less);
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
    EXPECT_EQ(it.getDepth(), tree.getTreeDepth());  // expanded: finest leaves
    out[it.getKey()] = it->getLogOdds();
  }
  return out;
}

// Two scans into the same tree (so hits and misses accumulate), with and
// without a max range: our parallel update equals OctoMap's insertPointCloud
// voxel for voxel, bit for bit.
TEST(ScanInsertion, EqualsOctomapInsertPointCloud) {
  const octomap::Pointcloud cloud = icl_cloud();
  ASSERT_GT(cloud.size(), 30000u);
  for (double max_range : {-1.0, 2.0}) {
    octomap::OcTree ours(0.05), reference(0.05);
    const octomap::point3d o1(1.0f, 0.0f, 0.0f), o2(1.2f, 0.1f, 0.3f);
    insert_scan(ours, cloud, o1, max_range, false);
    insert_scan(ours, cloud, o2, max_range, false);
    reference.insertPointCloud(cloud, o1, max_range, false, false);
    reference.insertPointCloud(cloud, o2, max_range, false, false);
    // Compare at the finest level: updateNode prunes as it goes, and in
    // what order it meets equal siblings is not part of the contract.
    ours.expand();
    reference.expand();
    const auto a = leaves(ours), b = leaves(reference);
    ASSERT_GT(a.size(), 10000u);
    ASSERT_EQ(a.size(), b.size()) << "max_range " << max_range;
    std::size_t differing = 0;
    for (const auto& [key, value] : a) {
      const auto it = b.find(key);
      if (it == b.end() || it->second != value) ++differing;
    }
    EXPECT_EQ(differing, 0u) << "max_range " << max_range;
  }
}

}  // namespace
}  // namespace ts
