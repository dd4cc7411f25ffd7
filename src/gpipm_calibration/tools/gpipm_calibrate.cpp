// gpipm-calibrate: the `gpipm calibrate` verbs (intrinsic, stereo, handeye, evaluate). Progress goes to stderr,
// tables to stdout. Usage errors exit 2, calibration errors exit 1.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <fstream>
#include <iostream>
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

// CLI11 reads each verb's options; a bad or missing value, an unknown option or a stray argument becomes a
// UsageError naming it. (Not gpipm_runtime's command_options.hpp: this package builds without the runtime.)
void parse_options(CLI::App& app, std::vector<std::string> words) {
  app.set_help_flag();  // main prints the usage for --help
  std::reverse(words.begin(), words.end());  // CLI11 takes them last first
  try {
    app.parse(words);
  } catch (const CLI::ParseError& e) {
    throw UsageError(e.what());
  }
}

struct TargetOptions {
  std::string type = "chessboard";
  int cols = 9, rows = 6;
  double square = 1.0;
};

void add_target_options(CLI::App& app, TargetOptions& t) {
  app.add_option("--target", t.type);
  app.add_option("--cols", t.cols);
  app.add_option("--rows", t.rows);
  app.add_option("--square", t.square);
}

CalibrationTarget target_of(const TargetOptions& o) {
  CalibrationTarget t;
  t.type = parse_target_type(o.type);
  t.cols = o.cols;
  t.rows = o.rows;
  t.square_size = o.square;
  return t;
}

void report_missing(const std::vector<std::string>& without) {
  for (const auto& name : without) std::cerr << "warning: no target found in " << name << "\n";
}

int intrinsic(const std::vector<std::string>& words) {
  TargetOptions target_options;
  std::string model = "plumb_bob", output, png;
  std::vector<std::string> images;
  IntrinsicOptions options;
  CLI::App app;
  add_target_options(app, target_options);
  app.add_option("--model", model);
  app.add_option("--name", options.camera_name);
  app.add_option("-o", output);
  app.add_option("--png", png);
  app.add_option("IMAGE", images);
  parse_options(app, words);
  if (images.empty()) throw UsageError("intrinsic: no images given");
  const CalibrationTarget target = target_of(target_options);
  options.model = parse_distortion_model(model);
  std::cerr << "detecting the target in " << images.size() << " images...\n";
  const TargetViews views = detect_target_views(images, target);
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
  if (!output.empty()) write_camera_info_yaml(output, r.camera), std::cerr << "wrote " << output << "\n";
  if (!png.empty()) write_error_plot_png(table, png, "reprojection RMS per view");
  return 0;
}

struct StereoCommand {
  TargetOptions target;
  std::string model = "plumb_bob", left_info, right_info, output, png;
  std::vector<std::string> left, right;
  bool joint = false;
  double square_mm = 0.0;
};

StereoCommand parse_stereo(const std::vector<std::string>& words) {
  StereoCommand c;
  CLI::App app;
  add_target_options(app, c.target);
  app.add_option("--model", c.model);
  app.add_option("--left-info", c.left_info);
  app.add_option("--right-info", c.right_info);
  app.add_option("--square-mm", c.square_mm);
  app.add_option("-o", c.output);
  app.add_option("--png", c.png);
  app.add_flag("--joint", c.joint);
  app.add_option("--left", c.left);  // the images until the next option
  app.add_option("--right", c.right);
  parse_options(app, words);
  if (c.left.empty() || c.right.empty()) throw UsageError("stereo: give --left IMAGE... and --right IMAGE...");
  return c;
}

