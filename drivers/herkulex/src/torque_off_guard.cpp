#include "graspkit/herkulex/torque_off_guard.hpp"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <mutex>
#include <stdexcept>

#include "graspkit/herkulex/codec.hpp"

namespace graspkit::herkulex {
namespace {

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT};
constexpr std::size_t kSignalCount = sizeof kSignals / sizeof kSignals[0];

struct Slot {
  std::atomic<int> fd{-1};
  std::atomic<bool> taken{false};
  std::size_t len = 0;
  std::uint8_t bytes[TorqueOffGuard::kMaxBytes];
};

// Static storage, zero-initialised: the handler touches nothing that could be half-built.
Slot g_slots[TorqueOffGuard::kSlots];
struct sigaction g_previous[kSignalCount];
std::mutex g_install_mutex;  // arm/disarm only, never in the handler
int g_armed = 0;
std::atomic<int> g_fired_signal{0};  // the last signal the handler turned torque off for
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void on_fatal_signal(int sig) {
  const int saved_errno = errno;
  g_fired_signal.store(sig);
  for (Slot& s : g_slots) {
    const int fd = s.fd.load(std::memory_order_acquire);
    if (fd < 0) continue;
    std::size_t done = 0;
    while (done < s.len) {
      const ssize_t n = ::write(fd, s.bytes + done, s.len - done);
      if (n > 0) {
        done += static_cast<std::size_t>(n);
      } else if (n < 0 && errno == EINTR) {
        continue;
      } else {
        break;  // EAGAIN on a full buffer: give up rather than spin inside a handler
      }
    }
  }
  for (std::size_t i = 0; i < kSignalCount; ++i) {
    if (kSignals[i] == sig) sigaction(sig, &g_previous[i], nullptr);
  }
  errno = saved_errno;
  raise(sig);  // blocked until this handler returns, then handled the previous way
}

void install() {
  struct sigaction sa {};
  sa.sa_handler = on_fatal_signal;
  sigemptyset(&sa.sa_mask);
  for (int s : kSignals) sigaddset(&sa.sa_mask, s);
  sa.sa_flags = SA_RESTART;
  for (std::size_t i = 0; i < kSignalCount; ++i) sigaction(kSignals[i], &sa, &g_previous[i]);
}

void uninstall() {
  for (std::size_t i = 0; i < kSignalCount; ++i) {
    struct sigaction current {};
    sigaction(kSignals[i], nullptr, &current);
    // Only put back what we replaced: a host that installed its own handler since keeps it.
    if (current.sa_handler == on_fatal_signal) sigaction(kSignals[i], &g_previous[i], nullptr);
  }
}

}  // namespace

void TorqueOffGuard::arm(int fd, const Bytes& packets) {
  if (packets.size() > kMaxBytes) {
    throw std::runtime_error("torque-off guard: " + std::to_string(packets.size()) +
                             " bytes of packets do not fit " + std::to_string(kMaxBytes));
  }
  disarm();
  g_fired_signal.store(0);
  for (std::size_t i = 0; i < kSlots; ++i) {
    bool expected = false;
    if (!g_slots[i].taken.compare_exchange_strong(expected, true)) continue;
    std::memcpy(g_slots[i].bytes, packets.data(), packets.size());
    g_slots[i].len = packets.size();
    {
      std::lock_guard lock(g_install_mutex);
      if (g_armed++ == 0) install();
    }
    g_slots[i].fd.store(fd, std::memory_order_release);
    slot_ = static_cast<int>(i);
    return;
  }
  throw std::runtime_error("torque-off guard: all " + std::to_string(kSlots) + " slots in use");
}

void TorqueOffGuard::disarm() noexcept {
  if (slot_ < 0) return;
  Slot& s = g_slots[slot_];
  s.fd.store(-1, std::memory_order_release);
  {
    std::lock_guard lock(g_install_mutex);
    if (--g_armed == 0) uninstall();
  }
  s.taken.store(false);
  slot_ = -1;
}

int TorqueOffGuard::fired_signal() noexcept { return g_fired_signal.load(); }

Bytes torque_off_packets(const std::vector<std::uint8_t>& ids) {
  Bytes out = encode_torque(kBroadcastId, kTorqueFree);
  for (std::uint8_t id : ids) {
    const Bytes p = encode_torque(id, kTorqueFree);
    out.insert(out.end(), p.begin(), p.end());
  }
  return out;
}

}  // namespace graspkit::herkulex
