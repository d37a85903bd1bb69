#pragma once
// A check on an ASCII PLY's body that assimp 5.2.5 does not make, run before assimp reads the
// file: assimp sizes each list (a face's vertex indices) by the count written in the file,
// without comparing it with the count's declared type or the values that follow, so a
// 320-byte file with the count 1111111111111111111111111111110 made it allocate 26 GB (found
// by tests/fuzz/fuzz_mesh).
#include <cstdint>
#include <istream>
#include <string>
#include <vector>

namespace graspkit::geometry {

struct PlyProperty {
  bool is_list = false;
  std::uint64_t max_count = 0;  // for a list: the largest count its count type holds
};

struct PlyElement {
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> properties;
};

// The largest value of a PLY count type ("uchar", "int32", ...); 0 for an unknown name.
std::uint64_t ply_type_max(const std::string& type);

// Reads the body from `body` (just past end_header, whose line number is `header_lines`): one
// line per element instance, in the declared order. Returns "" or the first problem, e.g.
// "PLY line 12: a list of 1111... values, but the line holds only 1 more". Values that are not
// numbers are left to assimp, which reports them itself.
std::string check_ascii_ply_lists(std::istream& body, int header_lines,
                                  const std::vector<PlyElement>& elements);

}  // namespace graspkit::geometry
