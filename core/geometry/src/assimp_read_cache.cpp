// The child-process reads kept for the life of the process (mesh.hpp, MeshReader: why).
#include <algorithm>
#include <atomic>
#include <deque>
#include <mutex>
#include <system_error>

#include "assimp_read.hpp"
#include "child_process.hpp"

namespace graspkit::geometry {
namespace {

constexpr std::size_t kMaxCachedReads = 16;

struct CachedRead {
  std::string path;  // canonical
  std::uintmax_t size = 0;
  std::filesystem::file_time_type modified;
  AssimpRead read;
};

std::mutex cache_mutex;
std::deque<CachedRead> cache;  // oldest first
std::atomic<std::size_t> cache_hits{0};

// The file's identity; false if it cannot be had (then nothing is cached for it).
bool identify(const std::filesystem::path& path, CachedRead& id) {
  std::error_code ec;
  const std::filesystem::path canonical = std::filesystem::canonical(path, ec);
  if (ec) return false;
  id.size = std::filesystem::file_size(canonical, ec);
  if (ec) return false;
  id.modified = std::filesystem::last_write_time(canonical, ec);
  if (ec) return false;
  id.path = canonical.string();
  return true;
}

}  // namespace

AssimpRead read_with_assimp_cached(const std::filesystem::path& path, double timeout_s) {
  CachedRead id;
  const bool identified = identify(path, id);
  if (identified) {
    const std::lock_guard<std::mutex> lock(cache_mutex);
    const auto hit = std::find_if(cache.begin(), cache.end(), [&](const CachedRead& c) {
      return c.path == id.path && c.size == id.size && c.modified == id.modified;
    });
    if (hit != cache.end()) {
      cache_hits.fetch_add(1);
      return hit->read;
    }
  }
  AssimpRead read = read_with_assimp_in_child(path, timeout_s);
  // A failure is not kept: a timeout on a loaded machine may pass the next time.
  if (identified && read.ok) {
    const std::lock_guard<std::mutex> lock(cache_mutex);
    std::erase_if(cache, [&](const CachedRead& c) { return c.path == id.path; });
    if (cache.size() >= kMaxCachedReads) cache.pop_front();
    id.read = read;
    cache.push_back(std::move(id));
  }
  return read;
}

MeshReaderStats mesh_reader_stats() {
  const ChildCounts children = child_counts();
  return {children.started, children.while_multithreaded, cache_hits.load()};
}

}  // namespace graspkit::geometry
