// gpipm-segment (run as `gpipm segment ...`): the perception library on PCD files, as the TableSegmenter and
// ObjectDescriber components run it, with pictures and labelled clouds to look at and per-stage timings.
#include <gpipm/command_options.hpp>
#include <gpipm/parameter_file.hpp>
#include <gpipm/parameter_store.hpp>

#include <pcl/io/pcd_io.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "gpipm_perception/perception_parameters.hpp"
#include "gpipm_perception/cloud_io.hpp"
#include "gpipm_perception/object_description.hpp"
#include "gpipm_perception/pcl_conversion.hpp"
#include "gpipm_perception/segmentation_image.hpp"
#include "gpipm_perception/table_segmenter.hpp"
#include "gpipm_viz/png_file.hpp"

namespace {

using namespace gpipm::perception;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const char* kUsage =
    "usage: gpipm segment SCENE.pcd [SCENE.pcd ...] [--params FILE] [-o DIR] [--codebook FILE] [--repeat N] [--json]\n"
    "       gpipm segment --learn-codebook OUT SCENE.pcd [...] [--words N] [--seed S] [--params FILE]\n"
    "  Segments the table and the objects on it with the TableSegmenter's parameters (FILE's /table_segmenter\n"
    "  entry, e.g. config/perception.params.yaml; defaults without --params) and prints each object and the time\n"
    "  of every stage. Writes DIR/<scene>_segmentation.png (each object in its own colour, the table shaded) and\n"
    "  DIR/<scene>_labels.pcd (x y z rgba label: 0 other, 1 table, 2, 3, ... the objects as printed); DIR defaults\n"
    "  to the current directory. --codebook also describes every object as the ObjectDescriber does (FILE's\n"
    "  /object_describer entry). --repeat N runs N times and reports median stage times; --json prints them as\n"
    "  one JSON object per scene instead of the table.\n"
    "  --learn-codebook: FPFH of every object of the scenes, k-means into N words (default 256), saved to OUT.\n";

using gpipm::command_line::UsageError;

struct Options {
  std::vector<std::string> scenes;
  std::string params, output_dir = ".", codebook, learn_codebook;
  int repeat = 1, words = 256;
  uint64_t seed = 1;
  bool json = false;
};

Options parse(int argc, char** argv) {
  Options o;
  bool help = false;
  CLI::App app;
  app.set_help_flag();
  const CLI::Validator positive = gpipm::command_line::whole_number(1);
  app.add_option("--params", o.params);
  app.add_option("-o,--output", o.output_dir);
  app.add_option("--codebook", o.codebook);
  app.add_option("--learn-codebook", o.learn_codebook);
  app.add_option("--repeat", o.repeat)->check(positive);
  app.add_option("--words", o.words)->check(positive);
  app.add_option("--seed", o.seed)->check(positive);
  app.add_flag("--json", o.json);
  app.add_flag("-h,--help", help);
  app.add_option("scenes", o.scenes);
  gpipm::command_line::parse_options(app, argc, argv);
  if (help) throw UsageError("");
  if (o.scenes.empty()) throw UsageError("no scene given");
  return o;
}

// A node's parameters from --params (or the defaults), refusing keys that node does not have.
template <class Declare>
auto parameters_of(const Options& o, const std::string& node, Declare declare) {
  return parameters_from_file(o.params, node, declare);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : (v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]));
}

std::string stem_of(const std::string& path) { return fs::path(path).stem().string(); }

void write_labels(const pcl::PointCloud<pcl::PointXYZRGBA>& cloud, const TableSegmentation& s, const std::string& path) {
  pcl::PointCloud<pcl::PointXYZRGBL> out;
  out.width = cloud.width;
  out.height = cloud.height;
  out.is_dense = cloud.is_dense;
  out.resize(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    auto& p = out[i];
    p.getVector3fMap() = cloud[i].getVector3fMap();
    p.rgba = cloud[i].rgba;
    p.label = 0;
  }
  for (int i : s.table_indices) out[static_cast<std::size_t>(i)].label = 1;
  for (std::size_t k = 0; k < s.objects.size(); ++k)
    for (int i : s.objects[k].indices) out[static_cast<std::size_t>(i)].label = static_cast<uint32_t>(k + 2);
  if (pcl::io::savePCDFileBinaryCompressed(path, out) != 0) throw std::runtime_error("cannot write " + path);
}

