#include "lgp/core/rng.hpp"

#include <cassert>
#include <cmath>

namespace lgp {
namespace {

uint64_t splitmix64(uint64_t& x) {
  uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

inline uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

}  // namespace

Rng::Rng(uint64_t seed) {
  uint64_t x = seed;
  for (auto& s : s_) s = splitmix64(x);
}

uint64_t Rng::next() {
  const uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double Rng::uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

double Rng::uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

int Rng::integer(int n) {
  assert(n > 0);
  // Lemire's multiply-shift with rejection: unbiased.
  const uint64_t range = static_cast<uint64_t>(n);
  const uint64_t threshold = (0 - range) % range;
  for (;;) {
    const uint64_t x = next();
    const __uint128_t m = static_cast<__uint128_t>(x) * range;
    if (static_cast<uint64_t>(m) >= threshold) return static_cast<int>(m >> 64);
  }
}

double Rng::normal(double mean, double stddev) {
  // Marsaglia's polar method; deterministic given the bit stream.
  if (haveSpare_) {
    haveSpare_ = false;
    return mean + stddev * spare_;
  }
  double u, v, s;
  do {
    u = 2.0 * uniform() - 1.0;
    v = 2.0 * uniform() - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double f = std::sqrt(-2.0 * std::log(s) / s);
  spare_ = v * f;
  haveSpare_ = true;
  return mean + stddev * u * f;
}

}  // namespace lgp
