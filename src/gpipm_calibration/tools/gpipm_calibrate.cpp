// gpipm-calibrate: the `gpipm calibrate` verbs (intrinsic, stereo, handeye, evaluate). Progress goes to stderr,
// tables to stdout. Usage errors exit 2, calibration errors exit 1.
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "gpipm_calibration/calibration_error.hpp"
#include "gpipm_calibration/camera_info_yaml.hpp"
#include "gpipm_calibration/error_plot.hpp"
#include "gpipm_calibration/handeye_calibration.hpp"
#include "gpipm_calibration/handeye_evaluation.hpp"
#include "gpipm_calibration/intrinsic_calibration.hpp"
#include "gpipm_calibration/pose_conversions.hpp"
#include "gpipm_calibration/stereo_evaluation.hpp"

using namespace gpipm::calibration;

namespace {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

const char* kUsage =
    "usage: gpipm calibrate VERB [OPTIONS]\n"
    "verbs:\n"
    "  intrinsic [TARGET] [--model plumb_bob|rational] [--name NAME] [-o camera.yaml] [--png FILE] IMAGE...\n"
    "  stereo    [TARGET] [--model M] [--left-info Y --right-info Y] [--joint] [--square-mm MM]\n"
    "            [-o stereo.yaml] [--png FILE] --left IMAGE... --right IMAGE...\n"
    "  handeye   (--visp DIR | --dataset FILE.yaml) [--loss huber|cauchy|none] [--loss-scale PX]\n"
    "            [--min-rotation DEG] [--min-axis-spread DEG] [-o handeye.yaml] [--png FILE]\n"
    "  evaluate  (--visp DIR | --dataset FILE.yaml) --result handeye.yaml [--png FILE]\n"
    "TARGET: --target chessboard|circles|acircles|charuco --cols N --rows N --square S (default 9x6 chessboard, S=1)\n"
    "Hand-eye YAML dataset layout: see include/gpipm_calibration/handeye_dataset.hpp.\n";

// Options with values; multi-valued ones (--left/--right and positionals) collect until the next option.
struct Args {
  std::map<std::string, std::string> values;
  std::map<std::string, std::vector<std::string>> lists;
  std::vector<std::string> positional;
  bool has(const std::string& k) const { return values.count(k) > 0; }
  std::string get(const std::string& k, const std::string& fallback = "") const {
    auto it = values.find(k);
    return it == values.end() ? fallback : it->second;
  }
  double number(const std::string& k, double fallback) const {
    if (!has(k)) return fallback;
    try {
      size_t used = 0;
      const double v = std::stod(get(k), &used);
      if (used != get(k).size()) throw std::invalid_argument("");
      return v;
    } catch (const std::exception&) {
      throw UsageError(k + ": not a number: '" + get(k) + "'");
    }
  }
};

Args parse(const std::vector<std::string>& words, const std::vector<std::string>& valued,
           const std::vector<std::string>& flags, const std::vector<std::string>& multi) {
  Args a;
  auto in = [](const std::vector<std::string>& v, const std::string& s) {
    return std::find(v.begin(), v.end(), s) != v.end();
  };
  std::vector<std::string>* current = &a.positional;
  for (size_t i = 0; i < words.size(); ++i) {
    const std::string& w = words[i];
    if (in(valued, w)) {
      if (i + 1 >= words.size()) throw UsageError(w + " needs a value");
      a.values[w] = words[++i];
      current = &a.positional;
    } else if (in(flags, w)) {
      a.values[w] = "1";
    } else if (in(multi, w)) {
      current = &a.lists[w];
    } else if (w.size() > 1 && w[0] == '-') {
      throw UsageError("unknown option " + w);
    } else {
      current->push_back(w);
    }
  }
  return a;
}

const std::vector<std::string> kTargetOptions = {"--target", "--cols", "--rows", "--square"};

CalibrationTarget target_of(const Args& a) {
  CalibrationTarget t;
  t.type = parse_target_type(a.get("--target", "chessboard"));
  t.cols = static_cast<int>(a.number("--cols", 9));
  t.rows = static_cast<int>(a.number("--rows", 6));
  t.square_size = a.number("--square", 1.0);
  return t;
}

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

void report_missing(const std::vector<std::string>& without) {
  for (const auto& name : without) std::cerr << "warning: no target found in " << name << "\n";
}

int intrinsic(const std::vector<std::string>& words) {
  const Args a = parse(words, with(kTargetOptions, {"--model", "--name", "-o", "--png"}), {}, {});
  if (a.positional.empty()) throw UsageError("intrinsic: no images given");
  const CalibrationTarget target = target_of(a);
  IntrinsicOptions options;
  options.model = parse_distortion_model(a.get("--model", "plumb_bob"));
  options.camera_name = a.get("--name", "camera");
  std::cerr << "detecting the target in " << a.positional.size() << " images...\n";
  const TargetViews views = detect_target_views(a.positional, target);
  report_missing(views.without_target);
  const IntrinsicResult r = calibrate_intrinsic(views, target, options);
  std::cerr << "calibrated in " << r.rounds << " rounds\n";
  ErrorTable table;
  table.unit = "px";
  std::printf("%-40s %10s %s\n", "view", "rms px", "status");
  for (const auto& v : r.views) {
    std::printf("%-40s %10.4f %s\n", v.name.c_str(), v.rms,
                v.rejected_round ? ("rejected in round " + std::to_string(v.rejected_round)).c_str() : "used");
    table.rows.push_back(error_row(v.name, {v.rms}));
  }
  table.overall = error_row("Overall (used)", {r.rms});
  const auto& k = r.camera.camera_matrix;
  std::printf("RMS %.4f px over %zu views; fx %.3f fy %.3f cx %.3f cy %.3f; %s\n", r.rms, r.used.size(), k(0, 0),
              k(1, 1), k(0, 2), k(1, 2), to_string(r.camera.distortion_model).c_str());
  if (a.has("-o")) write_camera_info_yaml(a.get("-o"), r.camera), std::cerr << "wrote " << a.get("-o") << "\n";
  if (a.has("--png")) write_error_plot_png(table, a.get("--png"), "reprojection RMS per view");
  return 0;
}

int stereo(const std::vector<std::string>& words) {
  const Args a = parse(words, with(kTargetOptions, {"--model", "--left-info", "--right-info", "--square-mm", "-o", "--png"}),
                       {"--joint"}, {"--left", "--right"});
  const auto left = a.lists.count("--left") ? a.lists.at("--left") : std::vector<std::string>{};
  const auto right = a.lists.count("--right") ? a.lists.at("--right") : std::vector<std::string>{};
  if (left.empty() || right.empty()) throw UsageError("stereo: give --left IMAGE... and --right IMAGE...");
  if (!a.positional.empty()) throw UsageError("stereo: unexpected argument " + a.positional.front());
  const CalibrationTarget target = target_of(a);
  StereoOptions options;
  options.intrinsic.model = parse_distortion_model(a.get("--model", "plumb_bob"));
  options.refine_intrinsics = a.has("--joint");
  std::optional<CameraInfo> li, ri;
  if (a.has("--left-info")) li = read_camera_info_yaml(a.get("--left-info"));
  if (a.has("--right-info")) ri = read_camera_info_yaml(a.get("--right-info"));
  std::cerr << "detecting the target in " << left.size() << " pairs...\n";
  const StereoViews views = detect_stereo_views(left, right, target);
  report_missing(views.without_target);
  const StereoResult s = calibrate_stereo(views, target, options, li, ri);
  std::printf("stereo RMS %.4f px over %zu pairs; |T| = %.4f (T = [%.4f %.4f %.4f]); rotation %.3f deg\n", s.rms,
              s.pairs.size(), cv::norm(s.T), s.T[0], s.T[1], s.T[2],
              cv::norm(cv::Vec3d(theta_u_of(Eigen::Matrix3d(Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(s.R.val))).data())) * 180 / M_PI);
  std::printf("rectified epipolar error %.4f px\n", rectified_epipolar_error(s, s.pairs));
  const double mm = a.number("--square-mm", 0.0);
  const ErrorTable table = evaluate_stereo(s, target, s.pairs, mm);
  std::printf("%s", format_error_table(table, "triangulated corners vs board geometry (best rigid fit)").c_str());
  if (a.has("-o")) {
    const std::string out = a.get("-o");
    const std::string stem = out.size() > 5 && out.substr(out.size() - 5) == ".yaml" ? out.substr(0, out.size() - 5) : out;
    CameraInfo l = s.left, r = s.right;
    l.camera_name = "left";
    r.camera_name = "right";
    write_camera_info_yaml(stem + "_left.yaml", l);
    write_camera_info_yaml(stem + "_right.yaml", r);
    std::ofstream f(out);
    f.precision(17);
    f << "left_camera_info: " << stem + "_left.yaml\nright_camera_info: " << stem + "_right.yaml\nrms_px: " << s.rms
      << "\nR: [";
    for (int i = 0; i < 9; ++i) f << (i ? ", " : "") << s.R.val[i];
    f << "]\nT: [" << s.T[0] << ", " << s.T[1] << ", " << s.T[2] << "]\nE: [";
    for (int i = 0; i < 9; ++i) f << (i ? ", " : "") << s.E.val[i];
    f << "]\nF: [";
    for (int i = 0; i < 9; ++i) f << (i ? ", " : "") << s.F.val[i];
    f << "]\n";
    if (!f) throw CalibrationError(out + ": write failed");
    std::cerr << "wrote " << out << ", " << stem << "_left.yaml, " << stem << "_right.yaml\n";
  }
  if (a.has("--png")) write_error_plot_png(table, a.get("--png"), "stereo 3D error per pair");
  return 0;
}

HandEyeObservations load_observations(const Args& a) {
  if (a.has("--visp") == a.has("--dataset")) throw UsageError("give exactly one of --visp DIR or --dataset FILE");
  const HandEyeDataset data = a.has("--visp") ? read_visp_dataset(a.get("--visp")) : read_handeye_yaml(a.get("--dataset"));
  std::cerr << "detecting the target in " << data.views.size() << " views (" << to_string(data.setup) << ")...\n";
  HandEyeObservations obs = detect_handeye_observations(data);
  report_missing(obs.without_target);
  return obs;
}

void print_evaluation(const HandEyeObservations& obs, const Eigen::Isometry3d& X, const Eigen::Isometry3d& W,
                      const Args& a) {
  const TargetSpread spread = target_pose_spread(obs, X);
  std::printf("target pose spread over the views: RMS %.3f mm / %.4f deg, mean %.3f mm / %.4f deg, max %.3f mm / "
              "%.4f deg\n", spread.rms_translation_mm, spread.rms_rotation_deg, spread.mean_translation_mm,
              spread.mean_rotation_deg, spread.max_translation_mm, spread.max_rotation_deg);
  const ErrorTable table = evaluate_handeye(obs, X, W);
  std::printf("%s", format_error_table(table, "target corners through the chain vs the calibrated target pose").c_str());
  if (a.has("--png")) write_error_plot_png(table, a.get("--png"), "hand-eye 3D error per view");
}

int handeye(const std::vector<std::string>& words) {
  const Args a = parse(words, {"--visp", "--dataset", "--loss", "--loss-scale", "--min-rotation", "--min-axis-spread", "-o", "--png"},
                       {}, {});
  if (!a.positional.empty()) throw UsageError("handeye: unexpected argument " + a.positional.front());
  MotionFilter filter;
  filter.min_rotation_deg = a.number("--min-rotation", filter.min_rotation_deg);
  filter.min_axis_spread_deg = a.number("--min-axis-spread", filter.min_axis_spread_deg);
  RefinementOptions options;
  options.loss = parse_robust_loss(a.get("--loss", "huber"));
  options.loss_scale_px = a.number("--loss-scale", options.loss_scale_px);
  const HandEyeObservations obs = load_observations(a);
  const HandEyeResult r = calibrate_handeye(obs, filter, options);
  for (const auto& v : r.rejected)
    std::printf("rejected view %s: reprojection RMS %.3f px (the intrinsic calibration's outlier rule)\n",
                v.name.c_str(), v.rms_px);
  std::cerr << r.motions.used.size() << " motions used, " << r.motions.dropped.size() << " dropped\n";
  for (const auto& d : r.motions.dropped) std::cerr << "  dropped " << d << "\n";
  const auto [parent, child] = x_frames(r.setup);
  std::printf("%s_T_%s:\n%-11s %9s %9s %9s %9s %9s %9s %9s %9s\n", parent.c_str(), child.c_str(), "method", "tx m",
              "ty m", "tz m", "rx", "ry", "rz", "rms px", "d deg/mm to chosen");
  std::vector<HandEyeEstimate> all = r.linear;
  all.push_back(r.refined.estimate);
  for (const auto& e : all) {
    const Eigen::Vector3d t = e.X.translation(), rv = theta_u_of(e.X.linear());
    std::printf("%-11s %9.5f %9.5f %9.5f %9.5f %9.5f %9.5f %9.4f %.3f/%.2f\n", e.method.c_str(), t.x(), t.y(), t.z(),
                rv.x(), rv.y(), rv.z(), e.rms_px, rotation_difference_deg(e.X, r.chosen.X),
                translation_difference(e.X, r.chosen.X) * 1000);
  }
  if (r.refinement_worse) std::cerr << "warning: the Ceres refinement fits the corners worse than its start\n";
  std::printf("chosen: %s\n", choice_summary(r).c_str());
  const Eigen::Vector3d st = translation_std_mm(r.refined.covariance_x), sr = rotation_std_deg(r.refined.covariance_x);
  std::printf("refined std: translation [%.3f %.3f %.3f] mm, rotation [%.4f %.4f %.4f] deg (sigma %.3f px)\n", st.x(),
              st.y(), st.z(), sr.x(), sr.y(), sr.z(), r.refined.sigma_px);
  print_evaluation(r.observations, r.chosen.X, r.chosen.W, a);
  if (a.has("-o")) write_handeye_yaml(a.get("-o"), r), std::cerr << "wrote " << a.get("-o") << "\n";
  return 0;
}

int evaluate(const std::vector<std::string>& words) {
  const Args a = parse(words, {"--visp", "--dataset", "--result", "--png"}, {}, {});
  if (!a.has("--result")) throw UsageError("evaluate: --result handeye.yaml is required");
  const HandEyeTransforms t = read_handeye_result_yaml(a.get("--result"));
  const HandEyeObservations obs = load_observations(a);
  if (obs.setup != t.setup)
    throw CalibrationError(a.get("--result") + ": result is " + to_string(t.setup) + ", the data is " + to_string(obs.setup));
  print_evaluation(obs, t.X, t.W, a);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> words(argv + 1, argv + argc);
  if (words.empty()) {
    std::cerr << kUsage;
    return 2;
  }
  if (words[0] == "--help" || words[0] == "-h") {
    std::cout << kUsage;
    return 0;
  }
  const std::string verb = words[0];
  words.erase(words.begin());
  if (std::find(words.begin(), words.end(), "--help") != words.end()) {
    std::cout << kUsage;
    return 0;
  }
  try {
    if (verb == "intrinsic") return intrinsic(words);
    if (verb == "stereo") return stereo(words);
    if (verb == "handeye") return handeye(words);
    if (verb == "evaluate") return evaluate(words);
    throw UsageError("unknown verb '" + verb + "'");
  } catch (const UsageError& e) {
    std::cerr << "gpipm calibrate: " << e.what() << "\n" << kUsage;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "gpipm calibrate: error: " << e.what() << "\n";
    return 1;
  }
}
