// Key-frame constraints CSV (io/constraints_csv.h): exact round trip, the
// written text, and the reader's error paths.

#include "io/constraints_csv.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "core/error.h"
#include "support/test_support.h"

namespace ts {
namespace {

std::vector<TangentConstraint> sample() {
  std::vector<TangentConstraint> cs;
  for (int k = 0; k < 50; ++k) {
    TangentConstraint c;
    c.position = Eigen::Vector2d(0.05 * k + 0.025, -3.0 + std::sqrt(k + 0.5));
    c.theta = std::remainder(0.37 * k, M_PI) / 2;  // within (-pi/2, pi/2]
    cs.push_back(c);
  }
  cs.push_back({Eigen::Vector2d(1e-300, -0.0), M_PI / 2});
  return cs;
}

TEST(ConstraintsCsv, RoundTripIsExact) {
  const auto cs = sample();
  std::ostringstream out;
  write_constraints_csv(out, cs);
  std::istringstream in(out.str());
  const auto back = read_constraints_csv(in, "mem");
  ASSERT_EQ(back.size(), cs.size());
  for (std::size_t k = 0; k < cs.size(); ++k) {
    EXPECT_EQ(back[k].position, cs[k].position) << k;
    EXPECT_EQ(back[k].theta, cs[k].theta) << k;
  }
}

TEST(ConstraintsCsv, TextHasTheHeaderAndOneLineEach) {
  std::ostringstream out;
  write_constraints_csv(out, {{Eigen::Vector2d(1.5, -0.25), 0.0},
                              {Eigen::Vector2d(0.1, 2.0), M_PI / 2}});
  EXPECT_EQ(out.str(), "x,y,theta\n1.5,-0.25,0\n0.1,2,1.5707963267948966\n");
  std::ostringstream empty;
  write_constraints_csv(empty, {});
  EXPECT_EQ(empty.str(), "x,y,theta\n");
  std::ostringstream bad;
  EXPECT_THROW(write_constraints_csv(bad, {{Eigen::Vector2d(NAN, 0), 0}}),
               Error);
}

TEST(ConstraintsCsv, PathOverloadsAndCrLf) {
  testing::TempDir dir;
  const auto cs = sample();
  write_constraints_csv(dir.file("c.csv"), cs);
  EXPECT_EQ(read_constraints_csv(dir.file("c.csv")).size(), cs.size());
  testing::write_file(dir.file("crlf.csv"), "x,y,theta\r\n1,2,0.5\r\n");
  const auto crlf = read_constraints_csv(dir.file("crlf.csv"));
  ASSERT_EQ(crlf.size(), 1u);
  EXPECT_EQ(crlf[0].theta, 0.5);
  EXPECT_THROW(write_constraints_csv(dir.file("nodir/c.csv"), cs), Error);
  EXPECT_THROW(read_constraints_csv(dir.file("missing.csv")), Error);
}

TEST(ConstraintsCsv, ReaderErrorsNameTheLine) {
  auto error_of = [](const std::string& text) -> std::string {
    std::istringstream in(text);
    try {
      read_constraints_csv(in, "c.csv");
    } catch (const Error& e) {
      EXPECT_EQ(e.file(), "c.csv");
      return e.what();
    }
    return "";
  };
  EXPECT_NE(error_of("").find("line 1"), std::string::npos);
  EXPECT_NE(error_of("x,y\n1,2\n").find("expected the header"),
            std::string::npos);
  EXPECT_NE(error_of("x,y,theta\n1,2\n").find("line 2"), std::string::npos);
  EXPECT_NE(error_of("x,y,theta\n1,2,0\n1,2,3,4\n").find("line 3"),
            std::string::npos);
  EXPECT_NE(error_of("x,y,theta\n1,abc,0\n").find("line 2"), std::string::npos);
  EXPECT_NE(error_of("x,y,theta\n1,2,nan\n").find("line 2"), std::string::npos);
  EXPECT_NE(error_of("x,y,theta\n1,2,2.0\n").find("theta must lie"),
            std::string::npos);
  EXPECT_NE(error_of("x,y,theta\n1,2,0\n\n").find("blank line"),
            std::string::npos);
}

}  // namespace
}  // namespace ts
