#pragma once
// The self-contained HTML page of a view document (view_document.hpp): the page's own template,
// CSS and script (assets/, compiled in), three.js r111 and its OrbitControls from Debian's
// libjs-three (read from its folder when the page is written: Debian ships one copy of a
// JavaScript library rather than a copy inside every program), and the document as JSON, all
// inline: the page needs no network and no server. The same document gives the same bytes.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace graspkit::view {

// The folder of libjs-three (three.min.js, examples/js/controls/OrbitControls.js).
[[nodiscard]] std::filesystem::path three_js_folder();

// Throws std::runtime_error naming the file when three.js or OrbitControls cannot be read.
[[nodiscard]] std::string page_html(const nlohmann::json& doc);

// The document as the text of a <script type="application/json"> element: compact JSON with
// every '<' written as \u003c, so no string in it can close the element.
[[nodiscard]] std::string script_safe_json(const nlohmann::json& doc);

}  // namespace graspkit::view
