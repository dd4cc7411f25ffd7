// Segmentation in clutter, scored against per-point ground truth (the measure of segmentation_score.hpp), for
// gpipm's TableSegmenter beside two PCL peers run in the same process on the same scenes:
//   lccp    PCL's LCCP over supervoxels (voxel 7.5 mm, seed 3 cm, concavity 10 degrees, untuned) on the points
//           above the table, after the same RANSAC table and polygonal prism as ours;
//   thesis  the stock PCL chain of the thesis: RANSAC, prism, Euclidean clustering at 1 cm.
// Prints a line per scene and method as it goes, then the totals, the time per scene (median and max) and the
// ratio of our median time to LCCP's. --png DIR writes each scene's segmentation against its ground truth.
//
//   clutter_bench [--params FILE] [--png DIR] [--methods gpipm,lccp,thesis] SCENE.pcd|DIR ...
#include <pcl/common/io.h>
#include <pcl/segmentation/extract_polygonal_prism_data.h>
#include <pcl/segmentation/lccp_segmentation.h>
#include <pcl/segmentation/supervoxel_clustering.h>

#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "gpipm_perception/cloud_io.hpp"
#include "gpipm_perception/pcl_conversion.hpp"
#include "gpipm_perception/perception_parameters.hpp"
#include "gpipm_perception/segmentation_image.hpp"
#include "gpipm_perception/segmentation_score.hpp"
#include "gpipm_perception/table_segmenter.hpp"
#include "gpipm_viz/png_file.hpp"

