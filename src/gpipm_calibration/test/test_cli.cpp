#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>

#include <opencv2/imgcodecs.hpp>

#include "handeye_yaml_dataset.hpp"
#include "test_data.hpp"

namespace {

struct CommandRun {
  int code;
  std::string out;
};

// The exit code and stdout; with_stderr: the errors too (stderr is where they go).
CommandRun run(const std::string& args, bool with_stderr = false) {
  const std::string cmd = std::string(GPIPM_CALIBRATE_EXE) + " " + args + (with_stderr ? " 2>&1" : " 2>/dev/null");
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  char buffer[4096];
  size_t n;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) out.append(buffer, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace

using namespace gpipm::calibration;

TEST(Cli, UsageAndErrorsExitCodes) {
  EXPECT_EQ(run("--help").code, 0);
  EXPECT_NE(run("--help").out.find("usage: gpipm calibrate"), std::string::npos);
  EXPECT_EQ(run("").code, 2);
  EXPECT_EQ(run("frobnicate").code, 2);
  EXPECT_EQ(run("intrinsic --bogus x").code, 2);
  EXPECT_EQ(run("intrinsic").code, 2);
  EXPECT_EQ(run("intrinsic /nonexistent.png").code, 1);
  EXPECT_EQ(run("handeye --visp /nonexistent").code, 1);
}

// Every verb's options through CLI11: a fractional, bad or missing value, a missing --result, an unknown option or a
// stray argument is a usage error (exit 2) naming it, before any image is read ("--cols 9.5" was read as 9).
TEST(Cli, ABadOrMissingValueIsAUsageErrorNamingTheOption) {
  const std::pair<std::string, std::string> cases[] = {
      {"intrinsic --cols 9.5 a.png", "--cols"},
      {"intrinsic --square=wide a.png", "--square"},
      {"stereo --left a.png --right b.png --rows", "--rows"},
      {"stereo --left --right b.png", "--left"},
      {"handeye --visp d --min-rotation x", "--min-rotation"},
      {"handeye --visp d stray", "stray"},
      {"handeye --visp d --bogus 1", "--bogus"},
      {"evaluate --visp d", "--result"},
  };
  for (const auto& [args, option] : cases) {
    const CommandRun r = run(args, true);
    EXPECT_EQ(r.code, 2) << args << ": " << r.out;
    EXPECT_NE(r.out.find(option), std::string::npos) << args << ": " << r.out;
    EXPECT_EQ(r.out.find("detecting"), std::string::npos) << args << ": " << r.out;
  }
}

TEST(Cli, IntrinsicStereoHandeyeEvaluate) {
  GPIPM_REQUIRE_DATA(test::stereo_dir());
  std::string left, right;
  for (const auto& p : test::stereo_images("left")) left += " " + p;
  for (const auto& p : test::stereo_images("right")) right += " " + p;
  const auto yaml = test::temp_path("left.yaml").string(), png = test::temp_path("left.png").string();
  const CommandRun i = run("intrinsic -o " + yaml + " --png " + png + left);
  EXPECT_EQ(i.code, 0) << i.out;
  EXPECT_NE(i.out.find("RMS 0."), std::string::npos) << i.out;
  EXPECT_TRUE(std::filesystem::exists(yaml));
  EXPECT_TRUE(std::filesystem::exists(png));
  const auto stereo_yaml = test::temp_path("stereo.yaml").string();
  const CommandRun s = run("stereo --left-info " + yaml + " -o " + stereo_yaml + " --left" + left + " --right" + right);
  EXPECT_EQ(s.code, 0) << s.out;
  EXPECT_NE(s.out.find("Overall"), std::string::npos) << s.out;
  for (const auto& f : {yaml, png, stereo_yaml, test::temp_path("stereo_left.yaml").string(),
                        test::temp_path("stereo_right.yaml").string()})
    std::filesystem::remove(f);

  GPIPM_REQUIRE_DATA(test::eye_in_hand_dir());
  const auto he = test::temp_path("handeye.yaml").string();
  const CommandRun h = run("handeye --visp " + test::eye_in_hand_dir().string() + " -o " + he);
  EXPECT_EQ(h.code, 0) << h.out;
  EXPECT_NE(h.out.find("ceres"), std::string::npos) << h.out;
  const CommandRun e = run("evaluate --visp " + test::eye_in_hand_dir().string() + " --result " + he);
  EXPECT_EQ(e.code, 0) << e.out;
  EXPECT_NE(e.out.find("Overall"), std::string::npos) << e.out;
  std::filesystem::remove(he);
}

TEST(Cli, TinyImageNamesTheFileNotAnOpenCvAssertion) {
  const auto path = test::temp_path("one_pixel.png").string();
  cv::imwrite(path, cv::Mat(1, 1, CV_8U, cv::Scalar(0)));
  const CommandRun r = run("intrinsic " + path, true);
  std::filesystem::remove(path);
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find(path), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("Assertion failed"), std::string::npos) << r.out;
}

TEST(Cli, HandeyeRejectsInvertedPosesAndReportsItsChoice) {
  GPIPM_REQUIRE_DATA(test::eye_in_hand_dir());
  const HandEyeDataset visp = read_visp_dataset(test::eye_in_hand_dir().string());
  const auto dir = test::temp_path("cli_inverted");
  const auto inverted = test::write_yaml_dataset(visp, dir, {true, ""});
  const auto out = (dir / "handeye.yaml").string();
  const CommandRun bad = run("handeye --dataset " + inverted.string() + " -o " + out, true);
  EXPECT_EQ(bad.code, 1) << bad.out;
  EXPECT_NE(bad.out.find(inverted.string()), std::string::npos) << bad.out;
  EXPECT_NE(bad.out.find("inverted"), std::string::npos) << bad.out;
  EXPECT_FALSE(std::filesystem::exists(out)) << "no result is written from inverted poses";
  // As given, the same recording calibrates; the output says which estimate was kept and gives the spread's RMS.
  const auto good = test::write_yaml_dataset(visp, dir);
  const CommandRun ok = run("handeye --dataset " + good.string() + " -o " + out, true);
  EXPECT_EQ(ok.code, 0) << ok.out;
  EXPECT_NE(ok.out.find("chosen: "), std::string::npos) << ok.out;
  EXPECT_NE(ok.out.find("spread over the views: RMS"), std::string::npos) << ok.out;
  EXPECT_TRUE(std::filesystem::exists(out));
  std::filesystem::remove_all(dir);
}
