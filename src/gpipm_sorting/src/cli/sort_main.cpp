// gpipm-sort (run as `gpipm sort ...`):
//   gpipm sort evaluate --dataset DESCRIPTORS.csv --codebook FILE [--worlds N] [--min-objects A] [--max-objects B]
//       [--policies gp_ipm,svm,greedy,random] [--threshold T] [--max-investigations K] [--max-cycles C] [--seed S]
//       [--params FILE] [--no-noise] [--disturb RATE] [--png-dir DIR] [-o SESSIONS.csv] [--log-cycles]
//       [--unseen A,B,C] [--open-set] [--unknown-quantile Q] [--operator-corrects] [--mix CAT=W,..]
//   N generated worlds of A..B objects of the dataset's categories, each sorted once by every policy (the same
//   world, camera and noise seed for all), with the GP (gp_ipm, greedy, random) or the SVM (svm) trained on the
//   dataset; prints the share of objects in the right bin per policy, cycles, isolations and per-stage timings.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include <gpipm/command_line.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "gpipm_learning/csv_dataset.hpp"
#include "gpipm_learning/gp_classifier_model.hpp"
#include "gpipm_learning/open_set_classifier.hpp"
#include "gpipm_learning/svm_classifier.hpp"
#include "gpipm_perception/perception_parameters.hpp"
#include "gpipm_sim/parametric_models.hpp"
#include "gpipm_sim/world_generator.hpp"
#include "gpipm_sorting/evaluation_plot.hpp"
#include "gpipm_sorting/session_plot.hpp"
#include "gpipm_sorting/sorting_session.hpp"
#include "correction_tally.hpp"
#include "open_set_tally.hpp"
#include "sample_statistics.hpp"
#include "session_compare.hpp"
#include "session_report.hpp"
#include "tty_operator.hpp"

namespace {

using namespace gpipm::sorting;
namespace gp = gpipm_perception;
namespace gl = gpipm_learning;
using Clock = std::chrono::steady_clock;

// Each verb's usage, with the defaults taken from the options themselves so that the text cannot drift.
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
         "                           [--mix CAT=W,..]\n"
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
         "  of the robot's own sorts per category before and after the session's 3rd mistake with it.\n" +
         std::string(defaults);
}
const char* kReportUsage =
    "usage: gpipm sort report SESSION.mcap [--png FILE] [--threshold T] [--report-topic T] [--world-topic T]\n"
    "                         [--hypotheses-topic T]\n"
    "  what a recorded session did: objects, cycles, actions, right bins (from the recorded /sim/world), time per\n"
    "  cycle; --png draws it (confidence of every object per cycle, the action taken).\n"
    "  Defaults: --threshold 0.8, --report-topic /sorting/report, --world-topic /sim/world,\n"
    "  --hypotheses-topic /perception/hypotheses.\n";
const char* kCompareUsage =
    "usage: gpipm sort compare ORIGINAL.mcap REPLAY.mcap [--original-topic T] [--replay-topic T]\n"
    "  whether a replay (bringup/sorting_replay.launch.yaml) took the original's decisions, view by view.\n"
    "  Defaults: --original-topic /sim/action, --replay-topic /replay/action.\n";
const char* kOperatorUsage =
    "usage: gpipm sort --operator tty [--action T] [--result T] [--forward T --forward-result T] [--domain N]\n"
    "  a person at the terminal executes the coordinator's actions (or, with --forward, approves them for an\n"
    "  arm); --operator tty --help for the answers it takes and the defaults.\n";
const std::string kUsage = evaluate_usage() + kReportUsage + kCompareUsage + kOperatorUsage;

using gpipm::command_line::number;
using gpipm::command_line::split_list;
using gpipm::command_line::UsageError;

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& i : items) out += (out.empty() ? "" : ",") + i;
  return out;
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

