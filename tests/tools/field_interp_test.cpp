// The field-interp tool end to end: the written sequence equals the library
// result frame for frame, carries the frame times and the provenance, its
// JSON summary describes it, reruns (also from another folder) are
// byte-identical, the linear baseline keeps the key frames exactly, the
// CHOLMOD reference agrees with the DCT, and a grown map is handled.
// Error paths: field_interp_cli_test.sh.

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "field/space_time.h"
#include "io/tfield.h"
#include "support/test_support.h"

namespace ts {
namespace {

using nlohmann::json;
using testing::quote;

// Two analytic key frames: a rotating field and a radial one.
TensorField analytic_key(const GridGeometry& g, int kind, double time) {
  TensorField f;
  f.grid = g;
  f.times = {time};
  f.frames.resize(1);
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i) {
      const Eigen::Vector2d p = g.cell_center(i, j);
      const double theta =
          kind == 0 ? 0.8 * p.x() + 0.3 * p.y() : std::atan2(p.y(), p.x());
      const double mu = kind == 0 ? 1.0 : 0.5 + 0.2 * std::cos(3 * p.y());
      f.frames[0].t11.push_back(static_cast<float>(mu * std::cos(2 * theta)));
      f.frames[0].t12.push_back(static_cast<float>(mu * std::sin(2 * theta)));
    }
  return f;
}

testing::CommandResult interp_in(const std::string& dir,
                                 const std::string& args) {
  return testing::run("cd " + quote(dir) + " && " +
                      quote(testing::tool_path("field-interp")) + " " + args);
}

void write_keys(const testing::TempDir& dir, const GridGeometry& g) {
  write_tfield(dir.file("prev.tfield"), analytic_key(g, 0, 12.0));
  write_tfield(dir.file("key.tfield"), analytic_key(g, 1, 16.0));
}

const GridGeometry kGrid{45, 31, 0.05, {-1.1, -0.75}};

TEST(FieldInterpTool, WritesTheLibrarySequence) {
  testing::TempDir a, b;
  write_keys(a, kGrid);
  write_keys(b, kGrid);
  const testing::CommandResult r =
      interp_in(a.path(), "prev.tfield key.tfield -o seq.tfield");
  ASSERT_EQ(r.status, 0) << r.err;

  const json j = json::parse(r.out);
  EXPECT_EQ(j["path"], "seq.tfield");
  EXPECT_EQ(j["format"], "tensor_field");
  EXPECT_EQ(j["frames"], 11);
  EXPECT_EQ(j["width"], 45);
  EXPECT_EQ(j["height"], 31);
  EXPECT_DOUBLE_EQ(j["times"][0].get<double>(), 12.0);
  EXPECT_DOUBLE_EQ(j["times"][10].get<double>(), 16.0);

  const TensorField seq = read_tfield(a.file("seq.tfield"));
  const TensorField expected =
      interpolate_key_frames(analytic_key(kGrid, 0, 12.0),
                             analytic_key(kGrid, 1, 16.0), InterpOptions());
  ASSERT_EQ(seq.frames.size(), 11u);
  EXPECT_TRUE(seq.grid.same_as(kGrid));
  EXPECT_EQ(seq.times, expected.times);
  for (std::size_t k = 0; k < 11; ++k) {
    EXPECT_EQ(seq.frames[k].t11, expected.frames[k].t11) << k;
    EXPECT_EQ(seq.frames[k].t12, expected.frames[k].t12) << k;
  }
  for (const char* key : {"field-interp", "sub-steps=10", "solver=\"dct\"",
                          "alpha=5000", "omega-t=2", "time-step=4"})
    EXPECT_NE(seq.provenance.find(key), std::string::npos)
        << key << " in " << seq.provenance;

  // Deterministic: a rerun in place and a run in another folder give the
  // same bytes; the folder holds no temporary file.
  const std::string bytes = testing::read_file(a.file("seq.tfield"));
  ASSERT_EQ(
      interp_in(a.path(), "prev.tfield key.tfield -o seq.tfield -q").status, 0);
  ASSERT_EQ(interp_in(b.path(), "prev.tfield key.tfield -o seq.tfield").status,
            0);
  EXPECT_EQ(testing::read_file(a.file("seq.tfield")), bytes);
  EXPECT_EQ(testing::read_file(b.file("seq.tfield")), bytes);
  EXPECT_EQ(
      testing::list_dir(a.path()),
      (std::vector<std::string>{"key.tfield", "prev.tfield", "seq.tfield"}));
}

TEST(FieldInterpTool, OptionsReachTheSolve) {
  testing::TempDir dir;
  write_keys(dir, kGrid);
  ASSERT_EQ(interp_in(dir.path(),
                      "prev.tfield key.tfield -o lin.tfield --interp linear "
                      "--sub-steps 4 --time-step 2")
                .status,
            0);
  const TensorField lin = read_tfield(dir.file("lin.tfield"));
  const TensorField prev = read_tfield(dir.file("prev.tfield"));
  const TensorField key = read_tfield(dir.file("key.tfield"));
  ASSERT_EQ(lin.frames.size(), 5u);
  EXPECT_EQ(lin.times, (std::vector<double>{12.0, 12.5, 13.0, 13.5, 14.0}));
  // The endpoints are the key frames, bit for bit.
  EXPECT_EQ(lin.frames[0].t11, prev.frames[0].t11);
  EXPECT_EQ(lin.frames[0].t12, prev.frames[0].t12);
  EXPECT_EQ(lin.frames[4].t11, key.frames[0].t11);
  EXPECT_EQ(lin.frames[4].t12, key.frames[0].t12);

  // The CHOLMOD reference agrees with the DCT, with non-default weights (on
  // a smaller grid: CHOLMOD is the slow reference).
  const GridGeometry small{24, 18, 0.05, {-0.6, -0.45}};
  write_tfield(dir.file("p.tfield"), analytic_key(small, 0, 0.0));
  write_tfield(dir.file("k.tfield"), analytic_key(small, 1, 4.0));
  const std::string weights = " --alpha 800 --omega-s 0.5 --omega-t 3";
  ASSERT_EQ(
      interp_in(dir.path(), "p.tfield k.tfield -o dct.tfield" + weights).status,
      0);
  ASSERT_EQ(
      interp_in(dir.path(),
                "p.tfield k.tfield -o chol.tfield --solver cholmod" + weights)
          .status,
      0);
  const TensorField dct = read_tfield(dir.file("dct.tfield"));
  const TensorField chol = read_tfield(dir.file("chol.tfield"));
  EXPECT_NE(chol.provenance.find("solver=\"cholmod\""), std::string::npos);
  double diff = 0.0, scale = 0.0;
  for (std::size_t k = 0; k < 11; ++k)
    for (std::size_t f = 0; f < small.size(); ++f) {
      diff = std::max(
          diff, std::abs(double(dct.frames[k].t11[f]) - chol.frames[k].t11[f]));
      diff = std::max(
          diff, std::abs(double(dct.frames[k].t12[f]) - chol.frames[k].t12[f]));
      scale = std::max(scale, std::abs(double(dct.frames[k].t11[f])));
    }
  EXPECT_GT(scale, 0.5);
  EXPECT_LE(diff, 1e-6 * scale);
  // ... and the weights reached the solve: the library with the same
  // weights gives the same frames, the defaults do not.
  const TensorField p = read_tfield(dir.file("p.tfield"));
  const TensorField k = read_tfield(dir.file("k.tfield"));
  InterpOptions weighted;
  weighted.alpha = 800;
  weighted.omega_s = 0.5;
  weighted.omega_t = 3;
  EXPECT_EQ(interpolate_key_frames(p, k, weighted).frames[5].t11,
            dct.frames[5].t11);
  EXPECT_NE(interpolate_key_frames(p, k, InterpOptions()).frames[5].t11,
            dct.frames[5].t11);
}

// The DCT solve splits into per-(channel, frame) tasks above 16384 cells;
// the bytes must not depend on how many threads run them.
TEST(FieldInterpTool, ThreadCountDoesNotChangeTheBytes) {
  const GridGeometry g{130, 128, 0.05, {-3.0, -2.5}};
  testing::TempDir one, two, three;
  std::vector<std::string> outputs;
  for (const auto& [dir, threads] :
       {std::make_pair(&one, "1"), std::make_pair(&two, "2"),
        std::make_pair(&three, "3")}) {
    write_keys(*dir, g);
    const testing::CommandResult r = testing::run(
        "cd " + quote(dir->path()) + " && OMP_NUM_THREADS=" + threads + " " +
        quote(testing::tool_path("field-interp")) +
        " prev.tfield key.tfield -o seq.tfield");
    ASSERT_EQ(r.status, 0) << r.err;
    outputs.push_back(testing::read_file(dir->file("seq.tfield")));
  }
  EXPECT_TRUE(outputs[1] == outputs[0]);  // (no dump of megabytes)
  EXPECT_TRUE(outputs[2] == outputs[0]);
}

// The map grew: the previous key frame covers a part of the new grid; the
// sequence lives on the new grid and starts from zero where the old one did
// not reach.
TEST(FieldInterpTool, GrownMap) {
  testing::TempDir dir;
  const GridGeometry small{20, 12, 0.05, {-0.5, -0.25}};
  write_tfield(dir.file("prev.tfield"), analytic_key(small, 0, 0.0));
  write_tfield(dir.file("key.tfield"), analytic_key(kGrid, 1, 4.0));
  ASSERT_EQ(interp_in(dir.path(),
                      "prev.tfield key.tfield -o lin.tfield --interp linear")
                .status,
            0);
  const TensorField lin = read_tfield(dir.file("lin.tfield"));
  EXPECT_TRUE(lin.grid.same_as(kGrid));
  // Old cell (0, 0) at (-0.475, -0.225) is new cell (12, 10).
  const TensorField old = analytic_key(small, 0, 0.0);
  EXPECT_EQ(lin.frames[0].t11[kGrid.index(12, 10)], old.frames[0].t11[0]);
  EXPECT_EQ(lin.frames[0].t11[kGrid.index(11, 10)], 0.0f);
  EXPECT_EQ(lin.frames[0].t12[kGrid.index(31, 21)],
            old.frames[0].t12[small.index(19, 11)]);
  EXPECT_EQ(lin.frames[0].t12[kGrid.index(32, 22)], 0.0f);
}

}  // namespace
}  // namespace ts
