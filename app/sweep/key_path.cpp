#include "app/sweep/key_path.hpp"

#include <cctype>
#include <stdexcept>

namespace pushsim::app {
namespace {

std::string describe(const std::vector<KeyStep>& path, std::size_t n) {
  std::string out;
  for (std::size_t i = 0; i < n && i < path.size(); ++i) {
    if (const std::string* key = std::get_if<std::string>(&path[i])) {
      out += (out.empty() ? "" : ".") + *key;
    } else {
      out += "[" + std::to_string(std::get<std::size_t>(path[i])) + "]";
    }
  }
  return out;
}

// a copy built node by node, so it carries no line and column: a value from the spec set into
// a scenario's tree must not be reported at the spec's line in the scenario's file
YAML::Node copyWithoutMarks(const YAML::Node& from) {
  switch (from.Type()) {
    case YAML::NodeType::Scalar: {
      YAML::Node out(from.Scalar());
      if (from.Tag() == "!") out.SetTag("!");  // quoted text stays text
      return out;
    }
    case YAML::NodeType::Sequence: {
      YAML::Node out(YAML::NodeType::Sequence);
      for (const YAML::Node& item : from) out.push_back(copyWithoutMarks(item));
      return out;
    }
    case YAML::NodeType::Map: {
      YAML::Node out(YAML::NodeType::Map);
      for (const auto& kv : from) {
        if (kv.first.IsScalar()) {
          out[kv.first.Scalar()] = copyWithoutMarks(kv.second);
        } else {
          out[copyWithoutMarks(kv.first)] = copyWithoutMarks(kv.second);
        }
      }
      return out;
    }
    default:
      return YAML::Node(YAML::NodeType::Null);
  }
}

}  // namespace

std::vector<KeyStep> parseKeyPath(const std::string& path) {
  std::vector<KeyStep> out;
  std::size_t i = 0;
  auto fail = [&](const std::string& why) {
    throw std::invalid_argument("key path '" + path + "': " + why);
  };
  if (path.empty()) fail("is empty");
  while (i < path.size()) {
    std::size_t end = path.find_first_of(".[", i);
    if (end == std::string::npos) end = path.size();
    if (end == i) fail("empty key at character " + std::to_string(i + 1));
    if (path.substr(i, end - i).find(']') != std::string::npos) fail("']' without '['");
    out.emplace_back(path.substr(i, end - i));
    i = end;
    while (i < path.size() && path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string::npos) fail("'[' without ']'");
      const std::string digits = path.substr(i + 1, close - i - 1);
      if (digits.empty() || digits.size() > 9) fail("expected a list index [0], [1], ...");
      for (char c : digits) {
        if (!std::isdigit(static_cast<unsigned char>(c))) fail("index '" + digits + "' is not a whole number");
      }
      out.emplace_back(static_cast<std::size_t>(std::stoul(digits)));
      i = close + 1;
    }
    if (i < path.size()) {
      if (path[i] != '.') fail("expected '.' or '[' at character " + std::to_string(i + 1));
      ++i;
      if (i == path.size()) fail("ends with '.'");
    }
  }
  return out;
}

void setKeyPath(YAML::Node root, const std::vector<KeyStep>& path, const YAML::Node& value) {
  if (path.empty()) throw std::invalid_argument("key path is empty");
  // yaml-cpp's `node = other` writes into the tree; reset() moves the handle, which walking needs
  YAML::Node node;
  node.reset(root);
  for (std::size_t i = 0; i < path.size(); ++i) {
    const bool last = i + 1 == path.size();
    if (const std::string* key = std::get_if<std::string>(&path[i])) {
      if (!node.IsMap() && !node.IsNull()) {
        throw std::invalid_argument("'" + describe(path, i) + "' is not a map, so it has no key '" + *key + "'");
      }
      if (last) {
        node[*key] = copyWithoutMarks(value);
        return;
      }
      // a missing section is made as an empty map, which the next step then fills
      const YAML::Node& here = node;
      if (!here[*key]) node[*key] = YAML::Node(YAML::NodeType::Map);
      YAML::Node next = node[*key];
      node.reset(next);
    } else {
      const std::size_t k = std::get<std::size_t>(path[i]);
      if (!node.IsSequence()) {
        throw std::invalid_argument("'" + describe(path, i) + "' is not a list, so it has no element [" +
                                    std::to_string(k) + "]");
      }
      if (k >= node.size()) {
        throw std::invalid_argument("'" + describe(path, i) + "' has " + std::to_string(node.size()) +
                                    " elements, so it has no element [" + std::to_string(k) + "]");
      }
      if (last) {
        node[k] = copyWithoutMarks(value);
        return;
      }
      YAML::Node next = node[k];
      node.reset(next);
    }
  }
}

std::optional<YAML::Node> findKeyPath(const YAML::Node& root, const std::vector<KeyStep>& path) {
  YAML::Node node;
  node.reset(root);
  for (const KeyStep& step : path) {
    // const access: a lookup must not add the key it looks for
    const YAML::Node& here = node;
    YAML::Node next;
    if (const std::string* key = std::get_if<std::string>(&step)) {
      if (!here.IsMap() || !here[*key]) return std::nullopt;
      next.reset(here[*key]);
    } else {
      const std::size_t k = std::get<std::size_t>(step);
      if (!here.IsSequence() || k >= here.size()) return std::nullopt;
      next.reset(here[k]);
    }
    node.reset(next);
  }
  return node;
}

}  // namespace pushsim::app
