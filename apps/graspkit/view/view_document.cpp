#include "view_document.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "compare_scene.hpp"
#include "graspkit/config/config.hpp"
#include "graspkit/pipeline/pipeline.hpp"
#include "graspkit/pipeline/plan_report.hpp"
#include "graspkit/config/problem_config.hpp"
#include "graspkit/kinematics/hand_loader.hpp"
#include "plan_epsilon.hpp"
#include "view_error.hpp"

namespace graspkit::view {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json read_json(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw ViewInputError(file.string() + ": cannot open");
  std::stringstream text;
  text << in.rdbuf();
  try {
    return json::parse(text.str());
  } catch (const json::parse_error& e) {
    throw ViewInputError(
        fmt::format("{}: not JSON (byte {}): not a graspkit result", file.string(), e.byte));
  }
}

bool has(const json& j, std::initializer_list<const char*> keys) {
  if (!j.is_object()) return false;
  for (const char* k : keys) {
    if (!j.contains(k)) return false;
  }
  return true;
}

bool is_compare(const json& j) { return has(j, {"cells", "variants", "problems"}); }
bool is_run(const json& j) { return has(j, {"execution", "feasible", "problem"}); }
bool is_plan(const json& j) { return has(j, {"feasible", "problem", "contacts"}); }

std::string stem_of_run_json(const fs::path& file) {
  std::string name = file.filename().string();
  const std::string suffix = "-run.json";
  if (name.size() > suffix.size() && name.ends_with(suffix))
    return name.substr(0, name.size() - suffix.size());
  return file.stem().string();
}

// The run folder's CSVs, by the names the run JSON gives them (the folder may have moved).
RunFiles run_files(const json& execution, const fs::path& folder, const fs::path& run_json) {
  RunFiles files;
  const json csv = execution.value("csv", json());
  if (csv.is_string()) {
    files.sim_csv = folder / fs::path(csv.get<std::string>()).filename();
    if (!fs::exists(files.sim_csv)) {
      throw ViewInputError(
          fmt::format("{}: the run's time series {} is missing (execution.csv "
                      "names it)",
                      run_json.string(), files.sim_csv.string()));
    }
  }
  const json joints = execution.value("joints_csv", json());
  if (joints.is_string() && !joints.get<std::string>().empty()) {
    files.joints_csv = folder / fs::path(joints.get<std::string>()).filename();
    if (!fs::exists(files.joints_csv)) {
      throw ViewInputError(
          fmt::format("{}: the run's joint samples {} are missing "
                      "(execution.joints_csv names them)",
                      run_json.string(), files.joints_csv.string()));
    }
  }
  return files;
}

ViewDocument run_view(const json& run, const fs::path& run_json) {
  const fs::path folder = run_json.parent_path();
  const json& execution = run["execution"];
  const std::string stem = stem_of_run_json(run_json);
  const RunFiles files = run_files(execution, folder, run_json);
  if (execution.value("executed", false) && files.sim_csv.empty() && files.joints_csv.empty()) {
    throw ViewInputError(run_json.string() +
                         ": the run was executed but names no CSV (execution.csv, joints_csv)");
  }
  return {run_document(sources_from_plan(run, folder), execution, files, stem + " (run)"),
          folder / (stem + "-view.html")};
}

ViewDocument load_unchecked(const fs::path& result);

ViewDocument compare_document(const fs::path& folder, const json& summary) {
  json doc = {{"graspkit_view", 1},
              {"kind", "compare"},
              {"title", folder.filename().string() + " (compare)"},
              {"plans", json::array()}};
  doc["compare"] = compare_view(folder, summary);
  return {doc, folder / "view.html"};
}

}  // namespace

