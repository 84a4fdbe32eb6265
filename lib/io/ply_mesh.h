#pragma once
// Triangle meshes from PLY files, read with the PLY parser of
// io/point_cloud.cpp instead of assimp (read_mesh of io/mesh.h; internal to
// lib/io). assimp 5.2's PLY loader crashes on malformed files (found by
// fuzzing, fuzz/) and misreads valid binary ones: after end_header it
// skips whitespace bytes, so a binary file whose first vertex begins with
// the byte 0x0a, 0x0d, 0x09 or 0x20 is read shifted by that byte and
// rejected ("mIndices[0] is out of range"); explore's own TSDF meshes hit
// it. Frames and units are the file's (metres in ours).

#include <istream>
#include <string>

#include "core/mesh.h"

namespace ts {

// The mesh of a PLY file (ascii or binary_little_endian): the vertex
// element's x, y, z (float or double) in file order, every vertex kept
// (none merged or dropped), and the faces' vertex_indices (or
// vertex_index) lists, a face of n >= 3 corners split into the fan
// (0, k, k + 1), k = 1 .. n - 2, with its winding; faces of 1 or 2 corners
// (points, lines) are skipped, as read_mesh skips them in other formats.
// Other elements and properties are walked and ignored. Throws
// ts::Error(source, ...) unless the header is valid, the data holds every
// record of every element (ascii: every value a number), every face's
// indices name a vertex of the file, no face is empty and there is at
// least one triangle.
TriangleMesh read_ply_mesh(std::istream& in, const std::string& source);

}  // namespace ts
