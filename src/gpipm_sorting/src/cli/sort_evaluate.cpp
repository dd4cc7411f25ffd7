// gpipm sort evaluate: N generated worlds of A..B objects of the dataset's categories, each sorted once by every
// policy (the same world, camera and noise seed for all), with the GP (gp_ipm, greedy, random) or the SVM (svm)
// trained on the dataset; prints the share of objects in the right bin per policy, cycles, isolations and
// per-stage timings. In stages: the options, the classifiers, the sessions, the tables.
#include "sort_evaluate.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <stdexcept>

#include <gpipm/command_line.hpp>
#include <gpipm/command_options.hpp>

#include "gpipm_learning/csv_dataset.hpp"
#include "gpipm_learning/gp_classifier_model.hpp"
#include "gpipm_learning/open_set.hpp"
#include "gpipm_learning/open_set_classifier.hpp"
#include "gpipm_learning/svm_classifier.hpp"
#include "gpipm_perception/perception_parameters.hpp"
#include "gpipm_sim/parametric_models.hpp"
#include "gpipm_sim/world_draw.hpp"
#include "gpipm_sim/world_presets.hpp"
#include "gpipm_sorting/category_sizes.hpp"
#include "gpipm_sorting/evaluation_plot.hpp"
#include "gpipm_sorting/session_plot.hpp"
#include "gpipm_sorting/sorting_session.hpp"
#include "correction_tally.hpp"
#include "open_set_tally.hpp"
#include "sample_statistics.hpp"

namespace gpipm::sorting {
namespace {

namespace gp = gpipm::perception;
namespace gl = gpipm::learning;
using Clock = std::chrono::steady_clock;
using command_line::split_list;
using command_line::UsageError;

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& i : items) out += (out.empty() ? "" : ",") + i;
  return out;
}

struct EvaluateOptions {
  std::string dataset_path, codebook_path, params, png_dir, output;
  std::string preset = "benign", ycb_directory;  // the worlds (gpipm_sim/world_presets.hpp)
  int worlds = 50, min_objects = 4, max_objects = 10;
  std::vector<std::string> policies = {"gp_ipm", "svm", "greedy", "random"};
  SessionOptions session;
  bool log_cycles = false, open_set = false;
  std::vector<std::string> unseen;
  gl::OpenSetOptions open_set_options;
  std::map<std::string, double> mix_weights;

  bool runs(const std::string& policy) const {
    return std::find(policies.begin(), policies.end(), policy) != policies.end();
  }
};

// The YCB scans of the shared data: $GPIPM_DATA/models/ycb, else ../shared/data/models/ycb.
std::string default_ycb_directory() {
  const char* data = std::getenv("GPIPM_DATA");
  return (std::filesystem::path(data && *data ? data : "../shared/data") / "models" / "ycb").string();
}

bool has_ycb_catalog(const std::string& directory) {
  return std::filesystem::exists(std::filesystem::path(directory) / "categories.csv");
}

void check(const EvaluateOptions& o) {
  if (o.dataset_path.empty() || o.codebook_path.empty()) throw UsageError("evaluate needs --dataset and --codebook");
  if (!(o.session.disturb_rate >= 0.0 && o.session.disturb_rate <= 1.0))
    throw UsageError("--disturb expects a chance in [0, 1], got " + std::to_string(o.session.disturb_rate));
  if (o.worlds < 1 || o.min_objects < 1 || o.max_objects < o.min_objects || o.max_objects > 30)
    throw UsageError("need --worlds >= 1 and 1 <= --min-objects <= --max-objects <= 30");
  if (!(o.open_set_options.quantile > 0.0 && o.open_set_options.quantile < 1.0))
    throw UsageError("--unknown-quantile expects a value in (0, 1), got " + std::to_string(o.open_set_options.quantile));
  for (const auto& p : o.policies) make_policy(p);  // unknown names fail here, before any training
  const auto& presets = gpipm::sim::world_preset_names();
  if (std::find(presets.begin(), presets.end(), o.preset) == presets.end())
    throw UsageError("--preset: unknown '" + o.preset + "' (" + joined(presets) + ")");
  if (o.preset.find("ycb") != std::string::npos && !has_ycb_catalog(o.ycb_directory))
    throw UsageError("--preset " + o.preset + " mixes in YCB scans, but " + o.ycb_directory +
                     "/categories.csv does not exist (set GPIPM_DATA or --ycb DIR)");
}

