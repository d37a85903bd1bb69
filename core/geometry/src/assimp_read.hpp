#pragma once
// The part of mesh loading that runs libassimp: the file's scene flattened into one raw
// (unwelded, unscaled) triangle list with what the importer reported. It is kept apart from
// mesh_io.cpp so that it can run in a child process (child_read.cpp): a fuzz campaign found heap
// corruption inside libassimp 5.2.5 that no single input reproduced (tests/fuzz/unfixed/), and
// whatever assimp does to a child's heap cannot reach graspkit's.
#include <filesystem>
#include <string>

#include "graspkit/geometry/mesh.hpp"

namespace graspkit::geometry {

struct AssimpRead {
  bool ok = false;
  std::string problem;  // why not, without the path (mesh_io.cpp adds it)
  TriangleMesh raw;     // as in the file's frame; vertices not welded
  int imported_vertices = 0;
  int dropped_faces = 0;
  int mesh_count = 0;
  int bad_face = -1;
  long long face_count = 0;  // faces assimp kept, before triangulation
};

// In this process.
[[nodiscard]] AssimpRead read_with_assimp(const std::filesystem::path& path);

// read_with_assimp in a forked child that sends its result back through a pipe. A child that
// crashes, or has not finished after `timeout_s`, gives a result with the reason (it is killed
// on timeout); never throws for anything the file does.
[[nodiscard]] AssimpRead read_with_assimp_in_child(const std::filesystem::path& path,
                                                   double timeout_s);

// read_with_assimp_in_child, or a copy of an earlier successful read of the same unchanged file
// (canonical path, size and modification time), without a child (mesh.hpp, MeshReader).
[[nodiscard]] AssimpRead read_with_assimp_cached(const std::filesystem::path& path,
                                                 double timeout_s);

}  // namespace graspkit::geometry
