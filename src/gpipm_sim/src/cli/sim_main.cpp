// gpipm-sim (run as `gpipm sim ...`):
//   gpipm sim render [--seed S] [--objects N] [--categories a,b,..] [--preset NAME] [--world FILE] [-o OUT]
//       a world (generated or read) rendered by the default camera: OUT.png (colour | depth | ids) and OUT.yaml
//   gpipm sim dataset -o DESCRIPTORS.csv [--categories a,b,..] [--instances N] [--elevations 35,55]
//       [--azimuths K] [--seed S] [--params FILE] [--codebook FILE | --save-codebook FILE] [--words N] [--no-noise]
//       every instance alone on the table seen from K azimuths at each elevation (a turntable capture), segmented
//       and described by gpipm_perception; one row per view: the code, the label, the instance (group) for
//       leave-one-instance-out evaluation (`gpipm learn evaluate DESCRIPTORS.csv --grouped`).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>

#include <gpipm/command_line.hpp>
#include <gpipm/command_options.hpp>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "gpipm_perception/bag_of_words.hpp"
#include "gpipm_perception/codebook.hpp"
#include "gpipm_perception/descriptor_csv.hpp"
#include "gpipm_perception/object_description.hpp"
#include "gpipm_perception/perception_parameters.hpp"
#include "gpipm_perception/table_segmenter.hpp"
#include "gpipm_sim/camera.hpp"
#include "gpipm_sim/parametric_models.hpp"
#include "gpipm_sim/pcl_cloud.hpp"
#include "gpipm_sim/frame_picture.hpp"
#include "gpipm_sim/rgbd_camera.hpp"
#include "gpipm_sim/stable_poses.hpp"
#include "gpipm_sim/world_draw.hpp"
#include "gpipm_sim/world_generator.hpp"
#include "gpipm_sim/world_presets.hpp"
#include "gpipm_sim/ycb_catalog.hpp"
#include "gpipm_sim/world_yaml.hpp"

