// gpipm-learn-dataset (run as `gpipm learn dataset ...`): the descriptor CSV of `gpipm sim dataset` from real
// captures (PCD files, MCAP recordings), segmented and described as the TableSegmenter and ObjectDescriber
// components do, labelled per capture, per object (YAML) or by a person at the terminal. Lives in the perception
// package so that `gpipm learn` (gpipm_learning) stays free of PCL.
#include <gpipm/command_line.hpp>
#include <pcl/common/point_tests.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <stdexcept>

#include "gpipm_perception/bag_of_words.hpp"
#include "gpipm_perception/codebook.hpp"
#include "gpipm_perception/descriptor_csv.hpp"
#include "gpipm_perception/object_description.hpp"
#include "gpipm_perception/perception_parameters.hpp"
#include "gpipm_perception/table_segmenter.hpp"
#include "learn_dataset/capture_source.hpp"
#include "learn_dataset/dataset_options.hpp"
#include "learn_dataset/interactive_labels.hpp"
#include "learn_dataset/label_file.hpp"
#include "learn_dataset/object_labels.hpp"

namespace {

using namespace gpipm::perception;
using namespace gpipm::perception::dataset;
using Cloud = pcl::PointCloud<pcl::PointXYZRGBA>;
using Clock = std::chrono::steady_clock;

// A capture that failed without --skip-bad: already names the capture, ends the run.
class CaptureFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Tally {
  std::size_t captures = 0, objects = 0, unlabelled = 0, without_objects = 0, bad = 0;
  std::map<std::string, std::size_t> per_label;
};

// Everything the captures are described with, made once.
struct Describer {
  explicit Describer(const Options& o)
      : segmenter(parameters_from_file(o.params, "/table_segmenter", declare_table_segmenter_parameters)),
        description(parameters_from_file(o.params, "/object_describer", declare_description_parameters)),
        features(description.fpfh),
        codebook(Codebook::load(o.codebook)) {}
  TableSegmenter segmenter;
  DescriptionParameters description;
  FpfhFeatures features;
  Codebook codebook;
};

class DatasetBuilder {
 public:
  DatasetBuilder(const Options& o, const Describer& d) : o_(o), d_(d) {
    if (!o.labels_file.empty()) labels_ = std::make_unique<LabelFile>(o.labels_file, o.inputs);
    if (o.interactive) picture_dir_ = o.picture_dir.empty() ? std::filesystem::path(o.output).parent_path().string()
                                                            : o.picture_dir;
    if (picture_dir_.empty()) picture_dir_ = ".";
  }

  // False when the person stopped (q).
  bool add(const Capture& c) {
    try {
      return describe(c);
    } catch (const std::exception& e) {
      const std::string what = e.what();
      // Messages from the cloud readers name the file already; the segmenter's do not.
      const std::string message = what.find(c.input) == std::string::npos ? c.where + ": " + what : what;
      if (!o_.skip_bad) throw CaptureFailed(message + " (--skip-bad goes on past such captures)");
      std::fprintf(stderr, "[dataset] skipped %s\n", message.c_str());
      ++tally_.bad;
      return true;
    }
  }
  void skipped_input(const std::string& why) {
    if (!o_.skip_bad) throw std::runtime_error(why + " (--skip-bad goes on past such inputs)");
    std::fprintf(stderr, "[dataset] skipped %s\n", why.c_str());
    ++tally_.bad;
  }
  const std::vector<DescriptorRow>& rows() const { return rows_; }
  const Tally& tally() const { return tally_; }

