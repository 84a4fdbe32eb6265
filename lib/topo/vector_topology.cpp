#include "topo/vector_topology.h"

#include <algorithm>
#include <cmath>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/parse.h"
#include "io/tfield.h"
#include "io/topology_json.h"
#include "topo/free_space.h"

namespace ts {
namespace {

constexpr double kPi = 3.14159265358979323846;

double wrap(double a) {  // to (-pi, pi]
  while (a > kPi) a -= 2.0 * kPi;
  while (a <= -kPi) a += 2.0 * kPi;
  return a;
}

class Sampler {
 public:
  explicit Sampler(const VectorField& f) : f_(f), g_(f.grid) {}
  Eigen::Vector2d corner(int i, int j) const {
    const std::size_t k = g_.index(i, j);
    return {f_.vx[k], f_.vy[k]};
  }
  bool inside(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d lo = g_.origin, hi = g_.max_corner();
    return p.x() >= lo.x() && p.y() >= lo.y() && p.x() < hi.x() &&
           p.y() < hi.y();
  }
  // Bilinear between the cell centres (clamped at the border).
  Eigen::Vector2d at(const Eigen::Vector2d& p) const {
    const double u = std::clamp((p.x() - g_.origin.x()) / g_.resolution - 0.5,
                                0.0, g_.width - 1.0);
    const double v = std::clamp((p.y() - g_.origin.y()) / g_.resolution - 0.5,
                                0.0, g_.height - 1.0);
    const int i = std::min(static_cast<int>(u), std::max(0, g_.width - 2));
    const int j = std::min(static_cast<int>(v), std::max(0, g_.height - 2));
    const double s = u - i, t = v - j;
    const int i1 = std::min(i + 1, g_.width - 1),
              j1 = std::min(j + 1, g_.height - 1);
    return (1 - s) * (1 - t) * corner(i, j) + s * (1 - t) * corner(i1, j) +
           (1 - s) * t * corner(i, j1) + s * t * corner(i1, j1);
  }