namespace {

using namespace gpipm::sim;
namespace gp = gpipm::perception;
using Clock = std::chrono::steady_clock;

const char* kRenderUsage =
    "usage: gpipm sim render [--seed S] [--objects N] [--categories a,b,..] [--preset NAME] [--world FILE]\n"
    "                        [-o OUT] [--no-noise]\n"
    "  render:  a generated (or --world) scene seen by the default camera: OUT.png (colour | depth | ids), OUT.yaml.\n"
    "           --preset: an evaluation world (benign, cluttered, ycb, cluttered_ycb; YCB scans from\n"
    "           $GPIPM_DATA/models/ycb), drawn again with another seed or fewer objects when it cannot be placed.\n"
    "           Defaults: --seed 1, --objects 8, every built-in category, no preset, -o sim_world, depth noise on.\n";
const char* kDatasetUsage =
    "usage: gpipm sim dataset -o DESCRIPTORS.csv [--categories a,b,..] [--instances N] [--elevations 35,55]\n"
    "                         [--azimuths K] [--seed S] [--params FILE] [--codebook FILE | --save-codebook FILE]\n"
    "                         [--words N] [--poses P] [--no-noise] [--png-dir DIR]\n"
    "  dataset: every instance of each category alone on the table in P stable poses (its base, then the\n"
    "           likeliest others), K azimuths at each elevation (a turntable capture), segmented and described by\n"
    "           gpipm_perception (--params: the perception params file); one CSV row per view (code, label,\n"
    "           group = instance). Without --codebook a codebook is learnt from these views' FPFH features\n"
    "           (k-means with --words words) and saved to --save-codebook. --png-dir: the first view of each pose.\n"
    "           Defaults: every built-in category, --instances 4, --poses 2, --elevations 35,55 (degrees),\n"
    "           --azimuths 8, --seed 1, --words 256, the built-in perception parameters, depth noise on.\n"
    "  Output folders (of -o, --save-codebook, --png-dir) are created when missing, before any work.\n";
const std::string kUsage = std::string(kRenderUsage) + kDatasetUsage;

using gpipm::command_line::UsageError;

struct Options {
  std::string verb, output, world_file, params, codebook, save_codebook, png_dir, preset;
  std::vector<std::string> categories;
  std::vector<double> elevations = {35, 55};
  int azimuths = 8, instances = 4, objects = 8, words = 256, poses = 2;
  uint64_t seed = 1;
  bool noise = true;
};

Options parse(const std::vector<std::string>& args) {
  if (args.empty()) throw UsageError("no verb given");
  Options o;
  o.verb = args[0];
  CLI::App app;
  app.set_help_flag();
  const CLI::Validator whole = gpipm::command_line::whole_number(0);
  app.add_option("-o,--output", o.output);
  app.add_option("--seed", o.seed)->check(whole);
  app.add_option("--objects", o.objects)->check(whole);
  app.add_option("--categories", o.categories)->delimiter(',')->allow_extra_args(false);
  app.add_option("--world", o.world_file);
  app.add_option("--preset", o.preset);
  app.add_option("--instances", o.instances)->check(whole);
  app.add_option("--azimuths", o.azimuths)->check(whole);
  app.add_option("--poses", o.poses)->check(whole);
  app.add_option("--elevations", o.elevations)->delimiter(',')->allow_extra_args(false);
  app.add_option("--params", o.params);
  app.add_option("--codebook", o.codebook);
  app.add_option("--save-codebook", o.save_codebook);
  app.add_option("--words", o.words)->check(whole);
  app.add_option("--png-dir", o.png_dir);
  bool no_noise = false;
  app.add_flag("--no-noise", no_noise);
  gpipm::command_line::parse_options(app, std::vector<std::string>(args.begin() + 1, args.end()));
  o.noise = !no_noise;
  if (o.objects < 1 || o.objects > 30) throw UsageError("--objects must be in [1, 30]");
  if (o.instances < 1 || o.azimuths < 1 || o.poses < 1 || o.elevations.empty())
    throw UsageError("--instances, --poses, --azimuths and --elevations need at least one each");
  for (const auto& c : o.categories) {
    bool known = false;
    for (const auto& k : model_categories()) known |= k == c;
    if (!known) {
      std::string all;
      for (const auto& k : model_categories()) all += (all.empty() ? "" : ", ") + k;
      throw UsageError("unknown category '" + c + "' (built-in: " + all + ")");
    }
  }
  return o;
}

// The world to render: read, generated, or drawn from a preset (saying what was drawn instead, if anything).
World render_world(const Options& o) {
  if (!o.world_file.empty()) return load_world(o.world_file);
  CategoryMix mix;
  for (const auto& c : o.categories) mix[c] = 1.0;
  if (o.preset.empty()) return generate_world(o.seed, o.objects, mix);
  WorldGeneratorOptions options;
  try {
    options = world_preset(o.preset, ycb_directory(), default_camera_view(Table{}));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--preset: ") + e.what());
  }
  std::printf("preset %s: %s\n", o.preset.c_str(), describe_world_options(options).c_str());
  DrawnWorld drawn = draw_world(o.seed, o.objects, mix, options);
  if (!drawn.note.empty()) std::fprintf(stderr, "note: %s\n", drawn.note.c_str());
  return std::move(drawn.world);
}

int render(const Options& o) {
  const std::string out = o.output.empty() ? "sim_world" : o.output;
  gpipm::command_line::prepare_output_file("-o", out + ".png");
  World world = render_world(o);
  RgbdCamera camera(CameraIntrinsics{}, default_camera_pose(world.table));
  camera.noise().enabled = o.noise;
  const RgbdFrame frame = camera.render(world);
  write_frame_png(frame, out + ".png");
  save_world(world, out + ".yaml");
  std::printf("wrote %s.png and %s.yaml (%zu objects, rendered in %.1f ms)\n", out.c_str(), out.c_str(),
              world.objects.size(), frame.render_milliseconds);
  return 0;
}

// The instance alone at the table centre, in up to `poses` stable poses: its own base first (when stable), then
// the others by probability, as a dropped object would land.
std::vector<World> instance_alone(const std::string& category, uint64_t seed, int poses) {
  WorldObject object;
  object.id = 1;
  object.model = random_instance(category, seed);
  prepare(object);
  std::vector<StablePose> all = stable_poses(*object.mesh, {1e-4, 2e-3, 0.01});
  if (all.empty()) throw std::runtime_error(category + " instance " + std::to_string(seed) + " has no stable pose");
  std::stable_sort(all.begin(), all.end(), [](const StablePose& a, const StablePose& b) {
    return (a.support_normal.z() < -0.95) > (b.support_normal.z() < -0.95);
  });
  std::vector<World> out;
  for (int p = 0; p < poses && p < static_cast<int>(all.size()); ++p) {
    World w;
    w.name = category + "_" + std::to_string(seed) + "_pose" + std::to_string(p);
    w.seed = seed;
    WorldObject placed = object;
    placed.pose = resting_pose(*object.mesh, all[static_cast<std::size_t>(p)].rotation, 0.0, {0.0, 0.0}, w.table.height);
    w.objects.push_back(placed);
    out.push_back(std::move(w));
  }
  return out;
}

// One view of one instance: the FPFH rows of the segmented object that covers most of the instance's pixels.
struct View {
  std::string label, group;
  Eigen::MatrixXf fpfh;
};

// The segment with the most pixels of the instance (id 1 in the ground truth); none when no segment has any.
std::optional<std::size_t> instance_segment(const gp::TableSegmentation& s, const RgbdFrame& frame) {
  std::size_t best = 0, best_hits = 0;
  for (std::size_t j = 0; j < s.objects.size(); ++j) {
    std::size_t hits = 0;
    for (int idx : s.objects[j].indices) hits += frame.object_id[static_cast<std::size_t>(idx)] == 1;
    if (hits > best_hits) best_hits = hits, best = j;
  }
  return best_hits ? std::optional<std::size_t>(best) : std::nullopt;
}

// Views done of the total, on standard error at most once a second (one line, rewritten on a terminal).
class Progress {
 public:
  explicit Progress(std::size_t total) : total_(total) {}
  void fewer(std::size_t views) { total_ -= views; }
  void view_done(const std::string& group, std::size_t missed) {
    ++done_;
    if (Clock::now() - last_ <= std::chrono::seconds(1) && done_ != total_) return;
    const double secs = std::chrono::duration<double>(Clock::now() - start_).count();
    std::fprintf(stderr, "%s[dataset] %zu / %zu views (%s), %zu without the object, %.0f s, ~%.0f s left%s",
                 tty_ ? "\r" : "", done_, total_, group.c_str(), missed, secs,
                 secs / static_cast<double>(done_) * static_cast<double>(total_ - done_), tty_ ? "" : "\n");
    last_ = Clock::now();
  }
  ~Progress() {
    if (tty_) std::fprintf(stderr, "\n");
  }

