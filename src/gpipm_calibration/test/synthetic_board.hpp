#pragma once
// A chessboard image rendered through a known pinhole camera with distortion: each output pixel is undistorted,
// intersected with the board plane and coloured by its square (4x4 supersampling for anti-aliased edges).
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include <cmath>

#include "gpipm_calibration/calibration_target.hpp"

namespace gpipm::calibration::test {

inline cv::Mat render_chessboard(const CalibrationTarget& target, const cv::Matx33d& k, const cv::Mat& d,
                                 const cv::Vec3d& rvec, const cv::Vec3d& tvec, cv::Size size) {
  cv::Matx33d r;
  cv::Rodrigues(rvec, r);
  constexpr int kSub = 4;
  std::vector<cv::Point2f> pixels;
  pixels.reserve(static_cast<size_t>(size.area() * kSub * kSub));
  for (int v = 0; v < size.height; ++v)
    for (int u = 0; u < size.width; ++u)
      for (int sv = 0; sv < kSub; ++sv)
        for (int su = 0; su < kSub; ++su)
          pixels.emplace_back(static_cast<float>(u + (su + 0.5) / kSub - 0.5),
                              static_cast<float>(v + (sv + 0.5) / kSub - 0.5));
  std::vector<cv::Point2f> rays;
  cv::undistortPoints(pixels, rays, k, d);
  // Board plane z = 0 in the board frame: camera ray s * (x, y, 1) = R p + t, p = (X, Y, 0).
  const cv::Vec3d n(r(0, 2), r(1, 2), r(2, 2));  // plane normal in the camera
  const double offset = n.dot(tvec);
  const double s = target.square_size;
  cv::Mat image(size, CV_8U);
  size_t i = 0;
  for (int v = 0; v < size.height; ++v)
    for (int u = 0; u < size.width; ++u) {
      int white = 0;
      for (int j = 0; j < kSub * kSub; ++j, ++i) {
        const cv::Vec3d ray(rays[i].x, rays[i].y, 1.0);
        const double depth = offset / n.dot(ray);
        const cv::Vec3d p = r.t() * (depth * ray - tvec);
        // Squares -1..cols along x and -1..rows along y (a one-square white frame beyond that).
        const int cx = static_cast<int>(std::floor(p[0] / s)), cy = static_cast<int>(std::floor(p[1] / s));
        const bool on_board = cx >= -1 && cx <= target.cols - 1 && cy >= -1 && cy <= target.rows - 1;
        white += (!on_board || ((cx + cy) & 1)) ? 1 : 0;
      }
      image.at<unsigned char>(v, u) = static_cast<unsigned char>(30 + 200 * white / (kSub * kSub));
    }
  return image;
}

}  // namespace gpipm::calibration::test
