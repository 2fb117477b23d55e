#pragma once
// The one seeded random generator that every random choice draws from. It is explicit
// (xoshiro256** seeded through splitmix64) and so are its distributions, so the same seed gives
// the same numbers with any standard library: `lgp gen` promises the same bytes for a seed.

#include <cstdint>
#include <vector>

namespace lgp {

class Rng {
 public:
  explicit Rng(uint64_t seed = 0);

  uint64_t next();                       // 64 random bits
  double uniform();                      // [0, 1), 53-bit resolution
  double uniform(double lo, double hi);  // [lo, hi)
  int integer(int n);                    // uniform in {0, ..., n-1}; n > 0
  double normal(double mean = 0.0, double stddev = 1.0);
  bool bernoulli(double p) { return uniform() < p; }

  template <class T>
  void shuffle(std::vector<T>& v) {
    for (int i = static_cast<int>(v.size()) - 1; i > 0; --i) std::swap(v[i], v[integer(i + 1)]);
  }

 private:
  uint64_t s_[4];
  bool haveSpare_ = false;
  double spare_ = 0.0;
};

}  // namespace lgp
