#include "gpipm_sorting/operator_labels.hpp"

#include <algorithm>
#include <stdexcept>

namespace gpipm::sorting {

void OperatorLabels::note_view(int64_t stamp_ns, const std::vector<std::uint32_t>& object_ids,
                               const std::vector<int>& tracks) {
  for (std::size_t k = 0; k < object_ids.size() && k < tracks.size(); ++k)
    if (tracks[k] != 0) last_seen_[tracks[k]] = {stamp_ns, object_ids[k]};
}

std::optional<OperatorLabels::Seen> OperatorLabels::correct(int track_id, const std::string& label,
                                                            const std::vector<std::string>& class_names) {
  const auto it = std::find(class_names.begin(), class_names.end(), label);
  if (it == class_names.end()) {
    std::string known;
    for (const auto& c : class_names) known += (known.empty() ? "" : ", ") + c;
    throw std::invalid_argument("the operator's label '" + label + "' for track " + std::to_string(track_id) +
                                " is not a class of the classifier (" + (known.empty() ? "none seen yet" : known) + ")");
  }
  told_[track_id] = static_cast<int>(it - class_names.begin());
  const auto seen = last_seen_.find(track_id);
  if (seen == last_seen_.end()) return std::nullopt;
  return seen->second;
}

int OperatorLabels::told(int track_id) const {
  const auto it = told_.find(track_id);
  return it == told_.end() ? -1 : it->second;
}

void OperatorLabels::clear() {
  last_seen_.clear();
  told_.clear();
}

}  // namespace gpipm::sorting