 private:
  bool describe(const Capture& c) {
    const auto start = Clock::now();
    const Cloud::Ptr cloud = c.load();
    std::size_t finite = 0;
    for (const auto& p : cloud->points) finite += pcl::isFinite(p);
    if (finite == 0) throw std::runtime_error("empty cloud (no point with finite x, y, z)");
    const TableSegmentation s = d_.segmenter.segment(*cloud);
    if (s.status != SegmentationStatus::ok && s.status != SegmentationStatus::no_objects)
      throw std::runtime_error(std::string("no table found (") + to_string(s.status) + ": " + s.message + ")");
    ++tally_.captures;
    const Answers answers = labels_of(c, *cloud, s);
    std::size_t labelled = 0;
    for (std::size_t k = 0; k < s.objects.size(); ++k) {
      if (answers.labels[k].empty()) continue;
      const Cloud points(*cloud, s.objects[k].indices);
      const Eigen::MatrixXf fpfh = object_fpfh(points, d_.description.voxel_size, d_.features);
      rows_.push_back({encode(d_.codebook, fpfh, d_.description.pooling), answers.labels[k], group_of(c)});
      ++tally_.per_label[answers.labels[k]];
      ++labelled;
    }
    tally_.objects += s.objects.size();
    tally_.unlabelled += s.objects.size() - labelled;
    tally_.without_objects += s.objects.empty();
    std::fprintf(stderr, "[dataset] %zu %s: %zu objects, %zu labelled, %.1f s\n", tally_.captures, c.where.c_str(),
                 s.objects.size(), labelled, std::chrono::duration<double>(Clock::now() - start).count());
    return !answers.stop;
  }

  Answers labels_of(const Capture& c, const Cloud& cloud, const TableSegmentation& s) {
    if (o_.interactive) return ask_labels(c, cloud, s, picture_dir_, std::cin);
    CaptureLabels given;
    if (!o_.label.empty()) given.whole = o_.label;
    else if (const CaptureLabels* found = labels_->find(c)) given = *found;
    return {object_labels(given, s, o_.largest), false};
  }

  std::string group_of(const Capture& c) const {
    if (o_.group == "capture") return c.id;
    if (o_.group == "instance") return std::filesystem::path(c.input).stem().string();
    return o_.group;
  }

  const Options& o_;
  const Describer& d_;
  std::unique_ptr<LabelFile> labels_;
  std::string picture_dir_;
  std::vector<DescriptorRow> rows_;
  Tally tally_;
};

int run(const Options& o) {
  gpipm::command_line::prepare_output_file("-o", o.output);
  if (!o.picture_dir.empty()) gpipm::command_line::prepare_output_dir("--png-dir", o.picture_dir);
  const Describer describer(o);
  DatasetBuilder builder(o, describer);
  for (const std::string& input : o.inputs) {
    bool go_on = true;
    try {
      go_on = visit_captures(input, o.capture, [&](const Capture& c) { return builder.add(c); });
    } catch (const CaptureFailed&) {
      throw;
    } catch (const std::exception& e) {
      const std::string what = e.what();
      builder.skipped_input(what.find(input) == std::string::npos ? input + ": " + what : what);
    }
    if (!go_on) break;
  }
  const Tally& t = builder.tally();
  if (builder.rows().empty())
    throw std::runtime_error("no object was labelled in " + std::to_string(t.captures) + " captures (" +
                             std::to_string(t.objects) + " objects segmented); " + o.output + " not written");
  write_descriptor_csv(o.output, "-o", describer.codebook.words(), builder.rows());
  std::string per_label;
  for (const auto& [label, n] : t.per_label) per_label += (per_label.empty() ? "" : ", ") + label + " " + std::to_string(n);
  std::printf("wrote %zu objects (%s) from %zu captures to %s; %zu objects without a label skipped, %zu captures "
              "without objects, %zu bad captures skipped\n",
              builder.rows().size(), per_label.c_str(), t.captures, o.output.c_str(), t.unlabelled, t.without_objects,
              t.bad);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || gpipm::command_line::wants_help(args)) {
    std::cout << kUsage;
    return args.empty() ? 2 : 0;
  }
  try {
    return run(parse_options(args));
  } catch (const gpipm::command_line::UsageError& e) {
    std::cerr << "gpipm learn dataset: " << e.what() << "\n" << kUsage;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "gpipm learn dataset: " << e.what() << "\n";
    return 1;
  }
}
