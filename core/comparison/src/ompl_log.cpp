#include "graspkit/comparison/ompl_log.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string_view>
#include <system_error>

namespace graspkit {
namespace {

enum class Kind { kBoolean, kInteger, kReal, kEnum, kString };

[[noreturn]] void fail(const std::string& what) {
  throw std::invalid_argument("OMPL benchmark log: " + what);
}

// Shows control characters, so that a message about a stray newline is readable.
std::string shown_quoted(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      out += "\\x";
      out += "0123456789abcdef"[(c >> 4) & 0xf];
      out += "0123456789abcdef"[c & 0xf];
    } else {
      out += c;
    }
  }
  return out + "\"";
}

bool is_control(char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; }
bool is_space(char c) { return c == ' ' || is_control(c); }
bool has_control(std::string_view s) { return std::any_of(s.begin(), s.end(), is_control); }
bool has_space(std::string_view s) { return std::any_of(s.begin(), s.end(), is_space); }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_alpha(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool is_word_char(char c) { return is_alpha(c) || is_digit(c) || c == '_'; }

bool trimmed(std::string_view s) { return s.empty() || (s.front() != ' ' && s.back() != ' '); }

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return out;
}

// The grammar's undefined symbols (names, host, version) are strings without whitespace, and
// ompl_benchmark_statistics.py takes them as one whitespace-separated token.
void require_token(std::string_view s, const std::string& field) {
  if (s.empty()) fail(field + " is empty");
  if (has_space(s)) fail(field + " " + shown_quoted(s) + " contains whitespace");
}

// ompl_benchmark_statistics.py turns the name into an unquoted SQL column name.
bool is_identifier(std::string_view s) {
  return !s.empty() && (is_alpha(s.front()) || s.front() == '_') &&
         std::all_of(s.begin(), s.end(), is_word_char);
}

// A run property name may have whitespace; the script joins its words with '_' for the column,
// so only single spaces between words survive the trip.
bool is_column_name(std::string_view s) {
  if (s.empty() || !trimmed(s) || s.find("  ") != std::string_view::npos) return false;
  if (!is_alpha(s.front()) && s.front() != '_') return false;
  return std::all_of(s.begin(), s.end(), [](char c) { return is_word_char(c) || c == ' '; });
}

std::string column_of(std::string_view name) {
  std::string out(name);
  std::replace(out.begin(), out.end(), ' ', '_');
  return out;
}

std::optional<Kind> kind_of(std::string_view type) {
  static constexpr std::array<std::pair<std::string_view, Kind>, 5> kKinds{{
      {"BOOLEAN", Kind::kBoolean},
      {"INTEGER", Kind::kInteger},
      {"REAL", Kind::kReal},
      {"ENUM", Kind::kEnum},
      {"STRING", Kind::kString},
  }};
  for (const auto& [spelling, kind] : kKinds) {
    if (type == spelling) return kind;
  }
  return std::nullopt;
}

bool is_int(std::string_view s) {
  if (!s.empty() && s.front() == '-') s.remove_prefix(1);
  return !s.empty() && std::all_of(s.begin(), s.end(), is_digit);
}

std::size_t skip_digits(std::string_view s, std::size_t i) {
  while (i < s.size() && is_digit(s[i])) ++i;
  return i;
}

// The grammar's num: an int or a decimal float such as 0.25, .5, 3., 1e-06 or -2.5E+10.
bool is_num(std::string_view s) {
  const std::size_t i = (!s.empty() && s.front() == '-') ? 1 : 0;
  std::size_t end = skip_digits(s, i);
  if (end < s.size() && s[end] == '.') end = skip_digits(s, end + 1);
  if (end - i == 0 || (end - i == 1 && s[i] == '.')) return false;
  if (end < s.size() && (s[end] == 'e' || s[end] == 'E')) {
    std::size_t exp = end + 1;
    if (exp < s.size() && (s[exp] == '+' || s[exp] == '-')) ++exp;
    const std::size_t exp_end = skip_digits(s, exp);
    if (exp_end == exp) return false;
    end = exp_end;
  }
  return end == s.size();
}

