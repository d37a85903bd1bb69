#include "graspkit/host/manifest.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "graspkit/config/config.hpp"
#include "graspkit/config/yaml_structure.hpp"
#include "graspkit/host/plugin_error.hpp"

namespace graspkit {
namespace fs = std::filesystem;

ParamInfo ParamInfo::from_decl(const ParamDecl& decl) {
  ParamInfo info;
  info.name = decl.name ? decl.name : "";
  info.type = decl.type;
  if (decl.default_yaml) info.default_yaml = decl.default_yaml;
  info.unit = decl.unit ? decl.unit : "";
  info.min = decl.min;
  info.max = decl.max;
  info.choices = decl.choices ? decl.choices : "";
  info.doc = decl.doc ? decl.doc : "";
  return info;
}

ClassInfo ClassInfo::from_row(const ClassRow& row) {
  ClassInfo info;
  info.name = row.name ? row.name : "";
  info.interface_name = row.interface_name ? row.interface_name : "";
  info.version_major = row.version_major;
  info.version_minor = row.version_minor;
  info.description = row.description ? row.description : "";
  for (std::size_t i = 0; i < row.param_count; ++i) {
    info.params.push_back(ParamInfo::from_decl(row.params[i]));
  }
  return info;
}

OutputInfo OutputInfo::from_decl(const OutputDecl& decl) {
  OutputInfo info;
  info.name = decl.name ? decl.name : "";
  info.kind = decl.kind;
  info.unit = decl.unit ? decl.unit : "";
  info.doc = decl.doc ? decl.doc : "";
  info.primary = decl.primary;
  info.better = decl.better;
  return info;
}

const ClassOutputs* table_outputs(const PluginTable& table, std::size_t row) {
  // ABI 1 tables end before class_outputs: reading it would read past the plugin's table.
  if (table.abi < 2 || table.class_outputs == nullptr) return nullptr;
  const ClassOutputs& outputs = table.class_outputs[row];
  return outputs.count > 0 ? &outputs : nullptr;
}

ClassInfo ClassInfo::from_table(const PluginTable& table, std::size_t row) {
  ClassInfo info = from_row(table.classes[row]);
  if (const ClassOutputs* outputs = table_outputs(table, row)) {
    for (std::size_t i = 0; i < outputs->count; ++i) {
      info.outputs.push_back(OutputInfo::from_decl(outputs->outputs[i]));
    }
  }
  return info;
}

const OutputInfo* find_output(const std::vector<OutputInfo>& outputs, const std::string& name,
                              OutputKind kind) {
  for (const OutputInfo& o : outputs) {
    if (o.name == name && o.kind == kind) return &o;
  }
  return nullptr;
}

std::string output_unit(const std::vector<OutputInfo>& outputs, const std::string& name,
                        OutputKind kind) {
  const OutputInfo* o = find_output(outputs, name, kind);
  return o ? o->unit : "?";
}

const OutputInfo* primary_output(const std::vector<OutputInfo>& outputs) {
  for (const OutputInfo& o : outputs) {
    if (o.primary) return &o;
  }
  return nullptr;
}

const char* to_string(OutputKind kind) {
  return kind == OutputKind::kPerContact ? "per_contact" : "scalar";
}

const char* to_string(Better better) {
  switch (better) {
    case Better::kLarger:
      return "larger";
    case Better::kSmaller:
      return "smaller";
    case Better::kNone:
      break;
  }
  return "none";
}

std::optional<OutputKind> output_kind_from_string(const std::string& text) {
  for (OutputKind k : {OutputKind::kScalar, OutputKind::kPerContact}) {
    if (text == to_string(k)) return k;
  }
  return std::nullopt;
}

std::optional<Better> better_from_string(const std::string& text) {
  for (Better b : {Better::kNone, Better::kLarger, Better::kSmaller}) {
    if (text == to_string(b)) return b;
  }
  return std::nullopt;
}

std::optional<ParamType> param_type_from_string(const std::string& text) {
  for (ParamType t : {ParamType::kBool, ParamType::kInt, ParamType::kDouble, ParamType::kString,
                      ParamType::kVector, ParamType::kMatrix}) {
    if (text == to_string(t)) return t;
  }
  return std::nullopt;
}

namespace {

[[noreturn]] void bad(const fs::path& path, const YAML::Node& node, const std::string& what) {
  std::ostringstream out;
  out << path.string();
  if (node.IsDefined() && node.Mark().line >= 0) {
    out << ":" << node.Mark().line + 1 << ":" << node.Mark().column + 1;
  }
  out << ": malformed plugin manifest: " << what;
  throw PluginError(PluginError::Kind::kBadManifest, out.str());
}

YAML::Node require_key(const fs::path& path, const YAML::Node& map, const char* key,
                       const std::string& where) {
  if (!map.IsMap()) bad(path, map, where + " is not a mapping");
  YAML::Node value = map[key];
  if (!value.IsDefined() || value.IsNull()) bad(path, map, where + " has no '" + key + "'");
  return value;
}

template <class T>
T scalar(const fs::path& path, const YAML::Node& node, const std::string& what) {
  if (!node.IsScalar()) bad(path, node, what + " is not a scalar");
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    bad(path, node, what + " has an invalid value '" + node.Scalar() + "'");
  }
}

// An optional scalar text key of a list entry, e.g. a parameter's unit.
void read_text(const fs::path& path, const YAML::Node& entry, const char* key,
               const std::string& where, std::string& out) {
  if (entry[key].IsDefined()) out = scalar<std::string>(path, entry[key], where + "." + key);
}

// The entry's required enumerated key (a parameter's type, an output's kind), parsed by `parse`.
template <class Parse>
auto read_choice(const fs::path& path, const YAML::Node& entry, const char* key,
                 const std::string& where, Parse parse, const std::string& expected) {
  const auto text =
      scalar<std::string>(path, require_key(path, entry, key, where), where + "." + key);
  const auto value = parse(text);
  if (!value) bad(path, entry[key], where + "." + key + " '" + text + "' is not " + expected);
  return *value;
}

// Calls read(entry, where) for each entry of the optional list `key` of a class (parameters,
// outputs); an absent or null key is an empty list.
template <class Read>
void for_each_entry(const fs::path& path, const YAML::Node& c, const char* key,
                    const std::string& where, Read read) {
  const YAML::Node list = c[key];
  if (!list.IsDefined() || list.IsNull()) return;
  if (!list.IsSequence()) bad(path, list, where + "." + key + " is not a list");
  for (std::size_t j = 0; j < list.size(); ++j)
    read(list[j], where + "." + key + "[" + std::to_string(j) + "]");
}

double limit(const fs::path& path, const YAML::Node& node, double fallback,
             const std::string& what) {
  if (!node.IsDefined()) return fallback;
  const double value = scalar<double>(path, node, what);
  if (std::isnan(value)) bad(path, node, what + " is NaN (a range limit is a number or +-.inf)");
  return value;
}

void emit_limit(YAML::Emitter& out, const char* key, double value) {
  out << YAML::Key << key << YAML::Value;
  if (std::isinf(value)) {
    out << (value > 0 ? ".inf" : "-.inf");
  } else {
    out << YAML::Precision(17) << value;
  }
}

}  // namespace

