#pragma once
#include <filesystem>
#include <string>

namespace graspkit {

// Writes `text` to a temporary file beside `path`, then renames it over `path`, so a reader
// never sees a half-written file and a failure leaves nothing behind. Throws std::runtime_error
// naming the path.
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace graspkit
