#include "engine/scenario/xml_depth.hpp"

#include <algorithm>

#include "engine/scenario/scenario_error.hpp"

namespace pushsim::engine {

void checkXmlDepth(std::string_view xml, const std::string& source, int max_depth) {
  int depth = 0;
  int line = 1;
  std::size_t i = 0;
  // moves i past the next `end`, counting lines; false when the text ends first
  auto skipPast = [&](std::string_view end) {
    const std::size_t at = xml.find(end, i);
    const std::size_t stop = at == std::string_view::npos ? xml.size() : at + end.size();
    line += static_cast<int>(std::count(xml.begin() + static_cast<std::ptrdiff_t>(i),
                                        xml.begin() + static_cast<std::ptrdiff_t>(stop), '\n'));
    i = stop;
    return at != std::string_view::npos;
  };
  while (i < xml.size()) {
    if (xml[i] != '<') {
      if (xml[i] == '\n') ++line;
      ++i;
      continue;
    }
    const std::string_view rest = xml.substr(i);
    if (rest.substr(0, 4) == "<!--") {
      if (!skipPast("-->")) return;
    } else if (rest.substr(0, 9) == "<![CDATA[") {
      if (!skipPast("]]>")) return;
    } else if (rest.size() > 1 && (rest[1] == '?' || rest[1] == '!' || rest[1] == '/')) {
      if (rest[1] == '/') --depth;
      if (!skipPast(">")) return;
    } else {
      // an opening tag; its attributes may hold '>' and "/>" only inside quotes
      const int tag_line = line;
      char quote = 0;
      std::size_t j = i + 1;
      for (; j < xml.size() && (quote != 0 || xml[j] != '>'); ++j) {
        if (xml[j] == '\n') ++line;
        if (quote != 0 && xml[j] == quote) {
          quote = 0;
        } else if (quote == 0 && (xml[j] == '"' || xml[j] == '\'')) {
          quote = xml[j];
        }
      }
      if (j >= xml.size()) return;
      if (xml[j - 1] != '/' && ++depth > max_depth) {
        throw ScenarioError(source + ":" + std::to_string(tag_line) + ": XML elements nested more than " +
                            std::to_string(max_depth) + " levels deep (a URDF needs 5)");
      }
      i = j + 1;
    }
  }
}

}  // namespace pushsim::engine
