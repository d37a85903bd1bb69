#pragma once
// cddlib's double build keeps global state: its constants must be set once before any call, and
// no two calls may run at once. Every cddlib user in graspkit holds a CddSession for the span of
// its cddlib calls, so cone_cdd.cpp and epsilon_cdd.cpp are serialised against each other too
// (`graspkit compare` plans on several threads).
#include <mutex>

namespace graspkit::mechanics {

class CddSession {
 public:
  CddSession();  // sets cddlib's constants on first use, then takes the one cddlib lock

 private:
  std::lock_guard<std::mutex> lock_;
};

}  // namespace graspkit::mechanics
