#include "io/tfield.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstring>
#include <random>
#include <sstream>

#include "core/error.h"
#include "support/test_support.h"

namespace ts {
namespace {

using testing::TempDir;

// Runs `f`, expects a ts::Error whose file is `file` and whose message holds
// `part`, and returns the message.
template <typename F>
std::string expect_error(F&& f, const std::string& file,
                         const std::string& part) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), file);
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos)
        << "message: " << e.what() << "\nexpected to contain: " << part;
    return e.what();
  }
  ADD_FAILURE() << "expected a ts::Error containing '" << part << "'";
  return "";
}

// A 7 x 5 field of three frames with pseudo-random values (fixed seed) plus
// a few awkward floats, on a grid whose doubles do not print short.
TensorField sample_field() {
  GridGeometry g;
  g.width = 7;
  g.height = 5;
  g.resolution = 0.1 + 0.2;  // 0.30000000000000004
  g.origin = Eigen::Vector2d(-1.0 / 3.0, 2.0e-7 + 12345.678);
  TensorField f = TensorField::zeros(g, 3);
  f.times = {0.0, 0.4, 4.0 / 3.0};
  f.provenance = "field-build 0.1.0 d_s=0.2 sigma=0.5 input=floor.yaml";
  std::mt19937 rng(20171127);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (TensorFrame& frame : f.frames) {
    for (float& v : frame.t11) v = u(rng);
    for (float& v : frame.t12) v = u(rng) * 1e3f;
  }
  f.frames[0].t11[0] = -0.0f;
  f.frames[0].t11[1] = FLT_MIN;
  f.frames[0].t11[2] = FLT_MAX;
  f.frames[1].t12[34] = 1e-40f;  // subnormal
  return f;
}

void expect_same_bits(const std::vector<float>& a,
                      const std::vector<float>& b) {
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)), 0);
}

void expect_same_field(const TensorField& a, const TensorField& b) {
  EXPECT_EQ(a.grid.width, b.grid.width);
  EXPECT_EQ(a.grid.height, b.grid.height);
  EXPECT_EQ(a.grid.resolution, b.grid.resolution);  // exact
  EXPECT_EQ(a.grid.origin.x(), b.grid.origin.x());
  EXPECT_EQ(a.grid.origin.y(), b.grid.origin.y());
  EXPECT_EQ(a.times, b.times);
  EXPECT_EQ(a.provenance, b.provenance);
  ASSERT_EQ(a.frames.size(), b.frames.size());
  for (std::size_t k = 0; k < a.frames.size(); ++k) {
    expect_same_bits(a.frames[k].t11, b.frames[k].t11);
    expect_same_bits(a.frames[k].t12, b.frames[k].t12);
  }
}

std::string to_bytes(const TensorField& f) {
  std::ostringstream out;
  write_tfield(out, f);
  return out.str();
}

// Byte count of the text header (everything up to and including DATA).
std::size_t header_size(const std::string& bytes) {
  const std::string data = "\nDATA float32_le\n";
  return bytes.find(data) + data.size();
}

// A stream that cannot seek (like a pipe), to test the reader's
// chunked path that cannot compare sizes up front.
class PipeBuf : public std::streambuf {
 public:
  explicit PipeBuf(std::string data) : data_(std::move(data)) {
    setg(data_.data(), data_.data(), data_.data() + data_.size());
  }
  // seekoff / seekpos keep std::streambuf's defaults: they fail.

 private:
  std::string data_;
};

TensorField read_from_pipe(const std::string& bytes) {
  PipeBuf buf(bytes);
  std::istream in(&buf);
  return read_tfield(in, "pipe");
}

TensorField read_from_string(const std::string& bytes) {
  std::istringstream in(bytes);
  return read_tfield(in, "mem");
}

