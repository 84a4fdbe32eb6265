// OctoMap .ot / .bt: round trips through our writers and readers, through
// OctoMap's own readers and writers, the real geb079.bt, and the error paths
// (truncated data, other tree types, garbage).

#include "io/octomap_io.h"

#include <gtest/gtest.h>
#include <octomap/ColorOcTree.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <map>
#include <sstream>
#include <tuple>

#include "core/error.h"
#include "support/test_support.h"

namespace ts {
namespace {

using Leaves = std::map<std::tuple<int, int, int, int>, float>;

// Every leaf: (key x, y, z, depth) -> log-odds.
Leaves leaves_of(const octomap::OcTree& tree) {
  Leaves out;
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
    const octomap::OcTreeKey k = it.getKey();
    out[{k[0], k[1], k[2], static_cast<int>(it.getDepth())}] = it->getLogOdds();
  }
  return out;
}

// A small tree with occupied, free and pruned regions and varied log-odds.
std::unique_ptr<octomap::OcTree> sample_tree() {
  auto tree = std::make_unique<octomap::OcTree>(0.1);
  octomap::Pointcloud cloud;
  for (int i = -10; i <= 10; ++i)
    for (int j = -5; j <= 5; ++j) cloud.push_back(2.0f, 0.1f * i, 0.1f * j);
  tree->insertPointCloud(cloud, octomap::point3d(0.05f, 0.05f, 0.05f));
  for (int k = 0; k < 3; ++k)
    tree->updateNode(octomap::point3d(-1.0f, -1.0f, 0.5f), true);
  tree->updateNode(octomap::point3d(-1.0f, 1.0f, 0.5f), false);
  // A block of 8 voxels set equal, which prune() merges into one leaf.
  for (float x : {0.85f, 0.95f})
    for (float y : {0.85f, 0.95f})
      for (float z : {0.85f, 0.95f})
        tree->updateNode(octomap::point3d(x + 4, y, z), true);
  tree->updateInnerOccupancy();
  tree->prune();
  return tree;
}

TEST(OctomapIo, OtRoundTripKeepsEveryLeafAndTheProvenance) {
  const auto tree = sample_tree();
  std::stringstream s;
  write_octree(s, *tree, "map-build 0.1.0 resolution=0.1");
  const std::string bytes = s.str();
  EXPECT_EQ(bytes.substr(0, 22), "# Octomap OcTree file\n");
  EXPECT_NE(bytes.find("\n# provenance: map-build 0.1.0 resolution=0.1\n"),
            std::string::npos);
  const OctreeFile f = read_octree(s, "mem");
  EXPECT_FALSE(f.binary);
  EXPECT_EQ(f.provenance, "map-build 0.1.0 resolution=0.1");
  EXPECT_EQ(f.tree->getResolution(), 0.1);
  EXPECT_EQ(f.tree->size(), tree->size());
  EXPECT_EQ(leaves_of(*f.tree), leaves_of(*tree));
  EXPECT_GT(leaves_of(*tree).size(), 100u);

  // Writing the read tree gives the same bytes (deterministic writer).
  std::stringstream again;
  write_octree(again, *f.tree, f.provenance);
  EXPECT_EQ(again.str(), bytes);
}

TEST(OctomapIo, BtRoundTripKeepsOccupancy) {
  const auto tree = sample_tree();
  std::stringstream s;
  write_octree_binary(s, *tree, "prov");
  EXPECT_EQ(s.str().substr(0, 29), "# Octomap OcTree binary file\n");
  const OctreeFile f = read_octree(s, "mem");
  EXPECT_TRUE(f.binary);
  EXPECT_EQ(f.provenance, "prov");
  // Every leaf of the original has the same occupied / free state.
  std::size_t checked = 0;
  for (auto it = tree->begin_leafs(); it != tree->end_leafs(); ++it) {
    const octomap::OcTreeNode* n = f.tree->search(it.getKey());
    ASSERT_NE(n, nullptr);
    EXPECT_EQ(f.tree->isNodeOccupied(n), tree->isNodeOccupied(*it));
    ++checked;
  }
  EXPECT_EQ(checked, leaves_of(*tree).size());
  // And nothing else is known.
  std::size_t read_volume = 0, original_volume = 0;
  for (auto it = f.tree->begin_leafs(); it != f.tree->end_leafs(); ++it)
    read_volume += std::size_t{1} << (3 * (16 - it.getDepth()));
  for (auto it = tree->begin_leafs(); it != tree->end_leafs(); ++it)
    original_volume += std::size_t{1} << (3 * (16 - it.getDepth()));
  EXPECT_EQ(read_volume, original_volume);
}

TEST(OctomapIo, OctomapReadsOurFilesAndWeReadOctomaps) {
  const auto tree = sample_tree();
  testing::TempDir dir;
  write_octree(dir.file("m.ot"), *tree, "p");
  write_octree(dir.file("m.bt"), *tree, "p");

  // OctoMap's own readers on our files.
  std::unique_ptr<octomap::AbstractOcTree> any(
      octomap::AbstractOcTree::read(dir.file("m.ot")));
  auto* ot = dynamic_cast<octomap::OcTree*>(any.get());
  ASSERT_NE(ot, nullptr);
  EXPECT_EQ(leaves_of(*ot), leaves_of(*tree));
  octomap::OcTree bt(0.1);
  ASSERT_TRUE(bt.readBinary(dir.file("m.bt")));
  EXPECT_EQ(bt.size(), read_octree(dir.file("m.bt")).tree->size());

  // Our reader on OctoMap's own files.
  ASSERT_TRUE(tree->write(dir.file("o.ot")));
  const OctreeFile a = read_octree(dir.file("o.ot"));
  EXPECT_EQ(leaves_of(*a.tree), leaves_of(*tree));
  EXPECT_EQ(a.provenance, "");
  octomap::OcTree copy(*tree);
  ASSERT_TRUE(copy.writeBinary(dir.file("o.bt")));
  const OctreeFile b = read_octree(dir.file("o.bt"));
  EXPECT_EQ(b.tree->size(), copy.size());
  EXPECT_EQ(leaves_of(*b.tree), leaves_of(bt));
}

TEST(OctomapIo, RealGeb079) {
  const OctreeFile f =
      read_octree(testing::data_path("real/octomap_geb079/geb079.bt"));
  EXPECT_TRUE(f.binary);
  EXPECT_EQ(f.tree->getResolution(), 0.08);
  EXPECT_EQ(f.tree->size(), 532566u);  // the "size" of its header
  double x0, y0, z0, x1, y1, z1;
  f.tree->getMetricMin(x0, y0, z0);
  f.tree->getMetricMax(x1, y1, z1);
  // A building floor: tens of metres across, a few metres high.
  EXPECT_GT(x1 - x0, 10.0);
  EXPECT_LT(z1 - z0, 10.0);
}

TEST(OctomapIo, EmptyTree) {
  octomap::OcTree empty(0.25);
  for (bool binary : {false, true}) {
    std::stringstream s;
    if (binary)
      write_octree_binary(s, empty, "");
    else
      write_octree(s, empty, "");
    EXPECT_EQ(s.str().find("provenance"), std::string::npos);
    const OctreeFile f = read_octree(s, "mem");
    EXPECT_EQ(f.tree->size(), 0u);
    EXPECT_EQ(f.tree->getResolution(), 0.25);
  }
}

void expect_error(const std::string& bytes, const std::string& needle) {
  std::istringstream in(bytes);
  try {
    read_octree(in, "m.ot");
    FAIL() << "no error, expected " << needle;
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "m.ot");
    EXPECT_NE(e.message().find(needle), std::string::npos) << e.message();
  }
}

