#pragma once
// OctoMap files through the OctoMap API: .ot (full log-odds, AbstractOcTree)
// and .bt (maximum-likelihood binary). Our writers add a "# provenance: ..."
// comment line to the header, which OctoMap's own readers skip.

#include <istream>
#include <memory>
#include <ostream>
#include <string>

namespace octomap {
class OcTree;
}

namespace ts {

struct OctreeFile {
  std::unique_ptr<octomap::OcTree> tree;
  std::string provenance;  // empty when the file has none
  bool binary = false;     // true when read from a .bt stream
};

// Reads either format, recognised by the first header line. Throws
// ts::Error(source, ...) on anything that is not a valid OcTree.
OctreeFile read_octree(std::istream& in, const std::string& source);
OctreeFile read_octree(const std::string& path);

// .ot with full log-odds (the map-build output).
void write_octree(std::ostream& out, const octomap::OcTree& tree,
                  const std::string& provenance);
// .ot or .bt chosen by the extension of `path`; atomic.
void write_octree(const std::string& path, const octomap::OcTree& tree,
                  const std::string& provenance);

}  // namespace ts
