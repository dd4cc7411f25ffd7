#pragma once
// The SceneModel component's memory for the operator's corrections ("refused by the operator: it is a cup"): where
// each track was last seen (the view's stamp and the segment's object id, by which the ObjectClassifier finds the
// descriptor it classified) and the label the operator gave each track, which from then on is its belief.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace gpipm::sorting {

class OperatorLabels {
 public:
  struct Seen {
    int64_t stamp_ns = 0;    // the view's header stamp
    std::uint32_t object_id = 0;
  };
  // One integrated view: `object_ids[k]` and `tracks[k]` of each of its objects (track 0: none).
  void note_view(int64_t stamp_ns, const std::vector<std::uint32_t>& object_ids, const std::vector<int>& tracks);
  // The operator says track `track_id` is `label`: remembered, and where the track was last seen is returned
  // (nullopt: never seen). Throws std::invalid_argument naming the label and the classes when `label` is not one
  // of `class_names`.
  std::optional<Seen> correct(int track_id, const std::string& label, const std::vector<std::string>& class_names);
  // The class index the operator gave the track, or -1.
  int told(int track_id) const;
  void clear();

 private:
  std::map<int, Seen> last_seen_;
  std::map<int, int> told_;
};

}  // namespace gpipm::sorting