// The describer's parameters, features and codebook, when --codebook asks for the objects' description too.
struct Description {
  DescriptionParameters parameters;
  Codebook codebook;
  FpfhFeatures features;
};

// Per-stage times of the repeated runs, in the order the stages first ran.
struct Timings {
  std::map<std::string, std::vector<double>> stages;
  std::vector<std::string> order;
  std::vector<double> totals;
  int fpfh_rows = 0;

  void add(const std::string& name, double milliseconds) {
    if (!stages.count(name)) order.push_back(name);
    stages[name].push_back(milliseconds);
  }
};

// Describes every object as the ObjectDescriber does, timing FPFH and encoding over all of them.
void describe_objects(const pcl::PointCloud<pcl::PointXYZRGBA>& cloud, const TableSegmentation& s,
                      const Description& d, Timings& timings) {
  double fpfh_ms = 0, encode_ms = 0;
  timings.fpfh_rows = 0;
  for (const SegmentedObject& obj : s.objects) {
    const ObjectCode c = describe_object(pcl::PointCloud<pcl::PointXYZRGBA>(cloud, obj.indices),
                                         d.parameters.voxel_size, d.features, d.codebook, d.parameters.pooling);
    fpfh_ms += c.fpfh_milliseconds;
    encode_ms += c.encode_milliseconds;
    timings.fpfh_rows += c.fpfh_rows;
  }
  timings.add("fpfh", fpfh_ms);
  timings.add("encode", encode_ms);
}

// Segments (and describes) the scene `repeat` times; `s` is the last run's segmentation.
Timings time_scene(const pcl::PointCloud<pcl::PointXYZRGBA>& cloud, const TableSegmenter& segmenter,
                   const std::optional<Description>& description, int repeat, TableSegmentation& s) {
  Timings timings;
  for (int r = 0; r < repeat; ++r) {
    const auto start = Clock::now();
    s = segmenter.segment(cloud);
    for (const StageTime& t : s.stage_times) timings.add(t.name, t.milliseconds);
    if (description) describe_objects(cloud, s, *description, timings);
    timings.totals.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
  }
  return timings;
}

// Milliseconds and metres as the table prints them, to 3 decimals.
double rounded(double value) { return std::round(value * 1000.0) / 1000.0; }

nlohmann::ordered_json scene_json(const std::string& scene, std::size_t input_points, const TableSegmentation& s,
                          const Timings& t, int repeat) {
  using Json = nlohmann::ordered_json;  // keys in the order written, stages in the order they ran
  Json sizes = Json::array(), points = Json::array(), stages = Json::object();
  for (const SegmentedObject& obj : s.objects) {
    const auto& e = obj.box.extents;
    sizes.push_back({rounded(e.x()), rounded(e.y()), rounded(e.z())});
    points.push_back(obj.indices.size());
  }
  for (const std::string& name : t.order) stages[name] = rounded(median(t.stages.at(name)));
  return {{"scene", scene}, {"input_points", input_points}, {"status", to_string(s.status)},
          {"objects", s.objects.size()}, {"object_sizes", sizes}, {"object_points", points},
          {"fpfh_points", t.fpfh_rows}, {"stages_ms", stages}, {"total_ms", rounded(median(t.totals))},
          {"repeat", repeat}};
}

void print_table(const std::string& scene, const pcl::PointCloud<pcl::PointXYZRGBA>& cloud, const TableSegmentation& s,
                 const Timings& t, int repeat) {
  std::printf("%s: %zu points (%ux%u), %s: %s\n", scene.c_str(), cloud.size(), cloud.width, cloud.height,
              to_string(s.status), s.message.c_str());
  if (s.has_plane())
    std::printf("  table: %.4f x + %.4f y + %.4f z + %.4f = 0, %zu points\n", s.plane[0], s.plane[1], s.plane[2],
                s.plane[3], s.table_indices.size());
  for (std::size_t k = 0; k < s.objects.size(); ++k) {
    const SegmentedObject& obj = s.objects[k];
    std::printf("  object %zu (label %zu): %7zu points, centroid (%.3f, %.3f, %.3f) m, box %.3f x %.3f x %.3f m, "
                "height above table %.3f m\n",
                k + 1, k + 2, obj.indices.size(), obj.centroid.x(), obj.centroid.y(), obj.centroid.z(),
                obj.box.extents.x(), obj.box.extents.y(), obj.box.extents.z(), obj.height_above_table);
  }
  std::printf("  stages (ms%s):", repeat > 1 ? ", median" : "");
  for (const auto& name : t.order) std::printf(" %s %.1f", name.c_str(), median(t.stages.at(name)));
  std::printf(" | total %.1f\n", median(t.totals));
}

