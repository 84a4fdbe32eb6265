#include "io/tfield.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/parse.h"
#include "io/open_input.h"

namespace ts {

namespace {

static_assert(sizeof(float) == 4 && std::numeric_limits<float>::is_iec559,
              ".tfield stores IEEE-754 binary32 floats");

constexpr int kVersion = 1;
constexpr const char* kDataLine = "DATA float32_le";

// The two files of this layout: a .tfield (tensor field, channels t11 t12,
// 1..N frames) and a .vfield (vector field, channels vx vy, one frame).
// Header and payload are the same; the magic and the channel names differ,
// so that a reader of one never takes the other for its own.
struct Layout {
  const char* magic;        // what line 1 starts with
  const char* description;  // the rest of line 1
  const char* extension;    // for messages
  const char* c0;           // channel names
  const char* c1;
};
constexpr Layout kTensorLayout{"# TFIELD", " tensor field (tensorscan)",
                               ".tfield", "t11", "t12"};
constexpr Layout kVectorLayout{"# VFIELD", " vector field (tensorscan)",
                               ".vfield", "vx", "vy"};
// A header line longer than this is not a .tfield header (it protects the
// reader from slurping a whole binary file as one "line"). The TIMES line of
// 100k frames still fits.
constexpr std::size_t kMaxHeaderLine = std::size_t{4} << 20;
// Payload read granularity (bytes).
constexpr std::size_t kReadChunk = std::size_t{1} << 24;

// Floats are packed into little-endian bytes with shifts, not memcpy, so the
// same code is correct on big-endian hosts (and is the code tested here).
void pack_le(const std::vector<float>& values, std::vector<char>& bytes) {
  bytes.resize(values.size() * 4);
  for (std::size_t k = 0; k < values.size(); ++k) {
    std::uint32_t u;
    std::memcpy(&u, &values[k], 4);
    bytes[4 * k + 0] = static_cast<char>(u & 0xffu);
    bytes[4 * k + 1] = static_cast<char>((u >> 8) & 0xffu);
    bytes[4 * k + 2] = static_cast<char>((u >> 16) & 0xffu);
    bytes[4 * k + 3] = static_cast<char>((u >> 24) & 0xffu);
  }
}

void unpack_le(const std::vector<char>& bytes, std::vector<float>& values) {
  values.resize(bytes.size() / 4);
  const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
  for (std::size_t k = 0; k < values.size(); ++k) {
    const std::uint32_t u = std::uint32_t{b[4 * k]} |
                            (std::uint32_t{b[4 * k + 1]} << 8) |
                            (std::uint32_t{b[4 * k + 2]} << 16) |
                            (std::uint32_t{b[4 * k + 3]} << 24);
    std::memcpy(&values[k], &u, 4);
  }
}

// Throws unless every value of a channel is finite: a NaN or infinity in a
// tensor field has no direction and would poison every later stage.
void check_finite(const std::vector<float>& values, const GridGeometry& grid,
                  std::size_t frame, const char* channel,
                  const std::string& source) {
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (!std::isfinite(values[k])) {
      const std::size_t w = static_cast<std::size_t>(grid.width);
      throw Error(source, "frame " + std::to_string(frame) + " channel " +
                              channel + " cell (" + std::to_string(k % w) +
                              ", " + std::to_string(k / w) +
                              ") is not a finite number");
    }
  }
}

void write_frames(std::ostream& out, const TensorField& field,
                  const std::string& source, const Layout& layout) {
  field.validate(source);
  if (field.provenance.find_first_of("\r\n") != std::string::npos)
    throw Error(source, "provenance must be a single line");
  for (std::size_t f = 0; f < field.frames.size(); ++f) {
    check_finite(field.frames[f].t11, field.grid, f, layout.c0, source);
    check_finite(field.frames[f].t12, field.grid, f, layout.c1, source);
  }

  const GridGeometry& g = field.grid;
  out << layout.magic << layout.description << "\n"
      << "VERSION " << kVersion << "\n"
      << "WIDTH " << g.width << "\n"
      << "HEIGHT " << g.height << "\n"
      << "RESOLUTION " << format_double(g.resolution) << "\n"
      << "ORIGIN " << format_double(g.origin.x()) << " "
      << format_double(g.origin.y()) << "\n"
      << "FRAMES " << field.frames.size() << "\n"
      << "TIMES";
  for (double t : field.times) out << " " << format_double(t);
  out << "\n"
      << "CHANNELS " << layout.c0 << " " << layout.c1 << "\n"
      << "PROVENANCE " << field.provenance << "\n"
      << kDataLine << "\n";

  std::vector<char> bytes;
  for (const TensorFrame& frame : field.frames) {
    for (const std::vector<float>* channel : {&frame.t11, &frame.t12}) {
      pack_le(*channel, bytes);
      out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    }
  }
  if (!out) throw Error(source, "write failed");
}

// Reads one '\n'-terminated header line (without the newline). Returns false
// at end of stream before any character.
bool read_line(std::istream& in, std::string& line, const std::string& source,
               int line_no) {
  line.clear();
  char c;
  while (in.get(c)) {
    if (c == '\n') return true;
    line.push_back(c);
    if (line.size() > kMaxHeaderLine)
      throw Error(source, "line " + std::to_string(line_no) +
                              ": header line too long (binary data where the "
                              "header was expected?)");
  }
  return !line.empty();
}

// Splits a header line into its key and value and checks the key.
std::string expect_key(std::istream& in, const std::string& key,
                       const std::string& usage, const std::string& source,
                       int& line_no) {
  ++line_no;
  std::string line;
  if (!read_line(in, line, source, line_no))
    throw Error(source, "line " + std::to_string(line_no) +
                            ": header ends early, expected '" + key + " " +
                            usage + "'");
  const std::size_t space = line.find(' ');
  const std::string found = line.substr(0, space);
  if (found != key)
    throw Error(source, "line " + std::to_string(line_no) + ": expected '" +
                            key + " " + usage + "', got '" +
                            line.substr(0, 60) + "'");
  return space == std::string::npos ? std::string() : line.substr(space + 1);
}

long positive_int(const std::string& text, const std::string& source,
                  int line_no, const std::string& key, long max) {
  const long v =
      parse_int(text, source, key + " (line " + std::to_string(line_no) + ")");
  if (v <= 0 || v > max)
    throw Error(source, "line " + std::to_string(line_no) + ": " + key +
                            " must be in 1.." + std::to_string(max) + ", got " +
                            std::to_string(v));
  return v;
}

TensorField read_frames(std::istream& in, const std::string& source,
                        const Layout& layout) {
  int line_no = 1;
  std::string line;
  if (!read_line(in, line, source, line_no) ||
      line.compare(0, std::strlen(layout.magic), layout.magic) != 0) {
    const Layout& other =
        &layout == &kTensorLayout ? kVectorLayout : kTensorLayout;
    if (line.compare(0, std::strlen(other.magic), other.magic) == 0)
      throw Error(source, std::string("a") + other.description + " (" +
                              other.extension + "), not a" +
                              layout.description);
    throw Error(source, std::string("not a ") + layout.extension +
                            " file (line 1 must start with '" + layout.magic +
                            "')");
  }

  const std::string version_text =
      expect_key(in, "VERSION", "<n>", source, line_no);
  const long version = parse_int(version_text, source, "VERSION (line 2)");
  if (version != kVersion)
    throw Error(source, std::string("unsupported ") + layout.extension +
                            " version " + std::to_string(version) +
                            " (this build reads version " +
                            std::to_string(kVersion) + ")");

  TensorField field;
  GridGeometry& g = field.grid;
  const long max_side = std::numeric_limits<int>::max();
  g.width = static_cast<int>(
      positive_int(expect_key(in, "WIDTH", "<cells>", source, line_no), source,
                   line_no, "WIDTH", max_side));
  g.height = static_cast<int>(
      positive_int(expect_key(in, "HEIGHT", "<cells>", source, line_no), source,
                   line_no, "HEIGHT", max_side));
  g.resolution = parse_double(
      expect_key(in, "RESOLUTION", "<metres per cell>", source, line_no),
      source, "RESOLUTION (line " + std::to_string(line_no) + ")");
  if (!(g.resolution > 0.0))
    throw Error(source, "line " + std::to_string(line_no) +
                            ": RESOLUTION must be positive");

  const std::vector<std::string> origin =
      split_whitespace(expect_key(in, "ORIGIN", "<x> <y>", source, line_no));
  if (origin.size() != 2)
    throw Error(source, "line " + std::to_string(line_no) +
                            ": ORIGIN needs 2 numbers (x y in metres), got " +
                            std::to_string(origin.size()));
  const std::string origin_what =
      "ORIGIN (line " + std::to_string(line_no) + ")";
  g.origin = Eigen::Vector2d(parse_double(origin[0], source, origin_what),
                             parse_double(origin[1], source, origin_what));

  const long frames =
      positive_int(expect_key(in, "FRAMES", "<count>", source, line_no), source,
                   line_no, "FRAMES", 1000000);

  const std::vector<std::string> times = split_whitespace(
      expect_key(in, "TIMES", "<t0> <t1> ...", source, line_no));
  if (times.size() != static_cast<std::size_t>(frames))
    throw Error(source, "line " + std::to_string(line_no) + ": FRAMES is " +
                            std::to_string(frames) + " but TIMES lists " +
                            std::to_string(times.size()) + " values");
  const int times_line = line_no;
  for (const std::string& t : times)
    field.times.push_back(parse_double(
        t, source, "TIMES (line " + std::to_string(line_no) + ")"));

  const std::string want = std::string(layout.c0) + " " + layout.c1;
  const std::vector<std::string> channels =
      split_whitespace(expect_key(in, "CHANNELS", want, source, line_no));
  if (channels != std::vector<std::string>{layout.c0, layout.c1})
    throw Error(source, "line " + std::to_string(line_no) +
                            ": CHANNELS must be exactly '" + want + "'");

  field.provenance = expect_key(in, "PROVENANCE", "<text>", source, line_no);

  const std::string data =
      expect_key(in, "DATA", "float32_le", source, line_no);
  if (data != "float32_le")
    throw Error(source, "line " + std::to_string(line_no) +
                            ": DATA must be 'float32_le', got '" + data + "'");

  // Frame times must be usable before the (possibly large) payload is read.
  for (std::size_t k = 0; k < field.times.size(); ++k)
    if (k > 0 && field.times[k] < field.times[k - 1])
      throw Error(source,
                  "line " + std::to_string(times_line) + ": TIMES decrease");

  const std::uint64_t cells = g.size();
  const std::uint64_t per_channel = cells * 4;
  if (per_channel / 4 != cells ||
      per_channel > std::numeric_limits<std::uint64_t>::max() / 2 /
                        static_cast<std::uint64_t>(frames))
    throw Error(source, "header announces a payload too large to address");
  const std::uint64_t expected =
      per_channel * 2 * static_cast<std::uint64_t>(frames);
  const std::string shape =
      std::to_string(g.width) + "x" + std::to_string(g.height) +
      " cells x 2 channels x " + std::to_string(frames) + " frames x 4 bytes";

  // On a seekable stream compare sizes before allocating anything.
  const std::streampos start = in.tellg();
  if (start != std::streampos(-1)) {
    in.seekg(0, std::ios::end);
    const std::streampos end = in.tellg();
    in.seekg(start);
    if (end != std::streampos(-1) && in) {
      const std::uint64_t available = static_cast<std::uint64_t>(end - start);
      if (available < expected)
        throw Error(source, "payload truncated: expected " +
                                std::to_string(expected) + " bytes (" + shape +
                                ") after the header, found " +
                                std::to_string(available));
      if (available > expected)
        throw Error(source, "payload has " +
                                std::to_string(available - expected) +
                                " trailing bytes after the " +
                                std::to_string(expected) +
                                " bytes the header announces (" + shape + ")");
    }
  }
  in.clear();

  field.frames.resize(static_cast<std::size_t>(frames));
  std::vector<char> bytes;
  std::uint64_t got = 0;
  for (long f = 0; f < frames; ++f) {
    TensorFrame& frame = field.frames[static_cast<std::size_t>(f)];
    for (std::vector<float>* channel : {&frame.t11, &frame.t12}) {
      // Read in bounded chunks so that a lying header on a pipe cannot make
      // us allocate more than the data that actually arrives.
      bytes.clear();
      while (bytes.size() < per_channel) {
        const std::size_t old = bytes.size();
        const std::size_t chunk = static_cast<std::size_t>(
            std::min<std::uint64_t>(per_channel - old, kReadChunk));
        bytes.resize(old + chunk);
        in.read(bytes.data() + old, static_cast<std::streamsize>(chunk));
        const auto n = static_cast<std::size_t>(in.gcount());
        got += n;
        if (n != chunk)
          throw Error(source, "payload truncated: expected " +
                                  std::to_string(expected) + " bytes (" +
                                  shape + ") after the header, found " +
                                  std::to_string(got));
      }
      unpack_le(bytes, *channel);
    }
    check_finite(frame.t11, g, static_cast<std::size_t>(f), layout.c0, source);
    check_finite(frame.t12, g, static_cast<std::size_t>(f), layout.c1, source);
  }
  if (in.peek() != std::char_traits<char>::eof())
    throw Error(source, "payload has trailing bytes after the " +
                            std::to_string(expected) +
                            " bytes the header announces (" + shape + ")");
  field.validate(source);
  return field;
}

// A vector field as the one-frame container of the layout.
TensorField as_frames(const VectorField& field, const std::string& source) {
  field.validate(source);
  TensorField f;
  f.grid = field.grid;
  f.times = {field.time};
  f.frames = {TensorFrame{field.vx, field.vy}};
  f.provenance = field.provenance;
  return f;
}

}  // namespace

