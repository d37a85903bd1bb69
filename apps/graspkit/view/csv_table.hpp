#pragma once
// A numeric CSV as graspkit writes it (a header line of names, then rows of numbers), read
// strictly: every problem throws ViewInputError naming the file, the line and the column.
#include <filesystem>
#include <string>
#include <vector>

namespace graspkit::view {

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  // The column named `name`; throws ViewInputError naming the file when it is missing.
  [[nodiscard]] std::size_t column(const std::string& name) const;
  std::filesystem::path file;
};

[[nodiscard]] CsvTable read_csv_table(const std::filesystem::path& file);

}  // namespace graspkit::view
