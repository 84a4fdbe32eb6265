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

// Reads either format, recognised by the first header line ("# Octomap
// OcTree file" or "# Octomap OcTree binary file"). Before OctoMap parses the
// data, the node structure is walked once to check that the data holds
// exactly the announced number of nodes (OctoMap's readers do not notice a
// truncated file). Throws ts::Error(source, ...) on anything that is not a
// valid OcTree: another tree type (ColorOcTree, ...), a bad header, truncated
// or trailing data. The tree has OctoMap's default sensor model; a caller
// that updates it sets its own.
OctreeFile read_octree(std::istream& in, const std::string& source);
OctreeFile read_octree(const std::string& path);

// .ot with full log-odds (the map-build output): OctoMap's first header
// line, the provenance comment (when not empty), then id/size/res/data and
// OcTree::writeData. Deterministic: the same tree gives the same bytes.
void write_octree(std::ostream& out, const octomap::OcTree& tree,
                  const std::string& provenance);
// .bt as OcTree::writeBinary writes it (a copy of the tree is converted to
// maximum likelihood and pruned first; `tree` is not changed), with the
// provenance comment in the header.
void write_octree_binary(std::ostream& out, const octomap::OcTree& tree,
                         const std::string& provenance);
// .ot or .bt chosen by the extension of `path`; atomic. Throws ts::Error for
// any other extension.
void write_octree(const std::string& path, const octomap::OcTree& tree,
                  const std::string& provenance);

}  // namespace ts
