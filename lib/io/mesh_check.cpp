#include "io/mesh_check.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "core/error.h"

namespace ts {

namespace {

// The characters that end a line for assimp's OBJ reader (IsLineEnd).
bool obj_line_end(char c) {
  return c == '\n' || c == '\r' || c == '\f' || c == '\0';
}

// The lines as assimp's IOStreamBuffer::getNextDataLine cuts them: each
// line-end character ends a line (so "\r\n" also gives an empty line), and
// a backslash followed by a line end drops everything up to and including
// the next '\n', joining what follows to the current line.
std::vector<std::string> obj_lines(const std::string& bytes) {
  std::vector<std::string> lines;
  std::string line;
  std::size_t i = 0;
  while (i < bytes.size()) {
    const char c = bytes[i];
    if (c == '\\' && i + 1 < bytes.size() && obj_line_end(bytes[i + 1])) {
      const std::size_t nl = bytes.find('\n', i + 1);
      i = nl == std::string::npos ? bytes.size() : nl + 1;
      continue;
    }
    if (obj_line_end(c)) {
      lines.push_back(line);
      line.clear();
    } else {
      line.push_back(c);
    }
    ++i;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

// The corners of a face, line or point statement as assimp's getFace sees
// them: the first word (up to a space or tab) is the keyword and skipped;
// the rest, up to a '#' anywhere, splits at spaces, tabs and vertical tabs.
std::vector<std::string> obj_corners(const std::string& line) {
  std::vector<std::string> words;
  const std::size_t start = line.find_first_of(" \t");
  if (start == std::string::npos) return words;
  std::string word;
  for (std::size_t i = start; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '#') break;
    if (c == ' ' || c == '\t' || c == '\v') {
      if (!word.empty()) words.push_back(word);
      word.clear();
    } else {
      word.push_back(c);
    }
  }
  if (!word.empty()) words.push_back(word);
  return words;
}

// The values of a v, vt or vn line (`text` after the keyword) as assimp
// counts them: words split at spaces and tabs only, up to a word starting
// with '#' (a '#' inside a word does not end the line for it).
std::vector<std::string> obj_values(const std::string& text) {
  std::vector<std::string> words;
  std::string word;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    const char c = i < text.size() ? text[i] : ' ';
    if (c == ' ' || c == '\t') {
      if (!word.empty()) {
        if (word[0] == '#') break;
        words.push_back(word);
      }
      word.clear();
    } else {
      word.push_back(c);
    }
  }
  return words;
}

// A coordinate as assimp counts one (it starts with a digit, '+' or '-')
// that is also a whole, finite number.
bool obj_number(const std::string& word, double& value) {
  const char c = word[0];
  if (!((c >= '0' && c <= '9') || c == '+' || c == '-')) return false;
  char* end = nullptr;
  value = std::strtod(word.c_str(), &end);
  return end == word.c_str() + word.size() && std::isfinite(value);
}

// An index as assimp's face parser reads it (atoi, then skipping as many
// characters as the value has digits): '-'? [1-9][0-9]{0,8}.
bool obj_index(const std::string& text, long& value) {
  std::size_t start = text.size() > 0 && text[0] == '-' ? 1 : 0;
  const std::size_t digits = text.size() - start;
  if (digits == 0 || digits > 9 || text[start] == '0') return false;
  for (std::size_t i = start; i < text.size(); ++i)
    if (text[i] < '0' || text[i] > '9') return false;
  value = std::strtol(text.c_str(), nullptr, 10);
  return true;
}

enum Kind { kVertex = 0, kTexture = 1, kNormal = 2 };
const char* const kKindName[] = {"vertex", "texture coordinate", "normal"};
const char* const kKindLine[] = {"v", "vt", "vn"};

}  // namespace

void check_obj_structure(const std::string& bytes, const std::string& source) {
  const std::vector<std::string> lines = obj_lines(bytes);
  std::array<long, 3> count{0, 0, 0};  // defined so far, per kind
  // The largest positive index per kind and the line it is on (checked
  // against the final counts: assimp resolves them after the whole file).
  std::array<long, 3> max_index{0, 0, 0};
  std::array<std::size_t, 3> max_line{0, 0, 0};
  for (std::size_t n = 0; n < lines.size(); ++n) {
    std::string line = lines[n];
    // assimp skips a UTF-8 byte order mark at the start of the file only.
    if (n == 0 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);
    if (line.empty()) continue;
    const std::string where = "line " + std::to_string(n + 1);
    if (line.compare(0, 6, "cstype") == 0)
      throw Error(source,
                  where + ": free-form geometry (cstype) is not supported");
    const char first = line[0];
    if (first == 'v') {
      int kind = -1;
      std::size_t skip = 1;
      if (line.size() > 1 && (line[1] == ' ' || line[1] == '\t')) {
        kind = kVertex;
      } else if (line.size() > 1 && line[1] == 't') {
        kind = kTexture;
        skip = 2;
      } else if (line.size() > 1 && line[1] == 'n') {
        kind = kNormal;
        skip = 2;
      }
      if (kind < 0) continue;  // vp and others: ignored by assimp
      const std::vector<std::string> words = obj_values(line.substr(skip));
      std::vector<double> values;
      for (const std::string& w : words) {
        double v = 0.0;
        if (!obj_number(w, v))
          throw Error(source, where + ": '" + w + "' in a '" + kKindLine[kind] +
                                  "' line is not a number");
        values.push_back(v);
      }
      const std::size_t k = values.size();
      const bool ok = kind == kVertex    ? (k == 3 || k == 4 || k == 6)
                      : kind == kTexture ? (k == 2 || k == 3)
                                         : k == 3;
      if (!ok)
        throw Error(source, where + ": a '" + kKindLine[kind] + "' line with " +
                                std::to_string(k) + " values (expected " +
                                (kind == kVertex    ? "3, 4 or 6"
                                 : kind == kTexture ? "2 or 3"
                                                    : "3") +
                                ")");
      if (kind == kVertex && k == 4 && values[3] == 0.0)
        throw Error(source, where + ": a homogeneous vertex with w = 0");
      ++count[kind];
      continue;
    }
    if (first != 'f' && first != 'l' && first != 'p') continue;
    // assimp takes any line starting with f, l or p for a face, line or
    // point statement.
    const std::vector<std::string> corners = obj_corners(line);
    if (corners.empty()) continue;  // an empty statement, ignored
    if (first == 'l' && corners.size() < 2)
      throw Error(source, where + ": a line element with one corner");
    int shape = -1;  // bit 0: texture index, bit 1: normal index
    for (const std::string& corner : corners) {
      std::array<std::string, 3> part;
      int parts = 0;
      std::size_t from = 0;
      while (parts < 3) {
        const std::size_t slash = corner.find('/', from);
        part[parts++] =
            corner.substr(from, slash == std::string::npos ? std::string::npos
                                                           : slash - from);
        if (slash == std::string::npos) break;
        from = slash + 1;
        if (parts == 3)
          throw Error(source, where + ": corner '" + corner +
                                  "' has more than three indices");
      }
      const bool texture = parts >= 2 && !part[1].empty();
      const bool normal = parts == 3;
      if ((parts == 2 && part[1].empty()) || (parts == 3 && part[2].empty()))
        throw Error(source, where + ": corner '" + corner + "' ends in a '/'");
      const int this_shape = (texture ? 1 : 0) | (normal ? 2 : 0);
      if (shape >= 0 && this_shape != shape)
        throw Error(source, where + ": corners of different forms ('" +
                                corners[0] + "', '" + corner + "')");
      shape = this_shape;
      for (int kind = kVertex; kind <= kNormal; ++kind) {
        if ((kind == kTexture && !texture) || (kind == kNormal && !normal))
          continue;
        long index = 0;
        if (!obj_index(part[kind], index))
          throw Error(source, where + ": '" + part[kind] + "' in corner '" +
                                  corner + "' is not a " + kKindName[kind] +
                                  " index");
        // Without texture coordinates so far, assimp reads the second index
        // as a normal index: such a face means something else to it.
        if (kind == kTexture && count[kTexture] == 0)
          throw Error(source, where +
                                  ": a texture coordinate index before any "
                                  "'vt' line");
        if (index < 0) {
          if (count[kind] + index < 0)
            throw Error(source,
                        where + ": relative " + kKindName[kind] + " index " +
                            std::to_string(index) + " with only " +
                            std::to_string(count[kind]) + " defined above");
        } else if (index > max_index[kind]) {
          max_index[kind] = index;
          max_line[kind] = n + 1;
        }
      }
    }
  }
  for (int kind = kVertex; kind <= kNormal; ++kind)
    if (max_index[kind] > count[kind])
      throw Error(source, "line " + std::to_string(max_line[kind]) + ": " +
                              kKindName[kind] + " index " +
                              std::to_string(max_index[kind]) +
                              " but the file has " +
                              std::to_string(count[kind]) + " " +
                              kKindLine[kind] + " lines");
}

namespace {

// A decimal number as assimp's fast_atoreal_move reads it whole:
// [+-]? (digits [. digits?] | . digits) ([eE] [+-]? digits)?.
bool stl_number(const std::string& w) {
  std::size_t i = 0;
  if (i < w.size() && (w[i] == '+' || w[i] == '-')) ++i;
  std::size_t digits = 0;
  while (i < w.size() && w[i] >= '0' && w[i] <= '9') ++i, ++digits;
  if (i < w.size() && w[i] == '.') {
    ++i;
    while (i < w.size() && w[i] >= '0' && w[i] <= '9') ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < w.size() && (w[i] == 'e' || w[i] == 'E')) {
    ++i;
    if (i < w.size() && (w[i] == '+' || w[i] == '-')) ++i;
    std::size_t exponent = 0;
    while (i < w.size() && w[i] >= '0' && w[i] <= '9') ++i, ++exponent;
    if (exponent == 0) return false;
  }
  return i == w.size();
}

// The ASCII STL grammar, one statement a line: "solid [name]", per facet
// "facet normal x y z", "outer loop", three "vertex x y z", "endloop",
// "endfacet", then "endsolid [name]"; more solids may follow. assimp's
// parser skips words it does not know and throws when a solid ends with a
// vertex count that is not a multiple of 3, fewer normals than corners or
// no corners at all, or when a number does not parse; it leaks the mesh
// it is building then (found by fuzzing: "vert^x" for "vertex").
void check_ascii_stl(const std::string& bytes, const std::string& source) {
  if (bytes.find('\0') != std::string::npos)
    throw Error(source, "ASCII STL with a NUL byte");
  enum State { kSolid, kFacet, kLoop, kVertex, kEndLoop, kEndFacet };
  State state = kSolid;
  int vertices = 0;    // of the current facet
  long facets = 0;     // of the current solid
  bool ended = false;  // an endsolid was seen, nothing open
  std::size_t start = 0;
  for (std::size_t n = 1; start < bytes.size(); ++n) {
    std::size_t end = bytes.find('\n', start);
    if (end == std::string::npos) end = bytes.size();
    std::string line = bytes.substr(start, end - start);
    start = end + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::vector<std::string> w;
    std::string word;
    for (std::size_t i = 0; i <= line.size(); ++i) {
      const char c = i < line.size() ? line[i] : ' ';
      if (c == ' ' || c == '\t') {
        if (!word.empty()) w.push_back(word);
        word.clear();
      } else {
        word.push_back(c);
      }
    }
    if (w.empty()) continue;
    const std::string where = "line " + std::to_string(n);
    auto numbers = [&](std::size_t from) {
      if (w.size() != from + 3)
        throw Error(source, where + ": expected '" + w[0] +
                                (from == 2 ? " normal" : "") +
                                "' and three numbers");
      for (std::size_t i = from; i < w.size(); ++i)
        if (!stl_number(w[i]))
          throw Error(source, where + ": '" + w[i] + "' is not a number");
    };
    switch (state) {
      case kSolid:
        // assimp keeps the word after "solid" as the name, up to 1024 bytes.
        if (w[0].compare(0, 5, "solid") != 0)
          throw Error(source, where + ": expected 'solid'");
        if (line.size() > 1000)
          throw Error(source, where + ": a 'solid' line of " +
                                  std::to_string(line.size()) + " bytes");
        facets = 0;
        ended = false;
        state = kFacet;
        break;
      case kFacet:
        if (w[0] == "endsolid") {
          if (facets == 0)
            throw Error(source, where + ": a solid without facets");
          ended = true;
          state = kSolid;
          break;
        }
        if (w[0] != "facet" || w.size() < 2 || w[1] != "normal")
          throw Error(source,
                      where + ": expected 'facet normal' or 'endsolid'");
        numbers(2);
        state = kLoop;
        break;
      case kLoop:
        if (w.size() != 2 || w[0] != "outer" || w[1] != "loop")
          throw Error(source, where + ": expected 'outer loop'");
        vertices = 0;
        state = kVertex;
        break;
      case kVertex:
        if (w[0] != "vertex")
          throw Error(source, where + ": expected 'vertex' (corner " +
                                  std::to_string(vertices + 1) + " of 3)");
        numbers(1);
        if (++vertices == 3) state = kEndLoop;
        break;
      case kEndLoop:
        if (w.size() != 1 || w[0] != "endloop")
          throw Error(source, where + ": expected 'endloop' after 3 corners");
        state = kEndFacet;
        break;
      case kEndFacet:
        if (w.size() != 1 || w[0] != "endfacet")
          throw Error(source, where + ": expected 'endfacet'");
        ++facets;
        state = kFacet;
        break;
    }
  }
  if (!ended || state != kSolid)
    throw Error(source,
                "truncated ASCII STL: no 'endsolid' after the last "
                "facet");
}

}  // namespace

void check_stl_structure(const std::string& bytes, const std::string& source) {
  // assimp converts text files by their byte order mark before it tells
  // binary from ASCII, without adjusting the size it then reads (a UTF-8
  // BOM removes 3 bytes of a binary STL; the UTF-32 BE swap writes past
  // the buffer). Such files are refused.
  for (const char* bom : {"\xEF\xBB\xBF", "\xFF\xFE", "\xFE\xFF"})
    if (bytes.compare(0, std::strlen(bom), bom) == 0)
      throw Error(source, "STL starting with a text byte order mark");
  if (bytes.compare(0, 4, std::string("\0\0\xFE\xFF", 4)) == 0)
    throw Error(source, "STL starting with a text byte order mark");
  const std::uint64_t size = bytes.size();
  if (size >= 84) {
    std::uint32_t triangles = 0;
    std::memcpy(&triangles, bytes.data() + 80, sizeof triangles);  // LE host
    const std::uint64_t needed = 84 + 50 * std::uint64_t{triangles};
    if (needed == size) return;  // a binary STL
    // assimp's test, in 32 bits: it would take this file for binary and
    // read `triangles` records from it.
    if (static_cast<std::uint32_t>(needed) == static_cast<std::uint32_t>(size))
      throw Error(source, "binary STL of " + std::to_string(triangles) +
                              " triangles needs " + std::to_string(needed) +
                              " bytes, the file has " + std::to_string(size));
  }
  std::size_t i = 0;
  while (i < bytes.size() && (bytes[i] == ' ' || bytes[i] == '\t')) ++i;
  if (bytes.compare(i, 5, "solid") == 0 && i + 5 < bytes.size()) {
    check_ascii_stl(bytes, source);
    return;
  }
  if (size < 84)
    throw Error(source, "not an STL file: " + std::to_string(size) +
                            " bytes, too short for a binary STL (84 bytes "
                            "and more), and no ASCII 'solid' line");
  std::uint32_t triangles = 0;
  std::memcpy(&triangles, bytes.data() + 80, sizeof triangles);
  throw Error(source, "not an STL file: a binary STL of " +
                          std::to_string(triangles) + " triangles is " +
                          std::to_string(84 + 50 * std::uint64_t{triangles}) +
                          " bytes, this one " + std::to_string(size) +
                          ", and it has no ASCII 'solid' line");
}

}  // namespace ts
