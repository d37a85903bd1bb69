// The mesh loaders: the input is written to a file (the first byte picks .stl, .obj or .ply),
// loaded through assimp with graspkit's checks, then checked (topology, volume).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "graspkit/geometry/mesh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const char* kExtensions[] = {".stl", ".obj", ".ply"};
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() /
      ("graspkit-fuzz-mesh-" + std::to_string(::getpid()) + kExtensions[data[0] % 3]);
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  const auto loaded = graspkit::geometry::load_mesh(file, 1.0, Eigen::Isometry3d::Identity(),
                                                      graspkit::geometry::MeshReader::in_process);
  if (loaded.ok) (void)graspkit::geometry::check_mesh(loaded.mesh);
  std::filesystem::remove(file);
  return 0;
}