TEST(Tfield, RoundTripIsExact) {
  TempDir dir;
  const std::string path = dir.file("seq.tfield");
  const TensorField f = sample_field();
  write_tfield(path, f);
  EXPECT_EQ(testing::list_dir(dir.path()),
            std::vector<std::string>{"seq.tfield"});  // no temp file left
  const TensorField back = read_tfield(path);
  expect_same_field(f, back);
  EXPECT_TRUE(std::signbit(back.frames[0].t11[0]));  // -0 stays -0

  // Byte-identical on a second write, and the stream writer agrees.
  const std::string bytes = testing::read_file(path);
  EXPECT_EQ(bytes, to_bytes(f));
  EXPECT_EQ(bytes, to_bytes(back));
  EXPECT_EQ(bytes.size(), header_size(bytes) + 7u * 5u * 2u * 3u * 4u);
  expect_same_field(f, read_from_pipe(bytes));
}

TEST(Tfield, HeaderIsReadableText) {
  TensorField f = TensorField::zeros(GridGeometry{3, 2, 0.05, {1.5, -2}}, 2);
  f.times = {0.0, 0.4};
  f.provenance = "tool 1.0 a=b";
  const std::string bytes = to_bytes(f);
  EXPECT_EQ(bytes.substr(0, header_size(bytes)),
            "# TFIELD tensor field (tensorscan)\n"
            "VERSION 1\n"
            "WIDTH 3\n"
            "HEIGHT 2\n"
            "RESOLUTION 0.05\n"
            "ORIGIN 1.5 -2\n"
            "FRAMES 2\n"
            "TIMES 0 0.4\n"
            "CHANNELS t11 t12\n"
            "PROVENANCE tool 1.0 a=b\n"
            "DATA float32_le\n");
}

TEST(Tfield, PayloadIsLittleEndianFrameChannelRowMajor) {
  // 2 x 2 grid, 1 frame: t11 = cells (0,0) (1,0) (0,1) (1,1) then t12.
  TensorField f = TensorField::zeros(GridGeometry{2, 2, 1.0, {0, 0}}, 1);
  f.frames[0].t11 = {1.0f, 2.0f, -1.0f, 0.5f};
  f.frames[0].t12 = {0.0f, -2.0f, 0.25f, 3.0f};
  const std::string bytes = to_bytes(f);
  const std::string payload = bytes.substr(header_size(bytes));
  const unsigned char expected[] = {
      0x00, 0x00, 0x80, 0x3f, 0x00, 0x00, 0x00, 0x40,  // 1, 2
      0x00, 0x00, 0x80, 0xbf, 0x00, 0x00, 0x00, 0x3f,  // -1, 0.5
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xc0,  // 0, -2
      0x00, 0x00, 0x80, 0x3e, 0x00, 0x00, 0x40, 0x40,  // 0.25, 3
  };
  ASSERT_EQ(payload.size(), sizeof(expected));
  EXPECT_EQ(std::memcmp(payload.data(), expected, sizeof(expected)), 0);
}

TEST(Tfield, TruncatedPayloadSaysExpectedAndFound) {
  const std::string bytes = to_bytes(sample_field());
  const std::string cut = bytes.substr(0, bytes.size() - 6);
  // 7*5 cells * 2 channels * 3 frames * 4 bytes = 840.
  expect_error([&] { read_from_string(cut); }, "mem", "expected 840 bytes");
  expect_error([&] { read_from_string(cut); }, "mem", "found 834");
  expect_error([&] { read_from_pipe(cut); }, "pipe", "found 834");

  TempDir dir;
  testing::write_file(dir.file("cut.tfield"), cut);
  expect_error([&] { read_tfield(dir.file("cut.tfield")); },
               dir.file("cut.tfield"), "payload truncated");
}

TEST(Tfield, TrailingBytesAreRejected) {
  const std::string bytes = to_bytes(sample_field()) + "xyz";
  expect_error([&] { read_from_string(bytes); }, "mem", "3 trailing bytes");
  expect_error([&] { read_from_pipe(bytes); }, "pipe", "trailing bytes");
}

