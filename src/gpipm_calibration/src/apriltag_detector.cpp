#include "gpipm_calibration/apriltag_detector.hpp"

#include <opencv2/imgproc.hpp>

#include "gpipm_calibration/calibration_error.hpp"

#ifdef GPIPM_CALIBRATION_HAVE_APRILTAG
#include <apriltag/apriltag.h>
#include <apriltag/tag16h5.h>
#include <apriltag/tag25h9.h>
#include <apriltag/tag36h11.h>
#include <apriltag/tagStandard41h12.h>
#endif

#include <memory>

namespace gpipm::calibration {

bool apriltag_available() {
#ifdef GPIPM_CALIBRATION_HAVE_APRILTAG
  return true;
#else
  return false;
#endif
}

#ifdef GPIPM_CALIBRATION_HAVE_APRILTAG
namespace {

struct Family {
  apriltag_family_t* family;
  void (*destroy)(apriltag_family_t*);
};

Family make_family(const std::string& name) {
  if (name == "tag36h11") return {tag36h11_create(), tag36h11_destroy};
  if (name == "tag25h9") return {tag25h9_create(), tag25h9_destroy};
  if (name == "tag16h5") return {tag16h5_create(), tag16h5_destroy};
  if (name == "tagStandard41h12") return {tagStandard41h12_create(), tagStandard41h12_destroy};
  throw CalibrationError("unknown AprilTag family '" + name + "' (tag36h11, tag25h9, tag16h5, tagStandard41h12)");
}

}  // namespace

std::optional<std::vector<cv::Point2f>> detect_apriltag(const cv::Mat& image, const AprilTagTarget& tag) {
  if (image.empty()) throw CalibrationError("detect_apriltag: empty image");
  cv::Mat grey;
  if (image.channels() == 1)
    grey = image.clone();
  else
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  const Family family = make_family(tag.family);
  std::unique_ptr<apriltag_detector_t, void (*)(apriltag_detector_t*)> detector(apriltag_detector_create(),
                                                                                 apriltag_detector_destroy);
  apriltag_detector_add_family(detector.get(), family.family);
  detector->quad_decimate = 1.0;  // full resolution: the corners feed a calibration
  detector->refine_edges = 1;
  image_u8_t frame{grey.cols, grey.rows, static_cast<int32_t>(grey.step), grey.data};
  zarray_t* detections = apriltag_detector_detect(detector.get(), &frame);
  std::optional<std::vector<cv::Point2f>> corners;
  for (int i = 0; i < zarray_size(detections) && !corners; ++i) {
    apriltag_detection_t* d = nullptr;
    zarray_get(detections, i, &d);
    if (tag.id >= 0 && d->id != tag.id) continue;
    std::vector<cv::Point2f> p;
    for (int k = 0; k < 4; ++k) p.emplace_back(static_cast<float>(d->p[k][0]), static_cast<float>(d->p[k][1]));
    corners = p;
  }
  apriltag_detections_destroy(detections);
  detector.reset();  // the detector refers to the family's tables until it is gone
  family.destroy(family.family);
  return corners;
}
#else
std::optional<std::vector<cv::Point2f>> detect_apriltag(const cv::Mat&, const AprilTagTarget&) {
  throw CalibrationError("AprilTag target: this build has no libapriltag");
}
#endif

}  // namespace gpipm::calibration
