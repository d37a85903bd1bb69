#pragma once
// Binding a YAML mapping to declared parameters: every key must be declared (did-you-mean on a
// misspelling), every value must have the declared type and lie in the declared range, every
// required parameter must be present; defaults fill the rest. Errors are ConfigErrors pointing
// at the offending key's line and column.
#include <yaml-cpp/yaml.h>

#include <span>
#include <string>
#include <vector>

#include "graspkit/config/config.hpp"
#include "graspkit/host/manifest.hpp"
#include "graspkit/params.hpp"

namespace graspkit {

// `node` may be undefined or null (no `with:` block): then only defaults apply.
Params bind_params(const std::vector<ParamInfo>& declared, const YAML::Node& node,
                   const Config& config, const std::string& key_path);

std::vector<ParamInfo> param_infos(std::span<const ParamDecl> decls);

// Parses a declaration's default text; throws std::invalid_argument if it does not fit the type
// (a defect in the plugin, reported by `graspkit plugins show` and the loader tests).
ParamValue parse_default(const ParamInfo& param);

// The value as YAML-ish text for tables ("true", "0.5", "[1, 2]").
std::string format_value(const ParamValue& value);

}  // namespace graspkit
