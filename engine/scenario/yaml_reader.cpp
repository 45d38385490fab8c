#include "engine/scenario/yaml_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>

#include "engine/scenario/input_file.hpp"

namespace pushsim::engine {
namespace {

std::string joinPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

std::string typeName(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Scalar: return "'" + n.Scalar() + "'";
    case YAML::NodeType::Null: return "nothing";
    default: return "an undefined value";
  }
}

// "line:col" of the file's last character, where a quoted text left open ends
std::string endOfText(const std::string& text) {
  int line = 1, col = 0;
  for (std::size_t i = 0; i + 1 < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 0;
    } else {
      ++col;
    }
  }
  return std::to_string(line) + ":" + std::to_string(col + 1);
}

// Where each document starts, nothing else: the parser's events for refuseStuckDocument().
class DocumentStarts : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> starts;
  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

// yaml-cpp 0.7's LoadAll never returns when a top-level ',' stands where a document's value
// should start (",a", or '"a"' then a line ", b"; found by fuzz/): its parser ends an empty
// document there without consuming the ',' and starts the next one at the same place, for
// ever, allocating as it goes. The parser is run here first, and a document that starts where
// the previous one did is refused at that place.
void refuseStuckDocument(const std::string& file, const std::string& text) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStarts docs;
  while (parser.HandleNextDocument(docs)) {
    const std::size_t n = docs.starts.size();
    if (n >= 2 && docs.starts[n - 1].pos == docs.starts[n - 2].pos) {
      const YAML::Mark& m = docs.starts[n - 1];
      const std::string token = m.pos >= 0 && static_cast<std::size_t>(m.pos) < text.size()
                                    ? std::string(1, text[static_cast<std::size_t>(m.pos)])
                                    : "";
      throw ScenarioError(file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1) +
                          ": malformed YAML: unexpected '" + token + "' where a value should start" +
                          (token == "," ? " (a ',' separates items inside [ ] or { } only)" : ""));
    }
  }
}

}  // namespace

YamlNode YamlNode::loadFile(const std::string& file) {
  std::string text = readInputFile(file, "YAML file", 16u << 20);
  const std::size_t size = text.size();
  // yaml-cpp 0.7 ends a quoted text left open at the end of the file without an error when
  // a line break comes last ('name: "abc' and a newline loads as "abc "); an empty comment
  // after the last line break changes no valid file and makes it report the open quote
  text += text.empty() || text.back() == '\n' ? "#" : "\n#";
  try {
    refuseStuckDocument(file, text);
    // every document is parsed, so that a malformed one after the first is found, and more
    // than one is an error: YAML::Load would read the first and ignore the rest
    const std::vector<YAML::Node> documents = YAML::LoadAll(text);
    if (documents.size() > 1) {
      const YAML::Mark mark = documents[1].Mark();
      throw ScenarioError(file + (mark.is_null() ? "" : ":" + std::to_string(mark.line + 1) + ":" +
                                                          std::to_string(mark.column + 1)) +
                          ": the file holds " + std::to_string(documents.size()) +
                          " YAML documents; it must be one (remove the second '---' and what follows)");
    }
    return YamlNode(documents.empty() ? YAML::Node() : documents[0], file, "");
  } catch (const YAML::Exception& e) {
    // an error at the end is placed at the file's end, not in the comment added to it
    const std::string where = e.mark.pos >= static_cast<int>(size)
                                  ? endOfText(text.substr(0, size))
                                  : std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1);
    std::string why = e.msg;
    if (e.msg == YAML::ErrorMsg::EOF_IN_SCALAR) {
      why += " (the file ends inside a quoted text: a closing quote is missing)";
    } else if (const auto* deep = dynamic_cast<const YAML::DeepRecursion*>(&e)) {
      // yaml-cpp's own message for its depth limit is "bad file"
      why = "nested too deeply (" + std::to_string(deep->depth()) + " levels of lists or maps)";
    }
    throw ScenarioError(file + ":" + where + ": malformed YAML: " + why);
  }
}

std::string YamlNode::where() const {
  const YAML::Mark mark = node_.Mark();
  std::string out = file_;
  if (!mark.is_null()) {
    out += ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
  }
  return out;
}

void YamlNode::fail(const std::string& message) const {
  throw ScenarioError(where() + ": " + (path_.empty() ? "" : path_ + ": ") + message);
}

void YamlNode::expectMap(std::initializer_list<const char*> allowed) const {
  expectMap(std::vector<std::string>(allowed.begin(), allowed.end()));
}

// the keys of a map, in file order; a key that is not plain text, or that comes twice (yaml-cpp
// keeps both and a lookup finds the first), is an error at the key
std::vector<std::string> YamlNode::keys() const {
  if (!node_.IsMap()) fail("expected a map, got " + typeName(node_));
  std::vector<std::string> out;
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) {
      YamlNode(kv.first, file_, path_).fail("a map key must be plain text, got " + typeName(kv.first));
    }
    const std::string key = kv.first.Scalar();
    if (std::find(out.begin(), out.end(), key) != out.end()) {
      YamlNode(kv.first, file_, joinPath(path_, key)).fail("duplicate key (each key may appear once in a map)");
    }
    out.push_back(key);
  }
  return out;
}

