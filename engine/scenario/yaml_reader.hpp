#pragma once
// Typed, strict access to a yaml-cpp document: every error names file:line:col and the key
// path, unknown keys are errors, and nothing falls back to a silent default.
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <initializer_list>
#include <string>
#include <vector>

#include "engine/scenario/scenario_error.hpp"

namespace pushsim::engine {

/// A YAML node with the file it came from and its key path, for messages.
class YamlNode {
 public:
  YamlNode(YAML::Node node, std::string file, std::string path)
      : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

  /// Loads a YAML file. @throws ScenarioError when unreadable or malformed.
  static YamlNode loadFile(const std::string& file);

  const YAML::Node& raw() const { return node_; }
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  bool isMap() const { return node_.IsMap(); }
  bool isSequence() const { return node_.IsSequence(); }
  bool isScalar() const { return node_.IsScalar(); }

  /// Requires a map whose keys are all in `allowed`.
  void expectMap(std::initializer_list<const char*> allowed) const;
  void expectMap(const std::vector<std::string>& allowed) const;
  bool has(const std::string& key) const;
  YamlNode child(const std::string& key) const;  // @throws when missing
  std::vector<YamlNode> items() const;           // a sequence's elements
  std::vector<std::pair<std::string, YamlNode>> entries() const;  // a map's entries, in order
  /// A map's keys, in order. @throws ScenarioError at a key that is not plain text or repeats.
  std::vector<std::string> keys() const;

  double asDouble() const;  // finite numbers only
  int asInt() const;
  std::uint64_t asUint64() const;
  bool asBool() const;
  std::string asString() const;
  Eigen::Vector3d asVector3() const;
  Eigen::VectorXd asVector() const;  // a number or a list of numbers

  double getDouble(const std::string& key, double fallback) const;
  int getInt(const std::string& key, int fallback) const;
  bool getBool(const std::string& key, bool fallback) const;
  std::string getString(const std::string& key, const std::string& fallback) const;
  Eigen::Vector3d getVector3(const std::string& key, const Eigen::Vector3d& fallback) const;

  /// "file:line:col: path: message"
  [[noreturn]] void fail(const std::string& message) const;
  std::string where() const;

 private:
  YAML::Node node_;
  std::string file_;
  std::string path_;
};

}  // namespace pushsim::engine
