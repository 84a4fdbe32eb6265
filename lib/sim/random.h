#pragma once
// Seeded random numbers that give the same values with every standard
// library. std::mt19937_64 is fully specified by the standard, but the
// std::*_distribution classes are not (libstdc++ and libc++ draw different
// numbers from the same engine), so the distributions are written here from
// the raw 64-bit output.

#include <cstdint>
#include <random>

namespace ts {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  // A seed for an independent stream `stream` of `seed` (SplitMix64 of the
  // pair), so that e.g. the furniture of a scene does not shift when the
  // layout draws one more number.
  static std::uint64_t derive(std::uint64_t seed, std::uint64_t stream) {
    std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (stream + 1);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }

  // Uniform in [0, 1) with 53 random bits.
  double uniform() {
    return static_cast<double>(engine_() >> 11) * (1.0 / 9007199254740992.0);
  }
  // Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform whole number in [lo, hi] (both included; lo <= hi).
  long uniform_int(long lo, long hi) {
    const double span = static_cast<double>(hi - lo + 1);
    const long k = lo + static_cast<long>(uniform() * span);
    return k > hi ? hi : k;
  }
  // True with probability p.
  bool chance(double p) { return uniform() < p; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace ts
