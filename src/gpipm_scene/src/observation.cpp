#include "gpipm_scene/observation.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace gpipm::scene {

namespace {

std::string where(std::size_t object) {
  return "Observation.objects[" + std::to_string(object) + "]";
}

}  // namespace

SegmentedObject describe_segment(const std::vector<Eigen::Vector3f>& cloud, std::vector<std::size_t> indices,
                                 std::vector<double> class_probabilities, double confidence) {
  if (indices.empty()) throw std::invalid_argument("describe_segment: no point indices");
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::AlignedBox3d box;
  for (std::size_t i : indices) {
    if (i >= cloud.size()) {
      throw std::invalid_argument("describe_segment: point index " + std::to_string(i) + " outside the cloud of " +
                                  std::to_string(cloud.size()) + " points");
    }
    const Eigen::Vector3d p = cloud[i].cast<double>();
    sum += p;
    box.extend(p);
  }
  SegmentedObject object;
  object.centroid = sum / static_cast<double>(indices.size());
  object.box.centre = box.center();
  object.box.size = box.sizes();
  object.point_indices = std::move(indices);
  object.class_probabilities = std::move(class_probabilities);
  object.confidence = confidence;
  return object;
}

void validate_observation(const Observation& observation, int class_count, double probability_sum_tolerance) {
  const auto finite_point = [](const Eigen::Vector3f& p) { return p.allFinite(); };
  for (std::size_t i = 0; i < observation.points.size(); ++i) {
    if (!finite_point(observation.points[i])) {
      std::ostringstream message;
      message << "Observation.points[" << i << "] is not finite (" << observation.points[i].x() << ", "
              << observation.points[i].y() << ", " << observation.points[i].z()
              << "): drop NaN pixels of an organized cloud before integrating";
      throw std::invalid_argument(message.str());
    }
  }
  if (!observation.sensor_origin.allFinite()) {
    std::ostringstream message;
    message << "Observation.sensor_origin is not finite (" << observation.sensor_origin.transpose() << ")";
    throw std::invalid_argument(message.str());
  }
  int expected = class_count;
  for (std::size_t o = 0; o < observation.objects.size(); ++o) {
    const SegmentedObject& object = observation.objects[o];
    const bool has_indices = !object.point_indices.empty(), has_points = !object.points.empty();
    if (has_indices == has_points) {
      throw std::invalid_argument(where(o) + ": give either point_indices or points (" +
                                  (has_indices ? "both are set" : "both are empty") + ")");
    }
    for (std::size_t k = 0; k < object.point_indices.size(); ++k) {
      if (object.point_indices[k] >= observation.points.size()) {
        throw std::invalid_argument(where(o) + ".point_indices[" + std::to_string(k) + "] = " +
                                    std::to_string(object.point_indices[k]) + " is outside the cloud of " +
                                    std::to_string(observation.points.size()) + " points");
      }
    }
    for (std::size_t k = 0; k < object.points.size(); ++k) {
      if (!finite_point(object.points[k])) {
        throw std::invalid_argument(where(o) + ".points[" + std::to_string(k) + "] is not finite");
      }
    }
    if (!object.centroid.allFinite() || !object.box.centre.allFinite() || !object.box.size.allFinite() ||
        !object.box.orientation.coeffs().allFinite() || (object.box.size.array() < 0).any()) {
      throw std::invalid_argument(where(o) + ": centroid or box is not finite (or has a negative size)");
    }
    const std::vector<double>& p = object.class_probabilities;
    if (p.empty()) throw std::invalid_argument(where(o) + ".class_probabilities is empty");
    if (expected == 0) expected = static_cast<int>(p.size());
    if (static_cast<int>(p.size()) != expected) {
      throw std::invalid_argument(where(o) + ".class_probabilities has " + std::to_string(p.size()) +
                                  " values, the scene model expects " + std::to_string(expected) +
                                  (class_count == 0 ? " (the size of the first object's)" : " classes"));
    }
    double sum = 0;
    for (std::size_t k = 0; k < p.size(); ++k) {
      if (!std::isfinite(p[k]) || p[k] < 0 || p[k] > 1) {
        std::ostringstream message;
        message << where(o) << ".class_probabilities[" << k << "] = " << p[k] << " is not a probability";
        throw std::invalid_argument(message.str());
      }
      sum += p[k];
    }
    if (std::abs(sum - 1) > probability_sum_tolerance) {
      std::ostringstream message;
      message << where(o) << ".class_probabilities sum to " << sum << ", not 1 (tolerance "
              << probability_sum_tolerance << ")";
      throw std::invalid_argument(message.str());
    }
    if (!std::isfinite(object.confidence) || object.confidence < 0 || object.confidence > 1) {
      std::ostringstream message;
      message << where(o) << ".confidence = " << object.confidence << " is not in [0, 1]";
      throw std::invalid_argument(message.str());
    }
  }
}

}  // namespace gpipm::scene
