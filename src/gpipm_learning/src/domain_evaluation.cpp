#include "gpipm_learning/domain_evaluation.hpp"

#include "gpipm_learning/errors.hpp"
#include "gpipm_learning/stratified_folds.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

namespace gpipm::learning {

namespace {

std::string where(const Dataset& d) { return d.source.empty() ? std::string("data set") : d.source; }

// The rows of `b` after those of `a` (both with the same classes and features).
Dataset concatenate(const Dataset& a, const Dataset& b) {
  Dataset out = a;
  out.features.conservativeResize(a.features.rows() + b.features.rows(), a.features.cols());
  out.features.bottomRows(b.features.rows()) = b.features;
  out.labels.insert(out.labels.end(), b.labels.begin(), b.labels.end());
  if (!a.groups.empty() && !b.groups.empty()) out.groups.insert(out.groups.end(), b.groups.begin(), b.groups.end());
  else out.groups.clear();
  out.source = a.source + " + " + b.source;
  return out;
}

// One fit and prediction over the union of classes: the classifier sees only the classes the training part
// has (it needs an example of each), absent classes get probability 0 and are added to `missing`.
Eigen::MatrixXd fit_predict(Classifier& classifier, const Dataset& train, const Eigen::MatrixXd& test,
                            std::map<std::string, int>& missing) {
  const std::vector<std::size_t> counts = train.class_counts();
  std::vector<int> compact(counts.size(), -1);
  Dataset present = train;
  present.class_names.clear();
  for (std::size_t c = 0; c < counts.size(); ++c) {
    if (counts[c] == 0) {
      ++missing[train.class_names[c]];
      continue;
    }
    compact[c] = static_cast<int>(present.class_names.size());
    present.class_names.push_back(train.class_names[c]);
  }
  for (int& label : present.labels) label = compact[static_cast<std::size_t>(label)];
  Eigen::MatrixXd p = Eigen::MatrixXd::Zero(test.rows(), train.num_classes());
  if (present.num_classes() == 1) {  // nothing to tell apart: the only class, for sure
    for (std::size_t c = 0; c < compact.size(); ++c)
      if (compact[c] == 0) p.col(static_cast<Eigen::Index>(c)).setOnes();
    return p;
  }
  classifier.fit(present);
  const Eigen::MatrixXd q = classifier.predict_proba(test);
  for (std::size_t c = 0; c < compact.size(); ++c)
    if (compact[c] >= 0) p.col(static_cast<Eigen::Index>(c)) = q.col(compact[c]);
  return p;
}

void check_plan(const FoldPlan& plan, const Dataset& target) {
  std::vector<int> times(target.size(), 0);
  for (const auto& rows : plan.test_rows)
    for (std::size_t r : rows)
      if (r < times.size()) ++times[r];
  bool once = plan.examples == target.size();
  for (int t : times) once = once && t == 1;
  if (!once) throw DataError(where(target) + ": the fold plan (" + plan.description + ") does not hold out every row once");
}

DomainSetting finish(std::string name, std::string training, std::string plan, const Eigen::MatrixXd& p,
                     const Dataset& target, const std::map<std::string, int>& missing, std::size_t fits) {
  DomainSetting s{std::move(name), std::move(training), std::move(plan), {}, {}, {}};
  s.metrics = evaluate_probabilities(p, target.labels, target.class_names);
  const std::size_t correct = static_cast<std::size_t>(s.metrics.confusion.trace());
  s.accuracy_interval = wilson_interval(correct, s.metrics.examples);
  const std::vector<std::size_t> in_target = target.class_counts();
  for (std::size_t c = 0; c < target.class_names.size(); ++c) {
    const auto m = missing.find(target.class_names[c]);
    if (in_target[c] == 0 || m == missing.end()) continue;
    s.notes.push_back("class '" + target.class_names[c] + "' (" + std::to_string(in_target[c]) +
                      " test examples) had no training example" +
                      (fits > 1 ? " in " + std::to_string(m->second) + " of " + std::to_string(fits) + " fits" : "") +
                      ": it cannot be predicted there");
  }
  return s;
}

}  // namespace

ProportionInterval wilson_interval(std::size_t successes, std::size_t trials) {
  if (trials == 0) return {};
  const double z = 1.959963984540054, n = static_cast<double>(trials), p = static_cast<double>(successes) / n;
  const double centre = (p + z * z / (2 * n)) / (1 + z * z / n);
  const double half = z * std::sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

std::vector<Domain> align_domains(std::vector<Domain> domains) {
  std::vector<std::string> classes;
  for (std::size_t i = 0; i < domains.size(); ++i) {
    const Dataset& d = domains[i].data;
    d.validate();
    for (std::size_t j = 0; j < i; ++j)
      if (domains[j].name == domains[i].name)
        throw DataError("two domains are named '" + domains[i].name + "' (" + where(domains[j].data) + " and " +
                        where(d) + ")");
    const Dataset& first = domains.front().data;
    if (d.dimension() != first.dimension())
      throw DataError(where(d) + " has " + std::to_string(d.dimension()) + " features, " + where(first) + " has " +
                      std::to_string(first.dimension()) + ": the domains must be described alike (the same codebook)");
    if (!d.feature_names.empty() && !first.feature_names.empty())
      for (std::size_t f = 0; f < d.feature_names.size(); ++f)
        if (d.feature_names[f] != first.feature_names[f])
          throw DataError("feature " + std::to_string(f) + " is '" + d.feature_names[f] + "' in " + where(d) +
                          " but '" + first.feature_names[f] + "' in " + where(first));
    for (const auto& c : d.class_names)
      if (std::find(classes.begin(), classes.end(), c) == classes.end()) classes.push_back(c);
  }
  for (Domain& domain : domains) {
    domain.data.labels = labels_in_model_order(domain.data, classes);
    domain.data.class_names = classes;
  }
  return domains;
}

DomainEvaluation evaluate_domains(Classifier& classifier, const std::vector<Domain>& aligned, const std::string& target,
                                  const FoldPlan& target_plan, const DomainProgress& progress) {
  const Domain* goal = nullptr;
  std::vector<const Domain*> others;
  for (const Domain& d : aligned) {
    if (d.name == target) goal = &d;
    else others.push_back(&d);
  }
  if (goal == nullptr) throw DataError("no domain is named '" + target + "' (the target)");
  const Dataset& t = goal->data;
  check_plan(target_plan, t);
  DomainEvaluation out{classifier.name(), target, t.class_names, {}};
  const auto timed_fit = [&](const std::string& setting, std::size_t fold, std::size_t folds, const Dataset& train,
                             const Eigen::MatrixXd& test, std::map<std::string, int>& missing) {
    const auto start = std::chrono::steady_clock::now();
    Eigen::MatrixXd p = fit_predict(classifier, train, test, missing);
    if (progress) progress(setting, fold, folds, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    return p;
  };
  for (const Domain* d : others) {
    const std::string name = d->name + "->" + target;
    std::map<std::string, int> missing;
    const Eigen::MatrixXd p = timed_fit(name, 0, 1, d->data, t.features, missing);
    out.settings.push_back(finish(name, d->name + " (" + std::to_string(d->data.size()) + ")", "all of " + target, p,
                                  t, missing, 1));
  }
  Dataset rest;  // every other domain, for the mixed setting
  for (const Domain* d : others) rest = rest.labels.empty() ? d->data : concatenate(rest, d->data);
  for (const bool mixed : {false, true}) {
    if (mixed && others.empty()) break;
    const std::string name = (mixed ? "mixed" : target) + "->" + target;
    Eigen::MatrixXd p = Eigen::MatrixXd::Zero(t.features.rows(), t.num_classes());
    std::map<std::string, int> missing;
    for (std::size_t f = 0; f < target_plan.size(); ++f) {
      const std::vector<std::size_t>& rows = target_plan.test_rows[f];
      const Dataset own = t.subset(complement_indices(t.size(), rows));
      const Dataset train = mixed ? concatenate(rest, own) : own;
      const Eigen::MatrixXd q = timed_fit(name, f, target_plan.size(), train, t.subset(rows).features, missing);
      for (std::size_t r = 0; r < rows.size(); ++r) p.row(static_cast<Eigen::Index>(rows[r])) = q.row(static_cast<Eigen::Index>(r));
    }
    std::string training;
    for (const Domain* d : others) training += d->name + " + ";
    out.settings.push_back(finish(name, (mixed ? training : std::string()) + target + " folds", target_plan.description,
                                  p, t, missing, target_plan.size()));
  }
  return out;
}

}  // namespace gpipm::learning
