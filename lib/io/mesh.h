#pragma once
// Triangle meshes on disk. Reading goes through assimp (OBJ, STL, glTF, ...
// anything it reads; lib/io/mesh_assimp.cpp), except PLY, which our own
// parser reads (lib/io/ply_mesh.h: assimp misreads some valid binary PLY
// files); writing is our own
// Wavefront OBJ and binary PLY (lib/io/mesh_write.cpp), deterministic
// byte for byte.

#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "core/mesh.h"

namespace ts {

// Reads every triangle of every mesh in the file (faces triangulated, node
// transforms applied). Throws ts::Error(path) if assimp cannot read it or it
// has no triangles.
TriangleMesh read_mesh(const std::string& path);
// The same from a memory stream; `hint` is the format extension ("obj").
TriangleMesh read_mesh(std::istream& in, const std::string& hint,
                       const std::string& source);

// Unit per-vertex normals: the sum of the normals of the triangles around
// each vertex, weighted by their areas (the cross product of two edges, so
// a large triangle counts more than a sliver), then normalised. Orientation
// follows the winding (CCW seen from outside). A vertex whose triangles all
// have zero area (or that no triangle uses) gets +z (0, 0, 1): every
// normal the PLY writer stores is unit length, as readers expect.
std::vector<Eigen::Vector3f> vertex_normals(const TriangleMesh& mesh);

void write_obj(std::ostream& out, const TriangleMesh& mesh,
               const std::string& comment = "");
// Binary PLY with per-vertex normals (nx ny nz, from vertex_normals) after
// x y z, so viewers shade it smoothly and point-to-plane tools can use it.
void write_mesh_ply(std::ostream& out, const TriangleMesh& mesh,
                    const std::string& comment = "");
// .obj or .ply by extension; atomic.
void write_mesh(const std::string& path, const TriangleMesh& mesh,
                const std::string& comment = "");

}  // namespace ts
