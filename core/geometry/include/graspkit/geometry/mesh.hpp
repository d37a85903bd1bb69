#pragma once
// Triangle meshes of the objects: loading (any format assimp reads), checking, the prism
// generator, and a binary STL writer.
//
// Frames and units: a TriangleMesh is in the object frame O (metres) once loaded; the file's own
// frame M is mapped by p_O = X_OM * (scale * p_M). Prisms follow docs/notation.md: base at z = 0,
// axis +z. No assimp type appears here: the importer is an implementation detail of
// assimp_read.cpp.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace graspkit::geometry {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices_m;    // O frame, m
  std::vector<std::array<int, 3>> triangles;  // indices into vertices_m, counter-clockwise seen
                                              // from outside for an outward-oriented mesh
};

struct MeshLoadResult {
  bool ok = false;
  TriangleMesh mesh;
  std::string message;  // why it failed, naming the file; empty when ok
  // What the file held before welding (for reports): vertices as the importer returned them,
  // and faces that were not triangles after triangulation (points, lines), which are dropped.
  int imported_vertices = 0;
  int dropped_faces = 0;
  int mesh_count = 0;  // meshes in the scene, all merged
  int bad_face = -1;   // the first triangle with a vertex index out of range (a failure), or -1
};

// Reads `path` with assimp (STL ascii/binary, OBJ, PLY, ... anything assimp reads), with
// aiProcess_ValidateDataStructure only (assimp's own post-processing steps hang or abort on some
// malformed files); polygons become triangle fans. All meshes of the scene are merged, each with
// its node's accumulated transform, then vertices at exactly equal positions are welded (STL
// facets carry their own normals and OBJ vertices their UVs, so assimp keeps them apart), then
// every vertex is scaled by `scale` and mapped by X_OM. Never throws for a bad file: a missing,
// unreadable or empty file, a file with no triangle, a non-finite coordinate or a
// non-positive/non-finite scale is a result with ok = false and a message that begins with the path
// and gives assimp's reason when assimp had one. Triangles are kept as read (also zero-area ones,
// which check_mesh reports).
//
// libassimp runs in a child process by default: a fuzz campaign found heap corruption inside
// libassimp 5.2.5 on malformed files that no single input reproduced, and a crash, a corrupted
// heap or a hang there (stopped after 120 s) then fails this load with a message instead of
// reaching the caller. MeshReader::in_process is for fuzz targets, which need assimp's code
// paths covered in their own process. The child adds the fork and the copy back: 1-9 ms a load
// on the YCB scans, which read in 6-80 ms in-process (measured under load).
//
// The child's successful reads are kept for the life of the process (up to 16 files), keyed by
// the file's canonical path, size and modification time: reading the same unchanged file again
// gives the first read's result without a child. This is what keeps the fork out of threads:
// fork() without exec copies only the calling thread, and a lock another thread held at that
// moment stays locked in the child for ever. glibc's malloc guards itself across fork, but
// ASan's allocator (GCC 12) does not, so a child forked by one comparison worker while another
// allocated hung in its first malloc (seen in full asan runs, caught with gdb). A comparison
// reads every mesh on its calling thread before the workers start, so they find it here.
enum class MeshReader { child_process, in_process };

// What the child-process reader has done in this process (tests, diagnostics).
struct MeshReaderStats {
  std::size_t children = 0;  // children started (reads the cache did not answer)
  // Of those, children started while this process had more than one thread (/proc/self/task).
  std::size_t children_while_multithreaded = 0;
  std::size_t cache_hits = 0;  // reads answered from an earlier read of the same file
};
[[nodiscard]] MeshReaderStats mesh_reader_stats();

[[nodiscard]] MeshLoadResult load_mesh(
    const std::filesystem::path& path, double scale = 1.0,
    const Eigen::Isometry3d& X_OM = Eigen::Isometry3d::Identity(),
    MeshReader reader = MeshReader::child_process);

// Welds vertices at exactly equal positions (bitwise equal after -0 == +0) and drops unreferenced
// vertices, keeping the first occurrence's order. load_mesh calls it; exposed for generated
// meshes.
[[nodiscard]] TriangleMesh weld_exact(const TriangleMesh& mesh);

// p <- X * p for every vertex.
void transform_mesh(TriangleMesh& mesh, const Eigen::Isometry3d& X);

