#include "graspkit/herkulex/transport.hpp"

#include "graspkit/herkulex/codec.hpp"

namespace graspkit::herkulex {

Transport::~Transport() = default;

void DryRunTransport::write_all(std::span<const std::uint8_t> bytes) {
  std::fprintf(out_, "%s%s\n", prefix_.c_str(), to_hex(bytes).c_str());
  std::fflush(out_);
}

}  // namespace graspkit::herkulex
