#include "gpipm_sorting/recogniser.hpp"

#include <chrono>

#include "gpipm_perception/object_description.hpp"

namespace gpipm::sorting {

namespace gp = gpipm::perception;
using Clock = std::chrono::steady_clock;

namespace {
double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }
}  // namespace

Recogniser::Recogniser(gp::SegmentationParameters segmentation, gp::DescriptionParameters description,
                       gp::Codebook codebook, std::shared_ptr<const gpipm::learning::Classifier> classifier)
    : segmenter_(std::move(segmentation)),
      description_(std::move(description)),
      features_(description_.fpfh),
      codebook_(std::move(codebook)),
      classifier_(std::move(classifier)) {
  if (!classifier_ || !classifier_->fitted()) throw std::invalid_argument("Recogniser: the classifier is not fitted");
}

Recogniser Recogniser::with_classifier(std::shared_ptr<const gpipm::learning::Classifier> classifier) const {
  Recogniser copy = *this;
  if (!classifier || !classifier->fitted()) throw std::invalid_argument("Recogniser: the classifier is not fitted");
  copy.classifier_ = std::move(classifier);
  return copy;
}

Recognition Recogniser::recognise(const pcl::PointCloud<pcl::PointXYZRGBA>& cloud) const {
  Recognition r;
  auto t = Clock::now();
  const gp::TableSegmentation s = segmenter_.segment(cloud);
  r.stages.push_back({"segment", ms_since(t)});
  t = Clock::now();
  Eigen::MatrixXd codes(static_cast<Eigen::Index>(s.objects.size()), codebook_.words());
  for (std::size_t k = 0; k < s.objects.size(); ++k) {
    const gp::ObjectCode c = gp::describe_object(pcl::PointCloud<pcl::PointXYZRGBA>(cloud, s.objects[k].indices),
                                                 description_.voxel_size, features_, codebook_, description_.pooling);
    codes.row(static_cast<Eigen::Index>(k)) = c.code.cast<double>().transpose();
  }
  r.stages.push_back({"describe", ms_since(t)});
  t = Clock::now();
  Eigen::VectorXd novelty;
  const Eigen::MatrixXd p = s.objects.empty() ? Eigen::MatrixXd() : classifier_->predict_with_novelty(codes, novelty);
  r.stages.push_back({"classify", ms_since(t)});
  for (std::size_t k = 0; k < s.objects.size(); ++k) {
    const auto row = static_cast<Eigen::Index>(k);
    r.objects.push_back({s.objects[k].indices, s.objects[k].centroid, p.row(row).transpose(),
                         codes.row(row).transpose(), s.objects[k].box.extents,
                         row < novelty.size() ? novelty(row) : 0.0});
  }
  return r;
}

}  // namespace gpipm::sorting
