#include "graspkit/params.hpp"

namespace graspkit {

const char* to_string(ParamType type) {
  switch (type) {
    case ParamType::kBool: return "bool";
    case ParamType::kInt: return "int";
    case ParamType::kDouble: return "double";
    case ParamType::kString: return "string";
    case ParamType::kVector: return "vector";
    case ParamType::kMatrix: return "matrix";
  }
  return "?";
}

ParamError::ParamError(std::string key, const std::string& message)
    : std::runtime_error(message), key_(std::move(key)) {}

void Params::set(std::string name, ParamValue value) {
  values_.insert_or_assign(std::move(name), std::move(value));
}

bool Params::has(std::string_view name) const { return values_.find(name) != values_.end(); }

const ParamValue& Params::at(std::string_view name) const {
  auto it = values_.find(name);
  if (it == values_.end()) {
    throw ParamError(std::string(name), "parameter '" + std::string(name) + "' is not set");
  }
  return it->second;
}

namespace {
template <class T>
const T& get_as(const ParamValue& value, std::string_view name, const char* wanted) {
  if (const T* v = std::get_if<T>(&value)) return *v;
  throw ParamError(std::string(name),
                   "parameter '" + std::string(name) + "' is not a " + wanted);
}
}  // namespace

bool Params::get_bool(std::string_view name) const { return get_as<bool>(at(name), name, "bool"); }
std::int64_t Params::get_int(std::string_view name) const {
  return get_as<std::int64_t>(at(name), name, "int");
}
double Params::get_double(std::string_view name) const {
  const ParamValue& value = at(name);
  if (const auto* i = std::get_if<std::int64_t>(&value)) return static_cast<double>(*i);
  return get_as<double>(value, name, "double");
}
const std::string& Params::get_string(std::string_view name) const {
  return get_as<std::string>(at(name), name, "string");
}
const std::vector<double>& Params::get_vector(std::string_view name) const {
  return get_as<std::vector<double>>(at(name), name, "vector");
}
const ParamMatrix& Params::get_matrix(std::string_view name) const {
  return get_as<ParamMatrix>(at(name), name, "matrix");
}

}  // namespace graspkit
