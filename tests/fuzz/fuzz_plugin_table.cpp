// The plugin table validator: a table built from the input bytes with any mix of null and
// dangling-free pointers, counts and parameter declarations. The validator must answer without
// reading past what the counts it accepts promise (ASan checks that), and a table it accepts
// must be safe to turn into ClassInfo (what the loader does next).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "graspkit/host/manifest.hpp"
#include "plugin_table_check.hpp"

namespace {

struct Reader {
  const std::uint8_t* data;
  std::size_t size;
  std::size_t at = 0;
  std::uint8_t byte() { return at < size ? data[at++] : 0; }
};

void* create(const graspkit::Params&) { return nullptr; }
void destroy(void*) {}

const char* kNames[] = {nullptr, "", "a", "b", "graspkit.ContactSelector"};
const double kBounds[] = {0.0,
                          1.0,
                          -1.0,
                          std::numeric_limits<double>::infinity(),
                          -std::numeric_limits<double>::infinity(),
                          std::numeric_limits<double>::quiet_NaN()};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Reader in{data, size};
  const std::size_t real_rows = in.byte() % 6;
  std::vector<graspkit::ClassRow> rows(real_rows);
  std::vector<std::vector<graspkit::ParamDecl>> params(real_rows);
  for (std::size_t i = 0; i < real_rows; ++i) {
    const std::uint8_t flags = in.byte();
    const std::size_t real_params = in.byte() % 5;
    for (std::size_t j = 0; j < real_params; ++j) {
      graspkit::ParamDecl d;
      d.name = kNames[in.byte() % 5];
      d.type = static_cast<graspkit::ParamType>(in.byte() % 8);  // 6 and 7 are not types
      d.min = kBounds[in.byte() % 6];
      d.max = kBounds[in.byte() % 6];
      params[i].push_back(d);
    }
    graspkit::ClassRow& r = rows[i];
    r.name = kNames[in.byte() % 5];
    r.interface_name = kNames[in.byte() % 5];
    r.description = (flags & 1) ? "d" : nullptr;
    r.create = (flags & 2) ? create : nullptr;
    r.destroy = (flags & 4) ? destroy : nullptr;
    r.params = (flags & 8) && real_params ? params[i].data() : nullptr;
    // The declared count may exceed what is there only when the pointer is null: a count over
    // real memory is the one thing no validator can check (the table is trusted that far).
    r.param_count = r.params ? real_params : (flags & 16 ? in.byte() : 0);
  }
  graspkit::PluginTable table{graspkit::kPluginAbi, "tag", nullptr, 0, nullptr};
  const std::uint8_t table_flags = in.byte();
  table.classes = (table_flags & 1) && real_rows ? rows.data() : nullptr;
  table.class_count = table.classes ? real_rows : (table_flags & 2 ? in.byte() : 0);
  if (table_flags & 4) table.class_count = table.classes ? real_rows : std::size_t{1} << 40;
  if (graspkit::plugin_table_problem(table).empty()) {
    for (std::size_t i = 0; i < table.class_count; ++i) {
      (void)graspkit::ClassInfo::from_row(table.classes[i]);
    }
  }
  return 0;
}
