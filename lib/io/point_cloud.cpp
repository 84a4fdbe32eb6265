#include "io/point_cloud.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/parse.h"
#include "io/open_input.h"
#include "io/ply_mesh.h"

// Binary PCD is written in the host byte order and binary PLY here is
// little-endian; both are read and written with memcpy, which is only right
// on a little-endian host (x86-64, arm64).
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "point_cloud.cpp assumes a little-endian host");

namespace ts {

namespace {

// One scalar column of a record: its byte size and whether it is a float.
struct Scalar {
  int size = 0;  // bytes
  bool floating = false;
};

// Reads a float or double scalar of `size` bytes at `bytes`.
double load_real(const char* bytes, int size) {
  if (size == 4) {
    float f;
    std::memcpy(&f, bytes, 4);
    return f;
  }
  double d;
  std::memcpy(&d, bytes, 8);
  return d;
}

// Appends (x, y, z) unless a coordinate is NaN or infinite: organised clouds
// mark pixels without a measurement that way.
void add_point(PointList& points, double x, double y, double z) {
  if (std::isfinite(x) && std::isfinite(y) && std::isfinite(z))
    points.emplace_back(static_cast<float>(x), static_cast<float>(y),
                        static_cast<float>(z));
}

// Reads exactly `count` bytes or throws naming what was being read.
void read_exact(std::istream& in, char* dst, std::size_t count,
                const std::string& source, const std::string& what) {
  in.read(dst, static_cast<std::streamsize>(count));
  if (static_cast<std::size_t>(in.gcount()) != count)
    throw Error(source, "truncated: the data ends inside " + what);
}

// ---------------------------------------------------------------- PCD ----

struct PcdField {
  std::string name;
  int size = 4;     // bytes per value
  char type = 'F';  // I, U or F
  int count = 1;    // values per point
};

}  // namespace

PointList read_pcd(std::istream& in, const std::string& source) {
  std::vector<PcdField> fields;
  std::vector<int> sizes, counts;
  std::vector<char> types;
  long width = -1, height = -1, points_announced = -1;
  std::string data;
  std::string line;
  std::size_t number = 0;
  while (data.empty()) {
    if (!std::getline(in, line))
      throw Error(source, "the PCD header ends before its DATA line");
    ++number;
    const std::vector<std::string> tok = split_whitespace(line);
    if (tok.empty() || tok[0][0] == '#') continue;
    const std::string where = "header line " + std::to_string(number);
    const std::string& key = tok[0];
    const std::size_t n = tok.size() - 1;
    if (key == "VERSION" || key == "VIEWPOINT") {
      continue;
    } else if (key == "FIELDS") {
      for (std::size_t k = 1; k < tok.size(); ++k)
        fields.push_back(PcdField{tok[k]});
    } else if (key == "SIZE") {
      for (std::size_t k = 1; k < tok.size(); ++k) {
        const long s = parse_int(tok[k], source, where + " SIZE");
        if (s != 1 && s != 2 && s != 4 && s != 8)
          throw Error(source, where + ": SIZE must be 1, 2, 4 or 8 bytes");
        sizes.push_back(static_cast<int>(s));
      }
    } else if (key == "TYPE") {
      for (std::size_t k = 1; k < tok.size(); ++k) {
        if (tok[k] != "I" && tok[k] != "U" && tok[k] != "F")
          throw Error(source,
                      where + ": TYPE must be I, U or F, got '" + tok[k] + "'");
        types.push_back(tok[k][0]);
      }
    } else if (key == "COUNT") {
      for (std::size_t k = 1; k < tok.size(); ++k) {
        const long c = parse_int(tok[k], source, where + " COUNT");
        if (c < 1 || c > 1000000)
          throw Error(source, where + ": COUNT must be >= 1");
        counts.push_back(static_cast<int>(c));
      }
    } else if (key == "WIDTH" && n == 1) {
      width = parse_int(tok[1], source, where + " WIDTH");
    } else if (key == "HEIGHT" && n == 1) {
      height = parse_int(tok[1], source, where + " HEIGHT");
    } else if (key == "POINTS" && n == 1) {
      points_announced = parse_int(tok[1], source, where + " POINTS");
    } else if (key == "DATA" && n == 1) {
      data = tok[1];
    } else {
      throw Error(source,
                  where + ": unexpected PCD header line '" + trim(line) + "'");
    }
  }
  if (fields.empty()) throw Error(source, "the PCD header has no FIELDS");
  if (sizes.size() != fields.size() || types.size() != fields.size())
    throw Error(source,
                "the PCD header must give SIZE and TYPE for each of "
                "its " +
                    std::to_string(fields.size()) + " FIELDS");
  if (!counts.empty() && counts.size() != fields.size())
    throw Error(source, "the PCD header's COUNT does not match its FIELDS");
  for (std::size_t k = 0; k < fields.size(); ++k) {
    fields[k].size = sizes[k];
    fields[k].type = types[k];
    fields[k].count = counts.empty() ? 1 : counts[k];
  }
  // Counts beyond 2^31 are refused before any multiplication (no overflow).
  const long kMaxCount = 2147483647L;
  for (const long c : {width, height, points_announced})
    if (c > kMaxCount)
      throw Error(source, "the PCD header announces more than 2^31 - 1 points");
  if (points_announced < 0) {
    if (width < 0 || height < 0)
      throw Error(source,
                  "the PCD header has neither POINTS nor WIDTH and "
                  "HEIGHT");
    points_announced = width * height;
  }
  if (width >= 0 && height >= 0 && width * height != points_announced)
    throw Error(source, "PCD WIDTH x HEIGHT (" + std::to_string(width) + " x " +
                            std::to_string(height) + ") differs from POINTS (" +
                            std::to_string(points_announced) + ")");

  // Where x, y and z are in a record: value index (ascii) and byte offset
  // (binary).
  int value_index[3] = {-1, -1, -1}, byte_offset[3] = {0, 0, 0},
      byte_size[3] = {0, 0, 0};
  int values_per_point = 0, bytes_per_point = 0;
  for (const PcdField& f : fields) {
    const int axis = f.name == "x"   ? 0
                     : f.name == "y" ? 1
                     : f.name == "z" ? 2
                                     : -1;
    if (axis >= 0) {
      if (f.type != 'F' || (f.size != 4 && f.size != 8) || f.count != 1)
        throw Error(source, "PCD field '" + f.name +
                                "' must be one float (F 4) or double (F 8)");
      value_index[axis] = values_per_point;
      byte_offset[axis] = bytes_per_point;
      byte_size[axis] = f.size;
    }
    values_per_point += f.count;
    bytes_per_point += f.size * f.count;
    // A point record of at most 1 MiB: a header cannot make the reader
    // allocate more per point than a real cloud needs (no overflow either).
    if (bytes_per_point > (1 << 20))
      throw Error(source, "a PCD point record of more than 1 MiB (FIELDS x "
                          "SIZE x COUNT)");
  }
  for (int a = 0; a < 3; ++a)
    if (value_index[a] < 0)
      throw Error(source,
                  std::string("the PCD file has no field '") + "xyz"[a] + "'");

  // The header's count is only a claim until the data holds the points:
  // reserve at most 2^20 points up front, the vector grows from there.
  PointList points;
  points.reserve(static_cast<std::size_t>(
      std::min<long>(points_announced, 1L << 20)));
  if (data == "ascii") {
    long read = 0;
    while (read < points_announced && std::getline(in, line)) {
      ++number;
      const std::vector<std::string> tok = split_whitespace(line);
      if (tok.empty()) continue;
      const std::string where = "line " + std::to_string(number);
      if (static_cast<int>(tok.size()) != values_per_point)
        throw Error(source, where + ": expected " +
                                std::to_string(values_per_point) +
                                " values, got " + std::to_string(tok.size()));
      double xyz[3];
      for (int a = 0; a < 3; ++a) {
        // "nan" is how PCL writes a missing measurement; strtod reads it.
        const std::string& t = tok[value_index[a]];
        char* end = nullptr;
        xyz[a] = std::strtod(t.c_str(), &end);
        if (end != t.c_str() + t.size())
          throw Error(source, where + ": expected a number for " +
                                  std::string(1, "xyz"[a]) + ", got '" + t +
                                  "'");
      }
      add_point(points, xyz[0], xyz[1], xyz[2]);
      ++read;
    }
    if (read < points_announced)
      throw Error(source, "truncated: the header announces " +
                              std::to_string(points_announced) +
                              " points, the data holds " +
                              std::to_string(read));
  } else if (data == "binary") {
    std::vector<char> record(static_cast<std::size_t>(bytes_per_point));
    for (long i = 0; i < points_announced; ++i) {
      read_exact(in, record.data(), record.size(), source,
                 "point " + std::to_string(i) + " of " +
                     std::to_string(points_announced));
      add_point(points, load_real(&record[byte_offset[0]], byte_size[0]),
                load_real(&record[byte_offset[1]], byte_size[1]),
                load_real(&record[byte_offset[2]], byte_size[2]));
    }
  } else if (data == "binary_compressed") {
    throw Error(source,
                "DATA binary_compressed PCD files are not supported; "
                "convert to binary or ascii first");
  } else {
    throw Error(source, "unknown PCD DATA type '" + data + "'");
  }
  return points;
}

namespace {

// ---------------------------------------------------------------- PLY ----

// Byte size and kind of a PLY scalar type name (both naming styles), or
// size 0 for an unknown name.
Scalar ply_scalar(const std::string& name) {
  if (name == "char" || name == "uchar" || name == "int8" || name == "uint8")
    return {1, false};
  if (name == "short" || name == "ushort" || name == "int16" ||
      name == "uint16")
    return {2, false};
  if (name == "int" || name == "uint" || name == "int32" || name == "uint32")
    return {4, false};
  if (name == "float" || name == "float32") return {4, true};
  if (name == "double" || name == "float64") return {8, true};
  return {0, false};
}

struct PlyProperty {
  std::string name;
  Scalar value;
  bool list = false;
  Scalar count;  // type of the list length, for lists
  bool count_signed = false;
};

struct PlyElement {
  std::string name;
  long count = 0;
  std::vector<PlyProperty> properties;
};

// The unsigned integer of a binary list length.
long load_count(const char* bytes, int size) {
  switch (size) {
    case 1: {
      std::uint8_t v;
      std::memcpy(&v, bytes, 1);
      return v;
    }
    case 2: {
      std::uint16_t v;
      std::memcpy(&v, bytes, 2);
      return v;
    }
    default: {
      std::int32_t v;  // lengths never exceed 2^31 in practice
      std::memcpy(&v, bytes, 4);
      return v;
    }
  }
}


// The PLY header up to and including end_header: its elements in order;
// `binary` tells binary_little_endian from ascii.
std::vector<PlyElement> read_ply_header(std::istream& in,
                                        const std::string& source,
                                        bool& binary) {
  std::string line;
  if (!std::getline(in, line) || trim(line) != "ply")
    throw Error(source, "not a PLY file (the first line must be 'ply')");
  binary = false;
  bool have_format = false;
  std::vector<PlyElement> elements;
  std::size_t number = 1;
  while (true) {
    if (!std::getline(in, line))
      throw Error(source, "the PLY header ends before 'end_header'");
    ++number;
    const std::vector<std::string> tok = split_whitespace(line);
    const std::string where = "header line " + std::to_string(number);
    if (tok.empty() || tok[0] == "comment" || tok[0] == "obj_info") continue;
    if (tok[0] == "end_header") break;
    if (tok[0] == "format" && tok.size() == 3) {
      if (tok[1] == "ascii") {
        binary = false;
      } else if (tok[1] == "binary_little_endian") {
        binary = true;
      } else if (tok[1] == "binary_big_endian") {
        throw Error(source,
                    "binary_big_endian PLY files are not supported "
                    "(ascii and binary_little_endian are)");
      } else {
        throw Error(source, where + ": unknown PLY format '" + tok[1] + "'");
      }
      have_format = true;
    } else if (tok[0] == "element" && tok.size() == 3) {
      PlyElement e;
      e.name = tok[1];
      e.count = parse_int(tok[2], source, where + " element count");
      if (e.count < 0) throw Error(source, where + ": negative element count");
      elements.push_back(e);
    } else if (tok[0] == "property" && !elements.empty() &&
               ((tok.size() == 3 && tok[1] != "list") ||
                (tok.size() == 5 && tok[1] == "list"))) {
      PlyProperty p;
      p.list = tok[1] == "list";
      p.name = tok.back();
      p.value = ply_scalar(tok[p.list ? 3 : 1]);
      if (p.value.size == 0)
        throw Error(source, where + ": unknown PLY property type '" +
                                tok[p.list ? 3 : 1] + "'");
      if (p.list) {
        p.count = ply_scalar(tok[2]);
        if (p.count.size == 0 || p.count.size == 8 || p.count.floating)
          throw Error(source, where +
                                  ": a list length must be an integer "
                                  "type, got '" +
                                  tok[2] + "'");
      }
      elements.back().properties.push_back(p);
    } else {
      throw Error(source,
                  where + ": unexpected PLY header line '" + trim(line) + "'");
    }
  }
  if (!have_format) throw Error(source, "the PLY header has no format line");
  return elements;
}

// A binary integer of `size` bytes (list lengths and indices); `is_signed`
// for the signed types of 4 bytes (int, int32), which is how vertex indices
// are stored.
long load_integer(const char* bytes, int size, bool is_signed) {
  if (size == 4 && is_signed) {
    std::int32_t v;
    std::memcpy(&v, bytes, 4);
    return v;
  }
  if (size == 4) {
    std::uint32_t v;
    std::memcpy(&v, bytes, 4);
    return static_cast<long>(v);
  }
  return load_count(bytes, size);
}

// Which coordinate (0, 1, 2 for x, y, z; -1: none) each property of a PLY
// element holds: all -1 unless it is the vertex element, which must have x,
// y and z as float or double scalars (else ts::Error(source, ...)).
std::vector<int> vertex_axes(const PlyElement& e, const std::string& source) {
  std::vector<int> axis_of(e.properties.size(), -1);
  if (e.name != "vertex") return axis_of;
  int found[3] = {-1, -1, -1};
  for (std::size_t k = 0; k < e.properties.size(); ++k) {
    const PlyProperty& p = e.properties[k];
    const int a = p.name == "x" ? 0 : p.name == "y" ? 1 : p.name == "z" ? 2 : -1;
    if (a < 0) continue;
    if (p.list || !p.value.floating)
      throw Error(source, "PLY vertex property '" + p.name +
                              "' must be a float or double");
    axis_of[k] = a;
    found[a] = static_cast<int>(k);
  }
  for (int a = 0; a < 3; ++a)
    if (found[a] < 0)
      throw Error(source,
                  std::string("the PLY vertex element has no property '") +
                      "xyz"[a] + "'");
  return axis_of;
}

}  // namespace

TriangleMesh read_ply_mesh(std::istream& in, const std::string& source) {
  bool binary = false;
  const std::vector<PlyElement> elements = read_ply_header(in, source, binary);
  long vertices = -1;
  for (const PlyElement& e : elements)
    if (e.name == "vertex") vertices = e.count;
  TriangleMesh mesh;
  for (const PlyElement& e : elements) {
    if (e.properties.empty()) continue;  // holds no bytes
    const bool face = e.name == "face";
    const bool vertex = e.name == "vertex";
    const std::vector<int> axis_of = vertex_axes(e, source);
    // The counts are claims until the data holds the records.
    if (vertex)
      mesh.vertices.reserve(
          static_cast<std::size_t>(std::min<long>(e.count, 1L << 20)));
    char buf[8];
    std::vector<int> corners;
    for (long i = 0; i < e.count; ++i) {
      const std::string what =
          e.name + " " + std::to_string(i) + " of " + std::to_string(e.count);
      double xyz[3] = {0, 0, 0};
      for (std::size_t k = 0; k < e.properties.size(); ++k) {
        const PlyProperty& p = e.properties[k];
        // The corner indices of a face must name vertices of the file.
        const bool indices = face && p.list &&
                             (p.name == "vertex_indices" ||
                              p.name == "vertex_index") &&
                             !p.value.floating;
        long items = 1;
        std::string t;
        if (p.list) {
          if (binary) {
            read_exact(in, buf, p.count.size, source, what);
            items = load_count(buf, p.count.size);
          } else {
            if (!(in >> t))
              throw Error(source, "truncated: the data ends inside " + what);
            items = parse_int(t, source, what + " list length");
          }
          if (items < 0) throw Error(source, what + ": negative list length");
          if (indices && items == 0)
            throw Error(source, what + ": a face without corners");
        }
        if (indices) corners.clear();
        for (long m = 0; m < items; ++m) {
          long index = 0;
          double real = 0.0;
          if (binary) {
            read_exact(in, buf, p.value.size, source, what);
            if (indices) index = load_integer(buf, p.value.size, true);
            if (axis_of[k] >= 0) real = load_real(buf, p.value.size);
          } else {
            if (!(in >> t))
              throw Error(source, "truncated: the data ends inside " + what);
            if (p.value.floating) {
              char* end = nullptr;
              real = std::strtod(t.c_str(), &end);
              if (end != t.c_str() + t.size())
                throw Error(source, what + ": expected a number for " +
                                        p.name + ", got '" + t + "'");
            } else {
              index = parse_int(t, source, what + " " + p.name);
            }
          }
          if (axis_of[k] >= 0) xyz[axis_of[k]] = real;
          if (indices) {
            if (index < 0 || index >= vertices)
              throw Error(source, what + ": vertex index " +
                                      std::to_string(index) + " outside 0.." +
                                      std::to_string(vertices - 1));
            corners.push_back(static_cast<int>(index));
          }
        }
        if (indices)
          for (std::size_t c = 1; c + 1 < corners.size(); ++c)
            mesh.triangles.emplace_back(corners[0], corners[c], corners[c + 1]);
      }
      if (vertex)
        mesh.vertices.emplace_back(static_cast<float>(xyz[0]),
                                   static_cast<float>(xyz[1]),
                                   static_cast<float>(xyz[2]));
    }
  }
  if (vertices < 0) throw Error(source, "the PLY file has no vertex element");
  if (mesh.triangles.empty()) throw Error(source, "the mesh has no triangles");
  return mesh;
}

namespace {

PointList read_ply_points(std::istream& in, const std::string& source) {
  bool binary = false;
  const std::vector<PlyElement> elements = read_ply_header(in, source, binary);

  PointList points;
  for (const PlyElement& e : elements) {
    const bool is_vertex = e.name == "vertex";
    if (e.properties.size() > 64)
      throw Error(source,
                  "PLY element '" + e.name + "' has more than 64 properties");
    const std::vector<int> axis_of = vertex_axes(e, source);
    // An element without properties holds no bytes: nothing to read (its
    // count, however large, must not spin the loop below).
    if (!is_vertex && e.properties.empty()) continue;
    // The count is a claim until the data holds the vertices (see read_pcd).
    if (is_vertex)
      points.reserve(
          static_cast<std::size_t>(std::min<long>(e.count, 1L << 20)));
    char buf[8];
    for (long i = 0; i < e.count; ++i) {
      const std::string what =
          e.name + " " + std::to_string(i) + " of " + std::to_string(e.count);
      double xyz[3] = {0, 0, 0};
      for (std::size_t k = 0; k < e.properties.size(); ++k) {
        const PlyProperty& p = e.properties[k];
        if (binary) {
          long items = 1;
          if (p.list) {
            read_exact(in, buf, p.count.size, source, what);
            items = load_count(buf, p.count.size);
            if (items < 0) throw Error(source, what + ": negative list length");
          }
          if (axis_of[k] >= 0) {
            read_exact(in, buf, p.value.size, source, what);
            xyz[axis_of[k]] = load_real(buf, p.value.size);
          } else {
            // Skip this property's bytes.
            const std::streamsize skip = items * p.value.size;
            if (!in.ignore(skip) || in.gcount() != skip)
              throw Error(source, "truncated: the data ends inside " + what);
          }
        } else {
          std::string t;
          long items = 1;
          if (p.list) {
            if (!(in >> t))
              throw Error(source, "truncated: the data ends inside " + what);
            items = parse_int(t, source, what + " list length");
            if (items < 0) throw Error(source, what + ": negative list length");
          }
          for (long m = 0; m < items; ++m) {
            if (!(in >> t))
              throw Error(source, "truncated: the data ends inside " + what);
            if (axis_of[k] >= 0) {
              char* end = nullptr;
              xyz[axis_of[k]] = std::strtod(t.c_str(), &end);
              if (end != t.c_str() + t.size())
                throw Error(source, what + ": expected a number for " + p.name +
                                        ", got '" + t + "'");
            }
          }
        }
      }
      if (is_vertex) add_point(points, xyz[0], xyz[1], xyz[2]);
    }
    // Elements after the vertices (faces, edges) are not needed.
    if (is_vertex) return points;
  }
  throw Error(source, "the PLY file has no vertex element");
}

}  // namespace

PointList read_ply(std::istream& in, const std::string& source) {
  return read_ply_points(in, source);
}

PointList read_point_cloud(const std::string& path) {
  const std::string ext = file_extension(path);
  if (ext != ".pcd" && ext != ".ply")
    throw Error(path, "unknown point cloud extension '" + ext +
                          "' (expected .pcd or .ply)");
  std::ifstream in = open_input(path);
  return ext == ".pcd" ? read_pcd(in, path) : read_ply(in, path);
}

namespace {
void write_floats(std::ostream& out, const PointList& points) {
  // Eigen::Vector3f stores x, y, z contiguously; write them point by point
  // so no padding assumption is made.
  for (const Eigen::Vector3f& p : points)
    out.write(reinterpret_cast<const char*>(p.data()), 3 * sizeof(float));
}
}  // namespace

void write_pcd(std::ostream& out, const PointList& points) {
  out << "# .PCD v0.7 - Point Cloud Data file format\n"
      << "VERSION 0.7\n"
      << "FIELDS x y z\n"
      << "SIZE 4 4 4\n"
      << "TYPE F F F\n"
      << "COUNT 1 1 1\n"
      << "WIDTH " << points.size() << "\n"
      << "HEIGHT 1\n"
      << "VIEWPOINT 0 0 0 1 0 0 0\n"
      << "POINTS " << points.size() << "\n"
      << "DATA binary\n";
  write_floats(out, points);
}

void write_ply(std::ostream& out, const PointList& points) {
  out << "ply\n"
      << "format binary_little_endian 1.0\n"
      << "element vertex " << points.size() << "\n"
      << "property float x\n"
      << "property float y\n"
      << "property float z\n"
      << "end_header\n";
  write_floats(out, points);
}

void write_point_cloud(const std::string& path, const PointList& points) {
  const std::string ext = file_extension(path);
  if (ext != ".pcd" && ext != ".ply")
    throw Error(path, "unknown point cloud extension '" + ext +
                          "' (expected .pcd or .ply)");
  write_atomic(path, [&](std::ostream& out) {
    if (ext == ".pcd")
      write_pcd(out, points);
    else
      write_ply(out, points);
  });
}

}  // namespace ts
