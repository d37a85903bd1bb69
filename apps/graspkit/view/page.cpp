#include "page.hpp"

#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "view_assets.hpp"

namespace graspkit::view {
namespace {

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw std::runtime_error(
        file.string() + ": cannot read three.js r111 (install the Debian package libjs-three)");
  }
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string html_escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// Replaces each @NAME@ of `page` with its value; values are not scanned again.
std::string fill(const std::string& page, const std::map<std::string, std::string>& values) {
  std::string out;
  std::size_t at = 0;
  while (true) {
    const std::size_t open = page.find('@', at);
    const std::size_t close = open == std::string::npos ? open : page.find('@', open + 1);
    if (close == std::string::npos) break;
    const auto it = values.find(page.substr(open + 1, close - open - 1));
    if (it == values.end()) {
      out += page.substr(at, close - at);
      at = close;
      continue;
    }
    out += page.substr(at, open - at) + it->second;
    at = close + 1;
  }
  return out + page.substr(at);
}

}  // namespace

std::filesystem::path three_js_folder() { return GRASPKIT_THREE_JS_DIR; }

std::string script_safe_json(const nlohmann::json& doc) {
  const std::string text = doc.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (c == '<') {
      out += "\\u003c";
    } else {
      out += c;
    }
  }
  return out;
}

std::string page_html(const nlohmann::json& doc) {
  const std::filesystem::path three = three_js_folder();
  return fill(assets::kPageHtml,
              {{"TITLE", html_escaped(doc.value("title", std::string("graspkit view")))},
               {"CSS", assets::kViewCss},
               {"DATA", script_safe_json(doc)},
               {"THREE", read_text(three / "three.min.js")},
               {"ORBIT", read_text(three / "examples/js/controls/OrbitControls.js")},
               {"VIEW_JS", assets::kViewJs}});
}

}  // namespace graspkit::view
