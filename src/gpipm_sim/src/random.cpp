#include "gpipm_sim/random.hpp"

#include <cmath>
#include <vector>

namespace gpipm::sim {

namespace {

uint64_t splitmix64(uint64_t& x) {
  uint64_t z = (x += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Inverse of the standard normal CDF by Newton's method from a nearby start (the previous table entry).
double normal_quantile(double p, double start) {
  double x = start;
  for (int i = 0; i < 50; ++i) {
    const double cdf = 0.5 * std::erfc(-x / std::sqrt(2.0));
    const double pdf = std::exp(-0.5 * x * x) / std::sqrt(2.0 * M_PI);
    const double step = (cdf - p) / pdf;
    x -= step;
    if (std::abs(step) < 1e-12) break;
  }
  return x;
}

constexpr int kQuantileBits = 12;

const std::vector<float>& quantile_table() {
  static const std::vector<float> table = [] {
    const int n = 1 << kQuantileBits;
    std::vector<float> t(n + 1);
    // Entries at (i + 0.5) / n, the last one repeated for the interpolation at the top end. The middle entry is
    // 0; from there outwards each entry starts Newton's method from its neighbour.
    std::vector<double> q(n);
    for (int i = n / 2; i < n; ++i) q[i] = normal_quantile((i + 0.5) / n, i == n / 2 ? 0.0 : q[i - 1]);
    for (int i = n / 2 - 1; i >= 0; --i) q[i] = -q[n - 1 - i];
    for (int i = 0; i < n; ++i) t[i] = static_cast<float>(q[i]);
    t[n] = t[n - 1];
    return t;
  }();
  return table;
}

}  // namespace

Random::Random(uint64_t seed) {
  for (auto& s : state_) s = splitmix64(seed);
}

float Random::fast_normal() {
  static const std::vector<float>& table = quantile_table();
  const uint64_t bits = next();
  const auto index = static_cast<std::size_t>(bits >> (64 - kQuantileBits));
  const float fraction = static_cast<float>((bits >> 20) & 0xffffffu) * (1.0f / 16777216.0f);
  return table[index] + fraction * (table[index + 1] - table[index]);
}

double Random::uniform() { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); }

double Random::uniform(double low, double high) { return low + (high - low) * uniform(); }

int Random::uniform_int(int low, int high) {
  if (high <= low) return low;
  const uint64_t span = static_cast<uint64_t>(static_cast<int64_t>(high) - low) + 1;
  return static_cast<int>(low + static_cast<int64_t>(next() % span));
}

double Random::normal(double mean, double sigma) {
  // Marsaglia's polar method: two normal draws per accepted pair, the second kept for the next call.
  if (has_spare_) {
    has_spare_ = false;
    return mean + sigma * spare_;
  }
  double u, v, s;
  do {
    u = 2.0 * uniform() - 1.0;
    v = 2.0 * uniform() - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double factor = std::sqrt(-2.0 * std::log(s) / s);
  spare_ = v * factor;
  has_spare_ = true;
  return mean + sigma * u * factor;
}

uint64_t derive_seed(uint64_t seed, uint64_t stream) {
  // splitmix64 finaliser over the combination: nearby seeds give unrelated sequences.
  uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace gpipm::sim
