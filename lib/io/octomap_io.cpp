#include "io/octomap_io.h"

#include <octomap/OcTree.h>

#include <cmath>
#include <cstring>
#include <iostream>
#include <iterator>
#include <sstream>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/log.h"
#include "core/parse.h"
#include "io/open_input.h"

namespace ts {

namespace {

// First header lines, exactly as OctoMap writes and checks them.
const char kTextHeader[] = "# Octomap OcTree file";
const char kBinaryHeader[] = "# Octomap OcTree binary file";
const char kProvenanceTag[] = "# provenance:";
// OcTree keys have 16 bits per axis: leaves sit at depth 16 below the root.
constexpr int kTreeDepth = 16;

bool starts_with(const std::string& s, const char* prefix) {
  return s.compare(0, std::strlen(prefix), prefix) == 0;
}

struct Header {
  bool binary = false;
  std::string id;
  bool has_size = false;
  unsigned long size = 0;  // nodes
  double resolution = 0.0;
  std::string provenance;
  std::size_t data_offset = 0;  // byte offset of the node data
};

// Parses the text header the way OctoMap's readHeader does (keywords id,
// size, res, then "data"; '#' lines are comments), keeping our provenance.
Header parse_header(const std::string& bytes, const std::string& source) {
  Header h;
  std::size_t pos = 0;
  auto next_line = [&](std::string& line) {
    if (pos >= bytes.size()) return false;
    std::size_t end = bytes.find('\n', pos);
    if (end == std::string::npos) end = bytes.size();
    line = bytes.substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    pos = end + 1;
    return true;
  };
  std::string line;
  if (!next_line(line)) throw Error(source, "empty file, expected an OctoMap");
  if (starts_with(line, kBinaryHeader)) {
    h.binary = true;
  } else if (starts_with(line, kTextHeader)) {
    h.binary = false;
  } else {
    throw Error(source, std::string("not an OctoMap file: the first line must "
                                    "be '") +
                            kTextHeader + "' (.ot) or '" + kBinaryHeader +
                            "' (.bt)");
  }
  std::size_t number = 1;
  bool has_res = false;
  while (true) {
    if (!next_line(line))
      throw Error(source, "the OctoMap header ends before its 'data' line");
    ++number;
    const std::string where = "header line " + std::to_string(number);
    const std::string text = trim(line);
    if (text.empty()) continue;
    if (text[0] == '#') {
      if (starts_with(text, kProvenanceTag))
        h.provenance = trim(text.substr(std::strlen(kProvenanceTag)));
      continue;
    }
    const std::vector<std::string> tok = split_whitespace(text);
    if (tok[0] == "data") {
      // OctoMap's header reader goes by tokens: its node data starts after
      // the first line whose first token is "data", whatever follows on it.
      // Text after "data" would make that another place than ours.
      if (tok.size() != 1)
        throw Error(source, where + ": unexpected text after 'data'");
      break;
    }
    if (tok.size() != 2)
      throw Error(source,
                  where + ": unexpected OctoMap header line '" + text + "'");
    if (tok[0] == "id") {
      h.id = tok[1];
    } else if (tok[0] == "size") {
      const long n = parse_int(tok[1], source, where + " size");
      if (n < 0) throw Error(source, where + ": negative size");
      h.size = static_cast<unsigned long>(n);
      h.has_size = true;
    } else if (tok[0] == "res") {
      h.resolution = parse_double(tok[1], source, where + " res");
      has_res = true;
    } else {
      // OctoMap skips unknown keywords with a warning; so do we.
      log_warning(source + ": " + where + ": unknown OctoMap header keyword '" +
                  tok[0] + "' ignored");
    }
  }
  h.data_offset = std::min(pos, bytes.size());
  if (h.id.empty()) throw Error(source, "the OctoMap header has no 'id'");
  // OctoMap renames the deprecated id "1" to OcTree.
  if (h.id == "1") h.id = "OcTree";
  if (h.id != "OcTree")
    throw Error(source,
                "holds an octree of type '" + h.id + "', expected 'OcTree'");
  if (!has_res || !(h.resolution > 0.0))
    throw Error(source, "the OctoMap header needs a resolution 'res' > 0");
  if (!h.has_size) throw Error(source, "the OctoMap header has no 'size'");
  return h;
}

// Walks the node records without building a tree, so that OctoMap is only
// handed data it can read completely: OctoMap's readers recurse once per
// tree level without a depth limit and, when the stream ends, keep reusing
// the last child byte they read, so a run of 0xff bytes overflowed the
// stack (found by fuzzing, tests/data/fuzz_regressions/octree/). The walk
// is iterative (an explicit stack of at most kTreeDepth + 1 entries), counts
// nodes and throws on truncation, nodes below the leaf depth and (.ot)
// non-finite log-odds.
class StructureCheck {
 public:
  StructureCheck(const std::string& bytes, std::size_t offset,
                 const std::string& source)
      : bytes_(bytes), pos_(offset), source_(source) {}

