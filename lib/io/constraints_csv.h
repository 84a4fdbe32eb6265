#pragma once
// Tangential boundary constraints of a key frame (§4.1) as CSV: the header
// line "x,y,theta", then one constraint a line, "x,y,theta" = the constraint
// point p_i in the floor frame (metres) and the direction of the boundary
// tangent there (radians, counter-clockwise from +x, in (-pi/2, pi/2]: a
// line direction, without orientation). field-build writes it with
// --constraints; docs/formats.md "Key-frame constraints (.csv)".

#include <Eigen/Core>
#include <istream>
#include <ostream>
#include <string>
#include <vector>

namespace ts {

struct TangentConstraint {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // p_i, metres
  double theta = 0.0;  // tangent direction, radians, in (-pi/2, pi/2]
};

// Writes the header and one line per constraint, every number in the
// shortest text that reads back to the same double. Throws ts::Error on a
// non-finite value or a write failure.
void write_constraints_csv(std::ostream& out,
                           const std::vector<TangentConstraint>& constraints);
// Atomic write to `path` (temporary file + rename).
void write_constraints_csv(const std::string& path,
                           const std::vector<TangentConstraint>& constraints);

// Reads the format back. The first line must be exactly "x,y,theta"; every
// other line three comma-separated finite numbers with theta in
// [-pi/2, pi/2] (a trailing '\r' is accepted). Blank lines are errors.
// Throws ts::Error(source, "line N: ...").
std::vector<TangentConstraint> read_constraints_csv(std::istream& in,
                                                    const std::string& source);
std::vector<TangentConstraint> read_constraints_csv(const std::string& path);

}  // namespace ts
