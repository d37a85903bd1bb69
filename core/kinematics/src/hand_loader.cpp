#include "graspkit/kinematics/hand_loader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <console_bridge/console.h>
#include <deque>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <urdf_parser/urdf_parser.h>

#include "graspkit/kinematics/bounded_yaml.hpp"

namespace graspkit::kinematics {
namespace {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------
// YAML helpers: every message starts with "file:line:column: key.path: ".

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (same ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string suggestion(const std::string& word, const std::vector<std::string>& names) {
  std::string best;
  std::size_t best_d = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const std::string& n : names) {
    const std::size_t d = edit_distance(word, n);
    if (d < best_d) {
      best_d = d;
      best = n;
    }
  }
  return best.empty() ? std::string() : " (did you mean '" + best + "'?)";
}

class Yaml {
 public:
  explicit Yaml(fs::path file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& key,
                         const std::string& message) const {
    std::ostringstream out;
    out << file_.string();
    if (node.IsDefined() && node.Mark().line >= 0) {
      out << ':' << node.Mark().line + 1 << ':' << node.Mark().column + 1;
    }
    out << ": " << (key.empty() ? std::string() : key + ": ") << message;
    throw HandLoadError(out.str());
  }

  // Checks that `map` is a mapping with only `allowed` keys, none twice.
  void check_keys(const YAML::Node& map, const std::string& where,
                  const std::vector<std::string>& allowed) const {
    if (!map.IsMap()) fail(map, where, "must be a mapping");
    std::set<std::string> seen;
    for (const auto& kv : map) {
      const std::string key = kv.first.as<std::string>();
      const std::string path = where.empty() ? key : where + "." + key;
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        fail(kv.first, path, "unknown key" + suggestion(key, allowed));
      }
      if (!seen.insert(key).second) fail(kv.first, path, "appears twice");
    }
  }

  YAML::Node required(const YAML::Node& map, const std::string& where,
                      const std::string& key) const {
    const YAML::Node n = map[key];
    if (!n.IsDefined() || n.IsNull()) {
      fail(map, where.empty() ? key : where + "." + key, "is required");
    }
    return n;
  }

  std::string str(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "must be a string");
    return n.as<std::string>();
  }
  double num(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "must be a number");
    try {
      const double v = n.as<double>();
      if (!std::isfinite(v)) fail(n, key, "must be finite");
      return v;
    } catch (const YAML::Exception&) {
      fail(n, key, "must be a number, got '" + n.as<std::string>() + "'");
    }
  }
  int integer(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "must be an integer");
    try {
      return n.as<int>();
    } catch (const YAML::Exception&) {
      fail(n, key, "must be an integer, got '" + n.as<std::string>() + "'");
    }
  }
  std::vector<double> vec(const YAML::Node& n, const std::string& key) const {
    if (!n.IsSequence()) fail(n, key, "must be a list of numbers");
    std::vector<double> out;
    for (std::size_t i = 0; i < n.size(); ++i) {
      out.push_back(num(n[i], key + "[" + std::to_string(i) + "]"));
    }
    return out;
  }

  const fs::path& file() const { return file_; }

 private:
  fs::path file_;
};

// ---------------------------------------------------------------------------------------------
// URDF parsing with console_bridge's messages captured.

class CaptureHandler final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      if (!text_.empty()) text_ += "; ";
      text_ += text;
    }
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

// The limits of the config loader (graspkit/kinematics/bounded_yaml.hpp): hand files and URDFs
// are a few kB; this bounds what a mistaken path (/dev/zero, a FIFO, a log) can cost.
constexpr std::uintmax_t kMaxHandFileBytes = std::uintmax_t{16} << 20;

urdf::ModelInterfaceSharedPtr parse_urdf(const fs::path& urdf_path, const std::string& context) {
  std::string text;
  try {
    text = read_bounded_file(urdf_path, kMaxHandFileBytes, "URDF");
  } catch (const InputLimitError& e) {
    throw HandLoadError(std::string(e.what()) + " (" + context + ")");
  }
  static std::mutex console_mutex;
  const std::lock_guard<std::mutex> lock(console_mutex);
  CaptureHandler capture;
  console_bridge::useOutputHandler(&capture);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(text);
  } catch (const std::exception& e) {
    console_bridge::restorePreviousOutputHandler();
    throw HandLoadError(urdf_path.string() + ": not a valid URDF: " + e.what());
  }
  console_bridge::restorePreviousOutputHandler();
  if (!model) {
    throw HandLoadError(urdf_path.string() + ": not a valid URDF: " +
                        (capture.text().empty() ? std::string("urdfdom gave no reason")
                                                : capture.text()));
  }
  return model;
}

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  double x = 0, y = 0, z = 0, w = 1;
  pose.rotation.getQuaternion(x, y, z, w);
  Eigen::Quaterniond q(w, x, y, z);
  if (q.norm() < 1e-12) q = Eigen::Quaterniond::Identity();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = q.normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return X;
}

