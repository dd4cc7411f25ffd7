#pragma once
// What a recording says about the session it comes from.
#include <dds/dds.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "gpipm_bag/mcap_records.hpp"

namespace gpipm::bag::detail {

// start_time (UTC, ISO 8601), host, git_revision (GPIPM_GIT_REVISION in the environment, else the
// revision this was built from, else "unknown"), domain_id, pid; then `extra`, which wins on conflicts.
KeyValueMap session_metadata(dds_entity_t participant, const KeyValueMap& extra);

// Each file's content, named by its path. Throws std::runtime_error naming the file that cannot be read.
std::vector<std::pair<std::string, std::vector<std::uint8_t>>> read_attachments(const std::vector<std::string>& paths);

}  // namespace gpipm::bag::detail