 private:
  const VectorField& f_;
  const GridGeometry& g_;
};

struct Critical {
  Eigen::Vector2d position;
  Eigen::Matrix2d jacobian;
  int winding;
};

// Step 2 on the dual square with lower-left centre (i, j).
Critical locate(const Sampler& s, const GridGeometry& g, int i, int j,
                int winding) {
  const Eigen::Vector2d v00 = s.corner(i, j), v10 = s.corner(i + 1, j),
                        v01 = s.corner(i, j + 1), v11 = s.corner(i + 1, j + 1);
  auto value = [&](double a, double b) {
    return ((1 - a) * (1 - b) * v00 + a * (1 - b) * v10 + (1 - a) * b * v01 +
            a * b * v11)
        .eval();
  };
  auto jac = [&](double a, double b) {
    Eigen::Matrix2d m;
    m.col(0) = (1 - b) * (v10 - v00) + b * (v11 - v01);
    m.col(1) = (1 - a) * (v01 - v00) + a * (v11 - v10);
    return m;
  };
  const double scale =
      std::max({v00.norm(), v10.norm(), v01.norm(), v11.norm()});
  double a = 0.5, b = 0.5;
  bool converged = false;
  for (int it = 0; it < 30; ++it) {
    const Eigen::Vector2d f = value(a, b);
    if (f.norm() <= 1e-9 * scale) {
      converged = true;
      break;
    }
    const Eigen::Matrix2d m = jac(a, b);
    if (!(std::abs(m.determinant()) > 1e-300)) break;
    const Eigen::Vector2d step = m.inverse() * f;
    a = std::clamp(a - step.x(), 0.0, 1.0);
    b = std::clamp(b - step.y(), 0.0, 1.0);
  }
  if (!converged) a = b = 0.5;
  Critical c;
  c.position = g.cell_center(i, j) + Eigen::Vector2d(a, b) * g.resolution;
  c.jacobian = jac(a, b) / g.resolution;
  c.winding = winding;
  return c;
}

DegenerateType classify(const Critical& c) {
  if (c.winding == -1) return DegenerateType::kSaddle;
  if (c.winding == 1) {
    // A centre (trace 0 up to rounding) is reported as a sink (header).
    const double tie = 1e-12 * c.jacobian.norm();
    return c.jacobian.trace() > tie ? DegenerateType::kSource
                                    : DegenerateType::kSink;
  }
  return DegenerateType::kHigherOrder;
}

}  // namespace

TopologyGraph extract_vector_topology(const VectorField& field,
                                      const FloorMap* map,
                                      const TraceOptions& trace,
                                      const std::string& source) {
  field.validate(source);
  trace.validate();
  const GridGeometry& g = field.grid;
  const Sampler sampler(field);
  const FreeSpace space = map ? FreeSpace(*map) : FreeSpace();
  TopologyGraph out;
  out.grid = g;
  out.time = field.time;
  double vmax = 0.0;
  for (std::size_t k = 0; k < g.size(); ++k)
    vmax = std::max(vmax, std::hypot(double{field.vx[k]}, double{field.vy[k]}));

  // Steps 1-2: every dual square.
  std::vector<Critical> all;
  for (int j = 0; j + 1 < g.height; ++j)
    for (int i = 0; i + 1 < g.width; ++i) {
      const Eigen::Vector2d c[4] = {
          sampler.corner(i, j), sampler.corner(i + 1, j),
          sampler.corner(i + 1, j + 1), sampler.corner(i, j + 1)};
      bool zero = false;
      for (const Eigen::Vector2d& v : c) zero |= v.x() == 0.0 && v.y() == 0.0;
      if (zero) continue;
      double turn = 0.0;
      for (int q = 0; q < 4; ++q) {
        const Eigen::Vector2d& a = c[q];
        const Eigen::Vector2d& b = c[(q + 1) % 4];
        turn += wrap(std::atan2(b.y(), b.x()) - std::atan2(a.y(), a.x()));
      }
      const int w = static_cast<int>(std::lround(turn / (2.0 * kPi)));
      if (w != 0) all.push_back(locate(sampler, g, i, j, w));
    }
  // Step 3.
  std::vector<int> node_of(all.size(), -1);
  for (std::size_t k = 0; k < all.size(); ++k) {
    const SpaceClass cls = space.classify(all[k].position);
    if (cls == SpaceClass::kOccupied) {
      ++out.excluded_occupied;
      continue;
    }
    if (cls == SpaceClass::kUnknown) {
      ++out.excluded_unknown;
      continue;
    }
    DegeneratePoint p;
    p.id = static_cast<int>(out.points.size());
    p.type = classify(all[k]);
    p.winding = all[k].winding;
    p.position = all[k].position;
    p.delta = all[k].jacobian.determinant();
    p.lfs = local_feature_size(space, p.position);
    p.location = DegeneratePoint::Location::kBilinearRoot;
    p.rays = DegeneratePoint::RaySource::kJacobian;
    node_of[k] = p.id;
    out.points.push_back(p);
  }
  // Buckets of every detected point by field cell, for the captures.
  std::vector<std::vector<int>> bucket(g.size());
  for (std::size_t k = 0; k < all.size(); ++k) {
    const Eigen::Vector2i c = g.world_to_cell(all[k].position);
    if (g.inside(c.x(), c.y())) bucket[g.index(c.x(), c.y())].push_back(k);
  }
  const double res = g.resolution;
  const double h = trace.step * res;
  const double capture = trace.capture_radius * res;
  const int reach = static_cast<int>(std::ceil(trace.capture_radius)) + 1;
  const double max_length = trace.max_length > 0.0
                                ? trace.max_length
                                : 2.0 * (g.width + g.height) * res;
  const double spacing = trace.polyline_spacing * res;
  auto captured = [&](const Eigen::Vector2d& p, int self, bool near_self) {
    const Eigen::Vector2i c = g.world_to_cell(p);
    int best = -1;
    double bd = capture;
    for (int j = c.y() - reach; j <= c.y() + reach; ++j)
      for (int i = c.x() - reach; i <= c.x() + reach; ++i) {
        if (!g.inside(i, j)) continue;
        for (int k : bucket[g.index(i, j)]) {
          if (k == self && near_self) continue;
          const double d = (all[k].position - p).norm();
          if (d <= bd) bd = d, best = k;
        }
      }
    return best;
  };
  auto direction = [&](const Eigen::Vector2d& p, double sign,
                       Eigen::Vector2d* d) {
    const Eigen::Vector2d v = sampler.at(p);
    const double n = v.norm();
    if (!(n > 1e-9 * vmax)) return false;
    *d = sign * v / n;
    return true;
  };

  // Step 4.
  for (std::size_t k = 0; k < all.size(); ++k) {
    if (node_of[k] < 0 || all[k].winding != -1) continue;
    const Eigen::Matrix2d& J = all[k].jacobian;
    const double tr = J.trace(), det = J.determinant();
    const double disc = 0.25 * tr * tr - det;
    if (!(disc > 0.0)) continue;
    struct Start {
      double angle;
      Eigen::Vector2d dir;
      double sign;
    };
    std::vector<Start> starts;
    for (double lambda :
         {0.5 * tr + std::sqrt(disc), 0.5 * tr - std::sqrt(disc)}) {
      const Eigen::Vector2d a(J(0, 1), lambda - J(0, 0)),
          b(lambda - J(1, 1), J(1, 0));
      Eigen::Vector2d e = a.norm() >= b.norm() ? a : b;
      if (!(e.norm() > 0.0)) continue;
      e.normalize();
      const double sign = lambda > 0.0 ? 1.0 : -1.0;  // unstable: along +v
      for (double s : {1.0, -1.0}) {
        double ang = std::atan2(s * e.y(), s * e.x());
        if (ang < 0) ang += 2.0 * kPi;
        starts.push_back({ang, s * e, sign});
      }
    }
    std::sort(starts.begin(), starts.end(),
              [](const Start& x, const Start& y) { return x.angle < y.angle; });
    DegeneratePoint& node = out.points[node_of[k]];
    for (const Start& st : starts) node.separatrix_angles.push_back(st.angle);
    for (const Start& st : starts) {
      TopoEdge e;
      e.id = static_cast<int>(out.edges.size());
      e.from = node_of[k];
      e.polyline.push_back(all[k].position);
      Eigen::Vector2d p = all[k].position + res * st.dir;
      double length = res, since = res;
      std::vector<Eigen::Vector2d> recent;
      e.end = EdgeEnd::kLengthLimit;
      for (;;) {
        if (!sampler.inside(p)) {
          e.end = EdgeEnd::kBorder;
          break;
        }
        const SpaceClass cls = space.classify(p);
        if (cls == SpaceClass::kOccupied) {
          e.end = EdgeEnd::kObstacle;
          break;
        }
        if (cls == SpaceClass::kUnknown) {
          e.end = EdgeEnd::kUnknown;
          break;
        }
        const int hit =
            captured(p, static_cast<int>(k), length < 4.0 * capture);
        if (hit >= 0) {
          p = all[hit].position;
          if (node_of[hit] >= 0) {
            e.end = EdgeEnd::kDegeneratePoint;
            e.to = node_of[hit];
          } else {
            e.end = EdgeEnd::kZeroField;
          }
          break;
        }
        if (length >= max_length) break;
        recent.push_back(p);
        if (recent.size() > 16) {
          if ((recent[recent.size() - 17] - p).norm() < res) {
            e.end = EdgeEnd::kZeroField;
            break;
          }
        }
        Eigen::Vector2d k1, k2, k3, k4;
        if (!direction(p, st.sign, &k1) ||
            !direction(p + 0.5 * h * k1, st.sign, &k2) ||
            !direction(p + 0.5 * h * k2, st.sign, &k3) ||
            !direction(p + h * k3, st.sign, &k4)) {
          e.end = EdgeEnd::kZeroField;
          break;
        }
        const Eigen::Vector2d q = p + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        const double step = (q - p).norm();
        length += step;
        since += step;
        if (since >= spacing) {
          e.polyline.push_back(p);
          since = 0.0;
        }
        p = q;
      }
      e.polyline.push_back(p);
      e.length = 0.0;
      for (std::size_t q = 1; q < e.polyline.size(); ++q)
        e.length += (e.polyline[q] - e.polyline[q - 1]).norm();
      out.edges.push_back(std::move(e));
    }
  }
  return out;
}

std::string extract_vector_topology_file(const std::string& input,
                                         const std::string& map_path,
                                         const std::string& output,
                                         const TraceOptions& trace,
                                         const std::string& provenance) {
  if (file_extension(output) != ".json")
    throw Error(output, "the output must be a .json file");
  check_not_input(output, {input, map_path});
  const VectorField field = read_vfield(input);
  const FloorMap map = read_floor_map(map_path);
  check_not_input(output, {resolve_beside(map_path, map.meta.image)});
  TopologyGraph g = extract_vector_topology(field, &map, trace, input);
  g.provenance = provenance;
  write_topology_json(output, g);
  return topology_info(g, output);
}

}  // namespace ts
