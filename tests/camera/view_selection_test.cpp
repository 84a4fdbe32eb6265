// The exact DP of eq. 8 (camera/view_selection.h) against brute-force
// enumeration, the limits of its weights, and the minimal relaxation.

#include "camera/view_selection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/error.h"

namespace ts {
namespace {

// Random candidates around a straight base path along +x: positions within
// `spread` m of the path point, yaw and pitch in [-0.6, 0.6] rad, quality
// in [0, 1]. `grid` > 0 rounds every number to a multiple of 1/grid (exact
// in binary), which produces many exactly tied energies.
CandidateSets random_instance(std::mt19937& rng, int S, int C, double spread,
                              int grid) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), q(0.0, 1.0);
  auto round = [&](double v) {
    return grid > 0 ? std::round(v * grid) / grid : v;
  };
  CandidateSets sets(S);
  for (int s = 0; s < S; ++s)
    for (int c = 0; c < C; ++c) {
      const Eigen::Vector3d p(round(0.1 * s + spread * u(rng)),
                              round(spread * u(rng)),
                              round(1.0 + spread * u(rng)));
      sets[s].push_back(make_candidate(p, round(0.6 * u(rng)),
                                       round(0.6 * u(rng)), round(q(rng))));
    }
  return sets;
}

SelectionParams params(double dt, double vm, double am) {
  SelectionParams p;
  p.omega_v = 1.0;
  p.omega_l = 10.0;
  p.omega_a = 1.0;
  p.max_speed = vm;
  p.max_angular_speed = am;
  p.dt = dt;
  return p;
}

TEST(ViewSelection, DpEqualsBruteForceOnRandomInstances) {
  std::mt19937 rng(7);
  int feasible = 0, infeasible = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const CandidateSets sets = random_instance(rng, 6, 4, 0.1, 0);
    // Limits tight enough that some chains (and some whole instances) are
    // infeasible: pairs move ~0.1 m and turn ~0.6 rad per 0.4 s.
    const SelectionParams p = params(0.4, 0.5, 1.6);
    const Selection dp = select_views(sets, p);
    const Selection bf = select_views_brute_force(sets, p);
    ASSERT_EQ(dp.feasible, bf.feasible) << "trial " << trial;
    if (!bf.feasible) {
      ++infeasible;
      continue;
    }
    ++feasible;
    EXPECT_EQ(dp.chosen, bf.chosen) << "trial " << trial;
    EXPECT_NEAR(dp.terms.energy, bf.terms.energy, 1e-12) << "trial " << trial;
    EXPECT_TRUE(chain_feasible(sets, dp.chosen, p));
  }
  // The instances exercise both outcomes.
  EXPECT_GT(feasible, 50);
  EXPECT_GT(infeasible, 0);
}

TEST(ViewSelection, TiesAreBrokenLikeTheBruteForce) {
  // Dyadic data: every energy is exact, so equal chains tie exactly and
  // both must return the lexicographically first optimal chain.
  std::mt19937 rng(11);
  int ties = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const CandidateSets sets = random_instance(rng, 6, 4, 0.25, 4);
    SelectionParams p = params(1.0, 10.0, 10.0);
    if (trial % 2) p.omega_l = p.omega_a = 0.0;  // many ties of the V sum
    const Selection dp = select_views(sets, p);
    const Selection bf = select_views_brute_force(sets, p);
    ASSERT_TRUE(bf.feasible);
    EXPECT_EQ(dp.chosen, bf.chosen) << "trial " << trial;
    EXPECT_EQ(dp.terms.energy, bf.terms.energy) << "trial " << trial;
    // Count instances where another chain has the same energy: the test
    // must really contain ties.
    std::vector<int> chain(6, 0);
    for (int n = 0; n < 4096; ++n) {
      int r = n;
      for (int s = 5; s >= 0; --s, r /= 4) chain[s] = r % 4;
      if (chain != bf.chosen &&
          chain_energy(sets, chain, p).energy == bf.terms.energy) {
        ++ties;
        break;
      }
    }
  }
  EXPECT_GT(ties, 10);
}

