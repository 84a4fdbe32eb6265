#pragma once
// Structural checks of OBJ and STL files for the mesh reader
// (mesh_assimp.cpp), in the spirit of io/ply_mesh.h: assimp 5.2 leaks the
// meshes it is building when an OBJ face names a vertex that does not exist
// or an ASCII STL facet has other than three corners (found by fuzzing,
// fuzz/), and its binary STL test computes 84 + 50 n in 32 bits. read_mesh
// hands assimp only files that pass. Internal to lib/io.

#include <string>

namespace ts {

// Walks an OBJ file line by line the way assimp's OBJ parser splits it
// (line ends \n \r \f \0; a backslash before a line end joins the next
// line) and throws ts::Error(source, ...) unless
// - every `v` line holds 3, 4 (w != 0) or 6 numbers, every `vt` line 2 or
//   3 and every `vn` line 3 (assimp would skip or misread other lines, and
//   so count other vertices than we do);
// - every corner of every `f`, `l` and `p` line is `v`, `v/vt`, `v//vn` or
//   `v/vt/vn`, the same form for all corners of a line, with indices
//   written as assimp's parser reads them (no sign but '-', no leading
//   zero, at most 9 digits), and each index names an existing element: a
//   positive index one of the file's (1-based), a negative one one of those
//   defined above the line (-1 is the last);
// - texture indices come after a `vt` line, normal indices with `vn` lines
//   in the file, and a `l` line has two corners or more;
// - there is no free-form geometry (`cstype`), whose sections assimp skips.
void check_obj_structure(const std::string& bytes, const std::string& source);

// A binary STL is 84 bytes (an 80-byte header and a 32-bit little-endian
// triangle count n) plus 50 bytes per triangle. Throws ts::Error(source,
// ...) unless the size is exactly 84 + 50 n (computed in 64 bits), or the
// file is an ASCII STL (starts with "solid" after spaces and tabs, is not
// sized like a binary STL with a wrapped-around count) that follows the
// grammar line by line: "facet normal x y z", "outer loop", three
// "vertex x y z", "endloop", "endfacet" per facet, "endsolid" after each
// solid's facets (assimp 5.2 leaks its mesh on an ASCII solid whose corner
// count is not 3 per facet, found by fuzzing). Files starting with a text
// byte order mark are refused (assimp strips or swaps them before it
// measures the file).
void check_stl_structure(const std::string& bytes, const std::string& source);

}  // namespace ts
