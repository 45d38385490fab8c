#include "engine/scenario/xml_depth.hpp"

#include <gtest/gtest.h>

#include <string>

#include "engine/scenario/scenario_error.hpp"

namespace pushsim::engine {
namespace {

std::string nested(int levels) {
  std::string xml = "<?xml version=\"1.0\"?>\n<!-- <a><a><a> -->\n";
  for (int i = 0; i < levels; ++i) xml += "<a x=\"/>\">\n";
  for (int i = 0; i < levels; ++i) xml += "</a>";
  return xml;
}

TEST(XmlDepth, TheBoundItselfPasses) { EXPECT_NO_THROW(checkXmlDepth(nested(100), "f.urdf")); }

TEST(XmlDepth, OneLevelMoreIsRefusedAtItsLine) {
  try {
    checkXmlDepth(nested(101), "f.urdf");
    FAIL() << "accepted";
  } catch (const ScenarioError& e) {
    // the prologue and the comment take lines 1-2; the 101st element is on line 103
    EXPECT_EQ(std::string(e.what()), "f.urdf:103: XML elements nested more than 100 levels deep (a URDF needs 5)");
  }
}

TEST(XmlDepth, SiblingsAndSelfClosedElementsDoNotNest) {
  std::string xml = "<robot>";
  for (int i = 0; i < 1000; ++i) xml += "<link name=\"l\"><inertial/><visual><geometry><box/></geometry></visual></link>";
  xml += "</robot>";
  EXPECT_NO_THROW(checkXmlDepth(xml, "f.urdf"));
}

}  // namespace
}  // namespace pushsim::engine