void YamlNode::expectMap(const std::vector<std::string>& allowed) const {
  if (!node_.IsMap()) fail("expected a map, got " + typeName(node_));
  keys();
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string list;
      for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
      YamlNode(kv.first, file_, joinPath(path_, key))
          .fail("unknown key (allowed here: " + list + ")");
    }
  }
}

bool YamlNode::has(const std::string& key) const { return node_.IsMap() && node_[key]; }

YamlNode YamlNode::child(const std::string& key) const {
  if (!node_.IsMap()) fail("expected a map, got " + typeName(node_));
  const YAML::Node c = node_[key];
  if (!c) fail("missing required key '" + key + "'");
  return YamlNode(c, file_, joinPath(path_, key));
}

std::vector<YamlNode> YamlNode::items() const {
  if (!node_.IsSequence()) fail("expected a list, got " + typeName(node_));
  std::vector<YamlNode> out;
  for (std::size_t i = 0; i < node_.size(); ++i) {
    out.emplace_back(node_[i], file_, path_ + "[" + std::to_string(i) + "]");
  }
  return out;
}

std::vector<std::pair<std::string, YamlNode>> YamlNode::entries() const {
  if (!node_.IsMap()) fail("expected a map, got " + typeName(node_));
  keys();
  std::vector<std::pair<std::string, YamlNode>> out;
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    out.emplace_back(key, YamlNode(kv.second, file_, joinPath(path_, key)));
  }
  return out;
}

// yaml-cpp tags a quoted scalar "!": "0.3" is text, not a number, and accepting it would make
// the file mean something other than it says
static bool isQuoted(const YAML::Node& node) { return node.Tag() == "!"; }

double YamlNode::asDouble() const {
  if (!node_.IsScalar()) fail("expected a number, got " + typeName(node_));
  const std::string& s = node_.Scalar();
  if (isQuoted(node_)) fail("expected a number, got the quoted text \"" + s + "\" (remove the quotes)");
  double value = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || end != s.data() + s.size()) fail("expected a number, got '" + s + "'");
  if (!std::isfinite(value)) fail("must be finite, got '" + s + "'");
  return value;
}

int YamlNode::asInt() const {
  if (!node_.IsScalar()) fail("expected an integer, got " + typeName(node_));
  const std::string& s = node_.Scalar();
  if (isQuoted(node_)) fail("expected an integer, got the quoted text \"" + s + "\" (remove the quotes)");
  int value = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || end != s.data() + s.size()) fail("expected an integer, got '" + s + "'");
  return value;
}

std::uint64_t YamlNode::asUint64() const {
  if (!node_.IsScalar()) fail("expected a non-negative integer, got " + typeName(node_));
  const std::string& s = node_.Scalar();
  if (isQuoted(node_)) fail("expected a non-negative integer, got the quoted text \"" + s + "\" (remove the quotes)");
  std::uint64_t value = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || end != s.data() + s.size()) {
    fail("expected a non-negative integer, got '" + s + "'");
  }
  return value;
}

bool YamlNode::asBool() const {
  if (!node_.IsScalar()) fail("expected true or false, got " + typeName(node_));
  const std::string& s = node_.Scalar();
  if (isQuoted(node_)) fail("expected true or false, got the quoted text \"" + s + "\" (remove the quotes)");
  if (s == "true") return true;
  if (s == "false") return false;
  fail("expected true or false, got '" + s + "'");
}

std::string YamlNode::asString() const {
  if (!node_.IsScalar()) fail("expected text, got " + typeName(node_));
  return node_.Scalar();
}

Eigen::Vector3d YamlNode::asVector3() const {
  if (!node_.IsSequence() || node_.size() != 3) fail("expected a list of 3 numbers [x, y, z]");
  const std::vector<YamlNode> xs = items();
  return Eigen::Vector3d(xs[0].asDouble(), xs[1].asDouble(), xs[2].asDouble());
}

Eigen::VectorXd YamlNode::asVector() const {
  if (node_.IsScalar()) return Eigen::VectorXd::Constant(1, asDouble());
  const std::vector<YamlNode> xs = items();
  Eigen::VectorXd out(static_cast<Eigen::Index>(xs.size()));
  for (std::size_t i = 0; i < xs.size(); ++i) out[static_cast<Eigen::Index>(i)] = xs[i].asDouble();
  return out;
}

double YamlNode::getDouble(const std::string& key, double fallback) const {
  return has(key) ? child(key).asDouble() : fallback;
}
int YamlNode::getInt(const std::string& key, int fallback) const {
  return has(key) ? child(key).asInt() : fallback;
}
bool YamlNode::getBool(const std::string& key, bool fallback) const {
  return has(key) ? child(key).asBool() : fallback;
}
std::string YamlNode::getString(const std::string& key, const std::string& fallback) const {
  return has(key) ? child(key).asString() : fallback;
}
Eigen::Vector3d YamlNode::getVector3(const std::string& key, const Eigen::Vector3d& fallback) const {
  return has(key) ? child(key).asVector3() : fallback;
}

}  // namespace pushsim::engine
