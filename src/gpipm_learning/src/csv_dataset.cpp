#include "gpipm_learning/csv_dataset.hpp"

#include "gpipm_learning/errors.hpp"

#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

namespace gpipm::learning {

namespace {

std::string read_whole_file(const std::string& path) {
  // gzread passes uncompressed files through unchanged, so one reader serves both cases.
  gzFile file = gzopen(path.c_str(), "rb");
  if (file == nullptr) throw FileFormatError(path + ": cannot open file for reading");
  std::string content;
  char buffer[1 << 16];
  for (;;) {
    const int got = gzread(file, buffer, sizeof(buffer));
    if (got < 0) {
      int code = 0;
      const std::string message = gzerror(file, &code);
      gzclose(file);
      throw FileFormatError(path + ": read error (" + message + ")");
    }
    if (got == 0) break;
    content.append(buffer, static_cast<std::size_t>(got));
  }
  gzclose(file);
  return content;
}

std::string trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  std::string t = s.substr(b, e - b);
  if (t.size() >= 2 && t.front() == '"' && t.back() == '"') t = t.substr(1, t.size() - 2);
  return t;
}

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(trim(field));
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

bool parse_number(const std::string& s, double& value) {
  if (s.empty()) return false;
  errno = 0;
  char* end = nullptr;
  value = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && errno == 0;
}

bool parse_integer(const std::string& s, long& value) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  value = std::strtol(s.c_str(), &end, 10);
  return end == s.c_str() + s.size() && errno == 0;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

struct Line {
  std::size_t number;  // 1-based line number in the file
  std::vector<std::string> fields;
};

std::vector<Line> split_lines(const std::string& content) {
  std::vector<Line> lines;
  std::size_t start = 0, number = 0;
  while (start <= content.size()) {
    std::size_t end = content.find('\n', start);
    if (end == std::string::npos) end = content.size();
    ++number;
    std::string text = content.substr(start, end - start);
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (!trim(text).empty()) lines.push_back({number, split_fields(text)});
    start = end + 1;
  }
  return lines;
}

std::string at(const std::string& path, const Line& line, std::size_t column) {
  return path + ":" + std::to_string(line.number) + ": column " + std::to_string(column + 1);
}

double feature_value(const std::string& path, const Line& line, std::size_t column) {
  double v = 0.0;
  if (!parse_number(line.fields[column], v)) {
    throw FileFormatError(at(path, line, column) + ": '" + line.fields[column] + "' is not a number");
  }
  if (!std::isfinite(v)) {
    throw FileFormatError(at(path, line, column) + ": value '" + line.fields[column] + "' is not finite");
  }
  return v;
}

void check_width(const std::string& path, const Line& line, std::size_t expected) {
  if (line.fields.size() != expected) {
    throw FileFormatError(path + ":" + std::to_string(line.number) + ": expected " + std::to_string(expected) +
                          " fields, found " + std::to_string(line.fields.size()));
  }
}

// scikit-learn layout: "n,d,names..." then rows of d features and a label index.
Dataset read_counted_layout(const std::string& path, const std::vector<Line>& lines, long n, long d) {
  const Line& head = lines.front();
  if (n < 0 || d <= 0) throw FileFormatError(path + ":1: invalid sizes n=" + std::to_string(n) + ", d=" + std::to_string(d));
  Dataset data;
  data.source = path;
  data.class_names.assign(head.fields.begin() + 2, head.fields.end());
  if (data.class_names.empty()) throw FileFormatError(path + ":1: the header declares no class names");
  if (static_cast<long>(lines.size()) - 1 != n) {
    throw FileFormatError(path + ": the header announces " + std::to_string(n) + " examples but " +
                          std::to_string(lines.size() - 1) + " data lines follow (truncated or corrupt file?)");
  }
  // Every row's width before the matrix is sized: the header's d is only a claim (a corrupt one asked for 10^17).
  for (std::size_t i = 1; i < lines.size(); ++i) check_width(path, lines[i], static_cast<std::size_t>(d) + 1);
  data.features.resize(n, d);
  data.labels.resize(static_cast<std::size_t>(n));
  const long num_classes = static_cast<long>(data.class_names.size());
  for (long i = 0; i < n; ++i) {
    const Line& line = lines[static_cast<std::size_t>(i) + 1];
    check_width(path, line, static_cast<std::size_t>(d) + 1);
    for (long j = 0; j < d; ++j) data.features(i, j) = feature_value(path, line, static_cast<std::size_t>(j));
    long label = 0;
    if (!parse_integer(line.fields[static_cast<std::size_t>(d)], label) || label < 0 || label >= num_classes) {
      throw FileFormatError(at(path, line, static_cast<std::size_t>(d)) + ": label '" +
                            line.fields[static_cast<std::size_t>(d)] + "' is not a class index in [0, " +
                            std::to_string(num_classes) + ")");
    }
    data.labels[static_cast<std::size_t>(i)] = static_cast<int>(label);
  }
  return data;
}

// Which column held the labels, in words, for messages ("the last column ('w255')").
std::string describe_label_column(const std::vector<std::string>& names, std::size_t column, std::size_t width) {
  const std::string which = column + 1 == width ? "the last column" : "column " + std::to_string(column + 1);
  return names.empty() ? which : which + " ('" + names[column] + "')";
}

// Where the labels and the groups are (width: none) and the header's names (empty without a header).
struct ColumnLayout {
  std::size_t label_col, group_col;
  std::vector<std::string> names;
};

std::size_t column_named(const std::vector<std::string>& names, const std::string& wanted) {
  for (std::size_t c = 0; c < names.size(); ++c)
    if (lower(names[c]) == lower(wanted)) return c;
  return names.size();
}

// The label column: the one named by --label-column, else the first named type, label, class or target, else the
// last; the group column: the one named, else the first named group or instance that is not the labels.
ColumnLayout find_columns(const std::string& path, const Line& head, bool has_header, bool no_labels,
                          const CsvDatasetOptions& options) {
  const std::size_t width = head.fields.size();
  ColumnLayout layout{no_labels ? width : width - 1, width, {}};
  if (!has_header) return layout;
  layout.names = head.fields;
  const auto find = [&](const std::string& wanted) { return column_named(layout.names, wanted); };
  if (no_labels) {
  } else if (!options.label_column.empty()) {
    layout.label_col = find(options.label_column);
    if (layout.label_col == width)
      throw FileFormatError(path + ":1: no label column named '" + options.label_column + "'");
  } else {
    for (const char* candidate : {"type", "label", "class", "target"}) {
      const std::size_t c = find(candidate);
      if (c != width) { layout.label_col = c; break; }
    }
  }
  if (!options.group_column.empty()) {
    layout.group_col = find(options.group_column);
    if (layout.group_col == width)
      throw FileFormatError(path + ":1: no group column named '" + options.group_column + "'");
  } else {
    for (const char* candidate : {"group", "instance"}) {
      const std::size_t c = find(candidate);
      if (c != width && c != layout.label_col) { layout.group_col = c; break; }
    }
  }
  return layout;
}

// Features and groups of every data line into `data`, the labels as written into raw_labels; returns whether
// every label is a finite number.
bool read_rows(const std::string& path, const std::vector<Line>& lines, std::size_t first, const ColumnLayout& layout,
               const std::vector<std::size_t>& feature_cols, bool no_labels, Dataset& data,
               std::vector<std::string>& raw_labels) {
  const std::size_t width = lines.front().fields.size(), n = lines.size() - first;
  data.features.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(feature_cols.size()));
  raw_labels.assign(n, std::string());
  bool numeric_labels = true;
  for (std::size_t i = 0; i < n; ++i) {
    const Line& line = lines[first + i];
    check_width(path, line, width);
    for (std::size_t k = 0; k < feature_cols.size(); ++k)
      data.features(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = feature_value(path, line, feature_cols[k]);
    if (layout.group_col < width) data.groups.push_back(line.fields[layout.group_col]);
    if (no_labels) continue;
    raw_labels[i] = line.fields[layout.label_col];
    if (raw_labels[i].empty()) throw FileFormatError(at(path, line, layout.label_col) + ": empty label");
    double v = 0.0;
    if (!parse_number(raw_labels[i], v) || !std::isfinite(v)) numeric_labels = false;
  }
  return numeric_labels;
}

// Class names: the distinct labels, in numeric order when all are numbers, else in order of appearance.
void number_classes(const std::vector<std::string>& raw_labels, bool numeric_labels, Dataset& data) {
  std::map<std::string, int> index_of;
  if (numeric_labels) {
    std::vector<std::pair<double, std::string>> distinct;
    for (const std::string& s : raw_labels) {
      if (index_of.count(s)) continue;
      index_of[s] = 0;
      distinct.emplace_back(std::strtod(s.c_str(), nullptr), s);
    }
    std::sort(distinct.begin(), distinct.end());
    for (std::size_t c = 0; c < distinct.size(); ++c) {
      index_of[distinct[c].second] = static_cast<int>(c);
      data.class_names.push_back(distinct[c].second);
    }
  } else {
    for (const std::string& s : raw_labels) {
      if (index_of.count(s)) continue;
      index_of[s] = static_cast<int>(data.class_names.size());
      data.class_names.push_back(s);
    }
  }
  data.labels.reserve(raw_labels.size());
  for (const std::string& s : raw_labels) data.labels.push_back(index_of.at(s));
}

// Header or header-less layout: labels are values of one column, class names their distinct values.
Dataset read_column_layout(const std::string& path, const std::vector<Line>& lines, bool has_header,
                           const CsvDatasetOptions& options) {
  const std::size_t width = lines.front().fields.size();
  const bool no_labels = is_unlabelled(options);
  if (width < (no_labels ? 1u : 2u))
    throw FileFormatError(path + ":1: need at least one feature column and a label column");
  const ColumnLayout layout = find_columns(path, lines.front(), has_header, no_labels, options);
  std::vector<std::size_t> feature_cols;
  for (std::size_t c = 0; c < width; ++c)
    if (c != layout.label_col && c != layout.group_col) feature_cols.push_back(c);
  Dataset data;
  data.source = path;
  if (has_header)
    for (std::size_t c : feature_cols) data.feature_names.push_back(layout.names[c]);
  if (!no_labels) data.label_column = describe_label_column(layout.names, layout.label_col, width);
  const std::size_t first = has_header ? 1 : 0;
  std::vector<std::string> raw_labels;
  const bool numeric_labels = read_rows(path, lines, first, layout, feature_cols, no_labels, data, raw_labels);
  if (lines.size() == first) throw FileFormatError(path + ": no data lines");
  if (no_labels) return data;
  number_classes(raw_labels, numeric_labels, data);
  return data;
}

}  // namespace