TEST(Tfield, FrameCountMustMatchPayload) {
  // The header says 3 frames but only 2 frames of data follow.
  TensorField two = sample_field();
  two.frames.pop_back();
  two.times.pop_back();
  std::string bytes = to_bytes(two);
  const std::string from = "FRAMES 2\nTIMES 0 0.4\n";
  const std::size_t at = bytes.find(from);
  ASSERT_NE(at, std::string::npos);
  bytes.replace(at, from.size(), "FRAMES 3\nTIMES 0 0.4 1\n");
  expect_error([&] { read_from_string(bytes); }, "mem", "expected 840 bytes");
  expect_error([&] { read_from_string(bytes); }, "mem", "found 560");
}

// Replaces the first occurrence of `from` in the header of a valid file.
std::string mutate(const std::string& from, const std::string& to) {
  std::string bytes = to_bytes(sample_field());
  const std::size_t at = bytes.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) bytes.replace(at, from.size(), to);
  return bytes;
}

TEST(Tfield, HeaderErrorsNameLineAndProblem) {
  struct Case {
    std::string from, to, message;
  };
  const std::vector<Case> cases = {
      {"# TFIELD", "# PCD v0.7", "not a .tfield file"},
      {"VERSION 1", "VERSION 2", "unsupported .tfield version 2"},
      {"VERSION 1", "VERSION one", "VERSION"},
      {"RESOLUTION 0.30000000000000004\n", "", "line 5: expected 'RESOLUTION"},
      {"PROVENANCE", "COMMENT", "line 10: expected 'PROVENANCE"},
      {"WIDTH 7", "WIDTH 0", "WIDTH must be in 1.."},
      {"HEIGHT 5", "HEIGHT -5", "HEIGHT must be in 1.."},
      {"RESOLUTION 0.30000000000000004", "RESOLUTION 0", "positive"},
      {"RESOLUTION 0.30000000000000004", "RESOLUTION nan", "RESOLUTION"},
      {"ORIGIN -0.3333333333333333 ", "ORIGIN ", "ORIGIN needs 2 numbers"},
      {"FRAMES 3", "FRAMES 0", "FRAMES must be in 1.."},
      {"TIMES 0 0.4 ", "TIMES 0 ", "FRAMES is 3 but TIMES lists 2"},
      {"TIMES 0 0.4", "TIMES 0 -0.4", "TIMES decrease"},
      {"CHANNELS t11 t12", "CHANNELS t12 t11", "exactly 't11 t12'"},
      {"DATA float32_le", "DATA float64_le", "DATA must be 'float32_le'"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.from + " -> " + c.to);
    const std::string bytes = mutate(c.from, c.to);
    expect_error([&] { read_from_string(bytes); }, "mem", c.message);
  }
  expect_error([&] { read_from_string(""); }, "mem", "not a .tfield file");
  expect_error([&] { read_from_string("# TFIELD x\nVERSION 1\nWIDTH 3\n"); },
               "mem", "line 4: header ends early, expected 'HEIGHT");
}

TEST(Tfield, NonFiniteValuesAreRejected) {
  TensorField f = sample_field();
  std::string bytes = to_bytes(f);
  // Cell (3, 2) of frame 1, channel t12: offset of that float in the payload.
  const std::size_t cell = 2 * 7 + 3;
  const std::size_t offset =
      header_size(bytes) + (1 * 2 + 1) * 35 * 4 + cell * 4;
  const unsigned char nan_le[] = {0x00, 0x00, 0xc0, 0x7f};
  bytes.replace(offset, 4, reinterpret_cast<const char*>(nan_le), 4);
  expect_error([&] { read_from_string(bytes); }, "mem",
               "frame 1 channel t12 cell (3, 2) is not a finite number");

  TempDir dir;
  f.frames[2].t11[5] = INFINITY;
  expect_error([&] { write_tfield(dir.file("x.tfield"), f); },
               dir.file("x.tfield"), "frame 2 channel t11 cell (5, 0)");
  EXPECT_TRUE(testing::list_dir(dir.path()).empty());  // nothing written
}