// The options as CLI11 reads them; lists and the mix stay text until the whole line is read.
struct EvaluateText {
  std::string policies, unseen, mix;
};

void add_evaluate_options(CLI::App& app, EvaluateOptions& o, EvaluateText& text) {
  SessionOptions& s = o.session;
  const CLI::Validator whole = command_line::whole_number(0);
  app.add_option("--dataset", o.dataset_path);
  app.add_option("--codebook", o.codebook_path);
  app.add_option("--params", o.params);
  app.add_option("--worlds", o.worlds)->check(whole);
  app.add_option("--min-objects", o.min_objects)->check(whole);
  app.add_option("--max-objects", o.max_objects)->check(whole);
  app.add_option("--policies", text.policies);
  app.add_option("--threshold", s.policy.confidence_threshold);
  app.add_option("--max-investigations", s.policy.max_investigations)->check(whole);
  app.add_option("--max-looks", s.policy.max_looks)->check(whole);
  app.add_option("--isolate-cost", s.policy.isolate_cost)->check(CLI::PositiveNumber);
  app.add_option("--look-cost", s.policy.look_cost)->check(CLI::PositiveNumber);
  app.add_option("--min-gain", s.policy.min_gain_per_cost)->check(CLI::NonNegativeNumber);
  app.add_flag("!--no-doubts", s.policy.segment_doubts);
  app.add_option("--viewpoint-resolution", s.scene.viewpoint_resolution)->check(CLI::NonNegativeNumber);
  app.add_option("--max-cycles", s.max_cycles)->check(whole);
  app.add_option("--seed", s.seed)->check(whole);
  app.add_flag("!--no-noise", s.noise);
  app.add_option("--disturb", s.disturb_rate);
  app.add_flag("--log-cycles", o.log_cycles);
  app.add_flag("--open-set", o.open_set);
  app.add_option("--unseen", text.unseen);
  app.add_option("--unknown-quantile", o.open_set_options.quantile);
  app.add_flag("--operator-corrects", s.operator_corrects);
  app.add_option("--mix", text.mix);
  app.add_option("--png-dir", o.png_dir);
  app.add_option("--preset", o.preset);
  app.add_option("--ycb", o.ycb_directory);
  app.add_option("-o,--output", o.output);
}

EvaluateOptions parse_options(const std::vector<std::string>& args) {
  EvaluateOptions o;
  EvaluateText text;
  CLI::App app;
  app.set_help_flag();  // sort_main prints the usage for --help
  add_evaluate_options(app, o, text);
  command_line::parse_options(app, args);
  if (app.count("--policies")) o.policies = split_list(text.policies);
  if (app.count("--unseen")) o.unseen = split_list(text.unseen), o.open_set = true;
  if (app.count("--mix")) o.mix_weights = parse_category_weights(text.mix, "--mix");
  if (o.ycb_directory.empty()) o.ycb_directory = default_ycb_directory();
  check(o);
  // The same GP without its "unknown" class, for comparison.
  if (o.open_set && o.runs("gp_ipm"))
    o.policies.insert(std::find(o.policies.begin(), o.policies.end(), "gp_ipm") + 1, "gp_ipm_closed");
  return o;
}

