#pragma once
// The `herkulex` actuator plugin, loaded from the build tree like any plugin, against the
// emulator on a pty, with the reference hand (configs/hands/reference_hand.yaml: ids 1..9).
#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <thread>

#include "graspkit/host/param_binding.hpp"
#include "graspkit/host/plugin_loader.hpp"
#include "graspkit/herkulex/emulator.hpp"
#include "graspkit/herkulex/servo_map.hpp"
#include "graspkit/kinematics/hand_loader.hpp"

namespace graspkit::test {

inline const std::filesystem::path kHandYaml =
    std::filesystem::path(GRASPKIT_SOURCE_DIR) / "configs" / "hands" / "reference_hand.yaml";

inline const PluginLoader& loader() {
  static const PluginLoader instance{LoaderOptions{}};
  return instance;
}

inline std::shared_ptr<Actuator> make_herkulex(const std::map<std::string, ParamValue>& with) {
  const ClassInfo info = loader().load_class("herkulex");
  Params params;
  for (const ParamInfo& p : info.params) {
    if (p.default_yaml) params.set(p.name, parse_default(p));
  }
  // Generous answer timeouts: the emulator thread shares a loaded 2-core machine (and ASan) with
  // other tests; a real servo answers within a few ms and the default is 25 ms.
  params.set("timeout_s", 0.2);
  for (const auto& [key, value] : with) params.set(key, value);
  return loader().create<Actuator>("herkulex", params);
}

inline ActuatorSetup reference_setup(const std::filesystem::path& output_dir = {}) {
  static const auto hand = std::make_shared<const HandModel>(kinematics::load_hand(kHandYaml).hand);
  ActuatorSetup s;
  s.hand = hand;
  s.hand_file = kHandYaml;
  s.output_dir = output_dir;
  s.run_name = "test";
  return s;
}

// The paper grasp's joint targets (docs/hand.md), finger by finger.
inline std::vector<double> paper_grasp_q() {
  return {-0.1433, -0.2514, 0.9261, -0.1125, -0.1512, 0.8666, 0.4102, -0.1920, 0.8935};
}

// The counts the driver must command for q on the reference hand (DRS-0201, offsets 0,
// directions +1 +1 -1 per finger): nearest count, computed here independently of the driver.
inline int reference_count(int joint, double q) {
  const int direction = joint % 3 == 2 ? -1 : 1;
  return static_cast<int>(std::lround(512 + direction * q * 180.0 / (3.14159265358979 * 0.325)));
}

template <class Pred>
bool eventually(Pred pred, double seconds = 2.0) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return pred();
}

inline bool all_torque_off(herkulex::Emulator& emulator) {
  for (int id : emulator.ids()) {
    if (emulator.torque_on(id)) return false;
  }
  return true;
}

// Runs read() every 20 ms until not busy (bounded): the host's loop.
inline JointState run_until_idle(Actuator& a, double limit_s = 3.0) {
  JointState st = a.read();
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(limit_s);
  while (st.busy && std::chrono::steady_clock::now() < until) {
    a.wait(0.02);
    st = a.read();
  }
  return st;
}

inline const ReportValue* field(const ExecutionReport& r, const std::string& name) {
  for (const auto& [k, v] : r.fields) {
    if (k == name) return &v;
  }
  return nullptr;
}

}  // namespace graspkit::test