Manifest read_manifest(const fs::path& path) {
  const auto fail = [&](const std::string& why) {
    return PluginError(PluginError::Kind::kBadManifest, path.string() + ": " + why);
  };
  // Checked before opening: a folder or a FIFO named *.plugin.yaml must not stop the listing.
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) throw fail("cannot read manifest (no such file)");
  if (!fs::is_regular_file(status)) throw fail("not a regular file, so not a manifest");
  if (fs::file_size(path, ec) > kMaxManifestBytes && !ec) {
    throw fail("larger than " + std::to_string(kMaxManifestBytes >> 20) + " MiB, not a manifest");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw fail("cannot read manifest");
  std::string text(kMaxManifestBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxManifestBytes) throw fail("grew past the manifest size limit");
  return parse_manifest(text, path);
}

Manifest parse_manifest(const std::string& text, const fs::path& path) {
  YAML::Node root;
  try {
    check_yaml_structure(text, path.string());
  } catch (const ConfigError& e) {
    throw PluginError(PluginError::Kind::kBadManifest,
                      std::string(e.what()) + " (in a plugin manifest)");
  }
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    std::ostringstream out;
    out << path.string() << ":" << e.mark.line + 1 << ":" << e.mark.column + 1
        << ": malformed plugin manifest: " << e.msg;
    throw PluginError(PluginError::Kind::kBadManifest, out.str());
  }
  if (!root.IsMap()) bad(path, root, "the document is not a mapping");
  Manifest manifest;
  manifest.path = path;
  const int format = scalar<int>(path, require_key(path, root, "graspkit_manifest", "manifest"),
                                 "graspkit_manifest");
  if (format != kManifestFormat) {
    bad(path, root["graspkit_manifest"],
        "format " + std::to_string(format) + " (this graspkit reads format " +
            std::to_string(kManifestFormat) + ")");
  }
  const auto library =
      scalar<std::string>(path, require_key(path, root, "library", "manifest"), "library");
  manifest.library_path = fs::absolute(path.parent_path() / library).lexically_normal();
  manifest.abi = scalar<std::uint32_t>(path, require_key(path, root, "abi", "manifest"), "abi");
  manifest.build_tag =
      scalar<std::string>(path, require_key(path, root, "build_tag", "manifest"), "build_tag");
  const YAML::Node classes = require_key(path, root, "classes", "manifest");
  if (!classes.IsSequence()) bad(path, classes, "'classes' is not a list");
  for (std::size_t i = 0; i < classes.size(); ++i) {
    const YAML::Node c = classes[i];
    const std::string where = "classes[" + std::to_string(i) + "]";
    ClassInfo info;
    info.name = scalar<std::string>(path, require_key(path, c, "name", where), where + ".name");
    info.interface_name =
        scalar<std::string>(path, require_key(path, c, "interface", where), where + ".interface");
    info.version_major = scalar<unsigned>(path, require_key(path, c, "version_major", where),
                                          where + ".version_major");
    info.version_minor = scalar<unsigned>(path, require_key(path, c, "version_minor", where),
                                          where + ".version_minor");
    if (c["description"].IsDefined()) {
      info.description = scalar<std::string>(path, c["description"], where + ".description");
    }
    for_each_entry(path, c, "parameters", where, [&](const YAML::Node& p, const std::string& pw) {
      ParamInfo param;
      param.name = scalar<std::string>(path, require_key(path, p, "name", pw), pw + ".name");
      param.type = read_choice(path, p, "type", pw, param_type_from_string, "a parameter type");
      if (p["default"].IsDefined() && !p["default"].IsNull()) {
        param.default_yaml = scalar<std::string>(path, p["default"], pw + ".default");
      }
      read_text(path, p, "unit", pw, param.unit);
      param.min = limit(path, p["min"], -kNoLimit, pw + ".min");
      param.max = limit(path, p["max"], kNoLimit, pw + ".max");
      read_text(path, p, "choices", pw, param.choices);
      read_text(path, p, "doc", pw, param.doc);
      info.params.push_back(std::move(param));
    });
    // Optional (IndexEvaluator 1.2): manifests of classes without outputs have no key.
    for_each_entry(path, c, "outputs", where, [&](const YAML::Node& o, const std::string& ow) {
      OutputInfo output;
      output.name = scalar<std::string>(path, require_key(path, o, "name", ow), ow + ".name");
      output.kind = read_choice(path, o, "kind", ow, output_kind_from_string, "scalar|per_contact");
      read_text(path, o, "unit", ow, output.unit);
      read_text(path, o, "doc", ow, output.doc);
      if (o["primary"].IsDefined())
        output.primary = scalar<bool>(path, o["primary"], ow + ".primary");
      if (o["better"].IsDefined()) {
        const auto text = scalar<std::string>(path, o["better"], ow + ".better");
        const auto better = better_from_string(text);
        if (!better)
          bad(path, o["better"], ow + ".better '" + text + "' is not none|larger|smaller");
        output.better = *better;
      }
      info.outputs.push_back(std::move(output));
    });
    manifest.classes.push_back(std::move(info));
  }
  return manifest;
}

