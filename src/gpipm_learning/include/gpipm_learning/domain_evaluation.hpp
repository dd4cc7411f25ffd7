#pragma once

// Accuracy per domain (issue 25): how well a classifier trained on one domain (the simulator's views), on the
// target domain itself (real views, grouped folds) or on both does on the target domain.

#include "gpipm_learning/classification_metrics.hpp"
#include "gpipm_learning/classifier.hpp"
#include "gpipm_learning/cross_validation.hpp"
#include "gpipm_learning/dataset.hpp"

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace gpipm::learning {

// A labelled data set and the name of its domain ("sim", "real", ...).
struct Domain {
  std::string name;
  Dataset data;
};

// Wilson score interval of a proportion `successes` of `trials` at 95 %; {0, 1} for no trials.
struct ProportionInterval {
  double low = 0.0, high = 1.0;
};
ProportionInterval wilson_interval(std::size_t successes, std::size_t trials);

// One way of training, always tested on the target domain.
struct DomainSetting {
  std::string name;                       // "sim->real", "real->real", "mixed->real"
  std::string training;                   // what it was trained on, e.g. "sim (732)" or "sim + real folds"
  std::string plan;                       // how the target was split; "all of real" without folds
  ClassificationMetrics metrics;          // on the target, over the union of classes
  ProportionInterval accuracy_interval;   // 95 %
  std::vector<std::string> notes;         // e.g. a class the training part never had
};

struct DomainEvaluation {
  std::string classifier;
  std::string target;
  std::vector<std::string> class_names;  // union over domains: first domain's order, then new ones
  std::vector<DomainSetting> settings;
};

// Called after every fit, for progress on long runs: the setting, the fold (0-based) and the fold count.
using DomainProgress = std::function<void(const std::string& setting, std::size_t fold, std::size_t folds,
                                          double fit_seconds)>;

// Gives every domain the union of classes (labels renumbered by name). Throws DataError naming both files when
// their feature counts or names differ, a domain is empty or two domains share a name.
std::vector<Domain> align_domains(std::vector<Domain> domains);

// For the domain named `target` (plan: folds over its rows that never split a group), the settings
//   <other>->target  for each other domain: trained on all of it, tested on all of the target;
//   target->target   trained on the target's other folds, tested on each fold;
//   mixed->target    (with at least one other domain) trained on every other domain plus the target's other folds.
// A class missing from a training part gets probability 0 and a note; a training part with one class predicts
// it with probability 1. Throws DataError when `target` names no domain or the plan does not fit the target.
DomainEvaluation evaluate_domains(Classifier& classifier, const std::vector<Domain>& aligned, const std::string& target,
                                  const FoldPlan& target_plan, const DomainProgress& progress = {});

// A summary table (setting, training, test examples, accuracy with its interval, recall of each class the target
// has), then for each setting its notes and format_metrics.
std::string format_domain_evaluation(const DomainEvaluation& evaluation);

}  // namespace gpipm::learning
