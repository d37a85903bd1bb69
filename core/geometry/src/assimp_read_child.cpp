// read_with_assimp in a child process: its result crosses the pipe as a flat record (same
// machine, same build: native byte order and sizes).
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "assimp_read.hpp"
#include "child_process.hpp"

namespace graspkit::geometry {
namespace {

template <typename T>
void put_value(std::string& out, const T& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

std::string encode_read(const AssimpRead& r) {
  std::string out;
  put_value(out, static_cast<std::uint8_t>(r.ok));
  for (int v : {r.imported_vertices, r.dropped_faces, r.mesh_count, r.bad_face})
    put_value(out, static_cast<std::int32_t>(v));
  put_value(out, static_cast<std::int64_t>(r.face_count));
  put_value(out, static_cast<std::uint64_t>(r.problem.size()));
  out += r.problem;
  put_value(out, static_cast<std::uint64_t>(r.raw.vertices_m.size()));
  for (const auto& p : r.raw.vertices_m)
    for (int k = 0; k < 3; ++k) put_value(out, p[k]);
  put_value(out, static_cast<std::uint64_t>(r.raw.triangles.size()));
  for (const auto& t : r.raw.triangles)
    for (int i : t) put_value(out, static_cast<std::int32_t>(i));
  return out;
}

// Reads what encode_read wrote; false if the bytes run out early.
class RecordReader {
 public:
  explicit RecordReader(const std::string& bytes) : bytes_(bytes) {}
  template <typename T>
  bool get(T& v) {
    if (bytes_.size() - at_ < sizeof v) return false;
    std::memcpy(&v, bytes_.data() + at_, sizeof v);
    at_ += sizeof v;
    return true;
  }
  bool get_string(std::string& s, std::uint64_t size) {
    if (bytes_.size() - at_ < size) return false;
    s.assign(bytes_, at_, size);
    at_ += size;
    return true;
  }
  bool has_room_for(std::uint64_t count, std::size_t each) const {
    return count <= (bytes_.size() - at_) / each;
  }
  bool at_end() const { return at_ == bytes_.size(); }

 private:
  const std::string& bytes_;
  std::size_t at_ = 0;
};

bool decode_read(const std::string& bytes, AssimpRead& r) {
  RecordReader in(bytes);
  std::uint8_t ok = 0;
  std::int32_t counts[4];
  std::int64_t faces = 0;
  std::uint64_t size = 0;
  if (!in.get(ok)) return false;
  for (auto& c : counts)
    if (!in.get(c)) return false;
  if (!in.get(faces) || !in.get(size) || !in.get_string(r.problem, size)) return false;
  r.ok = ok != 0;
  r.imported_vertices = counts[0];
  r.dropped_faces = counts[1];
  r.mesh_count = counts[2];
  r.bad_face = counts[3];
  r.face_count = faces;
  if (!in.get(size) || !in.has_room_for(size, 3 * sizeof(double))) return false;
  r.raw.vertices_m.resize(size);
  for (auto& p : r.raw.vertices_m)
    for (int k = 0; k < 3; ++k) in.get(p[k]);
  if (!in.get(size) || !in.has_room_for(size, 3 * sizeof(std::int32_t))) return false;
  r.raw.triangles.resize(size);
  for (auto& t : r.raw.triangles)
    for (int& i : t) {
      std::int32_t v = 0;
      in.get(v);
      i = v;
    }
  return in.at_end();
}

}  // namespace

AssimpRead read_with_assimp_in_child(const std::filesystem::path& path, double timeout_s) {
  const ChildResult child =
      run_in_child([&] { return encode_read(read_with_assimp(path)); }, timeout_s);
  AssimpRead r;
  if (!child.ok) {
    r.problem = "the mesh reader (libassimp, run in a child process) " + child.problem;
    return r;
  }
  if (!decode_read(child.bytes, r)) {
    r = AssimpRead{};
    r.problem = "the mesh reader's result was cut short";
  }
  return r;
}

}  // namespace graspkit::geometry
