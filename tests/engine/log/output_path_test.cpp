#include "engine/log/output_path.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "engine/log/atomic_file.hpp"
#include "tests/support/temp_dir.hpp"

namespace pushsim::engine {
namespace {

using pushsim::testing::TempDir;

// the message of the std::invalid_argument that `check` throws
template <typename Check>
std::string refusal(Check check) {
  try {
    check();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  ADD_FAILURE() << "not refused";
  return "";
}

std::size_t entries(const std::filesystem::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
  return n;
}

TEST(OutputPath, MissingFoldersAreMadeAndNothingIsLeftInThem) {
  TempDir dir;
  prepareOutputFolder(dir.path() / "a" / "b", "--out");
  EXPECT_TRUE(std::filesystem::is_directory(dir.path() / "a" / "b"));
  EXPECT_EQ(entries(dir.path() / "a" / "b"), 0u);
  prepareOutputFile(dir.path() / "c" / "video.mp4", "--video");
  EXPECT_TRUE(std::filesystem::is_directory(dir.path() / "c"));
  EXPECT_EQ(entries(dir.path() / "c"), 0u);
}

TEST(OutputPath, UnwritablePathsNameTheOptionAndThePath) {
  TempDir dir;
  const std::string file = dir.write("file.txt", "x");
  EXPECT_EQ(refusal([&] { prepareOutputFolder(file + "/out", "--out"); }).rfind("--out: '" + file + "/out' cannot be made as a folder: ", 0),
            0u);
  EXPECT_EQ(refusal([&] { prepareOutputFolder(file, "--out"); }), "--out: '" + file + "' exists and is not a folder");
  EXPECT_EQ(refusal([&] { prepareOutputFile(file + "/t.csv", "--trials"); }),
            "--trials: '" + file + "' (the folder of 't.csv') exists and is not a folder");
  EXPECT_EQ(refusal([&] { prepareOutputFile(dir.path(), "--video"); }).rfind("--video: output '" + dir.path().string() + "' exists and is a folder", 0),
            0u);
  EXPECT_EQ(refusal([&] { prepareOutputFile("/proc/pushsim.csv", "--out"); }).rfind("--out: '/proc/pushsim.csv' cannot be written: ", 0), 0u);
  EXPECT_EQ(refusal([&] { prepareOutputFile("", "--out"); }), "--out: an output file is required, got an empty path");
  EXPECT_EQ(refusal([&] { prepareOutputFolder("", "--out"); }), "--out: an output folder is required, got an empty path");
}

// a FIFO where the temporary goes is refused at once: opened for writing without a reader, it
// would block for ever
TEST(OutputPath, AFifoInTheWayDoesNotBlock) {
  TempDir dir;
  const std::filesystem::path file = dir.path() / "log.csv";
  ASSERT_EQ(::mkfifo(atomicTemporaryPath(file).c_str(), 0600), 0);
  EXPECT_NE(refusal([&] { prepareOutputFile(file, "--out"); }).find("cannot be written"), std::string::npos);
  EXPECT_TRUE(std::filesystem::is_fifo(atomicTemporaryPath(file)));
}

}  // namespace
}  // namespace pushsim::engine
