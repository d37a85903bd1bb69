#include "run_scene.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "csv_table.hpp"
#include "graspkit/kinematics/forward.hpp"
#include "hand_geometry.hpp"
#include "plan_panel.hpp"
#include "rounding.hpp"
#include "view_error.hpp"

namespace graspkit::view {
namespace {

using nlohmann::json;

// Rows kept: every `stride`-th and the last, at most max_frames.
std::vector<std::size_t> kept_rows(std::size_t rows, std::size_t max_frames) {
  std::vector<std::size_t> kept;
  if (rows == 0) return kept;
  const std::size_t stride = std::max<std::size_t>(1, (rows + max_frames - 2) / (max_frames - 1));
  for (std::size_t r = 0; r < rows; r += stride) kept.push_back(r);
  if (kept.back() != rows - 1) kept.push_back(rows - 1);
  return kept;
}

// Joint angles at time t from the read columns of the joints CSV: linear between polls, the
// first poll before it and the last after it.
std::vector<double> joints_at(const CsvTable& joints, const std::vector<std::size_t>& q_columns,
                              std::size_t t_column, double t) {
  const auto& rows = joints.rows;
  const auto after = std::upper_bound(rows.begin(), rows.end(), t,
                                      [&](double x, const auto& row) { return x < row[t_column]; });
  std::vector<double> q(q_columns.size());
  for (std::size_t k = 0; k < q_columns.size(); ++k) {
    if (after == rows.begin()) {
      q[k] = rows.front()[q_columns[k]];
    } else if (after == rows.end()) {
      q[k] = rows.back()[q_columns[k]];
    } else {
      const auto& a = *(after - 1);
      const auto& b = *after;
      const double span = b[t_column] - a[t_column];
      const double w = span > 0.0 ? (t - a[t_column]) / span : 1.0;
      q[k] = a[q_columns[k]] + w * (b[q_columns[k]] - a[q_columns[k]]);
    }
  }
  return q;
}

}  // namespace

json run_animation(const PlanSources& plan, const RunFiles& files, std::size_t max_frames) {
  const CsvTable sim = read_csv_table(files.sim_csv);
  if (sim.rows.empty())
    throw ViewInputError(files.sim_csv.string() + ": no samples after the header");
  const std::size_t t_col = sim.column("t_s");
  const std::vector<std::size_t> pose_cols = {sim.column("x_m"),       sim.column("y_m"),
                                              sim.column("z_m"),       sim.column("roll_rad"),
                                              sim.column("pitch_rad"), sim.column("yaw_rad")};
  const std::size_t lift_col = sim.column("hand_lift_m");
  std::size_t fingers = 0;
  while (std::find(sim.header.begin(), sim.header.end(), fmt::format("fn_{}_N", fingers + 1)) !=
         sim.header.end()) {
    ++fingers;
  }
  auto finger_cols = [&](const char* pattern) {
    std::vector<std::size_t> cols;
    for (std::size_t i = 1; i <= fingers; ++i)
      cols.push_back(sim.column(fmt::format(fmt::runtime(pattern), i)));
    return cols;
  };
  const auto fn_cols = finger_cols("fn_{}_N"), ft_cols = finger_cols("ft_{}_N"),
             dr_cols = finger_cols("dr_{}_m"), slip_cols = finger_cols("slip_{}_m"),
             mode_cols = finger_cols("contact_{}");

  std::optional<CsvTable> joints;
  std::vector<std::size_t> q_cols;
  std::size_t joints_t_col = 0;
  const std::optional<Eigen::Isometry3d> X_OH = palm_pose_O(plan.plan);
  const std::vector<double> q_target = joint_targets(plan.plan);
  const bool animate_hand =
      plan.hand && X_OH && q_target.size() == kinematics::joint_count(plan.hand->hand);
  if (animate_hand && !files.joints_csv.empty()) {
    joints = read_csv_table(files.joints_csv);
    joints_t_col = joints->column("t_s");
    for (std::size_t k = 1; k <= q_target.size(); ++k)
      q_cols.push_back(joints->column(fmt::format("q_{}_rad", k)));
    if (joints->rows.empty()) joints.reset();
  }

  json t = json::array(), object = json::array(), lift = json::array(), fn = json::array(),
       ft = json::array(), dr = json::array(), slip = json::array(), mode = json::array(),
       hand_frames = json::array(), tips = json::array();
  auto per_finger = [&](const std::vector<double>& row, const std::vector<std::size_t>& cols) {
    json out = json::array();
    for (std::size_t c : cols) out.push_back(rounded(row[c]));
    return out;
  };
  for (std::size_t r : kept_rows(sim.rows.size(), std::max<std::size_t>(2, max_frames))) {
    const std::vector<double>& row = sim.rows[r];
    t.push_back(rounded(row[t_col]));
    object.push_back(per_finger(row, pose_cols));
    lift.push_back(rounded(row[lift_col]));
    fn.push_back(per_finger(row, fn_cols));
    ft.push_back(per_finger(row, ft_cols));
    dr.push_back(per_finger(row, dr_cols));
    slip.push_back(per_finger(row, slip_cols));
    json m = json::array();
    for (std::size_t c : mode_cols) m.push_back(static_cast<int>(row[c]));
    mode.push_back(m);
    const Eigen::Isometry3d lifted = Eigen::Translation3d(0.0, 0.0, row[lift_col]) *
                                     X_OH.value_or(Eigen::Isometry3d::Identity());
    if (animate_hand) {
      const std::vector<double> q =
          joints ? joints_at(*joints, q_cols, joints_t_col, row[t_col]) : q_target;
      json frames = json::array();
      for (const Eigen::Isometry3d& X : hand_frames_O(*plan.hand, lifted, q)) {
        frames.push_back(frame_json(X));
      }
      hand_frames.push_back(frames);
    } else {
      // No hand model: the fingertips sit at their targets and rise with the lift.
      json at = json::array();
      const auto it = plan.plan.find("fingertip_targets");
      if (it != plan.plan.end() && it->is_array()) {
        for (const json& p : *it) {
          if (p.is_array() && p.size() == 3) {
            at.push_back({rounded(p[0].get<double>()), rounded(p[1].get<double>()),
                          rounded(p[2].get<double>() + row[lift_col])});
          }
        }
      }
      tips.push_back(at);
    }
  }
  json out = {{"t", t},       {"object", object}, {"lift", lift},
              {"fn", fn},     {"ft", ft},         {"dr", dr},
              {"slip", slip}, {"mode", mode},     {"sim_csv", files.sim_csv.filename().string()}};
  if (animate_hand) {
    out["hand_frames"] = hand_frames;
  } else {
    out["tips"] = tips;
  }
  out["joints_csv"] =
      files.joints_csv.empty() ? json() : json(files.joints_csv.filename().string());
  return out;
}

json execution_panel(const json& execution) {
  json rows = json::array();
  if (!execution.is_object()) return nullptr;
  for (const auto& [key, value] : execution.items()) {
    if (key == "csv" || key == "joints_csv" || key == "output_dir") continue;
    std::string text;
    if (value.is_boolean()) {
      text = value.get<bool>() ? "yes" : "no";
    } else if (value.is_number()) {
      text = panel_number(value, 5);
    } else if (value.is_string()) {
      text = value.get<std::string>();
      if (text.empty()) continue;
    } else if (value.is_null()) {
      text = "-";
    } else {
      text = value.dump();
    }
    rows.push_back({key, text});
  }
  return {{"title", "Execution"}, {"rows", rows}};
}

}  // namespace graspkit::view
