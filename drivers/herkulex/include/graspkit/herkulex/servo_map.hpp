#pragma once
// Joint <-> servo mapping. Per joint (hand YAML, kinematics::ServoConfig): id, zero offset,
// direction and the servo-side limits in rad; per model (herkulex.md): counts per rad, count
// range, centre. The command is
//   count = centre + direction * (q - offset) * counts_per_rad,
// rounded to the nearest count, then moved one count inwards if rounding crossed a joint limit,
// so a command never lands outside [lower, upper] or outside the count limits.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace graspkit::herkulex {

struct ModelSpec {
  std::string name;          // "DRS-0201"
  double deg_per_count = 0;  // 0.325
  int max_count = 1023;      // range 0..max_count
  int center_count = 512;
  int default_min_count = 21;
  int default_max_count = 1002;
  std::uint16_t position_mask = 0x03FF;  // read-back positions carry stray high bits
  bool voltage_known = false;            // V = 0.074 x raw known for this model
  double counts_per_rad() const;
};

// DRS-0101, 0201, 0401, 0601, 0402, 0602, or nullopt.
std::optional<ModelSpec> model_by_name(const std::string& name);
// From EEP 0 (model no. 1) and EEP 1 (model no. 2): 0x02, 0x01 -> DRS-0201.
std::string model_name(std::uint8_t model1, std::uint8_t model2);
// Model numbers for a name (the emulator's EEP 0 and 1); nullopt for an unknown name.
std::optional<std::pair<std::uint8_t, std::uint8_t>> model_numbers(const std::string& name);
// True when both models share one position scale (0101 and 0201, say).
bool same_scale(const ModelSpec& a, const ModelSpec& b);

struct JointServo {
  std::string joint;  // URDF joint name
  std::uint8_t id = 0;
  double offset_rad = 0;
  int direction = 1;
  double lower_rad = 0;
  double upper_rad = 0;
  int min_count = 0;  // count limits (the hand file's servo_model, within the model's range)
  int max_count = 1023;
  ModelSpec model;

  // The exact (unrounded) count for q.
  double exact_count(double q_rad) const;
  double angle(int count) const;
  // Nearest count that stays within both limits; q must already be within [lower, upper].
  int command_count(double q_rad) const;
  // Lowest / highest q the count limits allow, intersected with [lower, upper].
  double lowest_rad() const;
  double highest_rad() const;
  // "servo 4 (f2_abduction)"
  std::string label() const;
};

enum class LimitPolicy { kRefuse, kClamp };

struct LimitCheck {
  double q_rad = 0;  // what will be commanded
  bool clamped = false;
  std::string message;  // why refused or clamped; empty when the target was within limits
  bool refused = false;
};

// Applies the policy to one joint target (NaN or infinite targets are always refused).
LimitCheck check_limits(const JointServo& s, double q_rad, LimitPolicy policy);

}  // namespace graspkit::herkulex