 private:
  std::size_t total_, done_ = 0;
  const Clock::time_point start_ = Clock::now();
  Clock::time_point last_ = start_;
  const bool tty_ = isatty(2) != 0;
};

// The turntable capture: every view of every pose of every instance, segmented; the instance's FPFH rows.
struct Capture {
  const Options& o;
  const gp::TableSegmenter segmenter;
  const gp::DescriptionParameters dp;
  const gp::FpfhFeatures features;
  std::vector<View> views;
  std::size_t missed = 0;

  // One pose of one instance from every elevation and azimuth; a view where the instance is not found is
  // counted and left out, as a real capture's failed view would be.
  void pose(const World& world, uint64_t seed, const std::string& label, const std::string& group, std::size_t pose,
            Progress& progress) {
    RgbdCamera camera;
    camera.noise().enabled = o.noise;
    camera.reseed(seed);
    for (double elevation : o.elevations)
      for (int k = 0; k < o.azimuths; ++k) {
        camera.set_pose(default_camera_pose(world.table, 0.9, elevation, 360.0 * k / o.azimuths));
        const RgbdFrame frame = camera.render(world);
        const auto cloud = to_pcl_cloud(frame.cloud);
        const gp::TableSegmentation s = segmenter.segment(cloud);
        const std::optional<std::size_t> best = instance_segment(s, frame);
        if (!best) ++missed;
        else {
          const pcl::PointCloud<pcl::PointXYZRGBA> points(cloud, s.objects[*best].indices);
          views.push_back({label, group, gp::object_fpfh(points, dp.voxel_size, features)});
          if (!o.png_dir.empty() && k == 0)
            write_frame_png(frame, (std::filesystem::path(o.png_dir) / (group + "_p" + std::to_string(pose) + "_e" +
                                    std::to_string(static_cast<int>(elevation)) + ".png")).string());
        }
        progress.view_done(group, missed);
      }
  }