// A chain of nested nodes, each the first child of the one before: .ot
// bytes of `nodes` nodes, or .bt bytes of `records` inner-node records
// ending in an occupied leaf (records + 1 nodes).
std::string ot_chain(int nodes) {
  std::string s = "# Octomap OcTree file\nid OcTree\nsize " +
                  std::to_string(nodes) + "\nres 0.1\ndata\n";
  for (int i = 0; i < nodes; ++i) {
    const float log_odds = 0.5f;
    s.append(reinterpret_cast<const char*>(&log_odds), sizeof(float));
    s.push_back(i + 1 < nodes ? '\x01' : '\x00');
  }
  return s;
}

std::string bt_chain(int records) {
  std::string s = "# Octomap OcTree binary file\nid OcTree\nsize " +
                  std::to_string(records + 1) + "\nres 0.1\ndata\n";
  for (int i = 0; i < records; ++i) {
    s.push_back(i + 1 < records ? '\x03' : '\x02');  // inner / occupied
    s.push_back('\x00');
  }
  return s;
}

TEST(OctomapIo, NodesDownToTheLeafDepthAndNoDeeper) {
  // Root at depth 0, leaf at depth 16: the deepest valid chain. OctoMap
  // reads it into a tree of exactly these nodes with one leaf at depth 16.
  for (const std::string& bytes : {ot_chain(17), bt_chain(16)}) {
    std::istringstream in(bytes);
    const OctreeFile f = read_octree(in, "m.ot");
    EXPECT_EQ(f.tree->size(), 17u);
    const Leaves leaves = leaves_of(*f.tree);
    ASSERT_EQ(leaves.size(), 1u);
    EXPECT_EQ(std::get<3>(leaves.begin()->first), 16);
  }
  // One level more is refused before OctoMap sees it.
  expect_error(ot_chain(18),
               "node 16 has children at depth 17, below the "
               "leaf depth 16");
  expect_error(bt_chain(17), "below the leaf depth 16");
  // The shape of the fuzzer's stack overflow: a run of 0xff bytes (every
  // child an inner node) up to the end of the file. OctoMap's reader kept
  // recursing on the last byte once the stream had failed.
  const std::string bt_run =
      "# Octomap OcTree binary file\nid OcTree\nsize 1000\nres 0.1\ndata\n" +
      std::string(300, '\xff');
  expect_error(bt_run, "below the leaf depth 16");
  expect_error(bt_run.substr(0, bt_run.size() - 280), "truncated");
  // .ot: nodes with a finite log-odds and all eight children.
  std::string ot_run =
      "# Octomap OcTree file\nid OcTree\nsize 1000\nres 0.1\ndata\n";
  const std::size_t ot_header = ot_run.size();
  for (int i = 0; i < 60; ++i) ot_run += std::string("\0\0\0\0\xff", 5);
  expect_error(ot_run, "below the leaf depth 16");
  expect_error(ot_run.substr(0, ot_header + 5 * 10), "truncated");
}

