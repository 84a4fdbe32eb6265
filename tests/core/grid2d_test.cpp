#include "core/grid2d.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/tensor_field.h"

namespace ts {
namespace {

TEST(Grid2D, CellCentresAreAtHalfIntegerOffsets) {
  Grid2D<int> g(4, 3, 0.5, Eigen::Vector2d(-1.0, 2.0));
  EXPECT_EQ(g.size(), 12u);
  const Eigen::Vector2d c = g.cell_center(0, 0);
  EXPECT_DOUBLE_EQ(c.x(), -0.75);
  EXPECT_DOUBLE_EQ(c.y(), 2.25);
  const Eigen::Vector2d c2 = g.cell_center(3, 2);
  EXPECT_DOUBLE_EQ(c2.x(), 0.75);
  EXPECT_DOUBLE_EQ(c2.y(), 3.25);
}

TEST(Grid2D, WorldToCellRoundTripsEveryCentre) {
  Grid2D<int> g(7, 5, 0.05, Eigen::Vector2d(0.013, -0.2));
  for (int j = 0; j < g.height(); ++j)
    for (int i = 0; i < g.width(); ++i) {
      const Eigen::Vector2i c = g.world_to_cell(g.cell_center(i, j));
      EXPECT_EQ(c.x(), i);
      EXPECT_EQ(c.y(), j);
    }
  // Cell edges belong to the upper cell; points left of the origin are out.
  EXPECT_EQ(g.world_to_cell(Eigen::Vector2d(0.013 + 0.05, 0.0)).x(), 1);
  EXPECT_EQ(g.world_to_cell(Eigen::Vector2d(0.0, -0.2)).x(), -1);
  EXPECT_FALSE(g.inside(-1, 0));
  EXPECT_FALSE(g.inside(7, 0));
  EXPECT_TRUE(g.inside(6, 4));
}

TEST(Grid2D, RowMajorLowestRowFirst) {
  Grid2D<int> g(3, 2, 1.0, Eigen::Vector2d::Zero(), 0);
  g.at(2, 1) = 7;
  EXPECT_EQ(g[5], 7);
  EXPECT_EQ(g.geometry().index(1, 1), 4u);
}

TEST(TensorField, ValidateCatchesInconsistentFrames) {
  GridGeometry geo{4, 3, 0.05, Eigen::Vector2d::Zero()};
  TensorField f = TensorField::zeros(geo, 3);
  EXPECT_NO_THROW(f.validate("x"));
  EXPECT_EQ(f.times[2], 2.0);
  f.times[2] = 0.5;
  EXPECT_THROW(f.validate("x"), Error);
  f.times[2] = 2.0;
  f.frames[1].t12.pop_back();
  EXPECT_THROW(f.validate("x"), Error);
}

TEST(Error, MessageNamesTheFileOnOneLine) {
  Error e("a/b.tfield", "payload is 12 bytes\nshort");
  EXPECT_EQ(e.message(), "a/b.tfield: payload is 12 bytes short");
  EXPECT_EQ(Error("", "x").message(), "x");
}

}  // namespace
}  // namespace ts