// The GP and, when a policy needs it, the SVM, trained on `data` with a line before and after each: the SVM's
// grid search alone takes many seconds on a full data set, and silence looks like a hang.
void train_models(const gl::Dataset& data, gl::Classifier& gp_model, gl::SvmClassifier* svm_model) {
  const auto timed = [](const char* what, const std::function<std::string()>& fit) {
    std::fprintf(stderr, "[evaluate] training the %s...\n", what);
    const auto start = Clock::now();
    const std::string summary = fit();
    std::fprintf(stderr, "[evaluate] %s trained in %.1f s: %s\n", what,
                 std::chrono::duration<double>(Clock::now() - start).count(), summary.c_str());
  };
  timed("GP", [&] {
    gp_model.fit(data);
    return gp_model.fit_summary();
  });
  if (svm_model == nullptr) return;
  timed("SVM (grid search over C and gamma)", [&] {
    const bool tty = isatty(2);
    svm_model->fit(data, [&](const gl::SvmGridScore&, std::size_t done, std::size_t total) {
      if (tty || done == total || done % 10 == 0)
        std::fprintf(stderr, "%s[evaluate]   SVM grid point %zu / %zu%s", tty ? "\r" : "", done, total,
                     tty && done < total ? "" : "\n");
    });
    return svm_model->fit_summary();
  });
}

// The data set and a recogniser per classifier, trained once for every policy.
struct Recognisers {
  gl::Dataset data;   // every category (the worlds')
  gl::Dataset train;  // without --unseen
  std::shared_ptr<gl::OpenSetGpClassifier> open_model;
  std::unique_ptr<Recogniser> gp, open, svm;
  std::shared_ptr<const CategorySizes> sizes;  // what the policies judge a segment's size against

  // gp_ipm and greedy take the open set's "unknown" (the last class); svm, random and gp_ipm_closed do not.
  bool open_for(const std::string& policy) const { return open && (policy == "gp_ipm" || policy == "greedy"); }
  const Recogniser& for_policy(const std::string& policy) const {
    return policy == "svm" ? *svm : open_for(policy) ? *open : *gp;
  }
  const std::vector<std::string>& classes_for(const std::string& policy) const {
    return open_for(policy) ? open_model->class_names() : train.class_names;
  }
};

Recognisers train_recognisers(const EvaluateOptions& o) {
  Recognisers r;
  r.data = gl::read_csv_dataset(o.dataset_path);
  r.train = o.unseen.empty() ? r.data : without_categories(r.data, o.unseen, "--unseen");
  const auto& placeable = gpipm::sim::model_categories();
  for (const auto& c : r.data.class_names)
    if (std::find(placeable.begin(), placeable.end(), c) == placeable.end())
      throw std::runtime_error(o.dataset_path + ": class '" + c + "' is not a category the simulator can place");
  std::fprintf(stderr, "[evaluate] %zu views of %d classes from %s\n", r.train.size(), r.train.num_classes(),
               o.dataset_path.c_str());
  auto gp_model = std::make_shared<gl::GpClassifierModel>();
  auto svm_model = o.runs("svm") ? std::make_shared<gl::SvmClassifier>() : nullptr;
  if (o.open_set) {
    r.open_model = std::make_shared<gl::OpenSetGpClassifier>(o.open_set_options);
    train_models(r.train, *r.open_model, svm_model.get());
    *gp_model = gl::GpClassifierModel::from_trained(r.open_model->model());
  } else {
    train_models(r.train, *gp_model, svm_model.get());
  }
  const auto sp = gp::parameters_from_file(o.params, "/table_segmenter", gp::declare_table_segmenter_parameters);
  const auto dp = gp::parameters_from_file(o.params, "/object_describer", gp::declare_description_parameters);
  const gp::Codebook codebook = gp::Codebook::load(o.codebook_path);
  r.gp = std::make_unique<Recogniser>(sp, dp, codebook, gp_model);
  if (o.open_set) r.open = std::make_unique<Recogniser>(sp, dp, codebook, r.open_model);
  if (svm_model) r.svm = std::make_unique<Recogniser>(sp, dp, codebook, svm_model);
  // Every category as the simulator builds it, the YCB scans too when they are there, whatever the preset: what
  // a category allows does not depend on which objects this evaluation happens to lay out.
  const bool ycb = has_ycb_catalog(o.ycb_directory);
  r.sizes = std::make_shared<CategorySizes>(measure_simulated_sizes(r.data.class_names, ycb ? o.ycb_directory : ""));
  std::fprintf(stderr, "[evaluate] category sizes from %zu categories%s\n", r.sizes->ranges().size(),
               ycb ? (" and the YCB scans in " + o.ycb_directory).c_str() : " (no YCB scans found)");
  return r;
}