std::string format_number(double v, const std::string& field) {
  if (!std::isfinite(v) || v < 0) fail(field + " must be a finite number >= 0");
  // Shortest text that reads back as the same double; 32 chars hold any of them.
  std::array<char, 32> buf{};
  return std::string(buf.data(), std::to_chars(buf.data(), buf.data() + buf.size(), v).ptr);
}

// Checks a run value against its column's type; `enum_size` is used for ENUM only.
void check_run_value(std::string_view v, Kind kind, std::size_t enum_size,
                     const std::string& where) {
  if (v.empty()) fail(where + ": empty value; use std::nullopt for a run without a value");
  if (v.find(';') != std::string_view::npos || has_control(v)) {
    fail(where + ": value " + shown_quoted(v) + " contains ';' or a control character");
  }
  switch (kind) {
    case Kind::kBoolean:
      if (v != "0" && v != "1")
        fail(where + ": BOOLEAN value " + shown_quoted(v) + " is not 0 or 1");
      return;
    case Kind::kInteger:
      if (!is_int(v)) fail(where + ": INTEGER value " + shown_quoted(v) + " is not an integer");
      return;
    case Kind::kReal:
      if (!is_num(v) && v != "inf" && v != "nan") {
        fail(where + ": REAL value " + shown_quoted(v) + " is not a number, inf or nan");
      }
      return;
    case Kind::kEnum:
      if (std::size_t index = 0;
          !is_int(v) || v.front() == '-' ||
          std::from_chars(v.data(), v.data() + v.size(), index).ec != std::errc{} ||
          index >= enum_size) {
        fail(where + ": ENUM value " + shown_quoted(v) + " is not an index below " +
             std::to_string(enum_size));
      }
      return;
    case Kind::kString:
      // The statistics script reads "nan" and "inf" as no value.
      if (!trimmed(v) || v == "nan" || v == "inf") {
        fail(where + ": STRING value " + shown_quoted(v) +
             " has surrounding spaces or reads back as no value");
      }
      return;
  }
}

void append_line(std::string& out, std::string_view a, std::string_view b = {}) {
  out += a;
  out += b;
  out += '\n';
}

void append_multiline(std::string& out, std::string_view text, const std::string& field) {
  if (text.empty()) fail(field + " is empty; the grammar needs at least one line");
  for (const char c : text) {
    // A '\r' would be a line break to Python's universal-newline reading.
    if (is_control(c) && c != '\n' && c != '\t') {
      fail(field + " contains a control character other than newline and tab");
    }
  }
  for (std::size_t start = 0; start < text.size();) {
    if (text.substr(start, 4) == "|>>>") fail(field + " has a line starting with |>>>");
    const std::size_t nl = text.find('\n', start);
    start = nl == std::string_view::npos ? text.size() : nl + 1;
  }
  append_line(out, "<<<|");
  out += text;
  if (text.back() != '\n') out += '\n';
  append_line(out, "|>>>");
}

void append_parameters(std::string& out, const std::vector<OmplParameter>& parameters) {
  // Built-in columns of the statistics script's experiments table.
  static const std::set<std::string> kReserved{"id",          "name",     "totaltime", "timelimit",
                                               "memorylimit", "runcount", "version",   "hostname",
                                               "cpuinfo",     "date",     "seed",      "setup"};
  if (parameters.empty()) return;  // the grammar's block needs at least one property
  std::set<std::string> seen;
  append_line(out, std::to_string(parameters.size()), " experiment properties");
  for (const OmplParameter& p : parameters) {
    const std::string where = "experiment property " + shown_quoted(p.name);
    if (!is_identifier(p.name)) fail(where + ": the name must match [A-Za-z_][A-Za-z0-9_]*");
    if (kReserved.contains(lower(p.name))) fail(where + ": the name is a built-in column");
    if (!seen.insert(lower(p.name)).second) fail(where + ": the name is used twice");
    const std::optional<Kind> kind = kind_of(p.type);
    if (!kind || *kind == Kind::kEnum || *kind == Kind::kString) {
      fail(where + ": type " + shown_quoted(p.type) + " is not BOOLEAN, INTEGER or REAL");
    }
    // The grammar gives an experiment property a num value: no inf, nan or missing value.
    if (!is_num(p.value) || (*kind == Kind::kInteger && !is_int(p.value)) ||
        (*kind == Kind::kBoolean && p.value != "0" && p.value != "1")) {
      fail(where + ": value " + shown_quoted(p.value) + " is not a " + p.type + " number");
    }
    append_line(out, p.name + " " + p.type + " = ", p.value);
  }
}

