#include "gpipm_perception/codebook.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

namespace gpipm::perception {

namespace {

constexpr Eigen::Index kBlockRows = 4096;

// Nearest centre of every row and its squared distance, by |x|^2 - 2 x.c + |c|^2 with one product per block.
void assign_blocks(const Eigen::MatrixXf& rows, const Eigen::MatrixXf& centres, Eigen::VectorXi& labels,
                   Eigen::VectorXf* squared_distances) {
  labels.resize(rows.rows());
  if (squared_distances) squared_distances->resize(rows.rows());
  const Eigen::RowVectorXf centre_norms = centres.rowwise().squaredNorm().transpose();
  Eigen::MatrixXf scores;
  for (Eigen::Index start = 0; start < rows.rows(); start += kBlockRows) {
    const Eigen::Index n = std::min(kBlockRows, rows.rows() - start);
    scores.noalias() = rows.middleRows(start, n) * centres.transpose();
    for (Eigen::Index r = 0; r < n; ++r) {
      int best = 0;
      float best_score = std::numeric_limits<float>::infinity();
      for (Eigen::Index c = 0; c < centres.rows(); ++c) {
        const float s = centre_norms[c] - 2 * scores(r, c);
        if (s < best_score) {
          best_score = s;
          best = static_cast<int>(c);
        }
      }
      labels[start + r] = best;
      if (squared_distances)
        (*squared_distances)[start + r] = std::max(0.0f, best_score + rows.row(start + r).squaredNorm());
    }
  }
}

[[noreturn]] void fail(const std::string& path, int line, const std::string& what) {
  throw CodebookError(path + ":" + std::to_string(line) + ": " + what);
}

// "<keyword> <positive integer>" or a CodebookError naming the line.
long parse_header_number(const std::string& path, int line_no, const std::string& line, const std::string& keyword) {
  std::istringstream in(line);
  std::string word, rest;
  long value = 0;
  if (!(in >> word) || word != keyword || !(in >> value) || (in >> rest) || value <= 0)
    fail(path, line_no, "expected '" + keyword + " <positive integer>', found '" + line + "'");
  return value;
}

}  // namespace

Codebook::Codebook(Eigen::MatrixXf centres) : centres_(std::move(centres)) {
  if (centres_.rows() == 0 || centres_.cols() == 0) throw std::invalid_argument("codebook with no words");
  if (!centres_.allFinite()) throw std::invalid_argument("codebook centres are not all finite");
}

Codebook Codebook::learn(const Eigen::MatrixXf& features, int words, uint64_t seed, const KMeansProgress& progress,
                         const KMeansOptions& options) {
  if (words < 1) throw std::invalid_argument("codebook words = " + std::to_string(words) + ": must be >= 1");
  if (features.cols() == 0) throw std::invalid_argument("codebook features have no columns");
  if (features.rows() < words)
    throw std::invalid_argument("codebook of " + std::to_string(words) + " words needs at least as many feature "
                                "rows, got " + std::to_string(features.rows()));
  if (!features.allFinite()) throw std::invalid_argument("codebook features contain non-finite values");
  const Eigen::Index n = features.rows();
  std::mt19937_64 rng(seed);

  // k-means++: each new centre drawn with probability proportional to the squared distance to the nearest one.
  Eigen::MatrixXf centres(words, features.cols());
  centres.row(0) = features.row(std::uniform_int_distribution<Eigen::Index>(0, n - 1)(rng));
  Eigen::VectorXd nearest2 = (features.rowwise() - centres.row(0)).rowwise().squaredNorm().cast<double>();
  for (int k = 1; k < words; ++k) {
    const double total = nearest2.sum();
    if (!(total > 0))
      throw std::invalid_argument("codebook of " + std::to_string(words) + " words: the features have only " +
                                  std::to_string(k) + " distinct rows");
    const double target = std::uniform_real_distribution<double>(0, total)(rng);
    double cumulative = 0;
    Eigen::Index pick = n - 1;
    for (Eigen::Index i = 0; i < n; ++i) {
      cumulative += nearest2[i];
      if (cumulative > target && nearest2[i] > 0) {
        pick = i;
        break;
      }
    }
    while (nearest2[pick] <= 0) --pick;  // rounding at the end of the sum: take the last candidate
    centres.row(k) = features.row(pick);
    nearest2 = nearest2.cwiseMin((features.rowwise() - centres.row(k)).rowwise().squaredNorm().cast<double>());
  }
  if (progress) progress(0, nearest2.sum());

  // Lloyd iterations.
  Eigen::VectorXi labels, previous;
  Eigen::VectorXf distances;
  double last_inertia = std::numeric_limits<double>::infinity();
  for (int iteration = 1; iteration <= options.max_iterations; ++iteration) {
    assign_blocks(features, centres, labels, &distances);
    const double inertia = distances.cast<double>().sum();
    if (progress) progress(iteration, inertia);
    const bool unchanged = previous.size() == labels.size() && previous == labels;
    const bool converged =
        std::isfinite(last_inertia) && last_inertia - inertia <= options.relative_tolerance * last_inertia;
    previous = labels;
    last_inertia = inertia;
    Eigen::MatrixXd sums = Eigen::MatrixXd::Zero(words, features.cols());
    Eigen::VectorXi counts = Eigen::VectorXi::Zero(words);
    for (Eigen::Index i = 0; i < n; ++i) {
      sums.row(labels[i]) += features.row(i).cast<double>();
      ++counts[labels[i]];
    }
    for (int k = 0; k < words; ++k) {
      if (counts[k] > 0) {
        centres.row(k) = (sums.row(k) / counts[k]).cast<float>();
        continue;
      }
      // An empty cluster takes the row worst served by its centre.
      Eigen::Index worst = 0;
      distances.maxCoeff(&worst);
      centres.row(k) = features.row(worst);
      distances[worst] = 0;
    }
    if (unchanged || converged) break;
  }
  return Codebook(std::move(centres));
}

int Codebook::nearest(const Eigen::Ref<const Eigen::RowVectorXf>& row) const {
  if (row.size() != centres_.cols())
    throw std::invalid_argument("codebook of dimension " + std::to_string(centres_.cols()) + " asked for a row of " +
                                std::to_string(row.size()));
  Eigen::Index best = 0;
  (centres_.rowwise() - row).rowwise().squaredNorm().minCoeff(&best);
  return static_cast<int>(best);
}

Eigen::VectorXi Codebook::assign(const Eigen::MatrixXf& rows) const {
  if (rows.rows() > 0 && rows.cols() != centres_.cols())
    throw std::invalid_argument("codebook of dimension " + std::to_string(centres_.cols()) + " asked for rows of " +
                                std::to_string(rows.cols()));
  Eigen::VectorXi labels;
  if (rows.rows() == 0) return labels;
  assign_blocks(rows, centres_, labels, nullptr);
  return labels;
}

void Codebook::save(const std::string& path) const {
  std::ofstream out(path);
  if (!out) throw CodebookError("cannot open codebook file '" + path + "' for writing");
  out << kMagic << "\nversion " << kFormatVersion << "\nwords " << words() << "\ndimension " << dimension() << "\n";
  out.precision(std::numeric_limits<float>::max_digits10);  // exact round trip
  for (Eigen::Index r = 0; r < centres_.rows(); ++r) {
    for (Eigen::Index c = 0; c < centres_.cols(); ++c) out << (c ? " " : "") << centres_(r, c);
    out << "\n";
  }
  out.flush();
  if (!out) throw CodebookError("error writing codebook file '" + path + "'");
}

Codebook Codebook::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw CodebookError("cannot open codebook file '" + path + "'");
  std::string line;
  int line_no = 0;
  const auto next = [&](const std::string& expected) {
    if (!std::getline(in, line)) fail(path, line_no + 1, "file ends where " + expected + " was expected (truncated)");
    ++line_no;
  };
  next("the magic line '" + std::string(kMagic) + "'");
  if (line != kMagic) fail(path, line_no, "not a codebook: expected '" + std::string(kMagic) + "', found '" + line + "'");
  next("'version N'");
  const long version = parse_header_number(path, line_no, line, "version");
  if (version != kFormatVersion)
    fail(path, line_no, "format version " + std::to_string(version) + " is not supported (this build reads " +
                            std::to_string(kFormatVersion) + ")");
  next("'words N'");
  const long words = parse_header_number(path, line_no, line, "words");
  next("'dimension N'");
  const long dimension = parse_header_number(path, line_no, line, "dimension");
  if (words > 1000000 || dimension > 100000)
    fail(path, line_no, "implausible size " + std::to_string(words) + " x " + std::to_string(dimension));

  Eigen::MatrixXf centres(words, dimension);
  for (long r = 0; r < words; ++r) {
    next("row " + std::to_string(r + 1) + " of " + std::to_string(words));
    const char* p = line.c_str();
    long c = 0;
    for (;; ++c) {
      while (*p == ' ' || *p == '\t' || *p == '\r') ++p;
      if (!*p) break;
      char* end = nullptr;
      errno = 0;
      const float value = std::strtof(p, &end);
      if (end == p) fail(path, line_no, "not a number at column " + std::to_string(p - line.c_str() + 1));
      if (!std::isfinite(value) || errno == ERANGE)
        fail(path, line_no, "value " + std::to_string(c + 1) + " is not a finite float: '" +
                                std::string(p, static_cast<const char*>(end)) + "'");
      if (c >= dimension) fail(path, line_no, "more than " + std::to_string(dimension) + " values");
      centres(r, c) = value;
      p = end;
    }
    if (c != dimension)
      fail(path, line_no, "row has " + std::to_string(c) + " values, dimension is " + std::to_string(dimension));
  }
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") != std::string::npos)
      fail(path, line_no, "unexpected content after the " + std::to_string(words) + " rows");
  }
  return Codebook(std::move(centres));
}

}  // namespace gpipm::perception
