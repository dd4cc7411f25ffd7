#pragma once
// --labels FILE.yaml: for each input (or one capture of a recording) the category of its objects:
//   learn0.pcd: box                        # every object of the capture
//   learn1.pcd: {objects: {1: box, 3: cup}} # by number: the segmenter's order from 1, as `gpipm segment` and
//                                           # the --interactive picture number them (or a list: [box, "", cup])
//   learn2.pcd:                            # by position in the cloud's frame: the nearest centroid within radius
//     radius: 0.05
//     positions: [{at: [0.10, 0.02, 0.91], label: cup}]
// A key is an input as given, its file name, its stem, or STEM_K for message K of a recording.
#include <map>
#include <string>
#include <vector>

#include "capture_source.hpp"
#include "object_labels.hpp"

namespace gpipm::perception::dataset {

class LabelFile {
 public:
  // Throws std::runtime_error naming the file and the key (and the line) for a file that cannot be read, a key that
  // names none of `inputs`, an entry of the wrong shape, an unknown field or a category that cannot be one.
  LabelFile(const std::string& path, const std::vector<std::string>& inputs);

  // The entry for the capture (its own key first, then its input's); nullptr when the file has none.
  const CaptureLabels* find(const Capture& capture) const;

 private:
  std::map<std::string, CaptureLabels> entries_;
};

}  // namespace gpipm::perception::dataset
