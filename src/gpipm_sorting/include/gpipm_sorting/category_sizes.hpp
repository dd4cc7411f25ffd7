#pragma once
// What each category's objects measure: the smallest and largest edges of their boxes, largest edge first, so that
// a segment can be judged against what its believed category allows. A segment far larger than any mug is likely
// a mug and its neighbour in one segment; one far smaller is likely part of an object (hidden or cut off).
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace gpipm::sorting {

struct SizeRange {
  Eigen::Vector3d min = Eigen::Vector3d::Zero(), max = Eigen::Vector3d::Zero();  // per sorted edge, metres
};

struct SizeJudgement {
  double oversize = 0;   // largest ratio of a segment edge to the category's largest such edge (> 1: too big)
  double undersize = 0;  // largest edge of the segment over the category's smallest largest edge (< 1: too small)
};

// A box's edges largest first: its size without its orientation (an object lying down swaps height and length).
Eigen::Vector3d sorted_extents(Eigen::Vector3d extents);

class CategorySizes {
 public:
  void add(const std::string& category, const Eigen::Vector3d& sorted_extents);  // widens the category's range
  bool empty() const { return ranges_.empty(); }
  const SizeRange* find(const std::string& category) const;
  // `sorted_extents` of a segment (largest first) against the category; zero judgement when it is not known.
  SizeJudgement judge(const std::string& category, const Eigen::Vector3d& sorted_extents) const;
  const std::map<std::string, SizeRange>& ranges() const { return ranges_; }

 private:
  std::map<std::string, SizeRange> ranges_;
};

// The simulator's categories as it builds them: `samples` random instances of each of `categories`, and every YCB
// scan of them listed in `ycb_directory`/categories.csv (none when empty). Throws what the simulator throws for an
// unknown category or an unreadable scan, naming it.
CategorySizes measure_simulated_sizes(const std::vector<std::string>& categories, const std::string& ycb_directory = "",
                                      int samples = 40);

}  // namespace gpipm::sorting