bool is_unlabelled(const CsvDatasetOptions& options) { return lower(options.label_column) == "none"; }

Dataset read_csv_dataset(const std::string& path, const CsvDatasetOptions& options) {
  const std::vector<Line> lines = split_lines(read_whole_file(path));
  if (lines.empty()) throw FileFormatError(path + ": the file is empty");
  const Line& head = lines.front();
  bool all_numeric = true;
  for (const std::string& f : head.fields) {
    double v = 0.0;
    if (!parse_number(f, v)) { all_numeric = false; break; }
  }
  long n = 0, d = 0;
  const bool counted = head.fields.size() >= 3 && parse_integer(head.fields[0], n) && parse_integer(head.fields[1], d);
  Dataset data;
  if (counted && (!all_numeric || (lines.size() >= 2 && lines[1].fields.size() == static_cast<std::size_t>(d) + 1 &&
                                   lines[1].fields.size() != head.fields.size()))) {
    data = read_counted_layout(path, lines, n, d);
    data.label_column = "the label index column (" + std::to_string(d + 1) + ")";
    if (is_unlabelled(options)) {
      data.labels.clear();
      data.class_names.clear();
      data.label_column.clear();
    }
  } else {
    data = read_column_layout(path, lines, !all_numeric, options);
  }
  // Unlabelled data has only features to check (each was checked finite as it was read).
  if (!is_unlabelled(options)) data.validate();
  return data;
}

}  // namespace gpipm::learning
