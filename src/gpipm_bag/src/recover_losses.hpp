#pragma once
// What damage cost a recovered file, from the input's summary: the chunks its chunk index lists that
// were not read, their time ranges and message counts (from their Message Index records, which sit
// after the chunk and often survive its damage), and the statistics' counts minus what was kept.
// Private to recover.

#include <cstdint>
#include <map>
#include <set>

#include "gpipm_bag/mcap_reader.hpp"
#include "gpipm_bag/mcap_recover.hpp"
#include "posix_file.hpp"

namespace gpipm::bag::detail {

void account_losses(const McapReader& summary, const ReadOnlyFile& input, const std::set<std::uint64_t>& kept_chunks,
                    const std::map<std::uint16_t, std::uint64_t>& kept_by_channel, RecoverReport& report);

}  // namespace gpipm::bag::detail