void append_enums(std::string& out, const std::vector<OmplEnum>& enums) {
  if (enums.empty()) return;  // the grammar's block needs at least one enum
  std::set<std::string> seen;
  append_line(out, std::to_string(enums.size()), " enum type");
  for (const OmplEnum& e : enums) {
    const std::string where = "enum " + shown_quoted(e.name);
    if (!is_identifier(e.name)) fail(where + ": the name must match [A-Za-z_][A-Za-z0-9_]*");
    if (!seen.insert(e.name).second) fail(where + ": the name is used twice");
    if (e.values.empty()) fail(where + " has no values");
    std::string line = e.name;
    for (const std::string& v : e.values) {
      // OMPL's own status values have spaces ("Exact solution"); the script splits on '|'.
      if (v.empty() || !trimmed(v) || has_control(v) || v.find('|') != std::string::npos) {
        fail(where + ": value " + shown_quoted(v) +
             " is empty, has surrounding spaces, '|' or a control character");
      }
      line += '|';
      line += v;
    }
    append_line(out, line);
  }
}

const OmplEnum* find_enum(const std::vector<OmplEnum>& enums, const std::string& name) {
  const auto it =
      std::find_if(enums.begin(), enums.end(), [&](const OmplEnum& e) { return e.name == name; });
  return it == enums.end() ? nullptr : &*it;
}

void append_common(std::string& out, const OmplPlanner& p, const std::string& planner) {
  append_line(out, std::to_string(p.common.size()), " common properties");
  for (const auto& [name, value] : p.common) {
    const std::string where = planner + ", common property " + shown_quoted(name);
    // '=' would make " = " ambiguous; the script joins the lines with ';' into one setting.
    if (name.empty() || !trimmed(name) || has_control(name) ||
        name.find_first_of("=;") != std::string::npos) {
      fail(where + ": the name is empty, has surrounding spaces, '=', ';' or a control character");
    }
    require_token(value, where + ": value");
    if (value.find(';') != std::string::npos) fail(where + ": value contains ';'");
    append_line(out, name + " = ", value);
  }
}

struct Column {
  Kind kind;
  std::size_t enum_size;
};

std::vector<Column> append_properties(std::string& out, const OmplPlanner& p,
                                      const std::vector<OmplEnum>& enums,
                                      const std::string& planner) {
  // Built-in columns of the statistics script's runs table.
  static const std::set<std::string> kReserved{"id", "experimentid", "plannerid"};
  if (p.properties.empty()) fail(planner + " has no run properties; the grammar needs one");
  std::vector<Column> columns;
  std::set<std::string> seen;
  append_line(out, std::to_string(p.properties.size()), " properties for each run");
  for (const OmplProperty& prop : p.properties) {
    const std::string where = planner + ", property " + shown_quoted(prop.name);
    if (!is_column_name(prop.name)) {
      fail(where +
           ": the name must be words of [A-Za-z0-9_] separated by single spaces, "
           "starting with a letter or '_'");
    }
    const std::string column = column_of(prop.name);
    if (kReserved.contains(lower(column))) fail(where + ": the name is a built-in column");
    // SQL column names ignore case.
    if (!seen.insert(lower(column)).second) fail(where + ": the column name is used twice");
    const std::optional<Kind> kind = kind_of(prop.type);
    if (!kind) {
      fail(where + ": unknown type " + shown_quoted(prop.type) +
           " (BOOLEAN, INTEGER, REAL, ENUM or STRING)");
    }
    std::size_t enum_size = 0;
    if (*kind == Kind::kEnum) {
      const OmplEnum* e = find_enum(enums, column);
      if (e == nullptr)
        fail(where + ": ENUM property without an enum named " + shown_quoted(column));
      enum_size = e->values.size();
    }
    columns.push_back({*kind, enum_size});
    append_line(out, prop.name + " ", prop.type);
  }
  return columns;
}

