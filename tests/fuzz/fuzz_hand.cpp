// The hand loader (hand YAML + URDF through urdfdom): the input is the hand YAML, then a line
// "%%urdf", then the URDF; both are written to files in a temporary folder (the YAML's `urdf:`
// key names the file: hand.urdf) and loaded.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "graspkit/kinematics/hand_loader.hpp"

namespace {

void write(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() /
             ("graspkit-fuzz-hand-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  std::string yaml(reinterpret_cast<const char*>(data), size), urdf;
  if (const auto at = yaml.find("\n%%urdf\n"); at != std::string::npos) {
    urdf = yaml.substr(at + 8);
    yaml.resize(at + 1);
  }
  write(dir / "hand.yaml", yaml);
  write(dir / "hand.urdf", urdf);
  try {
    (void)graspkit::kinematics::load_hand(dir / "hand.yaml");
  } catch (const graspkit::kinematics::HandLoadError&) {
    // A located message is the loader's answer to a bad file; anything else escapes and fails.
  }
  return 0;
}
