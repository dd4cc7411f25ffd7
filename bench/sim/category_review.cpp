// The simulator's parametric categories against real objects (issue 25): for each category, the range of
// the resting dimensions (footprint long side, short side, height above the table, in cm) of
//   - real segments: the objects TableSegmenter finds in labelled mOSD scenes (all boxes in learn0..16, test0,
//     test5), measured by their oriented box, as ObjectDescriber sees them;
//   - YCB meshes (models/ycb, categories.csv), in their likeliest stable pose;
//   - the simulator's random instances in the poses `gpipm sim dataset` renders (base, then the likeliest other).
// Meshes are measured with the same oriented box as the real segments (their vertices over the plane z = 0).
//   usage: category_review [--data DIR] [--instances N] [--scenes learn0,...] [--segments FILE.csv]
//                          [--descriptors FILE.csv --codebook CODEBOOK]
// --descriptors also writes the real segments' codes as `gpipm sim dataset` does (label box, group = scene).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "gpipm_perception/bag_of_words.hpp"
#include "gpipm_perception/codebook.hpp"
#include "gpipm_perception/object_description.hpp"
#include "gpipm_perception/oriented_box.hpp"
#include "gpipm_perception/pcl_conversion.hpp"
#include "gpipm_perception/perception_parameters.hpp"
#include "gpipm_perception/segmentation_score.hpp"
#include "gpipm_perception/cloud_io.hpp"
#include "gpipm_perception/table_segmenter.hpp"
#include "gpipm_sim/mesh_io.hpp"
#include "gpipm_sim/parametric_models.hpp"
#include "gpipm_sim/stable_poses.hpp"
#include "gpipm_sim/ycb_catalog.hpp"

