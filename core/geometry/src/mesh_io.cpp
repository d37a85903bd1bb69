// Mesh import (checks before and after libassimp reads the file), exact welding, binary STL
// output.
#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <system_error>
#include <unordered_map>

#include "assimp_read.hpp"
#include "graspkit/geometry/mesh.hpp"
#include "ply_list_check.hpp"

namespace graspkit::geometry {
namespace {

std::string quoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

MeshLoadResult fail(const std::filesystem::path& path, const std::string& why) {
  MeshLoadResult r;
  r.ok = false;
  r.message = "cannot load mesh " + quoted(path) + ": " + why;
  return r;
}

// Hand-sized objects: a file in mm read as m is 1000 x too large, but 1e30 is a wrong scale,
// and sampling or slicing it fails later with a message that names nothing useful.
constexpr double kMaxExtentM = 100.0;
constexpr std::uintmax_t kMaxMeshBytes = std::uintmax_t{512} << 20;
// A 16 384-triangle scan reads in about 50 ms; the largest file taken (512 MiB) in well under
// this. Past it the reader is stopped, since assimp has looped forever on malformed files.
constexpr double kReaderTimeoutS = 120.0;

// What a PLY header says, read before assimp sees the file: assimp 5.2's PLY reader loops
// forever on some malformed headers (found by tests/fuzz/fuzz_mesh: "element 0 0.04 0" and no
// end_header; "end_header" followed by a vertical tab), so a header that is not well-formed is
// refused here. `faces` is the declared face count: assimp drops some faces without a word, and
// comparing counts is how the loader notices. An ASCII body's list counts are checked too
// (ply_list_check.hpp).
struct PlyHeader {
  bool is_ply = false;
  std::string problem;  // "" when well-formed
  std::optional<long long> faces;
};

PlyHeader read_ply_header(const std::filesystem::path& path) {
  PlyHeader h;
  std::ifstream in(path, std::ios::binary);
  std::string line;
  // assimp takes "ply" in any case as the magic ("pLy" too, a fuzz find that looped as well).
  const auto lower = [](char c) {
    return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  };
  if (!std::getline(in, line) || line.size() < 3 || lower(line[0]) != 'p' ||
      lower(line[1]) != 'l' || lower(line[2]) != 'y')
    return h;
  h.is_ply = true;
  bool ascii = false;
  std::vector<PlyElement> elements;
  for (int n = 2; n < 2000 && std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    // assimp separates header words by spaces and tabs only, and ends a line at \r, \f or \0
    // too: to it "end_header\v0" is one unknown word, so it never finds the end of the header
    // and reads on forever. istringstream splits at every whitespace; refusing other control
    // characters makes both read the same words.
    const auto control = std::find_if(line.begin(), line.end(), [](char c) {
      const auto u = static_cast<unsigned char>(c);
      return u < 0x20 && c != '\t';
    });
    if (control != line.end()) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02x", static_cast<unsigned char>(*control));
      h.problem = "PLY header line " + std::to_string(n) + ": control character " + hex +
                  " (words are separated by spaces or tabs, lines end with a newline)";
      return h;
    }
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "end_header") {
      if (ascii) h.problem = check_ascii_ply_lists(in, n, elements);
      return h;
    }
    if (keyword == "format") {
      std::string format;
      words >> format;
      ascii = format == "ascii";
    } else if (keyword == "property") {
      // "property TYPE NAME" or "property list COUNT_TYPE TYPE NAME", with PLY's types: assimp
      // reads on with a type it does not know (a fuzz input with "property floy" preceded an
      // assimp heap corruption, tests/fuzz/unfixed/).
      std::string type, count_type, value_type, name, extra;
      words >> type;
      PlyProperty property;
      bool well_formed = false;
      if (type == "list") {
        well_formed = (words >> count_type >> value_type >> name) && !(words >> extra) &&
                      ply_type_max(count_type) > 0 && ply_type_max(value_type) > 0;
        property.is_list = true;
        property.max_count = ply_type_max(count_type);
      } else {
        well_formed = (words >> name) && !(words >> extra) && ply_type_max(type) > 0;
      }
      if (!well_formed || elements.empty()) {
        h.problem = "PLY header line " + std::to_string(n) +
                    ": expected 'property TYPE NAME' or 'property list COUNT_TYPE TYPE NAME' "
                    "after an element, with PLY types (char, uchar, short, ushort, int, uint, "
                    "float, double, int8, ..., float64)";
        return h;
      }
      elements.back().properties.push_back(property);
    } else if (keyword == "element") {
      std::string name, count, extra;
      const bool digits = (words >> name >> count) && !(words >> extra) && count.size() < 19 &&
                          count.find_first_not_of("0123456789") == std::string::npos;
      if (!digits) {
        h.problem = "PLY header line " + std::to_string(n) + ": expected 'element NAME COUNT'";
        return h;
      }
      if (name == "face") h.faces = std::stoll(count);
      elements.push_back({name, std::stoll(count), {}});
    } else if (keyword != "property" && keyword != "comment" && keyword != "obj_info") {
      h.problem = "PLY header line " + std::to_string(n) + ": unknown keyword '" +
                  keyword.substr(0, 40) + "'";
      return h;
    }
  }
  h.problem = "the PLY header has no end_header line";
  return h;
}