TEST(OctomapIo, DataLineWithTextIsRefused) {
  // OctoMap would start the node data after "data 11"; we would read on.
  const std::string ok = bt_chain(3);
  std::string bytes = ok;
  bytes.insert(bytes.find("res 0.1\n"), "data 11\n");
  expect_error(bytes, "header line 4: unexpected text after 'data'");
  std::istringstream in(ok);
  EXPECT_EQ(read_octree(in, "m.bt").tree->size(), 4u);
}

TEST(OctomapIo, Errors) {
  const auto tree = sample_tree();
  std::stringstream ot, bt;
  write_octree(ot, *tree, "p");
  write_octree_binary(bt, *tree, "p");
  const std::string o = ot.str(), b = bt.str();
  // Truncated anywhere in the data: by one byte, by half, right after "data".
  expect_error(o.substr(0, o.size() - 1), "truncated");
  expect_error(o.substr(0, o.size() / 2), "truncated");
  expect_error(o.substr(0, o.find("data\n") + 5), "truncated");
  expect_error(b.substr(0, b.size() - 1), "truncated");
  expect_error(b.substr(0, b.size() * 2 / 3), "truncated");
  expect_error(o + "xy", "2 unexpected bytes after the tree data");
  expect_error(o.substr(0, o.find("data\n")), "ends before its 'data' line");
  expect_error("", "empty file");
  expect_error("P5\n10 10\n255\n", "not an OctoMap file");

  // A ColorOcTree written by OctoMap is another type.
  octomap::ColorOcTree color(0.1);
  color.updateNode(octomap::point3d(1, 1, 1), true);
  std::stringstream c;
  color.write(c);
  expect_error(c.str(), "of type 'ColorOcTree', expected 'OcTree'");

  // A header whose size disagrees with the data.
  std::string wrong = o;
  const std::size_t at = wrong.find("size ");
  wrong.replace(at, wrong.find('\n', at) - at, "size 3");
  expect_error(wrong, "the header announces 3 nodes");
  std::string no_res = o;
  no_res.replace(no_res.find("res 0.1"), 7, "res 0  ");
  expect_error(no_res, "resolution");

  EXPECT_THROW(read_octree("/nonexistent/map.ot"), Error);
  testing::TempDir dir;
  EXPECT_THROW(write_octree(dir.file("m.txt"), *tree, ""), Error);
  EXPECT_THROW(write_octree(dir.file("no/such.ot"), *tree, ""), Error);
  EXPECT_TRUE(testing::list_dir(dir.path()).empty());
}

}  // namespace
}  // namespace ts
