#include "camera/view_selection.h"

#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"
#include "core/geometry2d.h"
#include "io/robot_profile.h"

namespace ts {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void check_problem(const CandidateSets& candidates,
                   const SelectionParams& params) {
  if (candidates.empty())
    throw Error("", "view selection needs at least one path sample");
  for (std::size_t s = 0; s < candidates.size(); ++s)
    if (candidates[s].empty())
      throw Error(
          "", "path sample " + std::to_string(s) + " has no candidate view");
  if (!(params.dt > 0.0) || !std::isfinite(params.dt))
    throw Error("", "the time between path samples must be > 0");
  if (!(params.max_speed > 0.0) || !(params.max_angular_speed > 0.0))
    throw Error("", "the speed limits must be > 0");
  if (!(params.omega_v >= 0.0) || !(params.omega_l >= 0.0) ||
      !(params.omega_a >= 0.0) || !std::isfinite(params.omega_v) ||
      !std::isfinite(params.omega_l) || !std::isfinite(params.omega_a))
    throw Error("", "the energy weights must be finite and >= 0");
}

// The smoothness part of eq. 8 for the triple (a, b, c) centred at b.
double triple_cost(const CandidateView& a, const CandidateView& b,
                   const CandidateView& c, const SelectionParams& p) {
  const double lin = (a.position - 2.0 * b.position + c.position).squaredNorm();
  return p.omega_l * lin + p.omega_a * angle_second_difference2(a, b, c);
}

bool pair_feasible(const CandidateView& a, const CandidateView& b,
                   const SelectionParams& p) {
  return pair_speed_ratio(a, b, p) <= 1.0;
}

}  // namespace

CandidateView make_candidate(const Eigen::Vector3d& position, double yaw,
                             double pitch, double quality) {
  CandidateView v;
  v.position = position;
  v.yaw = yaw;
  v.pitch = pitch;
  v.quality = quality;
  v.rotation = optical_pose(position, yaw, pitch).rotation;
  return v;
}

double view_angle_between(const CandidateView& a, const CandidateView& b) {
  return a.rotation.angularDistance(b.rotation);
}

double pair_speed_ratio(const CandidateView& a, const CandidateView& b,
                        const SelectionParams& p) {
  const double lin = (b.position - a.position).norm() / (p.max_speed * p.dt);
  const double ang = view_angle_between(a, b) / (p.max_angular_speed * p.dt);
  return std::max(lin, ang);
}

double angle_second_difference2(const CandidateView& a, const CandidateView& b,
                                const CandidateView& c) {
  const double dyaw =
      wrap_angle_pi(c.yaw - b.yaw) - wrap_angle_pi(b.yaw - a.yaw);
  const double dpitch = a.pitch - 2.0 * b.pitch + c.pitch;
  return dyaw * dyaw + dpitch * dpitch;
}

SelectionTerms chain_energy(const CandidateSets& candidates,
                            const std::vector<int>& chain,
                            const SelectionParams& p) {
  SelectionTerms t;
  const std::size_t n = chain.size();
  for (std::size_t s = 0; s < n; ++s)
    t.quality += candidates[s][static_cast<std::size_t>(chain[s])].quality;
  for (std::size_t s = 1; s + 1 < n; ++s) {
    const CandidateView& a = candidates[s - 1][chain[s - 1]];
    const CandidateView& b = candidates[s][chain[s]];
    const CandidateView& c = candidates[s + 1][chain[s + 1]];
    t.linear += (a.position - 2.0 * b.position + c.position).squaredNorm();
    t.angular += angle_second_difference2(a, b, c);
  }
  t.energy =
      -p.omega_v * t.quality + p.omega_l * t.linear + p.omega_a * t.angular;
  return t;
}

bool chain_feasible(const CandidateSets& candidates,
                    const std::vector<int>& chain, const SelectionParams& p) {
  for (std::size_t s = 0; s + 1 < chain.size(); ++s)
    if (!pair_feasible(candidates[s][chain[s]], candidates[s + 1][chain[s + 1]],
                       p))
      return false;
  return true;
}