struct PositionKey {
  std::uint64_t x, y, z;
  bool operator==(const PositionKey&) const = default;
};

std::uint64_t bits_of(double v) {
  if (v == 0.0) v = 0.0;  // -0 and +0 weld
  return std::bit_cast<std::uint64_t>(v);
}

struct PositionHash {
  std::size_t operator()(const PositionKey& k) const noexcept {
    // splitmix-style mixing of the three words
    std::uint64_t h = k.x * 0x9E3779B97F4A7C15ULL;
    h ^= (k.y + 0x632BE59BD9B4E019ULL + (h << 6) + (h >> 2));
    h ^= (k.z + 0x85157AF5ULL + (h << 6) + (h >> 2));
    h ^= h >> 31;
    return static_cast<std::size_t>(h * 0xBF58476D1CE4E5B9ULL);
  }
};

}  // namespace

TriangleMesh weld_exact(const TriangleMesh& mesh) {
  TriangleMesh out;
  const std::size_t n = mesh.vertices_m.size();
  std::vector<int> remap(n, -1);
  std::vector<char> used(n, 0);
  for (const auto& t : mesh.triangles)
    for (int i : t)
      if (i >= 0 && static_cast<std::size_t>(i) < n) used[static_cast<std::size_t>(i)] = 1;
  std::unordered_map<PositionKey, int, PositionHash> index;
  index.reserve(n);
  out.vertices_m.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!used[i]) continue;
    const Eigen::Vector3d& p = mesh.vertices_m[i];
    const PositionKey key{bits_of(p.x()), bits_of(p.y()), bits_of(p.z())};
    auto [it, inserted] = index.try_emplace(key, static_cast<int>(out.vertices_m.size()));
    if (inserted) out.vertices_m.push_back(p);
    remap[i] = it->second;
  }
  out.triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    std::array<int, 3> r{};
    bool valid = true;
    for (int k = 0; k < 3; ++k) {
      const int i = t[static_cast<std::size_t>(k)];
      if (i < 0 || static_cast<std::size_t>(i) >= n) {
        valid = false;
        break;
      }
      r[static_cast<std::size_t>(k)] = remap[static_cast<std::size_t>(i)];
    }
    if (valid) out.triangles.push_back(r);
  }
  return out;
}

void transform_mesh(TriangleMesh& mesh, const Eigen::Isometry3d& X) {
  for (auto& p : mesh.vertices_m) p = X * p;
}