// What one policy did over all worlds.
struct PolicyTotals {
  std::size_t objects = 0, correct = 0, wrong = 0, left = 0, sessions = 0;
  int cycles = 0, actions = 0, investigations = 0, looks = 0, disturbances = 0, detected = 0, false_alarms = 0;
  // Sorts into a wrong bin by what the ground truth says went wrong: the segment held more than the object, the
  // object was a YCB scan (a shape not trained on), or neither (the classifier on a plain view of a known shape).
  int wrong_merged = 0, wrong_scan = 0, wrong_other = 0;
  std::vector<double> accuracies;  // per world, in world order

  void count_wrong(const SessionResult& r) {
    for (const CycleRecord& c : r.cycles) {
      if (c.decision.kind != Decision::Kind::sort || !c.executed || c.correct || c.bin == gl::kUnknownClass) continue;
      if (c.segment_objects >= 2) ++wrong_merged;
      else if (c.scanned_object) ++wrong_scan;
      else ++wrong_other;
    }
  }

  void add(const SessionResult& r) {
    objects += r.objects;
    correct += r.correct;
    wrong += r.wrong;
    left += r.left;
    cycles += static_cast<int>(r.cycles.size());
    investigations += r.investigations;
    looks += r.looks;
    actions += r.actions();
    disturbances += r.disturbances;
    detected += r.disturbances_detected;
    false_alarms += r.false_alarms;
    accuracies.push_back(r.accuracy());
    count_wrong(r);
    ++sessions;
  }
  double pooled() const { return objects ? double(correct) / double(objects) : 0.0; }
};

struct Evaluation {
  std::map<std::string, PolicyTotals> totals;
  std::map<std::string, OpenSetTally> open_set;
  std::map<std::string, CorrectionTally> learning;
  std::map<std::string, std::vector<double>> stage_ms;  // of gp_ipm's sessions (or the only policy's)
  std::vector<double> perception_ms;
  int redrawn = 0;  // worlds drawn again because their seed could not place the objects
};

// The preset's placement, for the session's camera (every object where it sees it, wholly or, as the preset
// says, partly).
gpipm::sim::WorldGeneratorOptions world_options(const EvaluateOptions& o) {
  const gpipm::sim::Table table;
  return gpipm::sim::world_preset(o.preset, o.ycb_directory,
                                  gpipm::sim::default_camera_view(table, o.session.camera_distance,
                                                                  o.session.camera_elevation,
                                                                  o.session.camera_azimuth));
}

const char* kind_name(Decision::Kind kind) {
  switch (kind) {
    case Decision::Kind::sort: return "sort";
    case Decision::Kind::isolate: return "isolate";
    case Decision::Kind::look: return "look";
    case Decision::Kind::none: return "none";
  }
  return "?";
}

