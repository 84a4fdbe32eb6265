#include "field/vector_fields.h"

#include <Eigen/CholmodSupport>
#include <Eigen/Sparse>
#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/cell_class.h"
#include "core/error.h"
#include "core/parse.h"
#include "info/artifact_info.h"
#include "io/tfield.h"

namespace ts {

std::vector<double> solve_laplace_dirichlet(
    const GridGeometry& grid, const std::vector<std::uint8_t>& domain,
    const std::vector<double>& value, double outside,
    const std::string& source) {
  const int w = grid.width, h = grid.height;
  const std::size_t n = grid.size();
  if (domain.size() != n || value.size() != n)
    throw Error(source, "Laplace solve: domain and values must cover the grid");
  std::vector<double> phi = value;
  // Unknowns: the domain cells, numbered row-major.
  std::vector<int> index(n, -1);
  int m = 0;
  for (std::size_t k = 0; k < n; ++k)
    if (domain[k]) index[k] = m++;
  if (m == 0) return phi;
  using Sparse = Eigen::SparseMatrix<double>;
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<std::size_t>(m) * 5);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(m);
  const int di[4] = {1, -1, 0, 0}, dj[4] = {0, 0, 1, -1};
  for (std::size_t k = 0; k < n; ++k) {
    const int row = index[k];
    if (row < 0) continue;
    const int i = static_cast<int>(k % w), j = static_cast<int>(k / w);
    t.emplace_back(row, row, 4.0);
    for (int q = 0; q < 4; ++q) {
      const int a = i + di[q], c = j + dj[q];
      if (a < 0 || c < 0 || a >= w || c >= h) {
        b[row] += outside;
        continue;
      }
      const std::size_t nk = static_cast<std::size_t>(c) * w + a;
      if (index[nk] >= 0)
        t.emplace_back(row, index[nk], -1.0);
      else
        b[row] += value[nk];  // Dirichlet
    }
  }
  Sparse a(m, m);
  a.setFromTriplets(t.begin(), t.end());
  Eigen::CholmodSupernodalLLT<Sparse, Eigen::Lower> cholesky;
  cholesky.cholmod().print = 0;
  cholesky.compute(a);
  if (cholesky.info() != Eigen::Success)
    throw Error(source, "CHOLMOD could not factor the Laplacian");
  const Eigen::VectorXd x = cholesky.solve(b);
  for (std::size_t k = 0; k < n; ++k)
    if (index[k] >= 0) phi[k] = x[index[k]];
  return phi;
}

namespace {

SpaceClass map_class(const FloorMap& map, int i, int j) {
  if (!map.cells.inside(i, j)) return SpaceClass::kUnknown;
  return classify_occupancy(map.cells.at(i, j), map.meta.free_thresh,
                            map.meta.occupied_thresh);
}

}  // namespace

VectorField build_potential_field(const FloorMap& map,
                                  const KeyFrameOptions& options,
                                  const std::string& provenance,
                                  const std::string& source,
                                  std::vector<KeyFrameConstraint>* normals,
                                  PotentialFieldReport* report) {
  options.validate();
  std::vector<KeyFrameConstraint> c = sample_constraints(map, options);
  if (c.empty())
    throw Error(source,
                "no boundary sample with a tangent: no wall normals to "
                "build a potential field from");
  const GridGeometry& mg = map.cells.geometry();
  const double res = mg.resolution;
  const double r = std::max(res, options.effective_tangent_radius());
  const int rc = static_cast<int>(std::ceil(r / res));
  PotentialFieldReport rep;
  for (KeyFrameConstraint& k : c) {
    const double theta = k.theta();
    Eigen::Vector2d n(-std::sin(theta), std::cos(theta));
    // Step 2: which side holds the free space.
    const Eigen::Vector2i pc = mg.world_to_cell(k.position);
    double side = 0.0;
    for (int j = pc.y() - rc; j <= pc.y() + rc; ++j)
      for (int i = pc.x() - rc; i <= pc.x() + rc; ++i) {
        if (map_class(map, i, j) != SpaceClass::kFree) continue;
        const Eigen::Vector2d d = mg.cell_center(i, j) - k.position;
        if (d.norm() <= r + 1e-9) side += d.dot(n);
      }
    // A side sum within rounding of 0 is a tie (symmetric free space).
    if (std::abs(side) <= 1e-9 * r) {
      ++rep.ambiguous;
    } else if (side < 0.0) {
      n = -n;
    }
    k.doubled = n;
  }
  rep.constraints = c.size();
  const TensorFrame blend =
      blend_constraints(c, key_frame_grid(mg, options),
                        options.effective_sigma(), options.cutoff);
  VectorField f;
  f.grid = key_frame_grid(mg, options);
  f.time = options.time;
  f.vx = blend.t11;
  f.vy = blend.t12;
  f.provenance = provenance;
  if (!f.provenance.empty()) f.provenance += " ";
  f.provenance += "blend=weight_normalised_normals sigma_m=" +
                  format_double(options.effective_sigma()) +
                  " cutoff_sigma2=" + format_double(options.cutoff);
  if (normals) *normals = std::move(c);
  if (report) *report = rep;
  return f;
}

