#pragma once
// A seeded random source whose draws are the same on every platform and standard library (the standard
// distributions are not specified bit for bit, and worlds and noise must be reproducible from a seed):
// xoshiro256** seeded through splitmix64, with our own uniform and normal transforms.
#include <cstdint>

namespace gpipm::sim {

class Random {
 public:
  explicit Random(uint64_t seed);

  double uniform();                          // [0, 1)
  double uniform(double low, double high);   // [low, high)
  int uniform_int(int low, int high);        // [low, high], both inclusive
  double normal(double mean = 0.0, double sigma = 1.0);
  // A standard normal from a quantile table (4096 steps, linearly interpolated; tails cut at 3.7 sigma, which
  // takes 0.1 % off the variance): several times cheaper, for per-pixel sensor noise.
  float fast_normal();
  uint64_t next() {
    const uint64_t result = rotl(state_[1] * 5, 7) * 9;
    const uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }

 private:
  static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  uint64_t state_[4];
  bool has_spare_ = false;
  double spare_ = 0.0;
};

// A new seed derived from a seed and a stream number, so that independent parts draw independent sequences.
uint64_t derive_seed(uint64_t seed, uint64_t stream);

}  // namespace gpipm::sim
