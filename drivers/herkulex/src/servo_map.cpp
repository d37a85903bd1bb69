#include "graspkit/herkulex/servo_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace graspkit::herkulex {
namespace {

const std::vector<ModelSpec>& models() {
  static const std::vector<ModelSpec> kModels = {
      {"DRS-0101", 0.325, 1023, 512, 21, 1002, 0x03FF, true},
      {"DRS-0201", 0.325, 1023, 512, 21, 1002, 0x03FF, true},
      {"DRS-0401", 0.163, 2047, 1024, 42, 2004, 0x07FF, false},
      {"DRS-0601", 0.163, 2047, 1024, 42, 2004, 0x07FF, false},
      {"DRS-0402", 0.02778, 32767, 16384, 10627, 22129, 0x7FFF, false},
      {"DRS-0602", 0.02778, 32767, 16384, 10627, 22129, 0x7FFF, false},
  };
  return kModels;
}

std::string fmt6(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

double ModelSpec::counts_per_rad() const { return 180.0 / (std::numbers::pi * deg_per_count); }

std::optional<ModelSpec> model_by_name(const std::string& name) {
  for (const ModelSpec& m : models()) {
    if (m.name == name) return m;
  }
  return std::nullopt;
}

std::string model_name(std::uint8_t model1, std::uint8_t model2) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "DRS-%02X%02X", model1, model2);
  return buf;
}

std::optional<std::pair<std::uint8_t, std::uint8_t>> model_numbers(const std::string& name) {
  if (!model_by_name(name)) return std::nullopt;
  unsigned a = 0, b = 0;
  if (std::sscanf(name.c_str(), "DRS-%2x%2x", &a, &b) != 2) return std::nullopt;
  return std::pair{std::uint8_t(a), std::uint8_t(b)};
}

bool same_scale(const ModelSpec& a, const ModelSpec& b) {
  return a.deg_per_count == b.deg_per_count && a.center_count == b.center_count &&
         a.max_count == b.max_count;
}

double JointServo::exact_count(double q_rad) const {
  return model.center_count + direction * (q_rad - offset_rad) * model.counts_per_rad();
}

double JointServo::angle(int count) const {
  return offset_rad + (count - model.center_count) / (direction * model.counts_per_rad());
}

int JointServo::command_count(double q_rad) const {
  int c = static_cast<int>(std::lround(exact_count(q_rad)));
  c = std::clamp(c, min_count, max_count);
  // Rounding may cross a joint limit by up to half a count: step back inside.
  if (angle(c) > upper_rad + 1e-12) c -= direction;
  if (angle(c) < lower_rad - 1e-12) c += direction;
  return std::clamp(c, min_count, max_count);
}

double JointServo::lowest_rad() const {
  return std::max(lower_rad, std::min(angle(min_count), angle(max_count)));
}

double JointServo::highest_rad() const {
  return std::min(upper_rad, std::max(angle(min_count), angle(max_count)));
}

std::string JointServo::label() const { return "servo " + std::to_string(id) + " (" + joint + ")"; }

LimitCheck check_limits(const JointServo& s, double q_rad, LimitPolicy policy) {
  LimitCheck out;
  out.q_rad = q_rad;
  if (!std::isfinite(q_rad)) {
    out.refused = true;
    out.message = "joint " + s.joint + ": target " + fmt6(q_rad) + " is not a number";
    return out;
  }
  const double lo = s.lowest_rad(), hi = s.highest_rad();
  if (q_rad >= lo && q_rad <= hi) return out;
  const bool above = q_rad > hi;
  const double limit = above ? hi : lo;
  const std::string text = "joint " + s.joint + " (servo " + std::to_string(s.id) + "): target " +
                           fmt6(q_rad) + " rad is " +
                           (above ? "above its upper" : "below its lower") + " limit " +
                           fmt6(limit) + " rad";
  if (policy == LimitPolicy::kRefuse) {
    out.refused = true;
    out.message = text + " (limit_policy refuse)";
  } else {
    out.clamped = true;
    out.q_rad = limit;
    out.message = text + ": clamped (limit_policy clamp)";
  }
  return out;
}

}  // namespace graspkit::herkulex