void append_runs(std::string& out, const OmplPlanner& p, const std::vector<Column>& columns,
                 std::size_t run_count, const std::string& planner) {
  if (p.runs.empty()) fail(planner + " has no runs; the grammar needs one");
  if (run_count != 0 && p.runs.size() != run_count) {
    fail(planner + " has " + std::to_string(p.runs.size()) + " runs but run_count is " +
         std::to_string(run_count));
  }
  append_line(out, std::to_string(p.runs.size()), " runs");
  for (std::size_t r = 0; r < p.runs.size(); ++r) {
    const auto& row = p.runs[r];
    const std::string where = planner + ", run " + std::to_string(r);
    if (row.size() != columns.size()) {
      fail(where + " has " + std::to_string(row.size()) + " values for " +
           std::to_string(columns.size()) + " properties");
    }
    std::string line;
    for (std::size_t k = 0; k < row.size(); ++k) {
      if (row[k]) {
        check_run_value(*row[k], columns[k].kind, columns[k].enum_size,
                        where + ", property " + shown_quoted(p.properties[k].name));
        line += *row[k];
      }
      line += "; ";
    }
    append_line(out, line);
  }
}

void append_planner(std::string& out, const OmplPlanner& p, const OmplExperiment& e) {
  const std::string planner = "planner " + shown_quoted(p.name);
  append_line(out, p.name);
  append_common(out, p, planner);
  const std::vector<Column> columns = append_properties(out, p, e.enums, planner);
  append_runs(out, p, columns, e.run_count, planner);
  append_line(out, ".");
}

void append_preamble(std::string& out, const OmplExperiment& e) {
  require_token(e.library_name, "library name");
  require_token(e.library_version, "library version");
  append_line(out, e.library_name + " version ", e.library_version);
  require_token(e.name, "experiment name");
  append_line(out, "Experiment ", e.name);
  append_parameters(out, e.parameters);
  require_token(e.host, "host");
  append_line(out, "Running on ", e.host);
  // OMPL's own date has a space; the script reads the words after "Starting at" joined by one.
  if (e.start_time.empty() || !trimmed(e.start_time) || has_control(e.start_time) ||
      e.start_time.find("  ") != std::string::npos) {
    fail("start time " + shown_quoted(e.start_time) +
         " is empty, has surrounding or double spaces, or a control character");
  }
  append_line(out, "Starting at ", e.start_time);
  append_multiline(out, e.setup, "setup");
  if (e.cpu_info) append_multiline(out, *e.cpu_info, "CPU info");
  append_line(out, std::to_string(e.seed), " is the random seed");
  append_line(out, format_number(e.time_limit_s, "time limit"), " seconds per run");
  append_line(out, format_number(e.memory_limit_mb, "memory limit"), " MB per run");
  append_line(out, std::to_string(e.run_count), " runs per planner");
  append_line(out, format_number(e.total_time_s, "total time"),
              " seconds spent to collect the data");
  append_enums(out, e.enums);
}

}  // namespace

std::string ompl_benchmark_log(const OmplExperiment& e) {
  if (e.planners.empty()) fail("no planners; the grammar needs at least one");
  std::string out;
  append_preamble(out, e);
  append_line(out, std::to_string(e.planners.size()), " planners");
  std::set<std::string> names;
  for (const OmplPlanner& p : e.planners) {
    require_token(p.name, "planner name");
    // Planner Arena labels its plots by planner name alone.
    if (!names.insert(p.name).second) fail("planner " + shown_quoted(p.name) + " is listed twice");
    append_planner(out, p, e);
  }
  return out;
}

}  // namespace graspkit
