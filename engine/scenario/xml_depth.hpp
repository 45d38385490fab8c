#pragma once
// A bound on how deeply a URDF's elements nest, checked before the XML reaches tinyxml, whose
// parser recurses once per level: about 10^5 nested elements overflow the stack (a crash, not
// an error; found by fuzz/). A URDF nests 5 levels (robot, link, visual, geometry, mesh).
#include <string>
#include <string_view>

namespace pushsim::engine {

inline constexpr int kMaxXmlDepth = 100;

/// @throws ScenarioError "source:line: ..." at the first element nested deeper than max_depth.
/// Only the nesting is read: malformed XML passes, for the XML parser to report.
void checkXmlDepth(std::string_view xml, const std::string& source, int max_depth = kMaxXmlDepth);

}  // namespace pushsim::engine
