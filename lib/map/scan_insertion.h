#pragma once
// Inserting one scan into an OcTree with OctoMap's sensor update, on all
// cores.
//
// OcTree::insertPointCloud casts every ray (OcTree::computeRayKeys), collects
// the set of traversed voxels (misses) and end voxels (hits), removes the
// hits from the misses and updates each voxel once. Debian's liboctomap is
// built without OpenMP, so that runs on one thread. insert_scan() does the
// same update with the rays cast in parallel (one KeyRay and key set per
// thread, merged afterwards). Every voxel still receives exactly one hit or
// one miss per scan, so the resulting log-odds equal insertPointCloud's bit
// for bit (the order of the per-voxel updates does not matter: each voxel is
// touched once), which the tests check.

#include <octomap/OcTree.h>

namespace ts {

// points: end points in the tree's frame (metres); origin: the sensor
// position in that frame; max_range (metres) <= 0: unlimited, otherwise
// longer rays are cut there and only clear free space. lazy_eval as in
// OctoMap (call tree.updateInnerOccupancy() afterwards when true).
void insert_scan(octomap::OcTree& tree, const octomap::Pointcloud& points,
                 const octomap::point3d& origin, double max_range,
                 bool lazy_eval);

}  // namespace ts
