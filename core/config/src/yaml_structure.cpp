#include "graspkit/config/yaml_structure.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include <sstream>
#include <string_view>
#include <vector>

#include "graspkit/config/config.hpp"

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
        throw ConfigError(at(name_, mark) +
                          ": invalid YAML: this alias refers to a node that contains it (a "
                          "self-referential alias makes an endless tree)");
      }
    }
    const std::size_t size = anchor < sizes_.size() ? sizes_[anchor] : 1;
    expanded_ += size;
    if (expanded_ > kMaxAliasExpansion) {
      throw ConfigError(at(name_, mark) + ": invalid YAML: aliases expand to more than " +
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
// of "- - - - ...") a few ten thousand deep overflow the stack before any error. Configs nest a
// few levels; refuse more than kMaxNesting flow brackets or a line whose indentation and "- "/
// "? " prefixes (the block nesting) are longer than kMaxNesting columns, before parsing.
void reject_deep_nesting(const std::string& text, const std::string& name) {
  constexpr int kMaxNesting = 200;
  int depth = 0, line = 1, column = 0, prefix = 0;
  bool at_line_start = true;
  char quote = 0, previous = '\n';  // previous: the last non-blank character outside quotes
  auto fail = [&](const char* what) {
    throw ConfigError(name + ":" + std::to_string(line) + ":" + std::to_string(column) +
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

void check_yaml_structure(const std::string& text, const std::string& name) {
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
      throw ConfigError(where +
                        ": invalid YAML: a second document starts here (at this ---); a config "
                        "is one document");
    }
  } catch (const YAML::Exception& e) {
    const std::string where = e.mark.line >= 0 ? at(name, e.mark) : name;
    throw ConfigError(where + ": invalid YAML: " + e.msg);
  }
}

}  // namespace graspkit
