#pragma once
// Deterministic random numbers: the same seed gives the same draws on every machine and
// compiler (no std:: distributions, whose output is implementation-defined).
//
// Per-item streams: Rng::Derive(run_seed, "stream name", index) gives an independent
// generator for item `index` of a named stream, so that shards, resumes and reruns draw
// exactly the same numbers for the same item.

#include <cmath>
#include <cstdint>
#include <string_view>
#include <vector>

namespace mjr {

/// SplitMix64-seeded xoshiro256** generator with hand-written distributions.
class Rng {
 public:
  explicit Rng(uint64_t seed) {
    uint64_t x = seed;
    for (auto& s : s_) s = SplitMix(x);
  }

  /// Generator for item `index` of stream `stream` under `run_seed`.
  static Rng Derive(uint64_t run_seed, std::string_view stream, uint64_t index = 0) {
    uint64_t h = 1469598103934665603ull;  // FNV-1a of the stream name
    for (unsigned char c : stream) h = (h ^ c) * 1099511628211ull;
    uint64_t x = run_seed ^ (h * 0x9E3779B97F4A7C15ull);
    x = SplitMix(x) ^ (index * 0xD1B54A32D192ED03ull);
    return Rng(SplitMix(x));
  }

  /// Uniform 64-bit integer.
  uint64_t NextU64() {
    const uint64_t result = Rotl(s_[1] * 5, 7) * 9;
    const uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = Rotl(s_[3], 45);
    return result;
  }

  /// Uniform in [0, 1) with 53 random bits.
  double Uniform() { return (NextU64() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  /// Uniform integer in [lo, hi] (inclusive). Precondition: lo <= hi.
  int64_t UniformInt(int64_t lo, int64_t hi) {
    const uint64_t span = static_cast<uint64_t>(hi - lo) + 1;
    if (span == 0) return static_cast<int64_t>(NextU64());
    const uint64_t limit = UINT64_MAX - UINT64_MAX % span;  // rejection: no modulo bias
    uint64_t v;
    do v = NextU64();
    while (v >= limit);
    return lo + static_cast<int64_t>(v % span);
  }
  /// Normal(mean, stddev) by the Box-Muller transform.
  double Normal(double mean = 0.0, double stddev = 1.0) {
    if (has_spare_) {
      has_spare_ = false;
      return mean + stddev * spare_;
    }
    double u1;
    do u1 = Uniform();
    while (u1 <= 0.0);
    const double u2 = Uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2.0 * M_PI * u2);
    has_spare_ = true;
    return mean + stddev * r * std::cos(2.0 * M_PI * u2);
  }
  /// True with probability p.
  bool Bernoulli(double p) { return Uniform() < p; }
  /// A uniformly chosen element. Precondition: !v.empty().
  template <typename T>
  const T& Pick(const std::vector<T>& v) {
    return v[static_cast<size_t>(UniformInt(0, static_cast<int64_t>(v.size()) - 1))];
  }

 private:
  static uint64_t Rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  static uint64_t SplitMix(uint64_t& x) {
    uint64_t z = (x += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  uint64_t s_[4];
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace mjr
