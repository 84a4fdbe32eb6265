#include "io/constraints_csv.h"

#include <cmath>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/parse.h"
#include "io/open_input.h"

namespace ts {

namespace {

constexpr const char* kHeader = "x,y,theta";

void write_to(std::ostream& out,
              const std::vector<TangentConstraint>& constraints,
              const std::string& source) {
  out << kHeader << '\n';
  for (std::size_t k = 0; k < constraints.size(); ++k) {
    const TangentConstraint& c = constraints[k];
    if (!std::isfinite(c.position.x()) || !std::isfinite(c.position.y()) ||
        !std::isfinite(c.theta))
      throw Error(source, "constraint " + std::to_string(k) + " is not finite");
    out << format_double(c.position.x()) << ',' << format_double(c.position.y())
        << ',' << format_double(c.theta) << '\n';
  }
  if (!out) throw Error(source, "write failed");
}

}  // namespace

void write_constraints_csv(std::ostream& out,
                           const std::vector<TangentConstraint>& constraints) {
  write_to(out, constraints, "");
}

void write_constraints_csv(const std::string& path,
                           const std::vector<TangentConstraint>& constraints) {
  write_atomic(path,
               [&](std::ostream& out) { write_to(out, constraints, path); });
}

std::vector<TangentConstraint> read_constraints_csv(std::istream& in,
                                                    const std::string& source) {
  std::string line;
  if (!std::getline(in, line))
    throw Error(source, "line 1: empty file, expected the header 'x,y,theta'");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != kHeader)
    throw Error(source, "line 1: expected the header 'x,y,theta', got '" +
                            line.substr(0, 60) + "'");
  std::vector<TangentConstraint> constraints;
  std::size_t number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string where = "line " + std::to_string(number);
    if (trim(line).empty()) throw Error(source, where + ": blank line");
    const std::vector<double> v =
        parse_double_list(line, source, where + " (x,y,theta)", 3);
    // A tiny tolerance keeps +-pi/2 computed in other ways acceptable.
    if (std::abs(v[2]) > M_PI / 2 + 1e-12)
      throw Error(source, where + ": theta must lie in [-pi/2, pi/2], got " +
                              format_double(v[2]));
    TangentConstraint c;
    c.position = Eigen::Vector2d(v[0], v[1]);
    c.theta = v[2];
    constraints.push_back(c);
  }
  return constraints;
}

std::vector<TangentConstraint> read_constraints_csv(const std::string& path) {
  std::ifstream in = open_input(path);
  return read_constraints_csv(in, path);
}

}  // namespace ts
