// See ply_list_check.hpp.
#include "ply_list_check.hpp"

#include <algorithm>
#include <cstddef>
#include <limits>
#include <map>
#include <string_view>

namespace graspkit::geometry {
namespace {

// assimp's separators within a line.
std::vector<std::string_view> words_of(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

}  // namespace

std::uint64_t ply_type_max(const std::string& type) {
  static const std::map<std::string, std::uint64_t> kMax = {
      {"char", 127},          {"int8", 127},           {"uchar", 255},
      {"uint8", 255},         {"short", 32767},        {"int16", 32767},
      {"ushort", 65535},      {"uint16", 65535},       {"int", 2147483647},
      {"int32", 2147483647},  {"uint", 4294967295},    {"uint32", 4294967295},
      {"float", 4294967295},  {"float32", 4294967295}, {"double", 4294967295},
      {"float64", 4294967295}};
  const auto it = kMax.find(type);
  return it == kMax.end() ? 0 : it->second;
}

std::string check_ascii_ply_lists(std::istream& body, int header_lines,
                                  const std::vector<PlyElement>& elements) {
  int line_number = header_lines;
  std::string line;
  for (const PlyElement& element : elements) {
    const bool has_list = std::any_of(element.properties.begin(), element.properties.end(),
                                      [](const PlyProperty& p) { return p.is_list; });
    for (long long instance = 0; instance < element.count;) {
      if (!std::getline(body, line)) return "";  // short files are assimp's to report
      ++line_number;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      const std::vector<std::string_view> words = words_of(line);
      if (words.empty()) continue;  // a blank line holds no instance
      ++instance;
      if (!has_list) continue;
      std::size_t next = 0;
      for (const PlyProperty& property : element.properties) {
        if (next >= words.size()) break;
        if (!property.is_list) {
          ++next;
          continue;
        }
        // The count as assimp reads it: the leading digits of the word.
        const std::string_view word = words[next++];
        const std::size_t digits = std::min(word.find_first_not_of("0123456789"), word.size());
        if (digits == 0) break;  // not a count: assimp's own error
        std::uint64_t count = 0;
        for (std::size_t k = 0; k < digits && count <= std::numeric_limits<std::uint32_t>::max();
             ++k)
          count = count * 10 + static_cast<std::uint64_t>(word[k] - '0');
        const std::string written(word.substr(0, std::min<std::size_t>(digits, 20)));
        const std::string where = "PLY line " + std::to_string(line_number) + ": element '" +
                                  element.name + "' has a list of " + written + " values";
        if (count > property.max_count) {
          return where + ", more than its count type holds (" + std::to_string(property.max_count) +
                 ")";
        }
        const std::size_t left = words.size() - next;
        if (count > left) {
          return where + ", but the line holds only " + std::to_string(left) + " more";
        }
        next += static_cast<std::size_t>(count);
      }
    }
  }
  return "";
}

}  // namespace graspkit::geometry
