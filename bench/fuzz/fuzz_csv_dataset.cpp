// libFuzzer target: a CSV data set of any bytes is either read (labelled, and unlabelled with label_column
// "none") or refused with FileFormatError, or DataError when it holds no examples; anything else (crash, sanitizer report, other exception) is a bug.
#include "fuzz_file.hpp"
#include "gpipm_learning/csv_dataset.hpp"
#include "gpipm_learning/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = gpipm_fuzz::write_input("input.csv", data, size);
  gpipm::learning::CsvDatasetOptions unlabelled;
  unlabelled.label_column = "none";
  const auto read = [&](const gpipm::learning::CsvDatasetOptions& options) {
    try {
      gpipm::learning::read_csv_dataset(path, options);
    } catch (const gpipm::learning::DataError& e) {
      if (std::string(e.what()).find(path) == std::string::npos) throw;  // must name the file
    }
  };
  gpipm_fuzz::allow<gpipm::learning::FileFormatError>([&] { read({}); });
  gpipm_fuzz::allow<gpipm::learning::FileFormatError>([&] { read(unlabelled); });
  return 0;
}