// --log-cycles: every cycle of a session on stderr, with what moved unannounced and what was learnt.
void log_cycles(const SessionResult& r, const std::string& policy) {
  for (const CycleRecord& c : r.cycles) {
    if (c.disturbed_object || !c.unexpected_changes.empty()) {
      std::string said;
      for (const auto& d : c.unexpected_changes) said += "; " + d;
      const std::string moved =
          c.disturbed_object ? "object " + std::to_string(c.disturbed_object) + " moved unannounced"
                             : "nothing moved unannounced";
      std::fprintf(stderr, "  %s %s cycle %d: %s; the scene model reported %zu unexpected changes%s\n",
                   r.world.c_str(), policy.c_str(), c.cycle, moved.c_str(), c.unexpected_changes.size(), said.c_str());
    }
    const std::string acted_on =
        c.object_id ? " [object " + std::to_string(c.object_id) + (c.scanned_object ? ", a scanned " : ", a ") +
                          c.true_category + ", " + std::to_string(c.segment_objects) + " in its segment]"
                    : "";
    std::fprintf(stderr, "  %s %s cycle %d: %zu segmented, %zu tracks; %s track %u (%s): %s%s\n", r.world.c_str(),
                 policy.c_str(), c.cycle, c.segmented, c.tracks, kind_name(c.decision.kind), c.decision.track_id,
                 c.decision.reason.c_str(), c.outcome.c_str(), acted_on.c_str());
    if (!c.learnt.empty())
      std::fprintf(stderr, "  %s %s cycle %d: %s\n", r.world.c_str(), policy.c_str(), c.cycle, c.learnt.c_str());
  }
}

std::vector<double> acted_confidences(const SessionResult& r) {
  std::vector<double> c;
  for (const CycleRecord& cycle : r.cycles) c.push_back(cycle.acted_confidence);
  return c;
}

// World w sorted by `policy`, with the seeds every policy shares on that world.
SessionResult run_policy(const gpipm::sim::World& world, int w, const std::string& policy,
                         const EvaluateOptions& o, const Recognisers& recognisers) {
  PolicyOptions po = o.session.policy;
  po.seed = o.session.seed + static_cast<std::uint64_t>(w);
  if (recognisers.open_for(policy))
    po.unknown_bin = static_cast<int>(recognisers.open_model->class_names().size()) - 1;
  po.sizes = recognisers.sizes;
  po.class_names = recognisers.classes_for(policy);
  auto chooser = make_policy(policy == "gp_ipm_closed" ? "gp_ipm" : policy, po);
  SessionOptions so = o.session;
  so.seed = o.session.seed * 31 + static_cast<std::uint64_t>(w);
  return run_session(world, recognisers.for_policy(policy), std::move(chooser), recognisers.classes_for(policy), so);
}

void print_progress(const EvaluateOptions& o, const Evaluation& e, int w, int objects, Clock::time_point start) {
  const double secs = std::chrono::duration<double>(Clock::now() - start).count();
  std::fprintf(stderr, "%s[evaluate] world %d / %d (%d objects)", isatty(2) ? "\r" : "", w + 1, o.worlds, objects);
  for (const auto& name : o.policies) std::fprintf(stderr, "  %s %.2f", name.c_str(), e.totals.at(name).pooled());
  std::fprintf(stderr, "  %.0f s, ~%.0f s left%s", secs, secs / (w + 1) * (o.worlds - w - 1), isatty(2) ? "" : "\n");
}

