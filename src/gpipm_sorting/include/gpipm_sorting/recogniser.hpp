#pragma once
// The perception half of a cycle without DDS: segment the cloud, describe every object (FPFH bag of words) and
// classify it with calibrated probabilities. What the TableSegmenter, ObjectDescriber and ObjectClassifier
// components do over DDS, in one call, for evaluations that run hundreds of sessions.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "gpipm_learning/classifier.hpp"
#include "gpipm_perception/codebook.hpp"
#include "gpipm_perception/fpfh_features.hpp"
#include "gpipm_perception/perception_parameters.hpp"
#include "gpipm_perception/table_segmenter.hpp"

namespace gpipm::sorting {

struct RecognisedObject {
  pcl::Indices indices;            // into the input cloud
  Eigen::Vector3f centroid;        // input cloud frame
  Eigen::VectorXd probabilities;   // parallel to the classifier's classes
  Eigen::VectorXd code;            // the descriptor it was classified from (what a correction teaches)
  Eigen::Vector3f extents = Eigen::Vector3f::Zero();  // its box on the table: footprint x >= y, height z (metres)
  double novelty = 0;              // how unlike the training views (Classifier::predict_with_novelty); 0 if unknown
};

struct StageTime {
  std::string stage;
  double milliseconds = 0;
};

struct Recognition {
  std::vector<RecognisedObject> objects;
  std::vector<StageTime> stages;  // segment, describe, classify
};

class Recogniser {
 public:
  // `classifier` must be fitted on codes of `codebook`'s length; it is shared, not copied.
  Recogniser(gpipm::perception::SegmentationParameters segmentation, gpipm::perception::DescriptionParameters description,
             gpipm::perception::Codebook codebook, std::shared_ptr<const gpipm::learning::Classifier> classifier);
  Recognition recognise(const pcl::PointCloud<pcl::PointXYZRGBA>& cloud) const;
  const std::shared_ptr<const gpipm::learning::Classifier>& classifier() const { return classifier_; }
  // The same segmentation and description with another classifier (e.g. one updated by the operator).
  Recogniser with_classifier(std::shared_ptr<const gpipm::learning::Classifier> classifier) const;

 private:
  gpipm::perception::TableSegmenter segmenter_;
  gpipm::perception::DescriptionParameters description_;
  gpipm::perception::FpfhFeatures features_;
  gpipm::perception::Codebook codebook_;
  std::shared_ptr<const gpipm::learning::Classifier> classifier_;
};

}  // namespace gpipm::sorting