const char* joint_type_name(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE: return "revolute";
    case urdf::Joint::CONTINUOUS: return "continuous";
    case urdf::Joint::PRISMATIC: return "prismatic";
    case urdf::Joint::FLOATING: return "floating";
    case urdf::Joint::PLANAR: return "planar";
    case urdf::Joint::FIXED: return "fixed";
    default: return "unknown";
  }
}

// Where a link's frame sits: fixed to H (finger -1) or to joint `joint` of finger `finger`.
struct LinkFrame {
  int finger = -1;
  int joint = -1;
  Eigen::Isometry3d X_JL = Eigen::Isometry3d::Identity();
};

struct Chain {
  std::vector<urdf::JointConstSharedPtr> joints;  // base outwards
};

// The joints from `base` down to `tip`; throws if base is not an ancestor of tip.
Chain chain_between(const urdf::ModelInterface& model, const std::string& base,
                    const std::string& tip, const std::string& urdf_name,
                    const std::string& context) {
  Chain chain;
  urdf::LinkConstSharedPtr link = model.getLink(tip);
  while (link && link->name != base) {
    if (!link->parent_joint) {
      throw HandLoadError(urdf_name + ": link '" + base + "' is not an ancestor of link '" + tip +
                          "', so the chain " + base + " -> " + tip + " is not a path (" +
                          context + ")");
    }
    chain.joints.push_back(link->parent_joint);
    link = model.getLink(link->parent_joint->parent_link_name);
  }
  std::reverse(chain.joints.begin(), chain.joints.end());
  return chain;
}

void check_link(const urdf::ModelInterface& model, const std::string& name,
                const std::string& urdf_name, const std::string& what) {
  if (model.getLink(name)) return;
  std::vector<urdf::LinkSharedPtr> links;
  model.getLinks(links);
  std::vector<std::string> names;
  for (const auto& l : links) names.push_back(l->name);
  throw HandLoadError(urdf_name + ": has no link '" + name + "'" + suggestion(name, names) + " (" +
                      what + ")");
}

}  // namespace

