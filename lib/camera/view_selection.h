#pragma once
// Discrete view selection of §5.2: one candidate view per path sample,
// minimising the discretised energy of eq. 8,
//
//   E = -w_V sum_s V(q_s, a_s)
//       + w_L sum_s |q_{s-1} - 2 q_s + q_{s+1}|^2
//       + w_A sum_s |a_{s-1} - 2 a_s + a_{s+1}|^2,
//
// subject to speed limits between consecutive samples. The paper solves it
// as a 0-1 integer linear programme; the energy is a second-order chain, so
// dynamic programming over pairs of consecutive candidates finds the exact
// optimum in O(S C^3) (select_views). select_views_brute_force enumerates
// every chain and is the reference of the tests and the benchmark.
//
// Conventions. Positions q in metres (world = floor frame, +z up). The
// viewing angle a = (yaw, pitch) in radians: yaw counter-clockwise about +z
// from +x, pitch positive = looking down (as CameraMount). Yaw differences
// are wrapped into (-pi, pi] before they enter the second difference.
//
// Speed limits. A pair of candidates at samples s and s+1 (dt seconds
// apart) is feasible when |q_{s+1} - q_s| <= v_m dt and the rotation angle
// between the two camera orientations is <= a_m dt. This consecutive form
// implies eq. 8's central form |q_{s+1} - q_{s-1}| <= 2 v_m dt (triangle
// inequality) and is what makes the interpolated trajectory obey the
// limits at any output rate (traj_opt.h): the central form alone admits
// zig-zags that no interpolation through the views can follow in time.
//
// Ties. The optimum returned is the lexicographically smallest chain
// (c_0, c_1, ...) among those of minimal energy, as the brute force that
// enumerates chains in lexicographic order and keeps a chain only when it
// is strictly better finds it. With exactly representable data (the tie
// tests) both compute identical energies, so they agree bit for bit.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace ts {

// One candidate view at one path sample.
struct CandidateView {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // q, world, metres
  double yaw = 0.0;      // radians, world, counter-clockwise from +x
  double pitch = 0.0;    // radians, + = looking down
  double quality = 0.0;  // V(q, a) in [0, 1] (map/view_quality.h)
  // The camera-to-world rotation of the optical frame (x right, y down,
  // z forward) of (yaw, pitch), no roll; set by make_candidate.
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
};

// A candidate with its rotation filled from yaw and pitch (optical_pose).
CandidateView make_candidate(const Eigen::Vector3d& position, double yaw,
                             double pitch, double quality);

// candidates[s] = the candidate views at path sample s (s = 0..S-1).
using CandidateSets = std::vector<std::vector<CandidateView>>;

struct SelectionParams {
  double omega_v = 1.0;    // w_V, weight of the view quality (1)
  double omega_l = 10.0;   // w_L, position second differences (1/m^2)
  double omega_a = 1.0;    // w_A, angle second differences (1/rad^2)
  double max_speed = 0.5;  // v_m, m/s
  double max_angular_speed = 0.6981317007977318;  // a_m, rad/s (40 deg/s)
  double dt = 1.0;  // seconds between consecutive samples (> 0)
};

// The energy terms of one chain: the sums without weights, and E.
struct SelectionTerms {
  double quality = 0.0;  // sum_s V (1)
  double linear = 0.0;   // sum_s |q_{s-1} - 2 q_s + q_{s+1}|^2 (m^2)
  double angular = 0.0;  // sum_s |a_{s-1} - 2 a_s + a_{s+1}|^2 (rad^2)
  double energy = 0.0;   // E of eq. 8 with the weights
};

struct Selection {
  bool feasible = false;    // false: no chain satisfies the speed limits
  std::vector<int> chosen;  // candidate index per sample (empty if infeasible)
  SelectionTerms terms;     // chain_energy of `chosen`
};

// Largest of |q_b - q_a| / (v_m dt) and angle(a, b) / (a_m dt): the pair
// (a at s, b at s+1) is feasible when this is <= 1.
double pair_speed_ratio(const CandidateView& a, const CandidateView& b,
                        const SelectionParams& params);

// Rotation angle (radians, [0, pi]) between the orientations of two views.
double view_angle_between(const CandidateView& a, const CandidateView& b);

// The angle second difference |a_{s-1} - 2 a_s + a_{s+1}|^2 (rad^2), yaw
// differences wrapped into (-pi, pi].
double angle_second_difference2(const CandidateView& a, const CandidateView& b,
                                const CandidateView& c);

// The terms of eq. 8 for `chain` (one index per sample), summed in sample
// order. Does not check feasibility (see chain_feasible).
SelectionTerms chain_energy(const CandidateSets& candidates,
                            const std::vector<int>& chain,
                            const SelectionParams& params);
bool chain_feasible(const CandidateSets& candidates,
                    const std::vector<int>& chain,
                    const SelectionParams& params);

// The exact optimum by dynamic programming over pairs of consecutive
// candidates. Throws ts::Error("", ...) when a sample has no candidate, no
// sample is given, or a parameter is out of range (dt <= 0, limits <= 0,
// negative weights).
Selection select_views(const CandidateSets& candidates,
                       const SelectionParams& params);

// The same optimum by enumerating all prod_s |candidates[s]| chains in
// lexicographic order (tests and benchmarks; refuses more than 1e8 chains).
Selection select_views_brute_force(const CandidateSets& candidates,
                                   const SelectionParams& params);

// The smallest factor k >= 0 such that scaling both limits (v_m, a_m) by k
// leaves a feasible chain: min over chains of max over consecutive pairs of
// pair_speed_ratio (a bottleneck-path dynamic programme, O(S C^2)). 0 for
// a single sample. The minimal relaxation of an infeasible problem is
// k (slightly enlarged so that rounding cannot undo it).
double minimal_speed_relaxation(const CandidateSets& candidates,
                                const SelectionParams& params);

}  // namespace ts
