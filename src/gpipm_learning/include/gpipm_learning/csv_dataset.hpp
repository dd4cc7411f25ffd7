#pragma once

#include "gpipm_learning/dataset.hpp"

#include <string>

namespace gpipm::learning {

struct CsvDatasetOptions {
  // Name of the label column in files with a column header; empty picks "Type", "label", "class" or
  // "target" (case-insensitive) if present, else the last column. "none" reads unlabelled data (every column but
  // the group is a feature; the Dataset has no labels and no classes, and only its features are validated).
  std::string label_column;
  // Name of an optional column with object-instance ids in files with a column header; empty picks
  // "group" or "instance" if present.
  std::string group_column;
};

// Whether `options` asks for unlabelled data (label_column "none", in any case).
bool is_unlabelled(const CsvDatasetOptions& options);

// Reads a classification data set from a CSV file (a name ending in ".gz" is decompressed with zlib).
// Three layouts are recognised from the first line:
//  - "n,d,name_0,...,name_{C-1}" (scikit-learn's bundled copies): n rows follow, each d features and
//    a label index in [0, C);
//  - a column header with at least one non-numeric name: one column holds the labels (see options),
//    the others are features; labels may be numbers or words, class names are the distinct label values
//    (numbers in ascending numeric order, words in order of first appearance);
//  - no header (every field numeric): the last column is the label, as in the previous layout.
// Throws FileFormatError naming the file, line and column on any unreadable, missing or non-finite value, and
// DataError naming the file when it holds no examples (a header alone).
Dataset read_csv_dataset(const std::string& path, const CsvDatasetOptions& options = {});

}  // namespace gpipm::learning
