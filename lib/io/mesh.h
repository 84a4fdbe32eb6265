#pragma once
// Triangle meshes on disk. Reading goes through assimp (OBJ, PLY, STL, glTF,
// ... anything it reads; lib/io/mesh_assimp.cpp); writing is our own
// Wavefront OBJ and binary PLY (lib/io/mesh_write.cpp), deterministic
// byte for byte.

#include <istream>
#include <ostream>
#include <string>

#include "core/mesh.h"

namespace ts {

// Reads every triangle of every mesh in the file (faces triangulated, node
// transforms applied). Throws ts::Error(path) if assimp cannot read it or it
// has no triangles.
TriangleMesh read_mesh(const std::string& path);
// The same from a memory stream; `hint` is the format extension ("obj").
TriangleMesh read_mesh(std::istream& in, const std::string& hint,
                       const std::string& source);

void write_obj(std::ostream& out, const TriangleMesh& mesh,
               const std::string& comment = "");
void write_mesh_ply(std::ostream& out, const TriangleMesh& mesh,
                    const std::string& comment = "");
// .obj or .ply by extension; atomic.
void write_mesh(const std::string& path, const TriangleMesh& mesh,
                const std::string& comment = "");

}  // namespace ts