MeshLoadResult load_mesh(const std::filesystem::path& path, double scale,
                         const Eigen::Isometry3d& X_OM, MeshReader reader) {
  if (!std::isfinite(scale) || scale <= 0.0) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", scale);
    return fail(path, std::string("scale must be finite and > 0, got ") + buf);
  }
  if (!X_OM.matrix().allFinite()) return fail(path, "the pose X_OM is not finite");
  std::error_code ec;
  // Checked before opening: opening a FIFO blocks, a device never ends.
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) return fail(path, "no such file");
  if (std::filesystem::is_directory(status)) return fail(path, "is a directory");
  if (!std::filesystem::is_regular_file(status))
    return fail(path, "not a regular file (a device, FIFO or socket)");
  if (std::filesystem::file_size(path, ec) > kMaxMeshBytes && !ec)
    return fail(path, "larger than 512 MiB, the largest mesh graspkit reads");
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) return fail(path, "cannot open the file for reading");
  }
  if (std::filesystem::file_size(path, ec) == 0 && !ec) return fail(path, "the file is empty");

  const PlyHeader ply = read_ply_header(path);
  if (!ply.problem.empty()) return fail(path, ply.problem);

  AssimpRead info = reader == MeshReader::in_process
                        ? read_with_assimp(path)
                        : read_with_assimp_cached(path, kReaderTimeoutS);
  if (!info.ok) return fail(path, info.problem);
  TriangleMesh& raw = info.raw;
  if (info.bad_face >= 0) {
    return fail(path, "face " + std::to_string(info.bad_face) +
                          " names a vertex index out of range (the file has " +
                          std::to_string(info.imported_vertices) + " vertices)");
  }
  if (raw.triangles.empty())
    return fail(path, "the file holds no triangle (" + std::to_string(info.dropped_faces) +
                          " point/line faces, " + std::to_string(info.imported_vertices) +
                          " vertices)");
  for (std::size_t i = 0; i < raw.vertices_m.size(); ++i) {
    if (!raw.vertices_m[i].allFinite())
      return fail(path, "vertex " + std::to_string(i) + " has a coordinate that is not finite");
  }
  if (const auto declared = ply.faces) {
    if (info.face_count < *declared) {
      return fail(path, "the header declares " + std::to_string(*declared) + " faces but " +
                            std::to_string(*declared - info.face_count) +
                            " were dropped on reading (a vertex index out of range, or a "
                            "malformed face)");
    }
  }

  MeshLoadResult r;
  r.ok = true;
  r.imported_vertices = info.imported_vertices;
  r.dropped_faces = info.dropped_faces;
  r.mesh_count = info.mesh_count;
  r.mesh = weld_exact(raw);
  double extent = 0.0;
  for (auto& p : r.mesh.vertices_m) {
    extent = std::max(extent, scale * p.cwiseAbs().maxCoeff());
    p = X_OM * (scale * p);
  }
  if (!(extent <= kMaxExtentM)) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "scaled by %g it reaches %.3g m from its origin; objects are at most %g m "
                  "(check the scale: mm are 0.001)",
                  scale, extent, kMaxExtentM);
    return fail(path, buf);
  }
  return r;
}

WriteResult write_stl(const TriangleMesh& mesh, const std::filesystem::path& path) {
  WriteResult r;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) {
    r.message = "cannot write STL " + quoted(path) + ": cannot open the file for writing";
    return r;
  }
  static_assert(std::endian::native == std::endian::little, "binary STL is little-endian");
  char header[80] = {};
  std::strncpy(header, "graspkit binary STL", sizeof header - 1);
  out.write(header, sizeof header);
  const auto count = static_cast<std::uint32_t>(mesh.triangles.size());
  out.write(reinterpret_cast<const char*>(&count), sizeof count);
  const std::size_t nv = mesh.vertices_m.size();
  for (const auto& t : mesh.triangles) {
    for (int i : t)
      if (i < 0 || static_cast<std::size_t>(i) >= nv) {
        r.message = "cannot write STL " + quoted(path) + ": a triangle index is out of range";
        return r;
      }
    const Eigen::Vector3d& a = mesh.vertices_m[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d& b = mesh.vertices_m[static_cast<std::size_t>(t[1])];
    const Eigen::Vector3d& c = mesh.vertices_m[static_cast<std::size_t>(t[2])];
    Eigen::Vector3d n = (b - a).cross(c - a);
    const double len = n.norm();
    if (len > 0.0) n /= len;
    float rec[12];
    for (int k = 0; k < 3; ++k) {
      rec[k] = static_cast<float>(n[k]);
      rec[3 + k] = static_cast<float>(a[k]);
      rec[6 + k] = static_cast<float>(b[k]);
      rec[9 + k] = static_cast<float>(c[k]);
    }
    out.write(reinterpret_cast<const char*>(rec), sizeof rec);
    const std::uint16_t attr = 0;
    out.write(reinterpret_cast<const char*>(&attr), sizeof attr);
  }
  out.flush();
  if (!out) {
    r.message = "cannot write STL " + quoted(path) + ": write failed";
    return r;
  }
  r.ok = true;
  return r;
}

}  // namespace graspkit::geometry
