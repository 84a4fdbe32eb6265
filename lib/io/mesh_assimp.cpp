// Reading triangle meshes through assimp (read_mesh of io/mesh.h).

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/parse.h"
#include "io/mesh.h"
#include "io/mesh_check.h"
#include "io/open_input.h"
#include "io/ply_mesh.h"

namespace ts {

namespace {

// Polygons are split into triangles; duplicated vertices (OBJ and STL store
// one per face corner) are merged; the structure is validated so that a
// corrupt file fails here and not in our traversal.
constexpr unsigned kImportFlags = aiProcess_Triangulate |
                                  aiProcess_JoinIdenticalVertices |
                                  aiProcess_ValidateDataStructure;

// Appends the triangles of `node` and its children, depth first, with the
// accumulated node transform applied to the vertices. Points and lines
// (faces with fewer than three corners) are skipped.
void collect(const aiScene& scene, const aiNode& node,
             const aiMatrix4x4& parent, TriangleMesh& out) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    const int base = static_cast<int>(out.vertices.size());
    bool any = false;
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;
      out.triangles.emplace_back(base + static_cast<int>(face.mIndices[0]),
                                 base + static_cast<int>(face.mIndices[1]),
                                 base + static_cast<int>(face.mIndices[2]));
      any = true;
    }
    if (!any) continue;
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      out.vertices.emplace_back(p.x, p.y, p.z);
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c)
    collect(scene, *node.mChildren[c], transform, out);
}

// Coordinates are taken as stored, in every format: assimp would otherwise
// rotate a COLLADA file declared Z_UP into its own y-up convention, while
// our scene meshes are z-up (the floor frame) as written.
void configure(Assimp::Importer& importer) {
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
}

TriangleMesh to_mesh(const aiScene* scene, const Assimp::Importer& importer,
                     const std::string& source) {
  if (!scene || !scene->mRootNode)
    throw Error(source, std::string("cannot read the mesh: ") +
                            importer.GetErrorString());
  TriangleMesh mesh;
  collect(*scene, *scene->mRootNode, aiMatrix4x4(), mesh);
  if (mesh.triangles.empty()) throw Error(source, "the mesh has no triangles");
  return mesh;
}

// The extension or hint in lower case, without its dot ("obj").
std::string lower_extension(const std::string& extension) {
  std::string ext;
  for (char c : extension)
    if (c != '.') ext.push_back(static_cast<char>(std::tolower(c)));
  return ext;
}

// assimp's PLY loader is not safe on malformed files (it reads past its
// buffer on a header without end_header, among others) and misreads some
// valid binary ones, so PLY is read by our own parser (io/ply_mesh.h).
// What counts as PLY is what assimp would give its PLY loader: the
// extension (hint) "ply" whatever the content, or content starting with
// "ply".
bool looks_ply(const std::string& ext, const std::string& bytes) {
  if (ext == "ply") return true;
  return bytes.size() >= 3 && std::tolower(bytes[0]) == 'p' &&
         std::tolower(bytes[1]) == 'l' && std::tolower(bytes[2]) == 'y';
}

bool looks_off(const std::string& ext, const std::string& bytes) {
  if (ext == "off") return true;
  return bytes.compare(0, 3, "OFF") == 0;
}

// For an extension no assimp loader claims, assimp asks each loader in
// turn whether the content is its format; the OBJ loader comes before the
// STL one and takes a file with an OBJ keyword at the start of a line in
// its first 200 bytes, the STL loader one with "solid" or "stl" in them
// (both in any case).
std::string first_bytes_lower(const std::string& bytes) {
  std::string head = bytes.substr(0, 200);
  for (char& c : head) c = static_cast<char>(std::tolower(c));
  return head;
}

bool obj_signature(const std::string& bytes) {
  const std::string head = first_bytes_lower(bytes);
  for (const char* token :
       {"mtllib", "usemtl", "v ", "vt ", "vn ", "o ", "g ", "s ", "f "}) {
    for (std::size_t at = head.find(token); at != std::string::npos;
         at = head.find(token, at + 1))
      if (at == 0 || head[at - 1] == '\n' || head[at - 1] == '\r') return true;
  }
  return false;
}

