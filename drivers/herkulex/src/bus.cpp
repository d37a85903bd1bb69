#include "graspkit/herkulex/bus.hpp"

#include <array>

namespace graspkit::herkulex {

Bus::Bus(std::unique_ptr<Transport> transport, BusOptions options)
    : transport_(std::move(transport)), options_(options) {
  dry_run_ = dynamic_cast<DryRunTransport*>(transport_.get()) != nullptr;
}

void Bus::note(std::string event) {
  stats_.events.push_back(std::move(event));
  while (stats_.events.size() > BusStats::kMaxEvents) stats_.events.pop_front();
}

void Bus::send(std::span<const std::uint8_t> packet) {
  transport_->write_all(packet);
  ++stats_.packets_sent;
  stats_.bytes_sent += packet.size();
}

void Bus::take_events(std::uint8_t id, Cmd request, std::uint8_t addr, std::uint8_t len,
                      std::optional<Ack>& found) {
  while (auto e = parser_.next()) {
    if (e->kind == ParseEvent::Kind::kDiscarded) {
      stats_.discarded_bytes += e->discarded;
      note("discarded " + e->reason);
      continue;
    }
    if (found) {
      ++stats_.unexpected_packets;
      note("extra packet after the answer from id " + std::to_string(e->packet.id));
      continue;
    }
    std::string why;
    if (auto ack = decode_ack(e->packet, id, request, &why, addr, len)) {
      ++stats_.acks;
      found = std::move(ack);
    } else {
      ++stats_.unexpected_packets;
      note("ignored packet: " + why);
    }
  }
}

std::optional<Ack> Bus::transact(std::span<const std::uint8_t> packet, std::uint8_t id, Cmd request,
                                 bool retry, std::uint8_t addr, std::uint8_t len) {
  const int attempts = retry ? 1 + options_.retries : 1;
  std::array<std::uint8_t, 256> buf{};
  for (int attempt = 1; attempt <= attempts; ++attempt) {
    // Anything still in the pipe answers an earlier request: it must not pass for this answer.
    if (const std::size_t stale = transport_->drain_input(); stale > 0) {
      stats_.discarded_bytes += stale;
      note("dropped " + std::to_string(stale) + " stale byte(s) before " + to_string(request) +
           " to id " + std::to_string(id));
    }
    parser_.clear();
    if (attempt > 1) ++stats_.retries;
    send(packet);
    if (dry_run_) return std::nullopt;
    std::optional<Ack> found;
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(options_.timeout_s);
    while (!found) {
      const double left =
          std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
      if (left <= 0) break;
      const std::size_t n = transport_->read_some(buf, left);
      if (n == 0) continue;
      parser_.feed(std::span<const std::uint8_t>(buf.data(), n));
      take_events(id, request, addr, len, found);
    }
    if (found) return found;
    while (auto e = parser_.expire()) {
      stats_.discarded_bytes += e->discarded;
      note("discarded " + e->reason);
      take_events(id, request, addr, len, found);
      if (found) return found;
    }
    ++stats_.timeouts;
    note("no answer from id " + std::to_string(id) + " to " + to_string(request) + " (attempt " +
         std::to_string(attempt) + "/" + std::to_string(attempts) + ", " +
         std::to_string(static_cast<int>(options_.timeout_s * 1000 + 0.5)) + " ms)");
  }
  ++stats_.failed_requests;
  return std::nullopt;
}

std::optional<Status> Bus::stat(std::uint8_t id, bool retry) {
  const Bytes p = encode_stat(id);
  auto ack = transact(p, id, Cmd::kStat, retry);
  if (!ack) return std::nullopt;
  return Status{ack->status_error, ack->status_detail};
}

std::optional<Ack> Bus::ram_read(std::uint8_t id, std::uint8_t addr, std::uint8_t len) {
  const Bytes p = encode_ram_read(id, addr, len);
  return transact(p, id, Cmd::kRamRead, true, addr, len);
}

std::optional<Ack> Bus::eep_read(std::uint8_t id, std::uint8_t addr, std::uint8_t len) {
  const Bytes p = encode_eep_read(id, addr, len);
  return transact(p, id, Cmd::kEepRead, true, addr, len);
}

}  // namespace graspkit::herkulex