  void all(const std::vector<std::string>& categories) {
    const std::size_t per_pose = o.elevations.size() * static_cast<std::size_t>(o.azimuths);
    Progress progress(categories.size() * o.instances * o.poses * per_pose);  // less where a pose is missing
    for (std::size_t c = 0; c < categories.size(); ++c)
      for (int i = 0; i < o.instances; ++i) {
        const uint64_t seed = o.seed * 1000003 + c * 1009 + static_cast<uint64_t>(i);
        const std::string group = categories[c] + "_" + std::to_string(i);
        const std::vector<World> posed = instance_alone(categories[c], seed, o.poses);
        progress.fewer((static_cast<std::size_t>(o.poses) - posed.size()) * per_pose);
        for (std::size_t p = 0; p < posed.size(); ++p) pose(posed[p], seed, categories[c], group, p, progress);
      }
  }
};

// --codebook, else k-means on a sample of at most 100 000 FPFH rows of all views (reservoir sampling), saved to
// --save-codebook when given.
gp::Codebook codebook_for(const Options& o, const std::vector<View>& views) {
  if (!o.codebook.empty()) return gp::Codebook::load(o.codebook);
  Eigen::Index rows = 0;
  for (const View& v : views) rows += v.fpfh.rows();
  const Eigen::Index keep = std::min<Eigen::Index>(rows, 100000);
  Eigen::MatrixXf sample(keep, gp::kFpfhBins);
  std::mt19937_64 rng(o.seed);
  Eigen::Index at = 0, seen = 0;
  for (const View& v : views)
    for (Eigen::Index r = 0; r < v.fpfh.rows(); ++r, ++seen) {
      if (at < keep) sample.row(at++) = v.fpfh.row(r);
      else {
        const auto j = std::uniform_int_distribution<Eigen::Index>(0, seen)(rng);
        if (j < keep) sample.row(j) = v.fpfh.row(r);
      }
    }
  gp::Codebook codebook = gp::Codebook::learn(sample, o.words, o.seed, [](int iteration, double inertia) {
    std::fprintf(stderr, "  k-means iteration %3d: inertia %.6g\n", iteration, inertia);
  });
  if (!o.save_codebook.empty()) codebook.save(o.save_codebook);
  return codebook;
}

int dataset(const Options& o) {
  if (o.output.empty()) throw UsageError("dataset needs -o DESCRIPTORS.csv");
  gpipm::command_line::prepare_output_file("-o", o.output);
  if (!o.save_codebook.empty()) gpipm::command_line::prepare_output_file("--save-codebook", o.save_codebook);
  if (!o.png_dir.empty()) gpipm::command_line::prepare_output_dir("--png-dir", o.png_dir);
  const auto dp = gp::parameters_from_file(o.params, "/object_describer", gp::declare_description_parameters);
  Capture capture{o, gp::TableSegmenter(gp::parameters_from_file(o.params, "/table_segmenter",
                                                                  gp::declare_table_segmenter_parameters)),
                  dp, gp::FpfhFeatures(dp.fpfh), {}, 0};
  const std::vector<std::string> categories = o.categories.empty() ? model_categories() : o.categories;
  capture.all(categories);
  if (capture.views.empty())
    throw std::runtime_error("no view produced a segmented object: check the perception parameters");
  const gp::Codebook codebook = codebook_for(o, capture.views);
  std::vector<gp::DescriptorRow> rows;
  rows.reserve(capture.views.size());
  for (const View& v : capture.views) rows.push_back({gp::encode(codebook, v.fpfh, dp.pooling), v.label, v.group});
  gp::write_descriptor_csv(o.output, "-o", codebook.words(), rows);
  std::printf("wrote %zu views of %zu categories x %d instances to %s (%zu views without the object)%s%s\n",
              capture.views.size(), categories.size(), o.instances, o.output.c_str(), capture.missed,
              o.save_codebook.empty() ? "" : ", codebook ", o.save_codebook.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return gpipm::command_line::run_tool(argc, argv, "sim", kUsage.c_str(), [](const std::vector<std::string>& args) {
    if (gpipm::command_line::wants_help(args)) {
      std::cout << (args[0] == "render" ? kRenderUsage : args[0] == "dataset" ? kDatasetUsage : kUsage.c_str());
      return 0;
    }
    const Options o = parse(args);
    if (o.verb == "render") return render(o);
    if (o.verb == "dataset") return dataset(o);
    throw UsageError("unknown verb '" + o.verb + "'");
  });
}