bool stl_signature(const std::string& bytes) {
  const std::string head = first_bytes_lower(bytes);
  return head.find("solid") != std::string::npos ||
         head.find("stl") != std::string::npos;
}

// assimp's OFF loader allocates the vertex and face arrays from the
// header's counts before it reads them (a 40-byte file announcing 10^9
// vertices cost 12 GB; found by fuzzing). Each vertex takes at least 6
// bytes ("0 0 0\n") and each face at least 2, so counts the file cannot
// hold are refused first.
void check_off_counts(const char* bytes, std::size_t size,
                      const std::string& source) {
  std::istringstream in(std::string(bytes, size));
  std::string token;
  long counts[2] = {-1, -1};
  int found = 0;
  bool first = true;
  while (found < 2 && in >> token) {
    if (token[0] == '#') {  // a comment to the end of the line
      std::getline(in, token);
      continue;
    }
    if (first && token.size() >= 3 &&
        token.compare(token.size() - 3, 3, "OFF") == 0) {
      first = false;
      continue;
    }
    first = false;
    char* end = nullptr;
    const long v = std::strtol(token.c_str(), &end, 10);
    if (end != token.c_str() + token.size() || v < 0)
      throw Error(source, "OFF header: expected vertex and face counts, got '" +
                              token + "'");
    counts[found++] = v;
  }
  if (found < 2) throw Error(source, "OFF header: no vertex and face counts");
  const double needed = 6.0 * counts[0] + 2.0 * counts[1];
  if (needed > static_cast<double>(size))
    throw Error(source, "OFF file is truncated: " + std::to_string(counts[0]) +
                            " vertices and " + std::to_string(counts[1]) +
                            " faces cannot fit in " + std::to_string(size) +
                            " bytes");
}

// The checks that keep malformed files away from assimp's loaders, chosen
// as assimp chooses the loader (by the extension, else by the content).
// Returns false for a format no check covers (COLLADA, glTF, 3DS, FBX, ...):
// read_mesh then runs assimp in a child process (read_isolated).
bool check_before_assimp(const std::string& extension, const std::string& bytes,
                         const std::string& source) {
  const std::string ext = lower_extension(extension);
  if (looks_off(ext, bytes)) {
    check_off_counts(bytes.data(), bytes.size(), source);
  } else if (ext == "obj") {
    check_obj_structure(bytes, source);
  } else if (ext == "stl") {
    check_stl_structure(bytes, source);
  } else if (!Assimp::Importer().IsExtensionSupported("." + ext)) {
    if (obj_signature(bytes))
      check_obj_structure(bytes, source);
    else if (stl_signature(bytes))
      check_stl_structure(bytes, source);
    else
      return false;
  } else {
    return false;
  }
  return true;
}

// One import: the scene assimp makes with `importer` (null on failure).
using Import = std::function<const aiScene*(Assimp::Importer&)>;

TriangleMesh read_in_process(const Import& import, const std::string& source) {
  Assimp::Importer importer;
  configure(importer);
  return to_mesh(import(importer), importer, source);
}

