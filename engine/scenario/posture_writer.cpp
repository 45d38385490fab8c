#include "engine/scenario/posture_writer.hpp"

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <sstream>

#include "engine/log/atomic_file.hpp"
#include "engine/log/csv_writer.hpp"
#include "engine/scenario/input_file.hpp"
#include "engine/scenario/scenario_error.hpp"
#include "engine/scenario/yaml_reader.hpp"

namespace pushsim::engine {
namespace {

std::string number(double x) {
  std::string s;
  appendNumber(s, x);
  return s;
}

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string at(const std::string& path, const YAML::Mark& m) {
  return path + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

// a line that ends the block of the posture before it: blank, or a comment no deeper than
// the posture keys (it introduces what follows, or closes the file)
bool trailingLine(const std::string& line, std::size_t key_indent) {
  const std::size_t first = line.find_first_not_of(' ');
  return first == std::string::npos || (line[first] == '#' && first <= key_indent);
}

}  // namespace

std::string postureBlock(const Posture& posture, const control::Model& model,
                         const std::vector<std::string>& comments, int indent) {
  const std::string k(static_cast<std::size_t>(indent), ' ');
  const std::string c = k + "  ";
  std::string out = k + posture.name + ":\n";
  for (const std::string& line : comments) out += c + "# " + line + "\n";
  std::string support;
  if (posture.left_support) support = "left";
  if (posture.right_support) support += support.empty() ? "right" : ", right";
  out += c + "support: [" + support + "]\n";
  out += c + "base_position: [" + number(posture.q[0]) + ", " + number(posture.q[1]) + ", " +
         number(posture.q[2]) + "]\n";
  // q stores (x, y, z, w); the file reads [w, x, y, z]
  out += c + "base_orientation: [" + number(posture.q[6]) + ", " + number(posture.q[3]) + ", " +
         number(posture.q[4]) + ", " + number(posture.q[5]) + "]  # [w, x, y, z]\n";
  out += c + "joints:\n";
  for (int j = 0; j < model.nj; ++j) {
    out += c + "  " + model.joint_names[static_cast<std::size_t>(j)] + ": " + number(posture.q[7 + j]) + "\n";
  }
  return out;
}

std::string postureFileWithPosture(const std::string& path, const std::string& text,
                                   const Posture& posture, const control::Model& model,
                                   const std::vector<std::string>& comments, bool replace) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    return "postures:\n" + postureBlock(posture, model, comments, 2);
  }
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(at(path, e.mark) + ": malformed YAML: " + e.msg);
  }
  if (!root.IsMap() || root.size() != 1 || !root["postures"]) {
    throw ScenarioError(path + ": expected a postures file: one key, 'postures:', a map of named postures");
  }
  const YAML::Node map = root["postures"];
  if (!map.IsMap() || map.size() == 0 || map.Style() == YAML::EmitterStyle::Flow) {
    throw ScenarioError(at(path, map.Mark()) + ": postures: expected a block-style map of named postures "
                        "(one key per line), which a posture is written into as text");
  }
  struct Entry {
    std::string name;
    YAML::Mark mark;
  };
  std::vector<Entry> entries;
  for (auto it = map.begin(); it != map.end(); ++it) entries.push_back({it->first.as<std::string>(), it->first.Mark()});
  const std::size_t key_indent = static_cast<std::size_t>(entries.front().mark.column);

  std::vector<std::string> lines = splitLines(text);
  // the lines [begin, end) of entry i: from its key to the next key, less trailing lines
  auto blockEnd = [&](std::size_t i) {
    std::size_t end = i + 1 < entries.size() ? static_cast<std::size_t>(entries[i + 1].mark.line) : lines.size();
    const std::size_t begin = static_cast<std::size_t>(entries[i].mark.line);
    while (end > begin + 1 && trailingLine(lines[end - 1], key_indent)) --end;
    return end;
  };
  std::size_t begin = 0;
  std::size_t end = 0;
  bool found = false;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (entries[i].name != posture.name) continue;
    if (!replace) {
      throw ScenarioError(at(path, entries[i].mark) + ": postures." + posture.name +
                          ": a posture of this name exists already; it is replaced only when asked "
                          "(pushsim pose --force)");
    }
    begin = static_cast<std::size_t>(entries[i].mark.line);
    end = blockEnd(i);
    found = true;
  }
  if (!found) begin = end = blockEnd(entries.size() - 1);

  const std::string block = postureBlock(posture, model, comments, static_cast<int>(key_indent));
  std::string out;
  for (std::size_t i = 0; i < begin; ++i) out += lines[i] + "\n";
  out += block;
  for (std::size_t i = end; i < lines.size(); ++i) out += lines[i] + "\n";
  return out;
}

void writePosture(const std::string& path, const Posture& posture, const control::Model& model,
                  const std::vector<std::string>& comments, bool replace) {
  std::string text;
  if (std::filesystem::exists(path)) {
    YamlNode::loadFile(path);  // its checks and messages: size, one document, well-formed
    text = readInputFile(path, "postures file", 16u << 20);
  }
  const std::string out = postureFileWithPosture(path, text, posture, model, comments, replace);
  try {
    requireReplaceableOutput(path);
    writeFileAtomic(path, out);
  } catch (const std::exception& e) {
    throw ScenarioError(path + ": cannot write the postures file: " + e.what());
  }
}

}  // namespace pushsim::engine