Evaluation run_worlds(const EvaluateOptions& o, const Recognisers& recognisers) {
  Evaluation e;
  gpipm::sim::CategoryMix mix;
  for (const auto& c : recognisers.data.class_names) mix[c] = 1.0;
  for (const auto& [c, weight] : o.mix_weights) {
    if (!mix.count(c)) throw UsageError("--mix: '" + c + "' is not a category of " + o.dataset_path);
    mix[c] = weight;
  }
  std::ofstream sessions_csv;
  if (!o.output.empty()) {
    sessions_csv.open(o.output);
    if (!sessions_csv) throw std::runtime_error("cannot write " + o.output);
    sessions_csv << "world,objects,policy,correct,wrong,left,cycles,investigations,looks,actions,accuracy\n";
  }
  const std::set<std::string> unseen(o.unseen.begin(), o.unseen.end());
  const gpipm::sim::WorldGeneratorOptions placement = world_options(o);
  std::mt19937_64 rng(o.session.seed);
  const auto start = Clock::now();
  for (int w = 0; w < o.worlds; ++w) {
    const int n = std::uniform_int_distribution<int>(o.min_objects, o.max_objects)(rng);
    // One world that cannot be laid as asked must not end the evaluation: another is drawn, and the log says so.
    const gpipm::sim::DrawnWorld drawn =
        gpipm::sim::draw_world(o.session.seed * 7919 + static_cast<std::uint64_t>(w), n, mix, placement);
    if (!drawn.note.empty()) {
      std::fprintf(stderr, "%s[evaluate] world %d: %s\n", isatty(2) ? "\n" : "", w + 1, drawn.note.c_str());
      e.redrawn++;
    }
    const gpipm::sim::World& world = drawn.world;
    for (const std::string& name : o.policies) {
      const SessionResult r = run_policy(world, w, name, o, recognisers);
      if (o.open_set) e.open_set[name].add(world, r, unseen);
      e.learning[name].add(r);
      if (o.log_cycles) log_cycles(r, name);
      e.totals[name].add(r);
      if (name == "gp_ipm" || o.policies.size() == 1)
        for (const CycleRecord& c : r.cycles) {
          for (const StageTime& st : c.stages) e.stage_ms[st.stage].push_back(st.milliseconds);
          e.perception_ms.push_back(c.perception_ms);
        }
      if (sessions_csv)
        sessions_csv << r.world << "," << r.objects << "," << name << "," << r.correct << "," << r.wrong << ","
                     << r.left << "," << r.cycles.size() << "," << r.investigations << "," << r.looks << ","
                     << r.actions() << "," << r.accuracy() << "\n";
      if (!o.png_dir.empty() && w < 5)
        write_session_png(r, (std::filesystem::path(o.png_dir) / ("session_" + std::to_string(w) + "_" + name + ".png")).string(),
                          o.session.policy.confidence_threshold, acted_confidences(r));
    }
    print_progress(o, e, w, n, start);
  }
  if (isatty(2)) std::fprintf(stderr, "\n");
  return e;
}