// OUT (stereo.yaml: R, T, E, F and the two cameras' files) and its STEM_left.yaml, STEM_right.yaml.
void write_stereo_yaml(const std::string& out, const StereoResult& s) {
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

int stereo(const std::vector<std::string>& words) {
  const StereoCommand c = parse_stereo(words);
  const CalibrationTarget target = target_of(c.target);
  StereoOptions options;
  options.intrinsic.model = parse_distortion_model(c.model);
  options.refine_intrinsics = c.joint;
  std::optional<CameraInfo> li, ri;
  if (!c.left_info.empty()) li = read_camera_info_yaml(c.left_info);
  if (!c.right_info.empty()) ri = read_camera_info_yaml(c.right_info);
  std::cerr << "detecting the target in " << c.left.size() << " pairs...\n";
  const StereoViews views = detect_stereo_views(c.left, c.right, target);
  report_missing(views.without_target);
  const StereoResult s = calibrate_stereo(views, target, options, li, ri);
  std::printf("stereo RMS %.4f px over %zu pairs; |T| = %.4f (T = [%.4f %.4f %.4f]); rotation %.3f deg\n", s.rms,
              s.pairs.size(), cv::norm(s.T), s.T[0], s.T[1], s.T[2],
              cv::norm(cv::Vec3d(theta_u_of(Eigen::Matrix3d(Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(s.R.val))).data())) * 180 / M_PI);
  std::printf("rectified epipolar error %.4f px\n", rectified_epipolar_error(s, s.pairs));
  const ErrorTable table = evaluate_stereo(s, target, s.pairs, c.square_mm);
  std::printf("%s", format_error_table(table, "triangulated corners vs board geometry (best rigid fit)").c_str());
  if (!c.output.empty()) write_stereo_yaml(c.output, s);
  if (!c.png.empty()) write_error_plot_png(table, c.png, "stereo 3D error per pair");
  return 0;
}

// Where hand-eye views come from: a ViSP folder or a YAML dataset, exactly one.
struct HandEyeSource {
  std::string visp, dataset;
};

void add_source_options(CLI::App& app, HandEyeSource& source) {
  app.add_option("--visp", source.visp);
  app.add_option("--dataset", source.dataset);
}

HandEyeObservations load_observations(const HandEyeSource& source) {
  if (source.visp.empty() == source.dataset.empty()) throw UsageError("give exactly one of --visp DIR or --dataset FILE");
  const HandEyeDataset data = !source.visp.empty() ? read_visp_dataset(source.visp) : read_handeye_yaml(source.dataset);
  std::cerr << "detecting the target in " << data.views.size() << " views (" << to_string(data.setup) << ")...\n";
  HandEyeObservations obs = detect_handeye_observations(data);
  report_missing(obs.without_target);
  return obs;
}

void print_evaluation(const HandEyeObservations& obs, const Eigen::Isometry3d& X, const Eigen::Isometry3d& W,
                      const std::string& png) {
  const TargetSpread spread = target_pose_spread(obs, X);
  std::printf("target pose spread over the views: RMS %.3f mm / %.4f deg, mean %.3f mm / %.4f deg, max %.3f mm / "
              "%.4f deg\n", spread.rms_translation_mm, spread.rms_rotation_deg, spread.mean_translation_mm,
              spread.mean_rotation_deg, spread.max_translation_mm, spread.max_rotation_deg);
  const ErrorTable table = evaluate_handeye(obs, X, W);
  std::printf("%s", format_error_table(table, "target corners through the chain vs the calibrated target pose").c_str());
  if (!png.empty()) write_error_plot_png(table, png, "hand-eye 3D error per view");
}

struct HandEyeCommand {
  HandEyeSource source;
  MotionFilter filter;
  RefinementOptions refinement;
  std::string output, png;
};

HandEyeCommand parse_handeye(const std::vector<std::string>& words) {
  HandEyeCommand c;
  std::string loss = "huber";
  CLI::App app;
  add_source_options(app, c.source);
  app.add_option("--loss", loss);
  app.add_option("--loss-scale", c.refinement.loss_scale_px);
  app.add_option("--min-rotation", c.filter.min_rotation_deg);
  app.add_option("--min-axis-spread", c.filter.min_axis_spread_deg);
  app.add_option("-o", c.output);
  app.add_option("--png", c.png);
  parse_options(app, words);
  c.refinement.loss = parse_robust_loss(loss);
  return c;
}

int handeye(const std::vector<std::string>& words) {
  const HandEyeCommand c = parse_handeye(words);
  const HandEyeObservations obs = load_observations(c.source);
  const HandEyeResult r = calibrate_handeye(obs, c.filter, c.refinement);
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
  print_evaluation(r.observations, r.chosen.X, r.chosen.W, c.png);
  if (!c.output.empty()) write_handeye_yaml(c.output, r), std::cerr << "wrote " << c.output << "\n";
  return 0;
}

int evaluate(const std::vector<std::string>& words) {
  HandEyeSource source;
  std::string result, png;
  CLI::App app;
  add_source_options(app, source);
  app.add_option("--result", result)->required();
  app.add_option("--png", png);
  parse_options(app, words);
  const HandEyeTransforms t = read_handeye_result_yaml(result);
  const HandEyeObservations obs = load_observations(source);
  if (obs.setup != t.setup)
    throw CalibrationError(result + ": result is " + to_string(t.setup) + ", the data is " + to_string(obs.setup));
  print_evaluation(obs, t.X, t.W, png);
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