  std::size_t nodes() const { return nodes_; }
  std::size_t position() const { return pos_; }

  // .ot: per node a float log-odds and a byte of child flags (bit i: child
  // i follows), depth first.
  void text_tree() {
    // pending[d]: children of the open node at depth d still to be read.
    std::vector<int> pending;
    do {
      const int depth = static_cast<int>(pending.size());
      if (!pending.empty()) --pending.back();
      need(sizeof(float) + 1);
      float value;
      std::memcpy(&value, &bytes_[pos_], sizeof(float));
      if (!std::isfinite(value))
        throw Error(source_, "node " + std::to_string(nodes_) +
                                 " has a non-finite log-odds value");
      const auto children = static_cast<unsigned char>(bytes_[pos_ + 4]);
      pos_ += sizeof(float) + 1;
      ++nodes_;
      if (children != 0) {
        if (depth >= kTreeDepth) throw below_leaf_depth(depth + 1);
        pending.push_back(count_bits(children));
      }
      while (!pending.empty() && pending.back() == 0) pending.pop_back();
    } while (!pending.empty());
  }

  // .bt: per inner node two bytes holding bits (2i+1, 2i) for child i: 01
  // free leaf, 10 occupied leaf, 11 inner node, 00 no child; the records
  // of the inner children follow, depth first. A record at depth d
  // describes children at depth d + 1.
  void binary_tree() {
    std::vector<int> pending;  // inner children still to be read, per level
    ++nodes_;                  // the root
    do {
      const int depth = static_cast<int>(pending.size());
      if (!pending.empty()) --pending.back();
      need(2);
      const auto lo = static_cast<unsigned char>(bytes_[pos_]);
      const auto hi = static_cast<unsigned char>(bytes_[pos_ + 1]);
      pos_ += 2;
      int inner = 0;
      for (int i = 0; i < 8; ++i) {
        const unsigned code = ((i < 4 ? lo : hi) >> (2 * (i % 4))) & 3u;
        if (code == 0) continue;
        ++nodes_;
        if (code == 3) ++inner;
      }
      if (inner > 0) {
        // Inner children at depth + 1 need their own children at depth + 2.
        if (depth + 1 >= kTreeDepth) throw below_leaf_depth(depth + 2);
        pending.push_back(inner);
      }
      while (!pending.empty() && pending.back() == 0) pending.pop_back();
    } while (!pending.empty());
  }

 private:
  static int count_bits(unsigned char b) {
    int n = 0;
    for (; b != 0; b &= static_cast<unsigned char>(b - 1)) ++n;
    return n;
  }

  Error below_leaf_depth(int depth) const {
    return Error(source_,
                 "node " + std::to_string(nodes_ - 1) +
                     " has children at depth " + std::to_string(depth) +
                     ", below the leaf depth " + std::to_string(kTreeDepth));
  }

  void need(std::size_t count) {
    if (pos_ + count > bytes_.size())
      throw Error(source_, "truncated: the tree data ends after " +
                               std::to_string(nodes_) + " nodes");
  }

  const std::string& bytes_;
  std::size_t pos_;
  const std::string& source_;
  std::size_t nodes_ = 0;
};

// OctoMap's library prints progress ("Reading octree type ...") and errors
// on std::cerr. While it reads, that text is captured here instead, so that
// the tools keep one line per message on stderr; it goes to the debug log.
class CerrCapture {
 public:
  CerrCapture() : old_(std::cerr.rdbuf(text_.rdbuf())) {}
  ~CerrCapture() { std::cerr.rdbuf(old_); }
  std::string text() const { return trim(text_.str()); }

