// JsonWriter's strings: escapes, and text that is not UTF-8 (a scenario name) kept out of the
// file as U+FFFD so that summary.json stays valid JSON (issue 18).
#include "engine/log/json_writer.hpp"

#include <gtest/gtest.h>

#include <string>

namespace pushsim::engine {
namespace {

std::string stringValue(const std::string& s) {
  JsonWriter j;
  j.beginArray().value(s).endArray();
  const std::string doc = j.str();
  const std::size_t a = doc.find('"'), b = doc.rfind('"');
  return doc.substr(a + 1, b - a - 1);
}

TEST(JsonWriter, EscapesQuotesBackslashesAndControlCharacters) {
  EXPECT_EQ(stringValue("a\"b\\c\nd\te\x01"), "a\\\"b\\\\c\\nd\\te\\u0001");
}

TEST(JsonWriter, KeepsValidUtf8) {
  for (const std::string s : {"Gr\xc3\xbc\xc3\x9f" "e", "\xe6\x97\xa5\xe6\x9c\xac", "\xf0\x9f\xa4\x96 robot",
                              "\xef\xbf\xbd", "\xf4\x8f\xbf\xbf"}) {
    EXPECT_EQ(stringValue(s), s);
  }
}

TEST(JsonWriter, ReplacesEachBrokenByteWithTheReplacementCharacter) {
  const std::string r = "\\ufffd";
  EXPECT_EQ(stringValue("a\xff" "b"), "a" + r + "b");                // never a UTF-8 byte
  EXPECT_EQ(stringValue("a\xc3"), "a" + r);                          // truncated at the end
  EXPECT_EQ(stringValue("\xc3(x"), r + "(x");                        // bad continuation
  EXPECT_EQ(stringValue("\xc0\xaf"), r + r);                         // overlong '/'
  EXPECT_EQ(stringValue("\xed\xa0\x80"), r + r + r);                 // a UTF-16 surrogate
  EXPECT_EQ(stringValue("\xf4\x90\x80\x80"), r + r + r + r);         // above U+10FFFF
  EXPECT_EQ(stringValue("\x80\xc3\xbc"), r + "\xc3\xbc");            // stray continuation, then valid
}

}  // namespace
}  // namespace pushsim::engine
