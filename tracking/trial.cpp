#include "tracking/trial.h"

#include <fstream>
#include <nlohmann/json.hpp>

#include "core/input_error.h"

namespace hoverlab {
namespace {

using nlohmann::json;

Eigen::Vector3d ReadVector(const json& value, const std::string& path, const std::string& key) {
  if (!value.is_array() || value.size() != 3) throw InputError::In(path, key + ": expected an array of three numbers");
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    if (!value[i].is_number()) throw InputError::In(path, key + ": expected an array of three numbers");
    v[i] = value[i].get<double>();
  }
  if (!(v.norm() > 0)) throw InputError::In(path, key + ": expected a non-zero vector");
  return v;
}

std::string ReadString(const json& value, const std::string& path, const std::string& key) {
  if (value.is_string()) return value.get<std::string>();
  if (value.is_number_integer()) return std::to_string(value.get<long>());  // a 1-based point index
  throw InputError::In(path, key + ": expected a string");
}

}  // namespace

TrialConfig ReadTrialConfig(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError::In(path, "cannot open file for reading");
  json root;
  try {
    root = json::parse(in);
  } catch (const json::parse_error& e) {
    throw InputError::In(path, std::string("not valid JSON: ") + e.what());
  }
  if (!root.is_object()) throw InputError::In(path, "expected a JSON object at the top level");
  TrialConfig trial;
  trial.path = path;
  bool has_rate = false;
  for (const auto& [key, value] : root.items()) {
    if (key == "name" || key == "notes" || key == "units") {
      const std::string text = ReadString(value, path, key);
      (key == "name" ? trial.name : key == "notes" ? trial.notes : trial.units) = text;
    } else if (key == "frame_rate_hz") {
      if (!value.is_number() || !(value.get<double>() > 0)) {
        throw InputError::In(path, "frame_rate_hz: expected a positive number");
      }
      trial.frame_rate_hz = value.get<double>();
      has_rate = true;
    } else if (key == "frame_count" || key == "cameras") {
      if (!value.is_number_integer() || value.get<long>() < 0) {
        throw InputError::In(path, key + ": expected a whole number >= 0");
      }
      (key == "frame_count" ? trial.frame_count : trial.cameras) = value.get<int>();
    } else if (key == "points") {
      if (!value.is_object()) throw InputError::In(path, "points: expected an object of role: point name");
      for (const auto& [role, point] : value.items()) {
        if (role != "head" && role != "abdomen" && role != "wingtip_left" && role != "wingtip_right") {
          throw InputError::In(path, "points." + role +
                                         ": unknown role; expected head, abdomen, wingtip_left or wingtip_right");
        }
        trial.points[role] = ReadString(point, path, "points." + role);
      }
    } else if (key == "up") {
      trial.up = ReadVector(value, path, key);
    } else if (key == "forward") {
      trial.forward = ReadVector(value, path, key);
    } else if (key == "image_origin") {
      trial.image_origin = ReadString(value, path, key);
      if (trial.image_origin != "top-left" && trial.image_origin != "lower-left") {
        throw InputError::In(path, "image_origin: expected \"top-left\" or \"lower-left\"");
      }
    } else {
      throw InputError::In(path, key + ": unknown key; expected name, frame_rate_hz, frame_count, cameras, points, "
                                       "up, forward, image_origin, units or notes");
    }
  }
  if (!has_rate) throw InputError::In(path, "frame_rate_hz: required key is missing");
  return trial;
}

}  // namespace hoverlab
