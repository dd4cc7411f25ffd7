#include "gpipm_sim/depth_noise.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gpipm::sim {

double axial_sigma(const DepthNoiseOptions& o, double z) {
  return o.axial_sigma_at_0_4 + o.axial_sigma_quadratic * (z - 0.4) * (z - 0.4);
}

double quantise_depth(const DepthNoiseOptions& o, double z) {
  const double fb = o.disparity_focal * o.disparity_baseline;
  const double disparity = fb / z;
  const double q = std::max(o.disparity_subpixel, 1e-9);
  const double quantised = std::round(disparity / q) * q;
  return quantised > 0 ? fb / quantised : std::numeric_limits<double>::quiet_NaN();
}

void apply_depth_noise(const DepthNoiseOptions& o, int width, int height, std::vector<float>& depth,
                       const std::vector<float>& cos_incidence, Random& random) {
  if (!o.enabled) return;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::size_t n = static_cast<std::size_t>(width) * height;
  // Lateral noise and edges look at the clean image, not at what the earlier steps made of it.
  const std::vector<float> clean = (o.lateral || o.edge_dropout) ? depth : std::vector<float>();
  auto at = [&](int u, int v) { return clean[static_cast<std::size_t>(v) * width + u]; };

  if (o.lateral && o.lateral_sigma_pixels > 0) {
    // The displacement only matters rounded to whole pixels, so it is drawn from the distribution of
    // round(N(0, sigma)) directly: one 32-bit uniform per axis instead of a Gaussian draw.
    const int reach = std::max(1, static_cast<int>(std::ceil(5 * o.lateral_sigma_pixels)));
    std::vector<uint32_t> cdf;  // P(offset <= k - reach) scaled to 2^32
    for (int k = -reach; k <= reach; ++k) {
      const double upper = (k + 0.5) / (o.lateral_sigma_pixels * std::sqrt(2.0));
      const double p = 0.5 * std::erfc(-upper);
      cdf.push_back(static_cast<uint32_t>(std::min(p * 4294967296.0, 4294967295.0)));
    }
    cdf.back() = 0xffffffffu;
    auto offset = [&](uint32_t r) {
      int k = 0;
      while (r > cdf[static_cast<std::size_t>(k)]) ++k;
      return k - reach;
    };
    for (int v = 0; v < height; ++v) {
      for (int u = 0; u < width; ++u) {
        const uint64_t bits = random.next();
        const int su = std::clamp(u + offset(static_cast<uint32_t>(bits)), 0, width - 1);
        const int sv = std::clamp(v + offset(static_cast<uint32_t>(bits >> 32)), 0, height - 1);
        depth[static_cast<std::size_t>(v) * width + u] = at(su, sv);
      }
    }
  }
  if (o.edge_dropout && o.edge_dropout_probability > 0) {
    // A pixel is on an edge when it and its right or lower neighbour differ by a jump (or one of them is
    // missing); both get marked, then the marks grow to edge_radius pixels.
    std::vector<uint8_t> edge(n, 0);
    auto jump = [&](float a, float b) {
      if (std::isnan(a) || std::isnan(b)) return std::isnan(a) != std::isnan(b);
      return std::abs(a - b) > static_cast<float>(o.edge_jump + o.edge_jump_relative * std::min(a, b));
    };
    for (int v = 0; v < height; ++v) {
      for (int u = 0; u < width; ++u) {
        const std::size_t i = static_cast<std::size_t>(v) * width + u;
        if (u + 1 < width && jump(clean[i], clean[i + 1])) edge[i] = edge[i + 1] = 1;
        if (v + 1 < height && jump(clean[i], clean[i + width])) edge[i] = edge[i + width] = 1;
      }
    }
    for (int grow = 1; grow < o.edge_radius; ++grow) {
      const std::vector<uint8_t> seed = edge;
      for (int v = 0; v < height; ++v) {
        for (int u = 0; u < width; ++u) {
          const std::size_t i = static_cast<std::size_t>(v) * width + u;
          if (seed[i]) continue;
          edge[i] = (u > 0 && seed[i - 1]) || (u + 1 < width && seed[i + 1]) || (v > 0 && seed[i - width]) ||
                    (v + 1 < height && seed[i + width]);
        }
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (edge[i] && !std::isnan(depth[i]) && random.uniform() < o.edge_dropout_probability) depth[i] = nan;
    }
  }
  const double cos_limit = std::cos(o.max_incidence_degrees * M_PI / 180.0);
  for (std::size_t i = 0; i < n; ++i) {
    float& z = depth[i];
    if (std::isnan(z)) continue;
    if (o.grazing_dropout && !cos_incidence.empty() && cos_incidence[i] < cos_limit) {
      z = nan;
      continue;
    }
    double d = z;
    if (o.axial) d += axial_sigma(o, d) * random.fast_normal();
    if (o.quantisation) d = quantise_depth(o, d);
    z = static_cast<float>(d);
  }
}

}  // namespace gpipm::sim
