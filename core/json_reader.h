// Strict reading of JSON configs at the edge (DESIGN.md §4): every key read is recorded, and
// Finish() refuses any key that was not, naming its path ("wing.planform.chord"). Errors name
// the file and the key and say what was expected.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace hoverlab {

class JsonObject {
 public:
  // Parses the file; throws InputError for a missing file, bad JSON or a non-object top level.
  static JsonObject Load(const std::string& path);
  JsonObject(const nlohmann::json& value, std::string file, std::string path);

  bool Has(const std::string& key) const;
  double Number(const std::string& key) const;  // required
  double Number(const std::string& key, double fallback) const;
  double PositiveNumber(const std::string& key) const;
  int Integer(const std::string& key, int fallback) const;
  std::string String(const std::string& key) const;
  std::string String(const std::string& key, const std::string& fallback) const;
  // A string, or a whole number given as its decimal text (a point named by its 1-based index).
  std::string StringOrIndex(const std::string& key) const;
  std::vector<std::string> Keys() const;  // in file order
  std::vector<double> Numbers(const std::string& key) const;  // an array of numbers, may be empty
  Eigen::Vector2d Vector2(const std::string& key) const;
  Eigen::Vector3d Vector3(const std::string& key) const;
  // An array of ROWS arrays of COLS numbers.
  Eigen::MatrixXd Matrix(const std::string& key, int rows, int cols) const;
  std::vector<std::string> Strings(const std::string& key) const;
  JsonObject Object(const std::string& key) const;
  std::vector<JsonObject> Objects(const std::string& key) const;  // an array of objects

  // Throws InputError for any key not read.
  void Finish() const;
  [[noreturn]] void Fail(const std::string& key, const std::string& what) const;
  std::string KeyPath(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const std::string& file() const { return file_; }

 private:
  const nlohmann::json& Get(const std::string& key) const;  // required
  nlohmann::json value_;
  std::string file_, path_;
  mutable std::set<std::string> read_;
};

}  // namespace hoverlab