 private:
  std::ostringstream text_;
  std::streambuf* old_;
};

void write_header(std::ostream& out, const char* first_line,
                  const octomap::OcTree& tree, const std::string& provenance) {
  out << first_line << '\n';
  if (!provenance.empty()) {
    std::string one_line = provenance;
    for (char& c : one_line)
      if (c == '\n' || c == '\r') c = ' ';
    out << kProvenanceTag << ' ' << one_line << '\n';
  }
  out << "id " << tree.getTreeType() << '\n'
      << "size " << tree.size() << '\n'
      << "res " << format_double(tree.getResolution()) << '\n'
      << "data\n";
}

}  // namespace

OctreeFile read_octree(std::istream& in, const std::string& source) {
  const std::string bytes((std::istreambuf_iterator<char>(in)),
                          std::istreambuf_iterator<char>());
  if (in.bad()) throw Error(source, "read error");
  const Header h = parse_header(bytes, source);

  StructureCheck check(bytes, h.data_offset, source);
  if (h.size > 0) {
    if (h.binary)
      check.binary_tree();
    else
      check.text_tree();
  }
  if (check.nodes() != h.size)
    throw Error(source, "the header announces " + std::to_string(h.size) +
                            " nodes, the data holds " +
                            std::to_string(check.nodes()));
  if (check.position() != bytes.size())
    throw Error(source, std::to_string(bytes.size() - check.position()) +
                            " unexpected bytes after the tree data");

  OctreeFile file;
  file.binary = h.binary;
  file.provenance = h.provenance;
  if (h.size == 0) {
    // OctoMap writes no data for an empty tree, but its .ot reader would
    // still try to read a root node.
    file.tree = std::make_unique<octomap::OcTree>(h.resolution);
    return file;
  }
  // OctoMap is handed only the node data the walk has checked, into a tree
  // made from our header: its own header reader (AbstractOcTree::read,
  // readBinary) never sees the file, so both cannot disagree on where the
  // data starts.
  std::istringstream stream(bytes.substr(h.data_offset));
  file.tree = std::make_unique<octomap::OcTree>(h.resolution);
  std::string octomap_says;
  {
    CerrCapture capture;
    if (h.binary)
      file.tree->readBinaryData(stream);
    else
      file.tree->readData(stream);
    octomap_says = capture.text();
  }
  if (!octomap_says.empty()) log_debug(source + ": OctoMap: " + octomap_says);
  if (stream.fail() ||
      static_cast<std::size_t>(stream.tellg()) !=
          bytes.size() - h.data_offset ||
      file.tree->size() != h.size)
    throw Error(source, "OctoMap read an inconsistent tree (" +
                            std::to_string(file.tree->size()) + " of " +
                            std::to_string(h.size) + " nodes)");
  return file;
}

OctreeFile read_octree(const std::string& path) {
  std::ifstream in = open_input(path);
  return read_octree(in, path);
}

void write_octree(std::ostream& out, const octomap::OcTree& tree,
                  const std::string& provenance) {
  write_header(out, kTextHeader, tree, provenance);
  tree.writeData(out);
}

void write_octree_binary(std::ostream& out, const octomap::OcTree& tree,
                         const std::string& provenance) {
  // What OcTree::writeBinary does to the tree itself, on a copy.
  octomap::OcTree ml(tree);
  ml.toMaxLikelihood();
  ml.prune();
  write_header(out, kBinaryHeader, ml, provenance);
  ml.writeBinaryData(out);
}

void write_octree(const std::string& path, const octomap::OcTree& tree,
                  const std::string& provenance) {
  const std::string ext = file_extension(path);
  if (ext != ".ot" && ext != ".bt")
    throw Error(
        path, "unknown OctoMap extension '" + ext + "' (expected .ot or .bt)");
  write_atomic(path, [&](std::ostream& out) {
    if (ext == ".bt")
      write_octree_binary(out, tree, provenance);
    else
      write_octree(out, tree, provenance);
  });
}

}  // namespace ts