int evaluate(const std::vector<std::string>& args) {
  std::string dataset_path, codebook_path, params, png_dir, output;
  int worlds = 50, min_objects = 4, max_objects = 10;
  std::vector<std::string> policies = {"gp_ipm", "svm", "greedy", "random"};
  SessionOptions options;
  bool log_cycles = false, open_set = false;
  std::vector<std::string> unseen;
  gl::OpenSetOptions open_set_options;
  std::map<std::string, double> mix_weights;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) throw UsageError("option " + a + " needs a value");
      return args[++i];
    };
    if (a == "--dataset") dataset_path = value();
    else if (a == "--codebook") codebook_path = value();
    else if (a == "--params") params = value();
    else if (a == "--worlds") worlds = static_cast<int>(number(a, value()));
    else if (a == "--min-objects") min_objects = static_cast<int>(number(a, value()));
    else if (a == "--max-objects") max_objects = static_cast<int>(number(a, value()));
    else if (a == "--policies") policies = split_list(value());
    else if (a == "--threshold") options.policy.confidence_threshold = number(a, value());
    else if (a == "--max-investigations") options.policy.max_investigations = static_cast<int>(number(a, value()));
    else if (a == "--max-cycles") options.max_cycles = static_cast<int>(number(a, value()));
    else if (a == "--seed") options.seed = static_cast<std::uint64_t>(number(a, value()));
    else if (a == "--no-noise") options.noise = false;
    else if (a == "--disturb") options.disturb_rate = number(a, value());
    else if (a == "--log-cycles") log_cycles = true;
    else if (a == "--open-set") open_set = true;
    else if (a == "--unseen") unseen = split_list(value()), open_set = true;
    else if (a == "--unknown-quantile") open_set_options.quantile = number(a, value());
    else if (a == "--operator-corrects") options.operator_corrects = true;
    else if (a == "--mix") mix_weights = parse_category_weights(value(), a);
    else if (a == "--png-dir") png_dir = value();
    else if (a == "-o" || a == "--output") output = value();
    else throw UsageError("unknown option " + a);
  }
  if (dataset_path.empty() || codebook_path.empty()) throw UsageError("evaluate needs --dataset and --codebook");
  if (!(options.disturb_rate >= 0.0 && options.disturb_rate <= 1.0))
    throw UsageError("--disturb expects a chance in [0, 1], got " + std::to_string(options.disturb_rate));
  if (worlds < 1 || min_objects < 1 || max_objects < min_objects || max_objects > 30)
    throw UsageError("need --worlds >= 1 and 1 <= --min-objects <= --max-objects <= 30");
  if (!(open_set_options.quantile > 0.0 && open_set_options.quantile < 1.0))
    throw UsageError("--unknown-quantile expects a value in (0, 1), got " + std::to_string(open_set_options.quantile));
  for (const auto& p : policies) make_policy(p);  // unknown names fail here, before any training
  // The same GP without its "unknown" class, for comparison.
  if (open_set && std::find(policies.begin(), policies.end(), "gp_ipm") != policies.end())
    policies.insert(std::find(policies.begin(), policies.end(), "gp_ipm") + 1, "gp_ipm_closed");
  if (!output.empty()) gpipm::command_line::prepare_output_file("-o", output);
  if (!png_dir.empty()) gpipm::command_line::prepare_output_dir("--png-dir", png_dir);

  const gl::Dataset data = gl::read_csv_dataset(dataset_path);
  const gl::Dataset train = unseen.empty() ? data : without_categories(data, unseen, "--unseen");
  for (const auto& c : data.class_names) {
    const auto& known = gpipm::sim::model_categories();
    if (std::find(known.begin(), known.end(), c) == known.end())
      throw std::runtime_error(dataset_path + ": class '" + c + "' is not a category the simulator can place");
  }
  std::fprintf(stderr, "[evaluate] %zu views of %d classes from %s\n", train.size(), train.num_classes(),
               dataset_path.c_str());
  auto gp_model = std::make_shared<gl::GpClassifierModel>();
  auto open_model = std::make_shared<gl::OpenSetGpClassifier>(open_set_options);
  auto svm_model = std::make_shared<gl::SvmClassifier>();
  const bool need_svm = std::find(policies.begin(), policies.end(), "svm") != policies.end();
  if (open_set) {
    train_models(train, *open_model, need_svm ? svm_model.get() : nullptr);
    *gp_model = gl::GpClassifierModel::from_trained(open_model->model());
  } else {
    train_models(train, *gp_model, need_svm ? svm_model.get() : nullptr);
  }
  const auto sp = gp::parameters_from_file(params, "/table_segmenter", gp::declare_table_segmenter_parameters);
  const auto dp = gp::parameters_from_file(params, "/object_describer", gp::declare_description_parameters);
  const gp::Codebook codebook = gp::Codebook::load(codebook_path);
  const Recogniser with_gp(sp, dp, codebook, gp_model);
  std::unique_ptr<Recogniser> with_open;
  if (open_set) with_open = std::make_unique<Recogniser>(sp, dp, codebook, open_model);
  const std::set<std::string> unseen_set(unseen.begin(), unseen.end());
  std::map<std::string, OpenSetTally> tallies;
  std::unique_ptr<Recogniser> with_svm;
  if (need_svm) with_svm = std::make_unique<Recogniser>(sp, dp, codebook, svm_model);

  gpipm::sim::CategoryMix mix;
  for (const auto& c : data.class_names) mix[c] = 1.0;
  for (const auto& [c, weight] : mix_weights) {
    if (!mix.count(c)) throw UsageError("--mix: '" + c + "' is not a category of " + dataset_path);
    mix[c] = weight;
  }
  std::map<std::string, CorrectionTally> learning;
  std::mt19937_64 rng(options.seed);
  std::ofstream sessions_csv;
  if (!output.empty()) {
    sessions_csv.open(output);
    if (!sessions_csv) throw std::runtime_error("cannot write " + output);
    sessions_csv << "world,objects,policy,correct,wrong,left,cycles,investigations,accuracy\n";
  }
  struct Totals {
    std::size_t objects = 0, correct = 0, wrong = 0, left = 0, sessions = 0;
    int cycles = 0, investigations = 0, disturbances = 0, detected = 0, false_alarms = 0;
    std::vector<double> accuracies;
  };
  std::map<std::string, Totals> totals;
  std::map<std::string, std::vector<double>> stage_ms;
  std::vector<double> perception_ms;
  // Every object where the session's camera sees it whole, as the arm puts them.
  gpipm::sim::WorldGeneratorOptions placement;
  placement.view = gpipm::sim::default_camera_view(placement.table, options.camera_distance, options.camera_elevation,
                                                   options.camera_azimuth);
  const auto start = Clock::now();
  for (int w = 0; w < worlds; ++w) {
    const int n = std::uniform_int_distribution<int>(min_objects, max_objects)(rng);
    const gpipm::sim::World world =
        gpipm::sim::generate_world(options.seed * 7919 + static_cast<std::uint64_t>(w), n, mix, placement);
    for (const std::string& name : policies) {
      PolicyOptions po = options.policy;
      po.seed = options.seed + static_cast<std::uint64_t>(w);
      // gp_ipm and greedy take the open set's "unknown" (the last class); svm, random and gp_ipm_closed do not.
      const bool open = open_set && (name == "gp_ipm" || name == "greedy");
      if (open) po.unknown_bin = static_cast<int>(open_model->class_names().size()) - 1;
      auto policy = make_policy(name == "gp_ipm_closed" ? "gp_ipm" : name, po);
      SessionOptions so = options;
      so.seed = options.seed * 31 + static_cast<std::uint64_t>(w);
      const SessionResult r = run_session(world, name == "svm" ? *with_svm : open ? *with_open : with_gp, *policy,
                                          open ? open_model->class_names() : train.class_names, so);
      if (open_set) tallies[name].add(world, r, unseen_set);
      learning[name].add(r);
      if (log_cycles)
        for (const CycleRecord& c : r.cycles) {
          if (c.disturbed_object || !c.unexpected_changes.empty()) {
            std::string said;
            for (const auto& d : c.unexpected_changes) said += "; " + d;
            std::fprintf(stderr, "  %s %s cycle %d: %s; the scene model reported %zu unexpected changes%s\n",
                         r.world.c_str(), name.c_str(), c.cycle,
                         c.disturbed_object ? ("object " + std::to_string(c.disturbed_object) + " moved unannounced").c_str()
                                            : "nothing moved unannounced",
                         c.unexpected_changes.size(), said.c_str());
          }
          std::fprintf(stderr, "  %s %s cycle %d: %zu segmented, %zu tracks; %s track %u (%s): %s\n", r.world.c_str(),
                       name.c_str(), c.cycle, c.segmented, c.tracks,
                       c.decision.kind == Decision::Kind::sort ? "sort" : c.decision.kind == Decision::Kind::isolate ? "isolate" : "none",
                       c.decision.track_id, c.decision.reason.c_str(),
                       (c.outcome + (c.object_id ? " [object " + std::to_string(c.object_id) + ", a " + c.true_category + "]" : "")).c_str());
          if (!c.learnt.empty()) std::fprintf(stderr, "  %s %s cycle %d: %s\n", r.world.c_str(), name.c_str(), c.cycle, c.learnt.c_str());
        }
      Totals& t = totals[name];
      t.objects += r.objects;
      t.correct += r.correct;
      t.wrong += r.wrong;
      t.left += r.left;
      t.cycles += static_cast<int>(r.cycles.size());
      t.investigations += r.investigations;
      t.disturbances += r.disturbances;
      t.detected += r.disturbances_detected;
      t.false_alarms += r.false_alarms;
      t.accuracies.push_back(r.accuracy());
      ++t.sessions;
      for (const CycleRecord& c : r.cycles) {
        if (name == "gp_ipm" || policies.size() == 1) {
          for (const StageTime& st : c.stages) stage_ms[st.stage].push_back(st.milliseconds);
          perception_ms.push_back(c.perception_ms);
        }
      }
      if (sessions_csv)
        sessions_csv << r.world << "," << r.objects << "," << name << "," << r.correct << "," << r.wrong << ","
                     << r.left << "," << r.cycles.size() << "," << r.investigations << "," << r.accuracy() << "\n";
      if (!png_dir.empty() && w < 5)
        write_session_png(r, (std::filesystem::path(png_dir) / ("session_" + std::to_string(w) + "_" + name + ".png")).string(),
                          options.policy.confidence_threshold);
    }
    const double secs = std::chrono::duration<double>(Clock::now() - start).count();
    std::fprintf(stderr, "%s[evaluate] world %d / %d (%d objects)", isatty(2) ? "\r" : "", w + 1, worlds, n);
    for (const auto& name : policies)
      std::fprintf(stderr, "  %s %.2f", name.c_str(),
                   totals[name].objects ? double(totals[name].correct) / double(totals[name].objects) : 0.0);
    std::fprintf(stderr, "  %.0f s, ~%.0f s left%s", secs, secs / (w + 1) * (worlds - w - 1), isatty(2) ? "" : "\n");
  }
  if (isatty(2)) std::fprintf(stderr, "\n");
  std::printf("%d worlds of %d-%d objects, %d categories (%s), threshold %.2f, at most %d isolations per object\n",
              worlds, min_objects, max_objects, data.num_classes(), dataset_path.c_str(),
              options.policy.confidence_threshold, options.policy.max_investigations);
  if (open_set)
    std::printf("open set: trained on %d categories%s; %s\n", train.num_classes(),
                unseen.empty() ? "" : (", unseen: " + joined(unseen)).c_str(),
                open_model->fit_summary().c_str());
  std::printf("\n");
  std::printf("| policy | objects | right bin | wrong bin | left | right-bin share | per world, mean and 95 %% CI "
              "| cycles per object | isolations | unannounced moves detected | false alarms |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::vector<PolicyScore> scores;
  for (const auto& name : policies) {
    const Totals& t = totals[name];
    const auto [mean, half] = mean_and_ci95(t.accuracies);
    const double pooled = double(t.correct) / double(std::max<std::size_t>(1, t.objects));
    scores.push_back({name, mean, half, pooled});
    std::printf("| %s | %zu | %zu | %zu | %zu | **%.1f %%** | %.1f +- %.1f %% | %.2f | %d | %d of %d | %d |\n",
                name.c_str(), t.objects, t.correct, t.wrong, t.left, 100.0 * pooled, 100.0 * mean, 100.0 * half,
                double(t.cycles) / double(std::max<std::size_t>(1, t.objects)), t.investigations, t.detected,
                t.disturbances, t.false_alarms);
  }
  if (options.operator_corrects || !mix_weights.empty()) {
    std::vector<std::pair<std::string, CorrectionTally>> rows;
    for (const auto& name : policies) rows.emplace_back(name, learning[name]);
    std::vector<std::string> weighted;
    for (const auto& [c, weight] : mix_weights) weighted.push_back(c);
    print_correction_table(rows, weighted);
  }
  if (open_set) {
    std::vector<std::pair<std::string, OpenSetTally>> rows;
    for (const auto& name : policies) rows.emplace_back(name, tallies[name]);
    print_open_set_table(rows);
  }
  // The policies sorted the same worlds: the per-world difference is the fair comparison.
  const auto first = std::find(policies.begin(), policies.end(), "gp_ipm");
  if (first != policies.end() && policies.size() > 1 && worlds > 1) {
    std::printf("\npaired over the %d worlds, gp_ipm minus:", worlds);
    for (const auto& name : policies) {
      if (name == "gp_ipm") continue;
      std::vector<double> d;
      for (std::size_t w = 0; w < totals[name].accuracies.size(); ++w)
        d.push_back(totals["gp_ipm"].accuracies[w] - totals[name].accuracies[w]);
      const auto [mean, half] = mean_and_ci95(d);
      std::printf(" %s %+.1f +- %.1f points;", name.c_str(), 100.0 * mean, 100.0 * half);
    }
    std::printf("\n");
  }
  if (!png_dir.empty()) {
    char title[200];
    std::snprintf(title, sizeof title, "%d worlds of %d-%d objects, %d categories, threshold %.2f", worlds,
                  min_objects, max_objects, data.num_classes(), options.policy.confidence_threshold);
    const std::string evaluation_png = (std::filesystem::path(png_dir) / "evaluation.png").string();
    write_evaluation_png(scores, title, evaluation_png);
    std::printf("\npictures: %s and the first sessions' session_*.png\n", evaluation_png.c_str());
  }
  std::printf("\nper cycle (median ms, %s sessions):", policies.size() == 1 ? policies[0].c_str() : "gp_ipm");
  for (const auto& [stage, v] : stage_ms) std::printf(" %s %.1f", stage.c_str(), median(v));
  std::printf(" | observation to action chosen %.1f\n", median(perception_ms));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return gpipm::command_line::run_tool(argc, argv, "sort", kUsage.c_str(), [](const std::vector<std::string>& args) {
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    if (args[0] != "--operator" && gpipm::command_line::wants_help(rest)) {
      if (args[0] == "evaluate") std::cout << evaluate_usage();
      else if (args[0] == "report") std::cout << kReportUsage;
      else if (args[0] == "compare") std::cout << kCompareUsage;
      else throw UsageError("unknown verb '" + args[0] + "'");
      return 0;
    }
    if (args[0] == "--operator") {
      if (args.size() < 2 || args[1] != "tty")
        throw UsageError("--operator expects 'tty', got '" + (args.size() < 2 ? std::string() : args[1]) + "'");
      return run_tty_operator({args.begin() + 2, args.end()});
    }
    if (args[0] == "evaluate") return evaluate({args.begin() + 1, args.end()});
    if (args[0] == "report") return report_command({args.begin() + 1, args.end()});
    if (args[0] == "compare") return compare_command({args.begin() + 1, args.end()});
    throw UsageError("unknown verb '" + args[0] + "'");
  });
}