Selection select_views(const CandidateSets& cand, const SelectionParams& p) {
  check_problem(cand, p);
  const std::size_t S = cand.size();
  Selection out;
  // The view term of each candidate: u_s(k) = -w_V V_s(k).
  std::vector<std::vector<double>> u(S);
  for (std::size_t s = 0; s < S; ++s)
    for (const CandidateView& v : cand[s])
      u[s].push_back(-p.omega_v * v.quality);

  if (S == 1) {  // no pairs: the best view, the first of equal ones
    std::size_t best = 0;
    for (std::size_t k = 1; k < u[0].size(); ++k)
      if (u[0][k] < u[0][best]) best = k;
    out.feasible = true;
    out.chosen = {static_cast<int>(best)};
    out.terms = chain_energy(cand, out.chosen, p);
    return out;
  }

  // State (i, j) at s = candidate i at sample s, j at s + 1 (s = 0..S-2).
  // J[s](i, j): the smallest energy of the terms that involve samples
  // s + 2 .. S - 1 (their view terms and the triples centred at s+1 ..
  // S-2), over feasible continuations; +inf when there is none or (i, j)
  // itself is infeasible. next[s](i, j): the first k attaining it.
  std::vector<std::vector<double>> J(S - 1);
  std::vector<std::vector<int>> next(S - 1);
  for (std::size_t s = 0; s + 1 < S; ++s) {
    J[s].assign(cand[s].size() * cand[s + 1].size(), kInf);
    next[s].assign(J[s].size(), -1);
  }
  {
    const std::size_t s = S - 2, nj = cand[s + 1].size();
    for (std::size_t i = 0; i < cand[s].size(); ++i)
      for (std::size_t j = 0; j < nj; ++j)
        if (pair_feasible(cand[s][i], cand[s + 1][j], p)) J[s][i * nj + j] = 0;
  }
  for (std::size_t s = S - 2; s-- > 0;) {
    const std::size_t nj = cand[s + 1].size(), nk = cand[s + 2].size();
    for (std::size_t i = 0; i < cand[s].size(); ++i) {
      for (std::size_t j = 0; j < nj; ++j) {
        if (!pair_feasible(cand[s][i], cand[s + 1][j], p)) continue;
        double best = kInf;
        int arg = -1;
        const double* Jn = &J[s + 1][j * nk];
        for (std::size_t k = 0; k < nk; ++k) {
          if (Jn[k] == kInf) continue;
          const double e =
              u[s + 2][k] +
              triple_cost(cand[s][i], cand[s + 1][j], cand[s + 2][k], p) +
              Jn[k];
          if (e < best) {  // strict: the first k of equal energies
            best = e;
            arg = static_cast<int>(k);
          }
        }
        J[s][i * nj + j] = best;
        next[s][i * nj + j] = arg;
      }
    }
  }
  // The first pair, lexicographically first among the optimal ones.
  double best = kInf;
  std::size_t bi = 0, bj = 0;
  const std::size_t n1 = cand[1].size();
  for (std::size_t i = 0; i < cand[0].size(); ++i)
    for (std::size_t j = 0; j < n1; ++j) {
      const double jv = J[0][i * n1 + j];
      if (jv == kInf) continue;
      const double e = u[0][i] + u[1][j] + jv;
      if (e < best) {
        best = e;
        bi = i;
        bj = j;
      }
    }
  if (best == kInf) return out;  // infeasible
  out.feasible = true;
  out.chosen = {static_cast<int>(bi), static_cast<int>(bj)};
  for (std::size_t s = 0; s + 2 < S; ++s) {
    const std::size_t i = out.chosen[s], j = out.chosen[s + 1];
    out.chosen.push_back(next[s][i * cand[s + 1].size() + j]);
  }
  out.terms = chain_energy(cand, out.chosen, p);
  return out;
}

Selection select_views_brute_force(const CandidateSets& cand,
                                   const SelectionParams& p) {
  check_problem(cand, p);
  double chains = 1.0;
  for (const auto& c : cand) chains *= static_cast<double>(c.size());
  if (chains > 1e8)
    throw Error("", "brute-force view selection refuses " +
                        std::to_string(chains) + " chains (more than 1e8)");
  const std::size_t S = cand.size();
  std::vector<int> chain(S, 0);
  Selection out;
  double best = kInf;
  for (;;) {
    if (chain_feasible(cand, chain, p)) {
      const SelectionTerms t = chain_energy(cand, chain, p);
      if (t.energy < best) {
        best = t.energy;
        out.feasible = true;
        out.chosen = chain;
        out.terms = t;
      }
    }
    // Odometer, the last sample fastest: lexicographic order.
    std::size_t s = S;
    while (s > 0) {
      --s;
      if (++chain[s] < static_cast<int>(cand[s].size())) break;
      chain[s] = 0;
      if (s == 0) return out;
    }
  }
}

double minimal_speed_relaxation(const CandidateSets& cand,
                                const SelectionParams& p) {
  check_problem(cand, p);
  // B[k]: the smallest possible largest ratio of a chain ending in k.
  std::vector<double> B(cand[0].size(), 0.0);
  for (std::size_t s = 0; s + 1 < cand.size(); ++s) {
    std::vector<double> nb(cand[s + 1].size(), kInf);
    for (std::size_t k = 0; k < nb.size(); ++k)
      for (std::size_t j = 0; j < B.size(); ++j)
        nb[k] = std::min(
            nb[k],
            std::max(B[j], pair_speed_ratio(cand[s][j], cand[s + 1][k], p)));
    B.swap(nb);
  }
  double k = kInf;
  for (double b : B) k = std::min(k, b);
  return k;
}

}  // namespace ts
