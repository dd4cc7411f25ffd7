#pragma once
// A soak run as a picture: each process's resident memory and open descriptors, and every cycle's time, over the
// run's minutes, the warm-up shaded.
#include <string>
#include <vector>

#include "soak_summary.hpp"

namespace gpipm::soak {

void write_soak_png(const std::vector<UsageSample>& usage, const std::vector<CycleSample>& cycles,
                    double warmup_minutes, double total_minutes, const std::string& path);

}  // namespace gpipm::soak