void write_tfield(std::ostream& out, const TensorField& field,
                  const std::string& source) {
  write_frames(out, field, source, kTensorLayout);
}

void write_tfield(const std::string& path, const TensorField& field) {
  write_atomic(path, [&](std::ostream& out) {
    write_frames(out, field, path, kTensorLayout);
  });
}

TensorField read_tfield(std::istream& in, const std::string& source) {
  return read_frames(in, source, kTensorLayout);
}

TensorField read_tfield(const std::string& path) {
  std::ifstream in = open_input(path);
  return read_tfield(in, path);
}

void write_vfield(std::ostream& out, const VectorField& field,
                  const std::string& source) {
  write_frames(out, as_frames(field, source), source, kVectorLayout);
}

void write_vfield(const std::string& path, const VectorField& field) {
  const TensorField f = as_frames(field, path);
  write_atomic(path, [&](std::ostream& out) {
    write_frames(out, f, path, kVectorLayout);
  });
}

VectorField read_vfield(std::istream& in, const std::string& source) {
  TensorField f = read_frames(in, source, kVectorLayout);
  if (f.frames.size() != 1)
    throw Error(source, "a .vfield holds exactly one frame, this one has " +
                            std::to_string(f.frames.size()));
  VectorField v;
  v.grid = f.grid;
  v.time = f.times[0];
  v.vx = std::move(f.frames[0].t11);
  v.vy = std::move(f.frames[0].t12);
  v.provenance = std::move(f.provenance);
  return v;
}

VectorField read_vfield(const std::string& path) {
  std::ifstream in = open_input(path);
  return read_vfield(in, path);
}

}  // namespace ts