std::vector<PolicyScore> print_policy_table(const EvaluateOptions& o, const Evaluation& e) {
  std::printf("| policy | objects | right bin | wrong bin | left | right-bin share | per world, mean and 95 %% CI "
              "| actions per object | isolations | looks | cycles per object | unannounced moves detected "
              "| false alarms |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::vector<PolicyScore> scores;
  for (const auto& name : o.policies) {
    const PolicyTotals& t = e.totals.at(name);
    const auto [mean, half] = mean_and_ci95(t.accuracies);
    scores.push_back({name, mean, half, t.pooled()});
    const double objects = double(std::max<std::size_t>(1, t.objects));
    std::printf("| %s | %zu | %zu | %zu | %zu | **%.1f %%** | %.1f +- %.1f %% | %.2f | %d | %d | %.2f | %d of %d | %d |\n",
                name.c_str(), t.objects, t.correct, t.wrong, t.left, 100.0 * t.pooled(), 100.0 * mean, 100.0 * half,
                double(t.actions) / objects, t.investigations, t.looks, double(t.cycles) / objects, t.detected,
                t.disturbances, t.false_alarms);
  }
  return scores;
}

void print_wrong_causes(const EvaluateOptions& o, const Evaluation& e) {
  std::printf("\nwrong bin, by cause (ground truth): ");
  for (const auto& name : o.policies) {
    const PolicyTotals& t = e.totals.at(name);
    std::printf("%s %d merged segment, %d YCB scan, %d other; ", name.c_str(), t.wrong_merged, t.wrong_scan,
                t.wrong_other);
  }
  std::printf("\n");
}

// The policies sorted the same worlds: the per-world difference is the fair comparison.
void print_paired_differences(const EvaluateOptions& o, const Evaluation& e) {
  if (!o.runs("gp_ipm") || o.policies.size() < 2 || o.worlds < 2) return;
  std::printf("\npaired over the %d worlds, gp_ipm minus:", o.worlds);
  const auto& ours = e.totals.at("gp_ipm").accuracies;
  for (const auto& name : o.policies) {
    if (name == "gp_ipm") continue;
    std::vector<double> d;
    const auto& theirs = e.totals.at(name).accuracies;
    for (std::size_t w = 0; w < theirs.size(); ++w) d.push_back(ours[w] - theirs[w]);
    const auto [mean, half] = mean_and_ci95(d);
    std::printf(" %s %+.1f +- %.1f points;", name.c_str(), 100.0 * mean, 100.0 * half);
  }
  std::printf("\n");
}

void print_evaluation(const EvaluateOptions& o, const Recognisers& recognisers, const Evaluation& e) {
  std::printf("%d worlds of %d-%d objects, %d categories (%s), threshold %.2f, at most %d isolations per object\n",
              o.worlds, o.min_objects, o.max_objects, recognisers.data.num_classes(), o.dataset_path.c_str(),
              o.session.policy.confidence_threshold, o.session.policy.max_investigations);
  std::printf("worlds: preset %s: %s%s\n", o.preset.c_str(), gpipm::sim::describe_world_options(world_options(o)).c_str(),
              e.redrawn ? (" (" + std::to_string(e.redrawn) + " drawn again, see the log)").c_str() : "");
  if (o.open_set)
    std::printf("open set: trained on %d categories%s; %s\n", recognisers.train.num_classes(),
                o.unseen.empty() ? "" : (", unseen: " + joined(o.unseen)).c_str(),
                recognisers.open_model->fit_summary().c_str());
  std::printf("\n");
  const std::vector<PolicyScore> scores = print_policy_table(o, e);
  if (o.session.operator_corrects || !o.mix_weights.empty()) {
    std::vector<std::pair<std::string, CorrectionTally>> rows;
    for (const auto& name : o.policies) rows.emplace_back(name, e.learning.at(name));
    std::vector<std::string> weighted;
    for (const auto& [c, weight] : o.mix_weights) weighted.push_back(c);
    print_correction_table(rows, weighted);
  }
  if (o.open_set) {
    std::vector<std::pair<std::string, OpenSetTally>> rows;
    for (const auto& name : o.policies) rows.emplace_back(name, e.open_set.at(name));
    print_open_set_table(rows);
  }
  print_wrong_causes(o, e);
  print_paired_differences(o, e);
  if (!o.png_dir.empty()) {
    char title[200];
    std::snprintf(title, sizeof title, "%d worlds of %d-%d objects, %d categories, threshold %.2f", o.worlds,
                  o.min_objects, o.max_objects, recognisers.data.num_classes(), o.session.policy.confidence_threshold);
    const std::string evaluation_png = (std::filesystem::path(o.png_dir) / "evaluation.png").string();
    write_evaluation_png(scores, title, evaluation_png);
    std::printf("\npictures: %s and the first sessions' session_*.png\n", evaluation_png.c_str());
  }
  std::printf("\nper cycle (median ms, %s sessions):", o.policies.size() == 1 ? o.policies[0].c_str() : "gp_ipm");
  for (const auto& [stage, v] : e.stage_ms) std::printf(" %s %.1f", stage.c_str(), median(v));
  std::printf(" | observation to action chosen %.1f\n", median(e.perception_ms));
}

}  // namespace

