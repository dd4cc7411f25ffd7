// The one PNG writer: what it writes reads back the same (grey, BGR, BGRA, 16-bit grey), and a file it cannot
// write is a PngWriteError naming the file, with no file left behind.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <unistd.h>

#include <filesystem>
#include <string>

#include "gpipm_viz/png_file.hpp"

namespace fs = std::filesystem;
using gpipm::viz::PngWriteError;
using gpipm::viz::write_png;

namespace {

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("test_png_file_" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
  std::string file(const std::string& name) const { return (path / name).string(); }
};

cv::Mat pattern(int type) {
  cv::Mat m(7, 5, type);
  cv::randu(m, cv::Scalar::all(0), cv::Scalar::all(CV_MAT_DEPTH(type) == CV_16U ? 65535 : 255));
  return m;
}

// The PngWriteError of writing `image` to `path`, which must be thrown.
PngWriteError failure_of(const cv::Mat& image, const std::string& path) {
  try {
    write_png(image, path);
  } catch (const PngWriteError& e) {
    return e;
  }
  ADD_FAILURE() << "no PngWriteError for " << path;
  return PngWriteError(path, "");
}

}  // namespace

TEST(PngFile, ReadsBackTheSamePixels) {
  TempDir dir;
  for (const int type : {CV_8UC1, CV_8UC3, CV_8UC4, CV_16UC1}) {
    const cv::Mat image = pattern(type);
    const std::string path = dir.file("image_" + std::to_string(type) + ".png");
    write_png(image, path);
    const cv::Mat back = cv::imread(path, cv::IMREAD_UNCHANGED);
    ASSERT_EQ(back.type(), image.type()) << path;
    EXPECT_EQ(cv::norm(back, image, cv::NORM_INF), 0.0) << path;
  }
}

TEST(PngFile, AMissingFolderIsAnErrorNamingTheFile) {
  TempDir dir;
  const std::string path = dir.file("missing/picture.png");
  const PngWriteError e = failure_of(pattern(CV_8UC3), path);
  EXPECT_EQ(e.path(), path);
  EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  EXPECT_FALSE(fs::exists(path));
}

TEST(PngFile, AFolderInTheWayOrAnEmptyImageIsAnErrorNamingTheFile) {
  TempDir dir;
  fs::create_directories(dir.file("folder.png"));
  EXPECT_NE(std::string(failure_of(pattern(CV_8UC1), dir.file("folder.png")).what()).find("folder.png"),
            std::string::npos);
  const std::string empty = dir.file("empty.png");
  EXPECT_NE(std::string(failure_of(cv::Mat(), empty).what()).find(empty), std::string::npos);
  EXPECT_FALSE(fs::exists(empty));
}
