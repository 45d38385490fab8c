// FileDigestCache: a file's FNV-1a, taken again when the file changes.
#include "engine/scenario/file_digests.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "tests/support/temp_dir.hpp"

namespace pushsim::engine {
namespace {

TEST(FileDigests, AFileDigestIsTheFnvOfItsBytesAndFollowsItsChanges) {
  const pushsim::testing::TempDir dir;
  // FNV-1a 64 of "a" (the published test vector)
  EXPECT_EQ(fnv1a(kFnvOffset, "a"), 0xaf63dc4c8601ec8cull);
  const std::string path = dir.write("f.txt", "abc");
  FileDigestCache cache;
  EXPECT_EQ(cache.digest(path), fnv1a(kFnvOffset, "abc"));
  EXPECT_EQ(cache.digest(path), fnv1a(kFnvOffset, "abc"));
  std::ofstream(path) << "abcd";
  EXPECT_EQ(cache.digest(path), fnv1a(kFnvOffset, "abcd"));
  EXPECT_EQ(cache.digest((dir.path() / "missing").string()), kFnvOffset);
}

}  // namespace
}  // namespace pushsim::engine