HandLoadResult load_hand(const fs::path& hand_yaml) {
  const fs::path yaml_path = fs::absolute(hand_yaml);
  const Yaml y(yaml_path);
  if (!fs::exists(yaml_path)) {
    throw HandLoadError(yaml_path.string() + ": no such hand file");
  }
  YAML::Node root;
  try {
    // Bounded as a config is: a regular file of at most 16 MiB, one document, no alias cycle
    // or alias bomb, no nesting deep enough to overflow yaml-cpp's recursive parser.
    const std::string text = read_bounded_file(yaml_path, kMaxHandFileBytes, "hand");
    check_yaml_limits(text, yaml_path.string());
    root = YAML::Load(text);
  } catch (const InputLimitError& e) {
    throw HandLoadError(e.what());
  } catch (const YAML::Exception& e) {
    throw HandLoadError(yaml_path.string() + ":" + std::to_string(e.mark.line + 1) + ":" +
                        std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  y.check_keys(root, "", {"name", "urdf", "palm_link", "servo_model", "fingers"});

  HandLoadResult result;
  result.hand.name = y.str(y.required(root, "", "name"), "name");
  const fs::path urdf_rel = y.str(y.required(root, "", "urdf"), "urdf");
  result.urdf_path = fs::absolute(yaml_path.parent_path() / urdf_rel).lexically_normal();
  const std::string urdf_name = result.urdf_path.string();
  const urdf::ModelInterfaceSharedPtr model =
      parse_urdf(result.urdf_path, "named by key 'urdf' in " + yaml_path.string());

  // The palm: the link whose frame is H.
  if (root["palm_link"]) {
    result.palm_link = y.str(root["palm_link"], "palm_link");
    check_link(*model, result.palm_link, urdf_name, "key 'palm_link' in " + yaml_path.string());
  } else {
    result.palm_link = model->getRoot()->name;
  }

  if (const YAML::Node sm = root["servo_model"]) {
    y.check_keys(sm, "servo_model",
                 {"model", "counts_per_rad", "center_count", "min_count", "max_count"});
    ServoModelInfo& info = result.servo_model;
    info.model = y.str(y.required(sm, "servo_model", "model"), "servo_model.model");
    info.counts_per_rad =
        y.num(y.required(sm, "servo_model", "counts_per_rad"), "servo_model.counts_per_rad");
    if (!(info.counts_per_rad > 0)) {
      y.fail(sm["counts_per_rad"], "servo_model.counts_per_rad", "must be > 0");
    }
    if (sm["center_count"]) info.center_count = y.integer(sm["center_count"], "servo_model.center_count");
    if (sm["min_count"]) info.min_count = y.integer(sm["min_count"], "servo_model.min_count");
    if (sm["max_count"]) info.max_count = y.integer(sm["max_count"], "servo_model.max_count");
    if (!(info.min_count <= info.center_count && info.center_count <= info.max_count)) {
      y.fail(sm, "servo_model", "needs min_count <= center_count <= max_count");
    }
  }

  const YAML::Node fingers = y.required(root, "", "fingers");
  if (!fingers.IsSequence() || fingers.size() == 0) {
    y.fail(fingers, "fingers", "must be a non-empty list");
  }

  // Link frames for collision geometry, seeded with the palm and each revolute joint's child,
  // then spread over fixed joints.
  std::map<std::string, LinkFrame> frames;
  std::deque<std::string> queue;
  frames[result.palm_link] = LinkFrame{};
  queue.push_back(result.palm_link);
  std::set<int> servo_ids;
  std::set<std::string> finger_names;

  for (std::size_t i = 0; i < fingers.size(); ++i) {
    const YAML::Node f = fingers[i];
    const std::string where = "fingers[" + std::to_string(i) + "]";
    y.check_keys(f, where,
                 {"name", "base_link", "tip_link", "tip_offset", "tip_radius", "tip_stiffness",
                  "preferred_posture", "servos"});
    FingerModel finger;
    finger.name = y.str(y.required(f, where, "name"), where + ".name");
    if (!finger_names.insert(finger.name).second) {
      y.fail(f["name"], where + ".name", "finger '" + finger.name + "' appears twice");
    }
    const std::string base = y.str(y.required(f, where, "base_link"), where + ".base_link");
    const std::string tip = y.str(y.required(f, where, "tip_link"), where + ".tip_link");
    const std::string context = "finger '" + finger.name + "' in " + yaml_path.string();
    check_link(*model, base, urdf_name, "key " + where + ".base_link of " + context);
    check_link(*model, tip, urdf_name, "key " + where + ".tip_link of " + context);

    // Palm -> base: fixed joints only, composed into X_HB.
    const Chain to_base = chain_between(*model, result.palm_link, base, urdf_name,
                                        "palm_link -> base_link of " + context);
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    for (const auto& j : to_base.joints) {
      if (j->type != urdf::Joint::FIXED) {
        throw HandLoadError(urdf_name + ": joint '" + j->name + "' between palm link '" +
                            result.palm_link + "' and base link '" + base + "' is " +
                            joint_type_name(j->type) +
                            "; only fixed joints may lie there (choose a base_link further up, " +
                            context + ")");
      }
      X = X * to_isometry(j->parent_to_joint_origin_transform);
    }

    const Chain chain = chain_between(*model, base, tip, urdf_name, context);
    std::vector<std::string> child_links;
    for (const auto& j : chain.joints) {
      X = X * to_isometry(j->parent_to_joint_origin_transform);
      if (j->type == urdf::Joint::FIXED) continue;
      if (j->type != urdf::Joint::REVOLUTE) {
        throw HandLoadError(urdf_name + ": joint '" + j->name + "' in the chain " + base + " -> " +
                            tip + " is " + joint_type_name(j->type) +
                            "; a finger chain takes revolute (with limits) and fixed joints only (" +
                            context + ")");
      }
      const Eigen::Vector3d axis(j->axis.x, j->axis.y, j->axis.z);
      if (!(axis.norm() > 1e-9)) {
        throw HandLoadError(urdf_name + ": revolute joint '" + j->name +
                            "' has an axis of zero length (" + context + ")");
      }
      if (!j->limits) {
        throw HandLoadError(urdf_name + ": revolute joint '" + j->name + "' has no <limit> (" +
                            context + ")");
      }
      if (!(j->limits->lower <= j->limits->upper)) {
        throw HandLoadError(urdf_name + ": revolute joint '" + j->name + "' has lower limit " +
                            std::to_string(j->limits->lower) + " > upper limit " +
                            std::to_string(j->limits->upper) + " (" + context + ")");
      }
      JointModel jm;
      jm.name = j->name;
      jm.X_PJ = X;
      jm.axis_J = axis.normalized();
      jm.lower_rad = j->limits->lower;
      jm.upper_rad = j->limits->upper;
      finger.joints.push_back(jm);
      child_links.push_back(j->child_link_name);
      X = Eigen::Isometry3d::Identity();
      frames[j->child_link_name] =
          LinkFrame{static_cast<int>(i), static_cast<int>(finger.joints.size()) - 1,
                    Eigen::Isometry3d::Identity()};
      queue.push_back(j->child_link_name);
    }
    if (finger.joints.empty()) {
      throw HandLoadError(urdf_name + ": the chain " + base + " -> " + tip +
                          " has no revolute joint (" + context + ")");
    }
    Eigen::Vector3d tip_offset = Eigen::Vector3d::Zero();
    if (f["tip_offset"]) {
      const std::vector<double> v = y.vec(f["tip_offset"], where + ".tip_offset");
      if (v.size() != 3) y.fail(f["tip_offset"], where + ".tip_offset", "needs 3 numbers [x, y, z]");
      tip_offset = Eigen::Vector3d(v[0], v[1], v[2]);
    }
    finger.p_LF = X * tip_offset;
    if (f["tip_radius"]) {
      finger.tip_radius_m = y.num(f["tip_radius"], where + ".tip_radius");
      if (!(finger.tip_radius_m > 0)) y.fail(f["tip_radius"], where + ".tip_radius", "must be > 0");
    }
    if (f["tip_stiffness"]) {
      finger.tip_stiffness_n_per_m2 = y.num(f["tip_stiffness"], where + ".tip_stiffness");
      if (!(finger.tip_stiffness_n_per_m2 > 0)) {
        y.fail(f["tip_stiffness"], where + ".tip_stiffness", "must be > 0");
      }
    }

    // Preferred posture: given, or 0 clamped into the limits.
    std::vector<double> q_pref;
    if (f["preferred_posture"]) {
      const std::string key = where + ".preferred_posture";
      q_pref = y.vec(f["preferred_posture"], key);
      if (q_pref.size() != finger.joints.size()) {
        y.fail(f["preferred_posture"], key,
               "has " + std::to_string(q_pref.size()) + " values but the chain has " +
                   std::to_string(finger.joints.size()) + " revolute joints");
      }
      for (std::size_t k = 0; k < q_pref.size(); ++k) {
        const JointModel& jm = finger.joints[k];
        if (q_pref[k] < jm.lower_rad || q_pref[k] > jm.upper_rad) {
          y.fail(f["preferred_posture"][k], key + "[" + std::to_string(k) + "]",
                 std::to_string(q_pref[k]) + " rad is outside the limits of joint '" + jm.name +
                     "' [" + std::to_string(jm.lower_rad) + ", " + std::to_string(jm.upper_rad) +
                     "]");
        }
      }
    } else {
      for (const JointModel& jm : finger.joints) {
        q_pref.push_back(std::clamp(0.0, jm.lower_rad, jm.upper_rad));
      }
    }

    // Servo data: one per chain joint, in order.
    std::vector<ServoConfig> servos;
    if (const YAML::Node s = f["servos"]) {
      const std::string key = where + ".servos";
      if (!s.IsSequence()) y.fail(s, key, "must be a list, one entry per joint");
      if (s.size() != finger.joints.size()) {
        y.fail(s, key,
               "has " + std::to_string(s.size()) + " entries but the chain has " +
                   std::to_string(finger.joints.size()) + " revolute joints");
      }
      for (std::size_t k = 0; k < s.size(); ++k) {
        const std::string sk = key + "[" + std::to_string(k) + "]";
        y.check_keys(s[k], sk, {"joint", "id", "offset", "direction", "lower", "upper"});
        const JointModel& jm = finger.joints[k];
        ServoConfig sc;
        sc.joint = y.str(y.required(s[k], sk, "joint"), sk + ".joint");
        if (sc.joint != jm.name) {
          y.fail(s[k]["joint"], sk + ".joint",
                 "is '" + sc.joint + "' but joint " + std::to_string(k) + " of the chain is '" +
                     jm.name + "'");
        }
        sc.id = y.integer(y.required(s[k], sk, "id"), sk + ".id");
        if (sc.id < 0 || sc.id > 253) y.fail(s[k]["id"], sk + ".id", "must be in 0..253");
        if (!servo_ids.insert(sc.id).second) {
          y.fail(s[k]["id"], sk + ".id", "servo id " + std::to_string(sc.id) + " is used twice");
        }
        sc.offset_rad = s[k]["offset"] ? y.num(s[k]["offset"], sk + ".offset") : 0.0;
        sc.direction = s[k]["direction"] ? y.integer(s[k]["direction"], sk + ".direction") : 1;
        if (sc.direction != 1 && sc.direction != -1) {
          y.fail(s[k]["direction"], sk + ".direction", "must be 1 or -1");
        }
        sc.lower_rad = s[k]["lower"] ? y.num(s[k]["lower"], sk + ".lower") : jm.lower_rad;
        sc.upper_rad = s[k]["upper"] ? y.num(s[k]["upper"], sk + ".upper") : jm.upper_rad;
        constexpr double kTol = 1e-9;
        if (!(sc.lower_rad <= sc.upper_rad) || sc.lower_rad < jm.lower_rad - kTol ||
            sc.upper_rad > jm.upper_rad + kTol) {
          y.fail(s[k], sk,
                 "servo limits [" + std::to_string(sc.lower_rad) + ", " +
                     std::to_string(sc.upper_rad) + "] must be ordered and within joint '" +
                     jm.name + "' limits [" + std::to_string(jm.lower_rad) + ", " +
                     std::to_string(jm.upper_rad) + "]");
        }
        servos.push_back(sc);
      }
    }

    result.hand.fingers.push_back(std::move(finger));
    result.hand.q_preferred_rad.push_back(std::move(q_pref));
    result.servos.push_back(std::move(servos));
    result.joint_child_links.push_back(std::move(child_links));
  }
  if (std::all_of(result.servos.begin(), result.servos.end(),
                  [](const auto& s) { return s.empty(); })) {
    result.servos.clear();
  }

  // Spread the link frames over fixed joints.
  while (!queue.empty()) {
    const std::string name = queue.front();
    queue.pop_front();
    const urdf::LinkConstSharedPtr link = model->getLink(name);
    const LinkFrame parent = frames[name];
    for (const auto& j : link->child_joints) {
      if (j->type != urdf::Joint::FIXED || frames.count(j->child_link_name)) continue;
      frames[j->child_link_name] = LinkFrame{
          parent.finger, parent.joint, parent.X_JL * to_isometry(j->parent_to_joint_origin_transform)};
      queue.push_back(j->child_link_name);
    }
  }

  std::vector<urdf::LinkSharedPtr> links;
  model->getLinks(links);
  std::sort(links.begin(), links.end(), [](const auto& a, const auto& b) { return a->name < b->name; });
  for (const auto& link : links) {
    if (link->collision_array.empty()) continue;
    const auto it = frames.find(link->name);
    if (it == frames.end()) {
      result.warnings.push_back(urdf_name + ": link '" + link->name +
                                "' is neither fixed to the palm nor moved by a finger joint; its "
                                "collision geometry is ignored");
      continue;
    }
    const LinkFrame& lf = it->second;
    for (const auto& c : link->collision_array) {
      if (!c || !c->geometry) continue;
      CollisionShape shape;
      shape.link = link->name;
      shape.finger = lf.finger;
      shape.joint = lf.joint;
      shape.X_LG = to_isometry(c->origin);
      switch (c->geometry->type) {
        case urdf::Geometry::SPHERE: {
          const auto& s = static_cast<const urdf::Sphere&>(*c->geometry);
          shape.kind = CollisionShape::Kind::kSphere;
          shape.radius_m = s.radius;
          shape.a_L = shape.b_L = shape.X_LG.translation();
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& s = static_cast<const urdf::Cylinder&>(*c->geometry);
          shape.kind = CollisionShape::Kind::kCylinder;
          shape.radius_m = s.radius;
          shape.a_L = shape.X_LG * Eigen::Vector3d(0, 0, -s.length / 2);
          shape.b_L = shape.X_LG * Eigen::Vector3d(0, 0, s.length / 2);
          break;
        }
        case urdf::Geometry::BOX: {
          const auto& s = static_cast<const urdf::Box&>(*c->geometry);
          shape.kind = CollisionShape::Kind::kBox;
          shape.box_half_extents_m = Eigen::Vector3d(s.dim.x, s.dim.y, s.dim.z) / 2;
          shape.a_L = shape.b_L = shape.X_LG.translation();
          break;
        }
        default:
          result.warnings.push_back(urdf_name + ": link '" + link->name +
                                    "' has mesh collision geometry; ignored (use spheres, "
                                    "cylinders or boxes)");
          continue;
      }
      shape.a_J = lf.X_JL * shape.a_L;
      shape.b_J = lf.X_JL * shape.b_L;
      shape.X_JG = lf.X_JL * shape.X_LG;
      result.collision.push_back(shape);
    }
  }
  return result;
}

}  // namespace graspkit::kinematics
