// The precompiled header of every GoogleTest executable (cmake/GraspkitTesting.cmake). A test
// TU spends about half its compile time parsing these; precompiled once per build, each TU loads
// them instead (docs/development.md, "Build time"). Only headers that do not change with the
// project's sources belong here, so that editing graspkit does not rebuild the header.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <string_view>
#include <variant>
#include <vector>