namespace {

namespace fs = std::filesystem;
namespace gp = gpipm::perception;
using namespace gpipm::sim;

// Resting dimensions in metres: footprint long >= short, height.
struct Dims {
  double long_side = 0, short_side = 0, height = 0;
};

// Every measured object of one category from one source.
using Table = std::map<std::string, std::map<std::string, std::vector<Dims>>>;  // category -> source -> dims

Dims dims_of(const gp::OrientedBox& b) { return {b.extents.x(), b.extents.y(), b.extents.z()}; }

// A mesh turned into `rotation` and measured over z = 0 like a segment over the table.
Dims mesh_dims(const TriangleMesh& mesh, const Eigen::Matrix3d& rotation) {
  pcl::PointCloud<pcl::PointXYZRGBA> cloud;
  pcl::Indices indices;
  double lowest = 1e9;
  for (const auto& v : mesh.vertices) lowest = std::min(lowest, (rotation * v.cast<double>()).z());
  for (const auto& v : mesh.vertices) {
    const Eigen::Vector3d p = rotation * v.cast<double>();
    pcl::PointXYZRGBA q;
    q.x = static_cast<float>(p.x()), q.y = static_cast<float>(p.y()), q.z = static_cast<float>(p.z() - lowest);
    indices.push_back(static_cast<int>(cloud.size()));
    cloud.push_back(q);
  }
  return dims_of(gp::fit_oriented_box(cloud, indices, Eigen::Vector4f(0, 0, 1, 0)));
}

// The poses `gpipm sim dataset` renders: the model's own base first when it is stable, then by probability.
std::vector<StablePose> dataset_poses(const TriangleMesh& mesh, int poses) {
  std::vector<StablePose> all = stable_poses(mesh, {1e-4, 2e-3, 0.01});
  std::stable_sort(all.begin(), all.end(), [](const StablePose& a, const StablePose& b) {
    return (a.support_normal.z() < -0.95) > (b.support_normal.z() < -0.95);
  });
  if (static_cast<int>(all.size()) > poses) all.resize(static_cast<std::size_t>(poses));
  return all;
}

void add_sim(Table& table, int instances) {
  for (std::size_t c = 0; c < model_categories().size(); ++c) {
    const std::string& category = model_categories()[c];
    for (int i = 0; i < instances; ++i) {
      const TriangleMesh mesh = make_model(random_instance(category, 1000003 + c * 1009 + static_cast<uint64_t>(i)));
      const std::vector<StablePose> poses = dataset_poses(mesh, 2);
      for (std::size_t p = 0; p < poses.size(); ++p)
        table[category][p == 0 ? "sim pose 1" : "sim pose 2"].push_back(mesh_dims(mesh, poses[p].rotation));
    }
  }
}

void add_ycb(Table& table, const std::string& data) {
  for (const YcbObject& object : read_ycb_catalog((fs::path(data) / "models" / "ycb").string())) {
    const TriangleMesh mesh = read_mesh(object.mesh_path);
    const std::vector<StablePose> poses = stable_poses(mesh, {1e-4, 2e-3, 0.01});
    if (!poses.empty()) table[object.category]["ycb"].push_back(mesh_dims(mesh, poses.front().rotation));
  }
}

// Where the real segments go besides the table: their dimensions and their codes (either stream may be closed).
struct RealOutputs {
  std::ofstream dims, codes;
  gp::Codebook codebook;
};

void write_code(RealOutputs& out, const pcl::PointCloud<pcl::PointXYZRGBA>& cloud, const pcl::Indices& indices,
                const std::string& scene) {
  static const auto dp = gp::parameters_from_file("", "/object_describer", gp::declare_description_parameters);
  static const gp::FpfhFeatures features(dp.fpfh);
  const pcl::PointCloud<pcl::PointXYZRGBA> points(cloud, indices);
  const Eigen::VectorXf code = gp::encode(out.codebook, gp::object_fpfh(points, dp.voxel_size, features), dp.pooling);
  for (Eigen::Index w = 0; w < code.size(); ++w) out.codes << code[w] << ",";
  out.codes << "box," << scene << "\n";
}

// Segments whose points are mostly one ground-truth object (label >= 20): the real objects, not table debris.
void add_real(Table& table, const std::string& data, const std::vector<std::string>& scenes, RealOutputs& out) {
  const auto sp = gp::parameters_from_file("", "/table_segmenter", gp::declare_table_segmenter_parameters);
  const gp::TableSegmenter segmenter(sp);
  for (const std::string& scene : scenes) {
    const std::string path = (fs::path(data) / "scenes" / "mosd" / (scene + ".pcd")).string();
    const auto message = gp::load_pcd(path);
    const std::vector<uint32_t> labels = gp::ground_truth_labels(message, path);
    const auto cloud = gp::to_pcl(message);
    const gp::TableSegmentation s = segmenter.segment(*cloud);
    for (std::size_t j = 0; j < s.objects.size(); ++j) {
      std::size_t on_object = 0;
      for (int idx : s.objects[j].indices) on_object += labels[static_cast<std::size_t>(idx)] >= 20;
      if (2 * on_object < s.objects[j].indices.size()) continue;
      const Dims d = dims_of(s.objects[j].box);
      table["box"]["real mOSD"].push_back(d);
      if (out.dims.is_open()) out.dims << scene << ',' << j << ',' << d.long_side << ',' << d.short_side << ',' << d.height << '\n';
      if (out.codes.is_open()) write_code(out, *cloud, s.objects[j].indices, scene);
    }
    // How the scene was seen, against the simulator's turntable (0.9 m, elevations 35 and 55 degrees).
    const Eigen::Vector3f ray = s.objects.empty() ? Eigen::Vector3f::UnitZ() : s.objects.front().centroid;
    const double elevation = std::asin(std::abs(s.plane.head<3>().dot(ray.normalized()))) * 180.0 / M_PI;
    std::fprintf(stderr, "[real] %s: %zu segments, camera %.2f m from the first, %.0f degrees above the table\n",
                 scene.c_str(), s.objects.size(), ray.norm(), elevation);
  }
}

std::string range_cm(const std::vector<Dims>& all, double Dims::*field) {
  double lo = 1e9, hi = 0;
  for (const Dims& d : all) lo = std::min(lo, d.*field), hi = std::max(hi, d.*field);
  char text[32];
  std::snprintf(text, sizeof text, "%5.1f-%5.1f", 100 * lo, 100 * hi);
  return text;
}

// Median of height / long side: tall (> 1) or lying (< 1) objects.
double median_aspect(std::vector<Dims> all) {
  std::vector<double> a;
  for (const Dims& d : all) a.push_back(d.height / std::max(d.long_side, 1e-6));
  std::nth_element(a.begin(), a.begin() + static_cast<long>(a.size() / 2), a.end());
  return a[a.size() / 2];
}

void print(const Table& table) {
  std::printf("%-8s %-10s %4s %13s %13s %13s %8s\n", "category", "source", "n", "long cm", "short cm", "height cm",
              "h/long");
  for (const auto& [category, sources] : table)
    for (const auto& [source, all] : sources)
      std::printf("%-8s %-10s %4zu %13s %13s %13s %8.2f\n", category.c_str(), source.c_str(), all.size(),
                  range_cm(all, &Dims::long_side).c_str(), range_cm(all, &Dims::short_side).c_str(),
                  range_cm(all, &Dims::height).c_str(), median_aspect(all));
}

std::vector<std::string> default_scenes() {
  std::vector<std::string> s;
  for (int i = 0; i <= 16; ++i) s.push_back("learn" + std::to_string(i));
  s.push_back("test0");
  s.push_back("test5");
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  const char* env = std::getenv("GPIPM_DATA");
  std::string data = env ? env : "../shared/data", segments_csv, descriptors_csv, codebook;
  int instances = 20;
  std::vector<std::string> scenes = default_scenes();
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--data" && i + 1 < argc) data = argv[++i];
    else if (a == "--instances" && i + 1 < argc) instances = std::atoi(argv[++i]);
    else if (a == "--segments" && i + 1 < argc) segments_csv = argv[++i];
    else if (a == "--descriptors" && i + 1 < argc) descriptors_csv = argv[++i];
    else if (a == "--codebook" && i + 1 < argc) codebook = argv[++i];
    else if (a == "--scenes" && i + 1 < argc) {
      scenes.clear();
      std::istringstream list(argv[++i]);
      for (std::string s; std::getline(list, s, ',');) scenes.push_back(s);
    } else {
      std::fprintf(stderr, "usage: category_review [--data DIR] [--instances N] [--scenes learn0,...] [--segments FILE.csv]\n"
                           "                       [--descriptors FILE.csv --codebook CODEBOOK]\n");
      return a == "-h" || a == "--help" ? 0 : 2;
    }
  }
  if (instances < 1 || descriptors_csv.empty() != codebook.empty()) {
    std::fprintf(stderr, "category_review: --instances must be at least 1; --descriptors and --codebook go together\n");
    return 2;
  }
  try {
    RealOutputs out;
    if (!segments_csv.empty()) {
      out.dims.open(segments_csv);
      if (!out.dims) throw std::runtime_error("cannot write --segments " + segments_csv);
      out.dims << "scene,segment,long,short,height\n";
    }
    if (!descriptors_csv.empty()) {
      out.codebook = gp::Codebook::load(codebook);
      out.codes.open(descriptors_csv);
      if (!out.codes) throw std::runtime_error("cannot write --descriptors " + descriptors_csv);
      for (int w = 0; w < out.codebook.words(); ++w) out.codes << "w" << w << ",";
      out.codes << "label,group\n";
    }
    Table table;
    add_sim(table, instances);
    add_ycb(table, data);
    add_real(table, data, scenes, out);
    print(table);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "category_review: %s\n", e.what());
    return 1;
  }
  return 0;
}