int segment_scenes(const Options& o) {
  const TableSegmenter segmenter(parameters_of(o, "/table_segmenter", declare_table_segmenter_parameters));
  std::optional<Description> description;
  if (!o.codebook.empty()) {
    const DescriptionParameters dp = parameters_of(o, "/object_describer", declare_description_parameters);
    description.emplace(Description{dp, Codebook::load(o.codebook), FpfhFeatures(dp.fpfh)});
  }
  if (!o.json) fs::create_directories(o.output_dir);
  for (const std::string& scene : o.scenes) {
    const auto cloud = load_pcd_as_pcl(scene);
    TableSegmentation s;
    const Timings timings = time_scene(*cloud, segmenter, description, o.repeat, s);
    if (o.json) {
      std::cout << scene_json(scene, cloud->size(), s, timings, o.repeat).dump() << std::endl;
      continue;
    }
    print_table(scene, *cloud, s, timings, o.repeat);
    const std::string base = (fs::path(o.output_dir) / stem_of(scene)).string();
    gpipm::viz::write_png(render_segmentation(*cloud, s), base + "_segmentation.png");
    write_labels(*cloud, s, base + "_labels.pcd");
    std::printf("  wrote %s_segmentation.png and %s_labels.pcd\n", base.c_str(), base.c_str());
  }
  return 0;
}

int learn_codebook(const Options& o) {
  const SegmentationParameters sp = parameters_of(o, "/table_segmenter", declare_table_segmenter_parameters);
  const DescriptionParameters dp = parameters_of(o, "/object_describer", declare_description_parameters);
  const TableSegmenter segmenter(sp);
  const FpfhFeatures features(dp.fpfh);
  std::vector<Eigen::MatrixXf> parts;
  Eigen::Index rows = 0;
  for (const std::string& scene : o.scenes) {
    const auto cloud = load_pcd_as_pcl(scene);
    const TableSegmentation s = segmenter.segment(*cloud);
    for (const SegmentedObject& obj : s.objects) {
      parts.push_back(object_fpfh(pcl::PointCloud<pcl::PointXYZRGBA>(*cloud, obj.indices), dp.voxel_size, features));
      rows += parts.back().rows();
    }
    std::fprintf(stderr, "%s: %zu objects, %lld FPFH rows so far\n", scene.c_str(), s.objects.size(),
                 static_cast<long long>(rows));
  }
  Eigen::MatrixXf all(rows, kFpfhBins);
  Eigen::Index at = 0;
  for (const auto& p : parts) {
    all.middleRows(at, p.rows()) = p;
    at += p.rows();
  }
  const Codebook codebook = Codebook::learn(all, o.words, o.seed, [](int iteration, double inertia) {
    std::fprintf(stderr, "  k-means iteration %3d: inertia %.6g\n", iteration, inertia);
  });
  codebook.save(o.learn_codebook);
  std::printf("codebook %s: %d words from %lld FPFH rows of %zu objects\n", o.learn_codebook.c_str(), codebook.words(),
              static_cast<long long>(rows), parts.size());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parse(argc, argv);
    return o.learn_codebook.empty() ? segment_scenes(o) : learn_codebook(o);
  } catch (const UsageError& e) {
    const std::string what = e.what();
    if (what.empty()) {
      std::cout << kUsage;
      return 0;
    }
    std::cerr << "gpipm segment: " << what << "\n" << kUsage;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "gpipm segment: " << e.what() << "\n";
    return 1;
  }
}