VectorField build_gradient_field(const FloorMap& map,
                                 const KeyFrameOptions& options,
                                 const std::string& provenance,
                                 const std::string& source,
                                 std::vector<double>* phi_out,
                                 GradientFieldReport* report) {
  options.validate();
  const GridGeometry grid = key_frame_grid(map.cells.geometry(), options);
  const int w = grid.width, h = grid.height;
  const std::size_t n = grid.size();
  std::vector<SpaceClass> cls(n);
  GradientFieldReport rep;
  std::vector<std::uint8_t> domain(n, 0);
  std::vector<double> value(n, 0.0);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const Eigen::Vector2i mc =
          map.cells.geometry().world_to_cell(grid.cell_center(i, j));
      const std::size_t k = grid.index(i, j);
      cls[k] = map_class(map, mc.x(), mc.y());
      if (cls[k] == SpaceClass::kFree) domain[k] = 1, ++rep.free_cells;
      if (cls[k] == SpaceClass::kOccupied) value[k] = 1.0, ++rep.obstacle_cells;
      if (cls[k] == SpaceClass::kUnknown) ++rep.unknown_cells;
    }
  if (rep.free_cells == 0)
    throw Error(source,
                "the map has no free cell: no domain for the "
                "harmonic potential");
  const std::vector<double> phi =
      solve_laplace_dirichlet(grid, domain, value, 0.0, source);
  // Frontier cells and the free regions that reach no 0 value (BFS over the
  // 4-neighbourhood the Laplacian couples).
  const int di[4] = {1, -1, 0, 0}, dj[4] = {0, 0, 1, -1};
  std::vector<std::uint8_t> open(n, 0);
  std::vector<std::size_t> queue;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const std::size_t k = grid.index(i, j);
      if (!domain[k]) continue;
      bool frontier = false, border = false;
      for (int q = 0; q < 4; ++q) {
        const int a = i + di[q], c = j + dj[q];
        if (!grid.inside(a, c))
          border = true;
        else if (cls[grid.index(a, c)] == SpaceClass::kUnknown)
          frontier = true;
      }
      rep.frontier_cells += frontier;
      if (frontier || border) open[k] = 1, queue.push_back(k);
    }
  for (std::size_t q = 0; q < queue.size(); ++q) {
    const int i = static_cast<int>(queue[q] % w),
              j = static_cast<int>(queue[q] / w);
    for (int e = 0; e < 4; ++e) {
      const int a = i + di[e], c = j + dj[e];
      if (!grid.inside(a, c)) continue;
      const std::size_t nk = grid.index(a, c);
      if (domain[nk] && !open[nk]) open[nk] = 1, queue.push_back(nk);
    }
  }
  for (std::size_t k = 0; k < n; ++k) rep.closed_cells += domain[k] && !open[k];

  VectorField f;
  f.grid = grid;
  f.time = options.time;
  f.vx.assign(n, 0.0f);
  f.vy.assign(n, 0.0f);
  const double inv = 1.0 / (2.0 * grid.resolution);
  auto at = [&](int i, int j) {
    return grid.inside(i, j) ? phi[grid.index(i, j)] : 0.0;  // beyond: 0
  };
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const std::size_t k = grid.index(i, j);
      // A closed region's phi is 1 up to rounding: its gradient is 0, not
      // the solver's noise.
      if (!domain[k] || !open[k]) continue;
      f.vx[k] = static_cast<float>(-(at(i + 1, j) - at(i - 1, j)) * inv);
      f.vy[k] = static_cast<float>(-(at(i, j + 1) - at(i, j - 1)) * inv);
    }
  f.provenance = provenance;
  if (!f.provenance.empty()) f.provenance += " ";
  f.provenance += "laplace=5point obstacles=1 unknown=0";
  if (phi_out) *phi_out = phi;
  if (report) *report = rep;
  return f;
}

const char* to_string(FieldKind kind) {
  switch (kind) {
    case FieldKind::kTensor:
      return "tensor";
    case FieldKind::kPotential:
      return "potential";
    case FieldKind::kGradient:
      return "gradient";
  }
  return "tensor";
}

bool parse_field_kind(const std::string& name, FieldKind* kind) {
  for (FieldKind k :
       {FieldKind::kTensor, FieldKind::kPotential, FieldKind::kGradient})
    if (name == to_string(k)) {
      *kind = k;
      return true;
    }
  return false;
}

std::string build_vector_field_file(const std::string& input,
                                    const std::string& output, FieldKind kind,
                                    const KeyFrameOptions& options,
                                    const std::string& provenance) {
  options.validate();
  if (kind == FieldKind::kTensor)
    throw Error("--kind", "the tensor field is build_key_frame_file's");
  if (file_extension(output) != ".vfield")
    throw Error(output, std::string("the output of --kind ") + to_string(kind) +
                            " must be a .vfield file");
  check_not_input(output, {input});
  const FloorMap map = read_floor_map(input);
  check_not_input(output, {resolve_beside(input, map.meta.image)});
  AtomicFile file(output);
  nlohmann::ordered_json extra;
  VectorField field;
  if (kind == FieldKind::kPotential) {
    PotentialFieldReport r;
    field = build_potential_field(map, options, provenance, input, nullptr, &r);
    extra = {{"constraints", r.constraints},
             {"ambiguous_normals", r.ambiguous},
             {"ds_m", options.ds},
             {"sigma_m", options.effective_sigma()},
             {"cutoff_sigma2", options.cutoff}};
  } else {
    GradientFieldReport r;
    std::vector<double> phi;
    field = build_gradient_field(map, options, provenance, input, &phi, &r);
    const auto mm = std::minmax_element(phi.begin(), phi.end());
    extra = {{"free_cells", r.free_cells},
             {"obstacle_cells", r.obstacle_cells},
             {"unknown_cells", r.unknown_cells},
             {"frontier_cells", r.frontier_cells},
             {"closed_cells", r.closed_cells},
             {"phi_min", *mm.first},
             {"phi_max", *mm.second}};
  }
  write_vfield(file.stream(), field, output);
  file.commit();
  nlohmann::ordered_json j =
      nlohmann::ordered_json::parse(vector_field_info(field, output));
  j[kind == FieldKind::kPotential ? "potential_field" : "gradient_field"] =
      extra;
  return j.dump(2);
}

}  // namespace ts