PlanSources sources_from_plan(const json& plan, const fs::path& json_folder) {
  PlanSources s;
  s.plan = plan;
  const json name = plan.value("config", json());
  if (!name.is_string()) {
    s.notes.push_back("the plan names no config: hand links and mesh not drawn");
    return s;
  }
  fs::path config_file = name.get<std::string>();
  if (!fs::exists(config_file) && config_file.is_relative() &&
      fs::exists(json_folder / config_file))
    config_file = json_folder / config_file;
  if (!fs::exists(config_file)) {
    s.notes.push_back("config " + name.get<std::string>() +
                      " not found: the fingers are drawn as the plan's joint chains");
    return s;
  }
  try {
    const Config config = Config::load_file(config_file);
    const YAML::Node hand = config.root()["hand"];
    const json palm = plan.value("palm_pose", json());
    if (hand.IsMap() && hand["model"].IsDefined() && palm.is_object()) {
      kinematics::HandLoadResult loaded =
          kinematics::load_hand(config.resolve_path(hand["model"].as<std::string>()));
      if (loaded.hand.name == palm.value("hand", "")) {
        s.hand = std::move(loaded);
      } else {
        s.notes.push_back("the config's hand is " + loaded.hand.name + ", the plan's " +
                          palm.value("hand", "") + ": the fingers are drawn as joint chains");
      }
    }
    const YAML::Node object = config.root()["object"];
    if (object.IsMap() && object["mesh"].IsDefined()) s.mesh = problem_from_config(config).mesh;
    std::string note;
    s.epsilon = plan_epsilon(plan, config, note);
    if (!note.empty()) s.notes.push_back(note);
  } catch (const std::exception& e) {
    s.notes.push_back(
        fmt::format("config {}: {}: drawn from the plan alone", config_file.string(), e.what()));
    s.hand.reset();
    s.mesh = {};
  }
  return s;
}

PlanSources sources_from_result(const PlanResult& result, const Config& config) {
  PlanSources s;
  s.plan = json::parse(plan_json(result, config.name()));
  s.mesh = result.problem.mesh;
  if (!result.hand_file.empty()) s.hand = kinematics::load_hand(result.hand_file);
  std::string note;
  s.epsilon = plan_epsilon(result.problem, result.contacts, result.forces, config, note);
  if (!note.empty()) s.notes.push_back(note);
  return s;
}

json plan_document(const PlanSources& sources, const std::string& title) {
  return {{"graspkit_view", 1},
          {"kind", "plan"},
          {"title", title},
          {"plans", json::array({plan_scene(sources)})}};
}

json run_document(const PlanSources& sources, const json& execution, const RunFiles& files,
                  const std::string& title) {
  json scene = plan_scene(sources);
  json panel = json::array({execution_panel(execution)});
  for (const json& s : scene["panel"]) panel.push_back(s);
  scene["panel"] = panel;
  json doc = {
      {"graspkit_view", 1}, {"kind", "run"}, {"title", title}, {"plans", json::array({scene})}};
  doc["run"] = files.sim_csv.empty() ? json() : run_animation(sources, files);
  return doc;
}

ViewDocument load_view_document(const fs::path& result) {
  try {
    return load_unchecked(result);
  } catch (const json::exception& e) {
    // A value of the wrong type somewhere in a JSON that looked like a result.
    throw ViewInputError(result.string() + ": not a graspkit result: " + e.what());
  }
}

namespace {

ViewDocument load_unchecked(const fs::path& result) {
  std::error_code error;
  if (fs::is_directory(result, error)) {
    if (fs::exists(result / "summary.json")) {
      const json summary = read_json(result / "summary.json");
      if (!is_compare(summary)) {
        throw ViewInputError((result / "summary.json").string() +
                             ": not a graspkit compare summary (no cells, variants, problems)");
      }
      return compare_document(result, summary);
    }
    std::vector<fs::path> runs;
    for (const auto& entry : fs::directory_iterator(result)) {
      if (entry.path().filename().string().ends_with("-run.json")) runs.push_back(entry.path());
    }
    if (runs.empty()) {
      throw ViewInputError(result.string() +
                           ": not a graspkit results folder (no *-run.json, no summary.json)");
    }
    if (runs.size() > 1) {
      std::sort(runs.begin(), runs.end());
      throw ViewInputError(fmt::format("{}: {} run JSONs ({}, {}, ...): name one of them",
                                       result.string(), runs.size(), runs[0].filename().string(),
                                       runs[1].filename().string()));
    }
    const json run = read_json(runs[0]);
    if (!is_run(run))
      throw ViewInputError(runs[0].string() + ": not a graspkit run JSON (no execution)");
    return run_view(run, runs[0]);
  }
  if (!fs::exists(result)) throw ViewInputError(result.string() + ": no such file or folder");
  const json doc = read_json(result);
  if (is_compare(doc)) return compare_document(result.parent_path(), doc);
  if (is_run(doc)) return run_view(doc, result);
  if (is_plan(doc)) {
    fs::path out = result;
    out.replace_filename(result.stem().string() + "-view.html");
    return {plan_document(sources_from_plan(doc, result.parent_path()),
                          result.stem().string() + " (plan)"),
            out};
  }
  throw ViewInputError(result.string() +
                       ": not a graspkit result (a plan or run JSON has \"feasible\", \"problem\" "
                       "and \"contacts\"; a compare summary.json has \"cells\", \"variants\", "
                       "\"problems\")");
}

}  // namespace

}  // namespace graspkit::view
