#include "app/gui/gui_script.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace pushsim::app {
namespace {

struct Arity {
  std::size_t min = 0;
  std::size_t max = 0;
  int numbers = 0;  // leading arguments that must be numbers
};

const std::map<std::string, Arity>& commands() {
  static const std::map<std::string, Arity> table = {
      {"key", {1, 1, 0}},          {"click", {2, 2, 2}},       {"drag", {4, 7, 4}},
      {"scroll", {3, 3, 3}},       {"move", {2, 2, 2}},       {"play", {0, 0, 0}},        {"pause", {0, 0, 0}},
      {"reset", {0, 0, 0}},        {"step", {1, 1, 1}},        {"speed", {1, 1, 1}},
      {"param", {2, 2, 0}},        {"overlay", {2, 2, 0}},     {"camera", {1, 1, 0}},
      {"joint", {1, 1, 0}},        {"open", {1, 1, 0}},        {"save-session", {1, 1, 0}},
      {"save-params", {1, 1, 0}},  {"screenshot", {1, 1, 0}},  {"wait-frames", {1, 1, 1}},
      {"wait-idle", {0, 0, 0}},    {"quit", {0, 0, 0}},        {"gait", {2, 2, 0}},
      {"walk", {1, 1, 0}},
  };
  return table;
}

bool parseNumber(const std::string& s, double& x) {
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
  return ec == std::errc() && end == s.data() + s.size() && std::isfinite(x);
}

}  // namespace

double scriptNumber(const ScriptCommand& c, std::size_t i, const std::string& file) {
  double x = 0.0;
  if (i >= c.args.size() || !parseNumber(c.args[i], x)) {
    throw std::invalid_argument(file + ":" + std::to_string(c.line) + ": " + c.name +
                                ": argument " + std::to_string(i + 1) + " must be a number");
  }
  return x;
}

std::vector<ScriptCommand> parseGuiScript(const std::string& text, const std::string& file) {
  std::vector<ScriptCommand> out;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream words(line);
    std::string time;
    if (!(words >> time)) continue;
    auto fail = [&](const std::string& why) {
      throw std::invalid_argument(file + ":" + std::to_string(line_no) + ": " + why);
    };
    ScriptCommand c;
    c.line = line_no;
    if (!parseNumber(time, c.t) || c.t < 0.0) fail("expected a time >= 0 [s], got '" + time + "'");
    if (!out.empty() && c.t < out.back().t) fail("times must not go backwards");
    if (!(words >> c.name)) fail("expected a command after the time");
    const auto it = commands().find(c.name);
    if (it == commands().end()) fail("unknown command '" + c.name + "'");
    for (std::string w; words >> w;) c.args.push_back(w);
    const Arity& a = it->second;
    if (c.args.size() < a.min || c.args.size() > a.max) {
      fail(c.name + " takes " +
           (a.min == a.max ? std::to_string(a.min) : std::to_string(a.min) + " to " + std::to_string(a.max)) +
           " arguments, got " + std::to_string(c.args.size()));
    }
    for (int i = 0; i < a.numbers; ++i) scriptNumber(c, static_cast<std::size_t>(i), file);
    if (c.name == "drag") {
      for (std::size_t i = 4; i < c.args.size(); ++i) {
        const std::string& w = c.args[i];
        double frames = 0.0;
        const bool ok = w == "left" || w == "right" || w == "middle" || w == "shift" ||
                        (i == 4 && parseNumber(w, frames) && frames >= 1.0);
        if (!ok) fail("drag: expected FRAMES (>= 1), a button or 'shift', got '" + w + "'");
      }
    }
    if (c.name == "overlay" && c.args[1] != "on" && c.args[1] != "off") {
      fail("overlay: expected on or off, got '" + c.args[1] + "'");
    }
    if (c.name == "walk" && c.args[0] != "start" && c.args[0] != "stop" && c.args[0] != "apply") {
      fail("walk: expected start, stop or apply, got '" + c.args[0] + "'");
    }
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<ScriptCommand> loadGuiScript(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read the script " + path);
  std::stringstream text;
  text << in.rdbuf();
  return parseGuiScript(text.str(), path);
}

}  // namespace pushsim::app
