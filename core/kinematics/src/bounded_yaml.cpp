// Bounded reading of a user's file and the structure checks on a YAML text (see
// bounded_yaml.hpp). Moved here from core/src/yaml_structure.cpp so that the hand loader shares
// them with the config loader.
#include "graspkit/kinematics/bounded_yaml.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include <fstream>
#include <sstream>
#include <system_error>
#include <vector>

namespace graspkit {
namespace {

std::string at(const std::string& name, const YAML::Mark& mark) {
  return name + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

// Counts nodes as an alias-expanding walk would see them: an alias costs the size of its anchor's
// node. Anchors are numbered 1, 2, ... by the parser in the order they appear.
class StructureCheck : public YAML::EventHandler {
 public:
  explicit StructureCheck(const std::string& name) : name_(name) {}

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t anchor) override { leaf(anchor); }
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t anchor,
                const std::string&) override {
    leaf(anchor);
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    for (const Open& o : open_) {
      if (o.anchor == anchor) {
        throw InputLimitError(at(name_, mark) +
                              ": invalid YAML: this alias refers to a node that contains it (a "
                              "self-referential alias makes an endless tree)");
      }
    }
    const std::size_t size = anchor < sizes_.size() ? sizes_[anchor] : 1;
    expanded_ += size;
    if (expanded_ > kMaxAliasExpansion) {
      throw InputLimitError(at(name_, mark) + ": invalid YAML: aliases expand to more than " +
                            std::to_string(kMaxAliasExpansion) +
                            " nodes (an alias of an alias of ...); write the values out");
    }
    add(size);
  }
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open_.push_back({anchor, 1});
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open_.push_back({anchor, 1});
  }
  void OnMapEnd() override { close(); }

 private:
  struct Open {
    YAML::anchor_t anchor;
    std::size_t size;
  };
  void record(YAML::anchor_t anchor, std::size_t size) {
    if (anchor == YAML::NullAnchor) return;
    if (sizes_.size() <= anchor) sizes_.resize(anchor + 1, 1);
    sizes_[anchor] = size;
  }
  void add(std::size_t size) {
    if (!open_.empty()) open_.back().size += size;
  }
  void leaf(YAML::anchor_t anchor) {
    record(anchor, 1);
    add(1);
  }
  void close() {
    if (open_.empty()) return;
    const Open done = open_.back();
    open_.pop_back();
    record(done.anchor, done.size);
    add(done.size);
  }

  const std::string& name_;
  std::vector<Open> open_;
  std::vector<std::size_t> sizes_;  // by anchor id
  std::size_t expanded_ = 0;
};

// yaml-cpp 0.7 parses nested nodes recursively without a depth limit, so "[[[[..." (or lines
// of "- - - - ...") a few ten thousand deep overflow the stack before any error. Configs and
// hands nest a few levels; refuse more than kMaxNesting flow brackets or a line whose
// indentation and "- "/"? " prefixes (the block nesting) are longer than kMaxNesting columns,
// before parsing.
void reject_deep_nesting(const std::string& text, const std::string& name) {
  constexpr int kMaxNesting = kMaxYamlNesting;
  int depth = 0, line = 1, column = 0, prefix = 0;
  bool at_line_start = true;
  char quote = 0, previous = '\n';  // previous: the last non-blank character outside quotes
  auto fail = [&](const char* what) {
    throw InputLimitError(name + ":" + std::to_string(line) + ":" + std::to_string(column) +
                          ": invalid YAML: " + what + " nest deeper than " +
                          std::to_string(kMaxNesting) + " levels");
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    ++column;
    if (c == '\n') {
      ++line;
      column = 0;
      prefix = 0;
      at_line_start = true;
      continue;
    }
    if (at_line_start) {
      if (!quote && (c == ' ' || c == '\t' || c == '-' || c == '?')) {
        if (++prefix > kMaxNesting) fail("indentation and '- ' entries");
        continue;
      }
      at_line_start = false;
      if (!quote) previous = '\n';
    }
    if (quote) {
      if (c == quote) {
        quote = 0;
      } else if (c == '\\' && quote == '"') {
        ++i;  // an escaped character, e.g. \"
      }
      previous = c;
      continue;
    }
    const char before = previous;
    if (c != ' ' && c != '\t') previous = c;
    // A quote opens a scalar only where a scalar can start (as reject_unterminated_quote in
    // config.cpp decides); an apostrophe inside a plain scalar opens nothing.
    if ((c == '"' || c == '\'') &&
        std::string_view("\n:-[{,?").find(before) != std::string_view::npos) {
      quote = c;
    } else if (c == '#' &&
               (i == 0 || text[i - 1] == ' ' || text[i - 1] == '\t' || text[i - 1] == '\n')) {
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxNesting) fail("brackets");
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
}

}  // namespace

void check_yaml_limits(const std::string& text, const std::string& name) {
  reject_deep_nesting(text, name);
  std::istringstream in(text);
  YAML::Parser parser(in);
  StructureCheck check(name);
  try {
    if (!parser.HandleNextDocument(check)) return;  // empty
    // A second document: its first event names where it starts.
    struct FirstMark : YAML::EventHandler {
      YAML::Mark mark = YAML::Mark::null_mark();
      bool seen = false;
      void note(const YAML::Mark& m) {
        if (!seen) mark = m;
        seen = true;
      }
      void OnDocumentStart(const YAML::Mark& m) override { note(m); }
      void OnDocumentEnd() override {}
      void OnNull(const YAML::Mark& m, YAML::anchor_t) override { note(m); }
      void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { note(m); }
      void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                    const std::string&) override {
        note(m);
      }
      void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                           YAML::EmitterStyle::value) override {
        note(m);
      }
      void OnSequenceEnd() override {}
      void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                      YAML::EmitterStyle::value) override {
        note(m);
      }
      void OnMapEnd() override {}
    } second;
    if (parser.HandleNextDocument(second)) {
      const std::string where = second.mark.line >= 0 ? at(name, second.mark) : name;
      throw InputLimitError(where +
                            ": invalid YAML: a second document starts here (at this ---); the file "
                            "holds one document");
    }
  } catch (const YAML::Exception& e) {
    const std::string where = e.mark.line >= 0 ? at(name, e.mark) : name;
    throw InputLimitError(where + ": invalid YAML: " + e.msg);
  }
}

std::string read_bounded_file(const std::filesystem::path& file, std::uintmax_t max_bytes,
                              std::string_view kind) {
  namespace fs = std::filesystem;
  const std::string k(kind);
  const auto fail = [&](const std::string& why) {
    return InputLimitError(file.string() + ": " + why);
  };
  std::error_code ec;
  const fs::file_status status = fs::status(file, ec);
  if (ec || !fs::exists(status)) throw fail("cannot open " + k + " file");
  if (fs::is_directory(status)) throw fail("is a folder, not a " + k + " file");
  if (!fs::is_regular_file(status)) {
    throw fail("is not a regular file (a device, FIFO or socket); give the path of a " + k +
               " file");
  }
  const auto too_big = [&] {
    return fail("larger than " + std::to_string(max_bytes >> 20) + " MiB, the largest " + k +
                " file graspkit reads");
  };
  if (fs::file_size(file, ec) > max_bytes && !ec) throw too_big();
  std::ifstream in(file, std::ios::binary);
  if (!in) throw fail("cannot open " + k + " file");
  // In chunks, stopping one chunk past the limit: the file may grow after the size check.
  std::string text;
  std::vector<char> chunk(64 * 1024);
  while (in) {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    text.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes) throw too_big();
  }
  if (in.bad()) throw fail("read error");
  return text;
}

}  // namespace graspkit