TEST(ViewSelection, EnergyTermsOfAKnownChain) {
  // Three samples: positions 0, 1, 3 on x (second difference 1 m), yaws
  // 0, 0.5, 0.5 (second difference -0.5 rad), pitch 0; V = 0.5 each.
  CandidateSets sets(3);
  sets[0].push_back(make_candidate({0, 0, 1}, 0.0, 0.0, 0.5));
  sets[1].push_back(make_candidate({1, 0, 1}, 0.5, 0.0, 0.5));
  sets[2].push_back(make_candidate({3, 0, 1}, 0.5, 0.0, 0.5));
  SelectionParams p = params(1.0, 10.0, 10.0);
  p.omega_v = 2.0;
  p.omega_l = 3.0;
  p.omega_a = 4.0;
  const SelectionTerms t = chain_energy(sets, {0, 0, 0}, p);
  EXPECT_DOUBLE_EQ(t.quality, 1.5);
  EXPECT_DOUBLE_EQ(t.linear, 1.0);
  EXPECT_DOUBLE_EQ(t.angular, 0.25);
  EXPECT_DOUBLE_EQ(t.energy, -2.0 * 1.5 + 3.0 * 1.0 + 4.0 * 0.25);
  // Yaw differences wrap: -3.0 -> 3.0 is a turn of 2 pi - 6 rad, not 6.
  CandidateSets w(3);
  w[0].push_back(make_candidate({0, 0, 1}, 3.0, 0.0, 0));
  w[1].push_back(make_candidate({0, 0, 1}, -3.0, 0.0, 0));
  w[2].push_back(make_candidate({0, 0, 1}, -3.0, 0.0, 0));
  const double turn = 2.0 * M_PI - 6.0;
  EXPECT_NEAR(chain_energy(w, {0, 0, 0}, p).angular, turn * turn, 1e-12);
  EXPECT_NEAR(view_angle_between(w[0][0], w[1][0]), turn, 1e-9);
}

TEST(ViewSelection, WithoutViewQualityTheSmoothestFeasibleChainWins) {
  // omega_V = 0: the DP returns the chain of least smoothness energy, which
  // the brute force confirms, and it ignores the qualities entirely.
  std::mt19937 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    CandidateSets sets = random_instance(rng, 6, 4, 0.1, 0);
    SelectionParams p = params(0.4, 0.5, 1.5);
    p.omega_v = 0.0;
    const Selection a = select_views(sets, p);
    for (auto& s : sets)
      for (auto& c : s) c.quality = 1.0 - c.quality;  // flip the qualities
    const Selection b = select_views(sets, p);
    ASSERT_EQ(a.feasible, b.feasible);
    if (!a.feasible) continue;
    EXPECT_EQ(a.chosen, b.chosen);
    const Selection bf = select_views_brute_force(sets, p);
    EXPECT_EQ(a.chosen, bf.chosen);
    const double smooth = 10.0 * a.terms.linear + a.terms.angular;
    EXPECT_NEAR(a.terms.energy, smooth, 1e-12);
  }
  // A straight line of candidates beside noisy ones: the line is chosen.
  CandidateSets line(5);
  for (int s = 0; s < 5; ++s) {
    line[s].push_back(make_candidate({0.1 * s, 0.2 * (s % 2), 1}, 0, 0, 1));
    line[s].push_back(make_candidate({0.1 * s, 0.0, 1}, 0.1, 0, 0));
  }
  SelectionParams p = params(0.4, 1.0, 1.0);
  p.omega_v = 0.0;
  const Selection sel = select_views(line, p);
  EXPECT_EQ(sel.chosen, std::vector<int>({1, 1, 1, 1, 1}));
  EXPECT_NEAR(sel.terms.linear, 0.0, 1e-15);
}

TEST(ViewSelection, WithoutSmoothingEachSampleTakesItsBestCandidate) {
  std::mt19937 rng(9);
  for (int trial = 0; trial < 20; ++trial) {
    const CandidateSets sets = random_instance(rng, 8, 10, 0.1, 0);
    SelectionParams p = params(0.4, 100.0, 100.0);  // no active limit
    p.omega_l = p.omega_a = 0.0;
    const Selection sel = select_views(sets, p);
    ASSERT_TRUE(sel.feasible);
    for (int s = 0; s < 8; ++s) {
      int best = 0;
      for (int c = 1; c < 10; ++c)
        if (sets[s][c].quality > sets[s][best].quality) best = c;
      EXPECT_EQ(sel.chosen[s], best) << "sample " << s;
    }
  }
}