TEST(Tfield, WriterValidatesTheField) {
  TempDir dir;
  const std::string path = dir.file("x.tfield");
  TensorField f = sample_field();
  f.frames[1].t12.pop_back();
  expect_error([&] { write_tfield(path, f); }, path,
               "does not match the grid size");
  f = sample_field();
  f.provenance = "two\nlines";
  expect_error([&] { write_tfield(path, f); }, path, "single line");
  f = sample_field();
  f.times.pop_back();
  expect_error([&] { write_tfield(path, f); }, path, "frame times");
  EXPECT_TRUE(testing::list_dir(dir.path()).empty());

  // A failed write leaves an existing output untouched.
  testing::write_file(path, "old");
  expect_error([&] { write_tfield(path, f); }, path, "frame times");
  EXPECT_EQ(testing::read_file(path), "old");
}

TEST(Tfield, MissingFileAndFolder) {
  TempDir dir;
  expect_error([&] { read_tfield(dir.file("none.tfield")); },
               dir.file("none.tfield"), "cannot open");
  expect_error([&] { read_tfield(dir.path()); }, dir.path(), "folder");
}

TEST(Tfield, EmptyProvenanceRoundTrips) {
  TensorField f = TensorField::zeros(GridGeometry{1, 1, 2.0, {0, 0}}, 1);
  f.frames[0].t11 = {0.75f};
  const TensorField back = read_from_string(to_bytes(f));
  EXPECT_EQ(back.provenance, "");
  EXPECT_EQ(back.frames[0].t11[0], 0.75f);
}

// ---- .vfield: the vector-field files of field-build --kind
// potential|gradient.

// A 6 x 4 vector field with pseudo-random values (fixed seed) and the same
// awkward floats and doubles as sample_field.
VectorField sample_vector_field() {
  VectorField f;
  f.grid.width = 6;
  f.grid.height = 4;
  f.grid.resolution = 0.1 + 0.2;
  f.grid.origin = Eigen::Vector2d(-1.0 / 3.0, 2.0e-7 + 12345.678);
  f.time = 4.0 / 3.0;
  f.provenance = "field-build 0.1.0 kind=\"gradient\" laplace=5point";
  std::mt19937 rng(20171127);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  f.vx.resize(24);
  f.vy.resize(24);
  for (float& v : f.vx) v = u(rng);
  for (float& v : f.vy) v = u(rng) * 1e3f;
  f.vx[0] = -0.0f;
  f.vx[1] = FLT_MIN;
  f.vy[2] = FLT_MAX;
  f.vy[23] = 1e-40f;  // subnormal
  return f;
}

std::string to_vfield_bytes(const VectorField& f) {
  std::ostringstream out;
  write_vfield(out, f);
  return out.str();
}

VectorField read_vfield_string(const std::string& bytes) {
  std::istringstream in(bytes);
  return read_vfield(in, "mem");
}

TEST(Vfield, RoundTripIsBitExact) {
  TempDir dir;
  const std::string path = dir.file("pf.vfield");
  const VectorField f = sample_vector_field();
  write_vfield(path, f);
  EXPECT_EQ(testing::list_dir(dir.path()),
            std::vector<std::string>{"pf.vfield"});  // no temp file left
  const VectorField back = read_vfield(path);
  EXPECT_EQ(back.grid.width, 6);
  EXPECT_EQ(back.grid.height, 4);
  EXPECT_EQ(back.grid.resolution, f.grid.resolution);  // exact doubles
  EXPECT_EQ(back.grid.origin.x(), f.grid.origin.x());
  EXPECT_EQ(back.grid.origin.y(), f.grid.origin.y());
  EXPECT_EQ(back.time, f.time);
  EXPECT_EQ(back.provenance, f.provenance);
  expect_same_bits(f.vx, back.vx);
  expect_same_bits(f.vy, back.vy);
  EXPECT_TRUE(std::signbit(back.vx[0]));  // -0 stays -0

  // The header, then vx then vy, 4 bytes each: 6*4 cells * 2 * 4 = 192.
  const std::string bytes = testing::read_file(path);
  EXPECT_EQ(bytes, to_vfield_bytes(f));
  EXPECT_EQ(bytes, to_vfield_bytes(back));  // a rewrite is byte-identical
  EXPECT_EQ(bytes.size(), header_size(bytes) + 192u);
  EXPECT_EQ(bytes.substr(0, bytes.find('\n') + 1),
            "# VFIELD vector field (tensorscan)\n");
  EXPECT_NE(bytes.find("\nFRAMES 1\nTIMES 1.3333333333333333\n"
                       "CHANNELS vx vy\n"),
            std::string::npos);
  // vx[0] = -0 is the first payload float: 00 00 00 80 little-endian.
  const std::string first = bytes.substr(header_size(bytes), 4);
  EXPECT_EQ(first, std::string("\x00\x00\x00\x80", 4));
}