struct MeshReport {
  int vertex_count = 0;
  int triangle_count = 0;
  int unused_vertices = 0;    // vertices no triangle refers to
  int invalid_triangles = 0;  // an index out of range (such triangles are ignored below)
  // A triangle is degenerate when two of its indices are equal or its height over its longest
  // edge is at most kDegenerateRelTol times that edge's length: |(b-a)x(c-a)| <= tol * l_max^2.
  // 1e-10 is a picometre on a centimetre edge, far above the rounding of computed coordinates
  // (~1e-16 relative) and far below any real facet.
  int degenerate_triangles = 0;
  // Undirected edges, counted over the valid triangles with three distinct indices (a triangle
  // (a, a, b) is a line, not a face: it is counted as degenerate and adds no edge; a zero-area
  // triangle with distinct indices does add its edges):
  int edge_count = 0;
  int boundary_edges = 0;      // used by exactly 1 triangle
  int non_manifold_edges = 0;  // used by 3 or more triangles
  // Edges used by exactly 2 triangles that traverse it in the same direction: the two faces
  // disagree on orientation.
  int inconsistent_edges = 0;
  bool watertight = false;             // at least one triangle and boundary_edges == 0
  bool consistently_oriented = false;  // watertight, no non-manifold or inconsistent edge
  Eigen::Vector3d bbox_min_m = Eigen::Vector3d::Zero();  // over all vertices
  Eigen::Vector3d bbox_max_m = Eigen::Vector3d::Zero();
  // Signed volume by the divergence theorem, sum over triangles of a.(b x c)/6 (about the bbox
  // centre, to limit cancellation). Meaningful only when watertight; > 0 means the triangles are
  // oriented outward (counter-clockwise seen from outside).
  double volume_m3 = 0.0;
  double surface_area_m2 = 0.0;
  bool outward = false;  // volume_m3 > 0

  static constexpr double kDegenerateRelTol = 1e-10;
};

// A plain summary; the caller decides what is a warning and what is an error.
[[nodiscard]] MeshReport check_mesh(const TriangleMesh& mesh);

struct CleanStats {
  int repeated_index = 0;  // triangles (a, a, b) dropped
  int invalid_index = 0;   // triangles with an index out of range dropped
  int fin_pairs = 0;       // pairs (a, b, c) + (b, a, c) on the same vertices, opposite ways
};

// Drops triangles with repeated or out-of-range indices and pairs of triangles on the same three
// vertices with opposite orientation (a zero-volume fin: what welding the scans' duplicated
// vertices leaves behind, e.g. mug.obj and the two STLs of the YCB set). The result of a
// closed scan is then a closed 2-manifold. Vertices are kept as they are (indices unchanged);
// kept_triangles (when non-null) receives, for each kept triangle, its index in the input.
[[nodiscard]] TriangleMesh clean_mesh(const TriangleMesh& mesh, CleanStats* stats = nullptr,
                                      std::vector<int>* kept_triangles = nullptr);

// One line for logs, e.g. "16384 triangles, 8194 vertices, watertight, volume 2.173e-03 m^3, ...".
[[nodiscard]] std::string describe(const MeshReport& report);

// A closed, outward-oriented prism: polygon_ccw (x, y in m, a simple polygon, no repeated closing
// vertex) extruded from z = 0 to z = height_m. A clockwise polygon is reversed first. Caps are
// triangulated by ear clipping (any simple polygon); each side face is two triangles. Returns an
// empty mesh for fewer than 3 vertices, a zero-area polygon, height <= 0 or non-finite input.
// Vertices: bottom ring 0..n-1, top ring n..2n-1.
[[nodiscard]] TriangleMesh prism_mesh(std::span<const Eigen::Vector2d> polygon_ccw,
                                      double height_m);

struct WriteResult {
  bool ok = false;
  std::string message;  // names the file; empty when ok
};

// Binary STL (80-byte header, little-endian float32 normals and vertices). float32 rounds each
// coordinate by at most half an ulp: 2^-30 m ~ 9.3e-10 m for |x| < 2^-5 m = 3.1 cm.
[[nodiscard]] WriteResult write_stl(const TriangleMesh& mesh, const std::filesystem::path& path);

}  // namespace graspkit::geometry