TEST(ViewSelection, SpeedLimitsExcludePairs) {
  // Two samples 1 s apart; candidate 1 at s = 1 is the better view but 2 m
  // away (above v_m = 0.5 m/s), candidate 0 is 0.4 m away.
  CandidateSets sets(2);
  sets[0].push_back(make_candidate({0, 0, 1}, 0, 0, 0.0));
  sets[1].push_back(make_candidate({0.4, 0, 1}, 0, 0, 0.1));
  sets[1].push_back(make_candidate({2.0, 0, 1}, 0, 0, 1.0));
  const SelectionParams p = params(1.0, 0.5, 0.7);
  EXPECT_EQ(select_views(sets, p).chosen, std::vector<int>({0, 0}));
  // Turning 1 rad in 1 s is above a_m = 0.7 rad/s.
  sets[1][0] = make_candidate({0.4, 0, 1}, 1.0, 0, 0.1);
  EXPECT_FALSE(select_views(sets, p).feasible);
  EXPECT_NEAR(pair_speed_ratio(sets[0][0], sets[1][0], p), 1.0 / 0.7, 1e-9);
}

TEST(ViewSelection, MinimalRelaxationIsTheBottleneckOfTheBestChain) {
  // Brute-force the bottleneck on random instances: min over chains of the
  // largest pair ratio; scaling the limits by it makes the DP feasible, and
  // by slightly less keeps it infeasible.
  std::mt19937 rng(3);
  for (int trial = 0; trial < 30; ++trial) {
    const CandidateSets sets = random_instance(rng, 5, 3, 0.3, 0);
    const SelectionParams p = params(0.2, 0.5, 0.7);
    double ref = 1e300;
    std::vector<int> chain(5);
    for (int n = 0; n < 243; ++n) {
      int r = n;
      for (int s = 4; s >= 0; --s, r /= 3) chain[s] = r % 3;
      double worst = 0;
      for (int s = 0; s < 4; ++s)
        worst = std::max(worst, pair_speed_ratio(sets[s][chain[s]],
                                                 sets[s + 1][chain[s + 1]], p));
      ref = std::min(ref, worst);
    }
    const double k = minimal_speed_relaxation(sets, p);
    EXPECT_NEAR(k, ref, 1e-12 * ref);
    SelectionParams relaxed = p;
    relaxed.max_speed *= k * (1 + 1e-12);
    relaxed.max_angular_speed *= k * (1 + 1e-12);
    EXPECT_TRUE(select_views(sets, relaxed).feasible);
    relaxed.max_speed = p.max_speed * k * 0.999;
    relaxed.max_angular_speed = p.max_angular_speed * k * 0.999;
    EXPECT_FALSE(select_views(sets, relaxed).feasible);
  }
}

TEST(ViewSelection, SingleSampleAndBadInput) {
  CandidateSets one(1);
  one[0].push_back(make_candidate({0, 0, 1}, 0, 0, 0.2));
  one[0].push_back(make_candidate({0, 0, 1}, 0, 0, 0.7));
  one[0].push_back(make_candidate({0, 0, 1}, 0, 0, 0.7));
  const SelectionParams p = params(1.0, 0.5, 0.7);
  EXPECT_EQ(select_views(one, p).chosen, std::vector<int>({1}));
  EXPECT_EQ(select_views_brute_force(one, p).chosen, std::vector<int>({1}));
  EXPECT_THROW(select_views({}, p), Error);
  CandidateSets hole(2);
  hole[0] = one[0];
  EXPECT_THROW(select_views(hole, p), Error);
  SelectionParams bad = p;
  bad.dt = 0.0;
  EXPECT_THROW(select_views(one, bad), Error);
  bad = p;
  bad.omega_l = -1.0;
  EXPECT_THROW(select_views(one, bad), Error);
}

}  // namespace
}  // namespace ts
