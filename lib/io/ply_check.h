#pragma once
// A structural walk of a whole PLY file (header and every element's data)
// with the PLY parser of io/point_cloud.cpp, for the mesh reader: assimp's
// own PLY loader crashes on malformed files (found by fuzzing, fuzz/), so
// read_mesh hands it only files that pass. Internal to lib/io.

#include <istream>
#include <string>

namespace ts {

// Throws ts::Error(source, ...) unless the header is valid, the data holds
// every record of every element (ascii: every value a number), and every
// face's vertex indices name a vertex of the file.
void check_ply_structure(std::istream& in, const std::string& source);

}  // namespace ts