namespace {

using namespace gpipm::perception;
namespace fs = std::filesystem;
using Cloud = pcl::PointCloud<pcl::PointXYZRGBA>;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

struct Run {
  TableSegmentation segmentation;
  double milliseconds = 0;
};

// The LCCP anchor: our table and prism (plain Euclidean clustering, which it does not use), then supervoxels and
// LCCP over every full-resolution point above the table inside the prism. Segments below min_cluster_points go,
// as ours do. Its time is our stages up to the prism plus its own prism, supervoxels and LCCP.
Run lccp_anchor(const Cloud& cloud, const SegmentationParameters& table_parameters) {
  SegmentationParameters p = table_parameters;
  p.surface_edges = false;  // the cluster path's stages, so that the table and prism are those stages
  p.convexity_split = false;
  Run run;
  run.segmentation = TableSegmenter(p).segment(cloud);
  TableSegmentation& s = run.segmentation;
  for (const auto& t : s.stage_times) {
    run.milliseconds += t.milliseconds;
    if (t.name == "polygonal_prism") break;
  }
  s.objects.clear();
  if (!s.has_plane()) return run;
  const auto start = Clock::now();
  auto input = Cloud::ConstPtr(&cloud, [](const Cloud*) {});
  auto hull = pcl::make_shared<Cloud>();
  for (const auto& q : s.hull) {
    pcl::PointXYZRGBA h;
    h.getVector3fMap() = q.getVector3fMap();
    hull->push_back(h);
  }
  pcl::PointIndices above;
  pcl::ExtractPolygonalPrismData<pcl::PointXYZRGBA> prism;
  prism.setInputCloud(input);
  prism.setInputPlanarHull(hull);
  prism.setHeightLimits(p.min_object_height, p.max_object_height);
  prism.setViewPoint(0, 0, 0);
  prism.segment(above);
  if (above.indices.size() < 2) return run;
  auto subset = pcl::make_shared<Cloud>();
  pcl::copyPointCloud(cloud, above, *subset);
  pcl::SupervoxelClustering<pcl::PointXYZRGBA> supervoxels(0.0075f, 0.03f);
  supervoxels.setUseSingleCameraTransform(false);
  supervoxels.setInputCloud(subset);
  supervoxels.setColorImportance(0);
  supervoxels.setSpatialImportance(1);
  supervoxels.setNormalImportance(4);
  std::map<uint32_t, pcl::Supervoxel<pcl::PointXYZRGBA>::Ptr> patches;
  supervoxels.extract(patches);
  std::multimap<uint32_t, uint32_t> adjacency;
  supervoxels.getSupervoxelAdjacency(adjacency);
  pcl::LCCPSegmentation<pcl::PointXYZRGBA> lccp;
  lccp.setConcavityToleranceThreshold(10.0f);
  lccp.setSanityCheck(false);
  lccp.setSmoothnessCheck(false, 0.0075f, 0.03f, 0.1f);
  lccp.setKFactor(0);
  lccp.setMinSegmentSize(0);
  lccp.setInputSupervoxels(patches, adjacency);
  lccp.segment();
  const auto labelled = supervoxels.getLabeledCloud();
  lccp.relabelCloud(*labelled);
  std::map<uint32_t, pcl::Indices> by_label;
  for (size_t k = 0; k < labelled->size() && k < above.indices.size(); ++k)
    if ((*labelled)[k].label != 0) by_label[(*labelled)[k].label].push_back(above.indices[k]);
  run.milliseconds += ms_since(start);
  for (auto& [label, indices] : by_label) {
    if (indices.size() < p.min_cluster_points || indices.size() > p.max_cluster_points) continue;
    SegmentedObject o;
    std::sort(indices.begin(), indices.end());
    o.indices = std::move(indices);
    s.objects.push_back(std::move(o));
  }
  return run;
}

Run table_segmenter(const Cloud& cloud, const SegmentationParameters& p) {
  Run run;
  const auto start = Clock::now();
  run.segmentation = TableSegmenter(p).segment(cloud);
  run.milliseconds = ms_since(start);
  return run;
}

struct Method {
  std::string name;
  std::function<Run(const Cloud&)> run;
  SegmentationScore total;
  std::vector<double> times;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

// Scene files, directories expanded to their .pcd files in natural order (learn2 before learn10).
std::vector<fs::path> scene_files(const std::vector<std::string>& arguments) {
  std::vector<fs::path> out;
  const auto natural = [](const fs::path& a, const fs::path& b) {
    const std::string x = a.stem().string(), y = b.stem().string();
    const auto digits = [](const std::string& s) { return s.find_first_of("0123456789"); };
    const size_t i = digits(x), j = digits(y);
    if (i != std::string::npos && j != std::string::npos && x.substr(0, i) == y.substr(0, j))
      return std::stol(x.substr(i)) < std::stol(y.substr(j));
    return x < y;
  };
  for (const auto& a : arguments) {
    if (fs::is_directory(a)) {
      std::vector<fs::path> in_dir;
      for (const auto& e : fs::directory_iterator(a))
        if (e.path().extension() == ".pcd") in_dir.push_back(e.path());
      std::sort(in_dir.begin(), in_dir.end(), natural);
      out.insert(out.end(), in_dir.begin(), in_dir.end());
    } else {
      out.emplace_back(a);
    }
  }
  return out;
}

void print_total(const Method& m) {
  const auto& t = m.total;
  std::printf("%-8s %6zu %6zu %6zu %7.3f %9.3f %8.3f %5zu %5zu %9.1f (%.1f)\n", m.name.c_str(), t.objects, t.segments,
              t.found, t.recall(), t.precision(), t.mean_iou(), t.under_segmented, t.over_segmented, median(m.times),
              m.times.empty() ? 0.0 : *std::max_element(m.times.begin(), m.times.end()));
}

}  // namespace

int main(int argc, char** argv) {
  // The heap settings gpipm's runtime gives every process (context.cpp): large blocks are kept and reused, not
  // mapped fresh and faulted in on each scene. Both methods run under them.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 128 << 20);
  std::string params, png_dir, methods_list = "gpipm,lccp,thesis";
  std::vector<std::string> inputs;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--params" && has_value) params = argv[++i];
    else if (a == "--png" && has_value) png_dir = argv[++i];
    else if (a == "--methods" && has_value) methods_list = argv[++i];
    else if (a == "-h" || a == "--help" || a.rfind("-", 0) == 0) {
      std::fprintf(a == "-h" || a == "--help" ? stdout : stderr,
                   "usage: clutter_bench [--params FILE] [--png DIR] [--methods gpipm,lccp,thesis] SCENE.pcd|DIR ...\n"
                   "  Scenes need a per-point 'label' field (0 no depth, 1-9 table, 20, 30, ... objects).\n");
      return a == "-h" || a == "--help" ? 0 : 2;
    } else inputs.push_back(a);
  }
  try {
    const SegmentationParameters ours =
        parameters_from_file(params, "/table_segmenter", declare_table_segmenter_parameters);
    SegmentationParameters thesis = ours;
    thesis.surface_edges = false;
    thesis.convexity_split = false;
    thesis.cluster_tolerance = 0.01f;
    std::map<std::string, std::function<Run(const Cloud&)>> available = {
        {"gpipm", [&](const Cloud& c) { return table_segmenter(c, ours); }},
        {"lccp", [&](const Cloud& c) { return lccp_anchor(c, ours); }},
        {"thesis", [&](const Cloud& c) { return table_segmenter(c, thesis); }},
    };
    std::vector<Method> methods;
    for (const auto& name : split_list(methods_list)) {
      if (!available.count(name)) {
        std::fprintf(stderr, "clutter_bench: unknown method '%s' (gpipm, lccp, thesis)\n", name.c_str());
        return 2;
      }
      methods.push_back({name, available[name], {}, {}});
    }
    const auto scenes = scene_files(inputs);
    if (scenes.empty()) {
      std::fprintf(stderr, "clutter_bench: no scene given\n");
      return 2;
    }
    if (!png_dir.empty()) fs::create_directories(png_dir);
    std::printf("%-10s %-8s %6s %6s %6s %7s %9s %8s %5s %5s %9s\n", "scene", "method", "objects", "segs", "found",
                "recall", "precision", "meanIoU", "under", "over", "ms");
    for (size_t n = 0; n < scenes.size(); ++n) {
      const auto& path = scenes[n];
      const auto message = load_pcd(path.string());
      const auto labels = ground_truth_labels(message, "PCD file '" + path.string() + "'");
      const auto cloud = to_pcl(message);
      for (auto& m : methods) {
        const Run run = m.run(*cloud);
        std::vector<pcl::Indices> segments;
        for (const auto& o : run.segmentation.objects) segments.push_back(o.indices);
        const SegmentationScore s = score_segmentation(labels, segments);
        m.total += s;
        m.times.push_back(run.milliseconds);
        std::printf("%-10s %-8s %6zu %6zu %6zu %7.3f %9.3f %8.3f %5zu %5zu %9.1f\n", path.stem().string().c_str(),
                    m.name.c_str(), s.objects, s.segments, s.found, s.recall(), s.precision(), s.mean_iou(),
                    s.under_segmented, s.over_segmented, run.milliseconds);
        if (!png_dir.empty()) {
          char title[160];
          std::snprintf(title, sizeof title, "%s %s: %zu/%zu found, %zu segments, %zu under, %zu over, %.0f ms",
                        path.stem().string().c_str(), m.name.c_str(), s.found, s.objects, s.segments,
                        s.under_segmented, s.over_segmented, run.milliseconds);
          gpipm::viz::write_png(render_segmentation_against_truth(*cloud, run.segmentation, labels, s, title),
                    (fs::path(png_dir) / (path.stem().string() + "_" + m.name + ".png")).string());
        }
      }
      std::fflush(stdout);
      std::fprintf(stderr, "[%zu/%zu] %s\n", n + 1, scenes.size(), path.stem().string().c_str());
    }
    std::printf("\noverall over %zu scenes\n%-8s %6s %6s %6s %7s %9s %8s %5s %5s %9s\n", scenes.size(), "method",
                "objects", "segs", "found", "recall", "precision", "meanIoU", "under", "over", "ms median (max)");
    for (const auto& m : methods) print_total(m);
    const auto find = [&](const char* name) -> const Method* {
      for (const auto& m : methods)
        if (m.name == name) return &m;
      return nullptr;
    };
    if (const Method *g = find("gpipm"), *l = find("lccp"); g && l && median(l->times) > 0)
      std::printf("time ratio gpipm / lccp (median per scene): %.2f (target <= 0.5)\n",
                  median(g->times) / median(l->times));
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "clutter_bench: %s\n", e.what());
    return 1;
  }
}