std::string evaluate_usage() {
  const SessionOptions d;
  char defaults[400];
  std::snprintf(defaults, sizeof defaults,
                "  Defaults: --worlds 50, --min-objects 4, --max-objects 10, --policies gp_ipm,svm,greedy,random,\n"
                "  --threshold %.2f, --max-investigations %d, --max-cycles %d, --seed %llu, the built-in perception\n"
                "  parameters, depth noise on, --disturb %.1f. Output folders (-o, --png-dir) are created when missing.\n",
                d.policy.confidence_threshold, d.policy.max_investigations, d.max_cycles,
                static_cast<unsigned long long>(d.seed), d.disturb_rate);
  return "usage: gpipm sort evaluate --dataset DESCRIPTORS.csv --codebook FILE [--worlds N] [--min-objects A]\n"
         "                           [--max-objects B] [--policies gp_ipm,svm,greedy,random] [--threshold T]\n"
         "                           [--max-investigations K] [--max-cycles C] [--seed S] [--params FILE] [--no-noise]\n"
         "                           [--disturb RATE] [--png-dir DIR] [-o SESSIONS.csv] [--log-cycles]\n"
         "                           [--unseen A,B,C] [--open-set] [--unknown-quantile Q] [--operator-corrects]\n"
         "                           [--mix CAT=W,..] [--preset benign|cluttered|ycb|cluttered_ycb] [--ycb DIR]\n"
         "                           [--max-looks L] [--isolate-cost C] [--look-cost C] [--min-gain G] [--no-doubts]\n"
         "                           [--viewpoint-resolution M]\n"
         "  N generated worlds of A..B objects of the dataset's categories, each sorted by every policy on the same\n"
         "  world, camera and noise; the classifiers (GP for gp_ipm, greedy and random; SVM for svm) are trained on\n"
         "  DESCRIPTORS.csv (`gpipm sim dataset`) whose codes were made with the codebook FILE.\n"
         "  --disturb RATE: per cycle, the chance that an object is moved without telling the robot (counts what the\n"
         "  scene model reports). --png-dir: evaluation.png and the first five worlds' sessions.\n"
         "  --open-set: the GP also says \"unknown\" (novelty above the --unknown-quantile of held-out known views,\n"
         "  default 0.95) and gp_ipm and greedy set such objects aside; a gp_ipm_closed row runs the same GP without.\n"
         "  --unseen A,B,C: the classifiers are trained without those categories, the worlds hold all of them; implies\n"
         "  --open-set and adds a table of where the known and the unseen objects went.\n"
         "  --operator-corrects: the operator refuses a sort into a wrong bin naming the category; the robot takes\n"
         "  its word for that object and the GP learns the view (theta kept) for the rest of the session (the SVM\n"
         "  does not learn). --mix cup=6: a category's weight in the worlds (default 1 each). Either adds a table\n"
         "  of the robot's own sorts per category before and after the session's 3rd mistake with it.\n"
         "  --preset: the worlds. benign (default): every object wholly in view, some touching; cluttered: many\n"
         "  touching, some behind others, some only partly in view; ycb: half the objects YCB scans of the\n"
         "  categories DIR/categories.csv lists (--ycb DIR, default $GPIPM_DATA/models/ycb, else\n"
         "  ../shared/data/models/ycb); cluttered_ycb: both. The report prints the preset's options. A world whose\n"
         "  seed cannot place its objects is drawn again (another seed, then fewer objects) and the log says so.\n"
         "  The interactive policy (gp_ipm, svm) sorts when the right-bin chance passes --threshold, else isolates or\n"
         "  looks again (--max-investigations, --max-looks per object) by expected gain per cost (--isolate-cost 1,\n"
         "  --look-cost 0.5; only from --min-gain 0.05); --no-doubts: by the belief alone, without the segment's size,\n"
         "  overlap and split doubts. --viewpoint-resolution M: views from within M metres of an earlier one of an\n"
         "  unmoved object replace its evidence (default 0.05; 0: every view multiplies in, as before).\n" +
         std::string(defaults);
}
int evaluate_command(const std::vector<std::string>& args) {
  const EvaluateOptions o = parse_options(args);
  if (!o.output.empty()) command_line::prepare_output_file("-o", o.output);
  if (!o.png_dir.empty()) command_line::prepare_output_dir("--png-dir", o.png_dir);
  const Recognisers recognisers = train_recognisers(o);
  const Evaluation evaluation = run_worlds(o, recognisers);
  print_evaluation(o, recognisers, evaluation);
  return 0;
}

}  // namespace gpipm::sorting