// write(2) / read(2) of a whole buffer, retrying short transfers and EINTR.
bool write_all(int fd, const void* data, std::size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

// assimp's loaders for the formats no check covers are not safe on
// malformed files: fuzzing found a leak in the glTF loader within two
// seconds (docs/fuzzing.md), and assimp's bug tracker lists crashes in
// COLLADA, 3DS and FBX. So they run in a child process (fork), which sends
// the triangles back through a pipe: a crash, abort or leak there cannot
// touch the caller, which reports a crash as one ts::Error. The child
// writes one status byte, then either the message of its ts::Error or the
// counts (two uint64) and the raw vertices (3 float each) and triangles
// (3 int32 each), and leaves with _exit (no exit handlers, no leak check
// of what assimp did not free).
TriangleMesh read_isolated(const Import& import, const std::string& source) {
  int fds[2];
  if (::pipe(fds) != 0)
    throw Error(source,
                std::string("cannot make a pipe: ") + std::strerror(errno));
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw Error(source, std::string("cannot fork: ") + std::strerror(errno));
  }
  if (pid == 0) {
    ::close(fds[0]);
    std::string out;
    try {
      const TriangleMesh mesh = read_in_process(import, source);
      const std::uint64_t counts[2] = {mesh.vertices.size(),
                                       mesh.triangles.size()};
      out.push_back('\0');
      out.append(reinterpret_cast<const char*>(counts), sizeof(counts));
      for (const Eigen::Vector3f& v : mesh.vertices)
        out.append(reinterpret_cast<const char*>(v.data()), 3 * sizeof(float));
      for (const Eigen::Vector3i& t : mesh.triangles)
        out.append(reinterpret_cast<const char*>(t.data()), 3 * sizeof(int));
    } catch (const Error& e) {
      out = std::string(1, '\1') + e.what();
    } catch (const std::exception& e) {
      out = std::string(1, '\1') + "cannot read the mesh: " + e.what();
    }
    const bool ok = write_all(fds[1], out.data(), out.size());
    ::close(fds[1]);
    ::_exit(ok ? 0 : 1);
  }
  ::close(fds[1]);
  std::string in;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fds[0], buffer, sizeof(buffer));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    in.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFSIGNALED(status))
    throw Error(source, "assimp crashed reading it (signal " +
                            std::to_string(WTERMSIG(status)) +
                            "): a malformed or unsupported mesh file");
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || in.empty())
    throw Error(source, "the mesh reader process failed");
  if (in[0] == '\1') {
    std::string message = in.substr(1);
    for (char& c : message)
      if (c == '\n' || c == '\r') c = ' ';
    throw Error(source, message);
  }
  std::uint64_t counts[2];
  if (in.size() < 1 + sizeof(counts))
    throw Error(source, "the mesh reader process sent a short answer");
  std::memcpy(counts, in.data() + 1, sizeof(counts));
  const std::size_t vbytes = 3 * sizeof(float), tbytes = 3 * sizeof(int);
  if (counts[0] > in.size() / vbytes || counts[1] > in.size() / tbytes ||
      in.size() != 1 + sizeof(counts) + counts[0] * vbytes + counts[1] * tbytes)
    throw Error(source, "the mesh reader process sent a short answer");
  TriangleMesh mesh;
  mesh.vertices.resize(counts[0]);
  mesh.triangles.resize(counts[1]);
  const char* p = in.data() + 1 + sizeof(counts);
  for (Eigen::Vector3f& v : mesh.vertices) {
    std::memcpy(v.data(), p, vbytes);
    p += vbytes;
  }
  for (Eigen::Vector3i& t : mesh.triangles) {
    std::memcpy(t.data(), p, tbytes);
    p += tbytes;
  }
  return mesh;
}

}  // namespace

TriangleMesh read_mesh(const std::string& path) {
  bool checked = false;
  {
    std::ifstream in =
        open_input(path);  // the shared wording for missing files
    const std::string bytes((std::istreambuf_iterator<char>(in)),
                            std::istreambuf_iterator<char>());
    if (in.bad()) throw Error(path, "read error");
    // PLY never reaches assimp (io/ply_mesh.h).
    if (looks_ply(lower_extension(file_extension(path)), bytes)) {
      std::istringstream ply(bytes);
      return read_ply_mesh(ply, path);
    }
    checked = check_before_assimp(file_extension(path), bytes, path);
  }
  const Import import = [&](Assimp::Importer& importer) {
    return importer.ReadFile(path, kImportFlags);
  };
  return checked ? read_in_process(import, path) : read_isolated(import, path);
}

TriangleMesh read_mesh(std::istream& in, const std::string& hint,
                       const std::string& source) {
  const std::string bytes((std::istreambuf_iterator<char>(in)),
                          std::istreambuf_iterator<char>());
  if (in.bad()) throw Error(source, "read error");
  if (bytes.empty()) throw Error(source, "empty mesh file");
  if (looks_ply(lower_extension(hint), bytes)) {
    std::istringstream ply(bytes);
    return read_ply_mesh(ply, source);
  }
  const bool checked = check_before_assimp(hint, bytes, source);
  const Import import = [&](Assimp::Importer& importer) {
    return importer.ReadFileFromMemory(bytes.data(), bytes.size(), kImportFlags,
                                       hint.c_str());
  };
  return checked ? read_in_process(import, source)
                 : read_isolated(import, source);
}

}  // namespace ts