std::string manifest_text(const PluginTable& table, const std::string& library_file) {
  YAML::Emitter out;
  out << YAML::Comment("Generated by `graspkit plugins manifest` from the library's table.");
  out << YAML::BeginMap;
  out << YAML::Key << "graspkit_manifest" << YAML::Value << kManifestFormat;
  out << YAML::Key << "library" << YAML::Value << library_file;
  out << YAML::Key << "abi" << YAML::Value << table.abi;
  out << YAML::Key << "build_tag" << YAML::Value << YAML::DoubleQuoted << table.build_tag;
  out << YAML::Key << "classes" << YAML::Value << YAML::BeginSeq;
  for (std::size_t i = 0; i < table.class_count; ++i) {
    const ClassInfo info = ClassInfo::from_table(table, i);
    out << YAML::BeginMap;
    out << YAML::Key << "name" << YAML::Value << info.name;
    out << YAML::Key << "interface" << YAML::Value << info.interface_name;
    out << YAML::Key << "version_major" << YAML::Value << info.version_major;
    out << YAML::Key << "version_minor" << YAML::Value << info.version_minor;
    out << YAML::Key << "description" << YAML::Value << YAML::DoubleQuoted << info.description;
    out << YAML::Key << "parameters" << YAML::Value << YAML::BeginSeq;
    for (const ParamInfo& p : info.params) {
      out << YAML::BeginMap;
      out << YAML::Key << "name" << YAML::Value << p.name;
      out << YAML::Key << "type" << YAML::Value << to_string(p.type);
      if (p.default_yaml) {
        out << YAML::Key << "default" << YAML::Value << YAML::DoubleQuoted << *p.default_yaml;
      }
      out << YAML::Key << "unit" << YAML::Value << YAML::DoubleQuoted << p.unit;
      emit_limit(out, "min", p.min);
      emit_limit(out, "max", p.max);
      out << YAML::Key << "choices" << YAML::Value << YAML::DoubleQuoted << p.choices;
      out << YAML::Key << "doc" << YAML::Value << YAML::DoubleQuoted << p.doc;
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
    if (!info.outputs.empty()) {  // no key without outputs: those manifests read as before
      out << YAML::Key << "outputs" << YAML::Value << YAML::BeginSeq;
      for (const OutputInfo& o : info.outputs) {
        out << YAML::BeginMap;
        out << YAML::Key << "name" << YAML::Value << o.name;
        out << YAML::Key << "kind" << YAML::Value << to_string(o.kind);
        out << YAML::Key << "unit" << YAML::Value << YAML::DoubleQuoted << o.unit;
        out << YAML::Key << "doc" << YAML::Value << YAML::DoubleQuoted << o.doc;
        out << YAML::Key << "primary" << YAML::Value << o.primary;
        out << YAML::Key << "better" << YAML::Value << to_string(o.better);
        out << YAML::EndMap;
      }
      out << YAML::EndSeq;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

std::string manifest_disagreement(const Manifest& manifest, const PluginTable& table) {
  std::ostringstream out;
  if (manifest.abi != table.abi) {
    out << "abi " << manifest.abi << " in the manifest, " << table.abi << " in the library; ";
  }
  if (manifest.build_tag != table.build_tag) {
    out << "build tag '" << manifest.build_tag << "' in the manifest, '" << table.build_tag
        << "' in the library; ";
  }
  std::vector<ClassInfo> in_table;
  for (std::size_t i = 0; i < table.class_count; ++i) {
    in_table.push_back(ClassInfo::from_table(table, i));
  }
  for (const ClassInfo& listed : manifest.classes) {
    auto it = std::find_if(in_table.begin(), in_table.end(),
                           [&](const ClassInfo& c) { return c.name == listed.name; });
    if (it == in_table.end()) {
      out << "class '" << listed.name << "' is in the manifest but not in the library; ";
    } else if (!(*it == listed)) {
      out << "class '" << listed.name << "' differs (interface, version, description, "
          << "parameters or outputs); ";
    }
  }
  for (const ClassInfo& present : in_table) {
    auto it = std::find_if(manifest.classes.begin(), manifest.classes.end(),
                           [&](const ClassInfo& c) { return c.name == present.name; });
    if (it == manifest.classes.end()) {
      out << "class '" << present.name << "' is in the library but not in the manifest; ";
    }
  }
  std::string text = out.str();
  if (text.size() >= 2) text.resize(text.size() - 2);
  return text;
}

}  // namespace graspkit