TEST(Vfield, TensorAndVectorReadersRefuseEachOther) {
  TempDir dir;
  const std::string vpath = dir.file("gf.vfield");
  const std::string tpath = dir.file("key.tfield");
  write_vfield(vpath, sample_vector_field());
  write_tfield(tpath, sample_field());
  const std::string vmsg =
      expect_error([&] { read_tfield(vpath); }, vpath,
                   "a vector field (tensorscan) (.vfield), not a tensor "
                   "field (tensorscan)");
  const std::string tmsg =
      expect_error([&] { read_vfield(tpath); }, tpath,
                   "a tensor field (tensorscan) (.tfield), not a vector "
                   "field (tensorscan)");
  EXPECT_EQ(vmsg.find('\n'), std::string::npos);
  EXPECT_EQ(tmsg.find('\n'), std::string::npos);
  // Other files are "not a .vfield file".
  expect_error([&] { read_vfield_string("P5\n2 2\n255\n"); }, "mem",
               "not a .vfield file (line 1 must start with '# VFIELD')");
}

TEST(Vfield, TruncatedAndMalformedFilesAreRefused) {
  const std::string bytes = to_vfield_bytes(sample_vector_field());
  const std::string cut = bytes.substr(0, bytes.size() - 5);
  expect_error([&] { read_vfield_string(cut); }, "mem",
               "payload truncated: expected 192 bytes");
  expect_error([&] { read_vfield_string(cut); }, "mem", "found 187");
  {
    PipeBuf buf(cut);  // unseekable: the chunked reader notices too
    std::istream in(&buf);
    expect_error([&] { read_vfield(in, "pipe"); }, "pipe", "found 187");
  }
  // Cut inside the header.
  expect_error(
      [&] { read_vfield_string(bytes.substr(0, bytes.find("CHANNELS"))); },
      "mem", "header ends early, expected 'CHANNELS vx vy'");
  expect_error([&] { read_vfield_string(bytes + "z"); }, "mem",
               "1 trailing bytes");

  TempDir dir;
  testing::write_file(dir.file("cut.vfield"), cut);
  expect_error([&] { read_vfield(dir.file("cut.vfield")); },
               dir.file("cut.vfield"), "payload truncated");

  // The tensor channel names or two frames in a VFIELD header.
  std::string swapped = bytes;
  swapped.replace(swapped.find("CHANNELS vx vy"), 14, "CHANNELS t11 t12");
  expect_error([&] { read_vfield_string(swapped); }, "mem",
               "CHANNELS must be exactly 'vx vy'");
  std::string two = bytes;
  const std::string one_frame = "FRAMES 1\nTIMES 1.3333333333333333";
  two.replace(two.find(one_frame), one_frame.size(),
              "FRAMES 2\nTIMES 0 1.3333333333333333");
  two += std::string(192, '\0');  // a second frame of zeros
  expect_error([&] { read_vfield_string(two); }, "mem",
               "a .vfield holds exactly one frame, this one has 2");
}

TEST(Vfield, WriterValidatesTheField) {
  TempDir dir;
  const std::string path = dir.file("x.vfield");
  VectorField f = sample_vector_field();
  f.vy.pop_back();
  expect_error([&] { write_vfield(path, f); }, path,
               "channels do not match the grid size");
  f = sample_vector_field();
  f.vx[7] = NAN;
  expect_error([&] { write_vfield(path, f); }, path,
               "frame 0 channel vx cell (1, 1) is not a finite number");
  EXPECT_TRUE(testing::list_dir(dir.path()).empty());  // nothing written
}

}  // namespace
}  // namespace ts
