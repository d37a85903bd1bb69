#include "csv_table.hpp"

#include <fmt/format.h>

#include <charconv>
#include <fstream>
#include <sstream>

#include "view_error.hpp"

namespace graspkit::view {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

}  // namespace

std::size_t CsvTable::column(const std::string& name) const {
  for (std::size_t k = 0; k < header.size(); ++k) {
    if (header[k] == name) return k;
  }
  throw ViewInputError(fmt::format("{}: no column '{}'", file.string(), name));
}

CsvTable read_csv_table(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw ViewInputError(file.string() + ": cannot open");
  CsvTable table;
  table.file = file;
  std::string line;
  if (!std::getline(in, line) || line.empty()) {
    throw ViewInputError(file.string() + ":1: empty file, expected a header line");
  }
  table.header = split(line);
  for (std::size_t number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    const std::vector<std::string> fields = split(line);
    if (fields.size() != table.header.size()) {
      throw ViewInputError(fmt::format("{}:{}: {} fields, the header has {}", file.string(), number,
                                       fields.size(), table.header.size()));
    }
    std::vector<double> row(fields.size());
    for (std::size_t k = 0; k < fields.size(); ++k) {
      const std::string& f = fields[k];
      const auto [end, error] = std::from_chars(f.data(), f.data() + f.size(), row[k]);
      if (error != std::errc() || end != f.data() + f.size() || f.empty()) {
        throw ViewInputError(fmt::format("{}:{}: column '{}': not a number: '{}'", file.string(),
                                         number, table.header[k], f));
      }
    }
    table.rows.push_back(std::move(row));
  }
  return table;
}

}  // namespace graspkit::view
