#pragma once
// Null-safe reads of the result documents (plan.json, run.json) that the view's panels and
// scenes walk: a key or an index that is absent gives nullptr or null, never an exception,
// because a page shows what a result has and leaves out what it does not.
#include <cstddef>
#include <nlohmann/json.hpp>

namespace graspkit::view {

// The member `key` of an object, or nullptr when j is not an object, has no such key or holds
// null there.
inline const nlohmann::json* child(const nlohmann::json& j, const char* key) {
  if (!j.is_object()) return nullptr;
  const auto it = j.find(key);
  return it == j.end() || it->is_null() ? nullptr : &*it;
}

// Element i of an array, or null when there is no array or no element i.
inline nlohmann::json at(const nlohmann::json* array, std::size_t i) {
  return array && array->is_array() && i < array->size() ? (*array)[i] : nlohmann::json();
}

}  // namespace graspkit::view
