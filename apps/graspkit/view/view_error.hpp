#pragma once
// A RESULT that `graspkit view` cannot show: not a graspkit result, a run folder without its CSV,
// a CSV with a bad row. The message names the file (and the key, line or byte); the command
// prints it and exits 1 without writing anything.
#include <stdexcept>

namespace graspkit::view {

class ViewInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace graspkit::view
