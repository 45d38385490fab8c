// The files of a sweep's folder: case files that refuse another spec's columns, manifests
// that read back, and merges that refuse what does not belong together.
#include "app/sweep/sweep_output.hpp"

#include <gtest/gtest.h>

#include "app/sweep/sweep_case_run.hpp"
#include "app/sweep/sweep_merge.hpp"
#include "tests/support/temp_dir.hpp"

namespace pushsim::app {
namespace {

using testing::readFile;
using testing::TempDir;

SweepManifest manifestOf(std::size_t index, std::size_t count, const std::string& spec_hash = "00000000000000aa") {
  SweepManifest m;
  m.pushsim_version = "1.0";
  m.spec = "s.yaml";
  m.spec_hash = spec_hash;
  m.scenario = "stand.yaml";
  m.scenario_hash = "00000000000000bb";
  m.kind = "run";
  m.case_count = 4;
  m.shard_index = index;
  m.shard_count = count;
  m.shard_cases = 2;
  m.finished = 2;
  return m;
}

void writeShard(const std::filesystem::path& dir, const SweepManifest& m, const std::string& csv) {
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "manifest.json") << manifestJson(m);
  std::ofstream(dir / "results.csv") << csv;
}

TEST(SweepOutput, ManifestReadsBack) {
  const TempDir dir;
  writeShard(dir.path(), manifestOf(1, 3), "case\n");
  const SweepManifest m = readManifest(dir.path());
  EXPECT_EQ(m.spec_hash, "00000000000000aa");
  EXPECT_EQ(m.scenario_hash, "00000000000000bb");
  EXPECT_EQ(m.case_count, 4u);
  EXPECT_EQ(m.shard_index, 1u);
  EXPECT_EQ(m.shard_count, 3u);
  std::ofstream(dir.path() / "manifest.json") << "[1, 2]";
  EXPECT_THROW(readManifest(dir.path()), std::invalid_argument);
}

TEST(SweepOutput, CaseFilesRefuseAnotherHeader) {
  const TempDir dir;
  EXPECT_FALSE(readCaseRow(dir.path(), 3, "case,outcome"));
  writeCaseFile(dir.path(), 3, "case,outcome", "3,completed");
  EXPECT_EQ(*readCaseRow(dir.path(), 3, "case,outcome"), "3,completed");
  EXPECT_THROW(readCaseRow(dir.path(), 3, "case,x,outcome"), std::invalid_argument);
  writeCaseFile(dir.path(), 4, "case,outcome", "3,completed");
  EXPECT_THROW(readCaseRow(dir.path(), 4, "case,outcome"), std::invalid_argument);
}

TEST(SweepOutput, MergeSortsByCaseIdAndRefusesAnotherSpec) {
  const TempDir dir;
  writeShard(dir.path() / "a", manifestOf(0, 2), "case,outcome,wall_time\n0,completed,1\n2,fell,1\n");
  writeShard(dir.path() / "b", manifestOf(1, 2), "case,outcome,wall_time\n1,completed,2\n3,completed,2\n");
  const MergeReport r = mergeSweeps({dir.path() / "b", dir.path() / "a"}, dir.path() / "m", false);
  EXPECT_EQ(r.rows, 4u);
  EXPECT_EQ(readFile((dir.path() / "m" / "results.csv").string()),
            "case,outcome,wall_time\n0,completed,1\n1,completed,2\n2,fell,1\n3,completed,2\n");
  EXPECT_EQ(readManifest(dir.path() / "m").shard_count, 1u);
  // another spec's shard
  writeShard(dir.path() / "c", manifestOf(1, 2, "00000000000000cc"), "case,outcome,wall_time\n1,completed,2\n3,completed,2\n");
  EXPECT_THROW(mergeSweeps({dir.path() / "a", dir.path() / "c"}, dir.path() / "m2", false), std::invalid_argument);
  // a case missing, unless partial; a case twice
  EXPECT_THROW(mergeSweeps({dir.path() / "a"}, dir.path() / "m3", false), std::invalid_argument);
  EXPECT_EQ(mergeSweeps({dir.path() / "a"}, dir.path() / "m3", true).rows, 2u);
  EXPECT_THROW(mergeSweeps({dir.path() / "a", dir.path() / "a"}, dir.path() / "m4", true), std::invalid_argument);
  // other columns
  writeShard(dir.path() / "d", manifestOf(1, 2), "case,x,outcome,wall_time\n1,0,completed,2\n3,0,completed,2\n");
  EXPECT_THROW(mergeSweeps({dir.path() / "a", dir.path() / "d"}, dir.path() / "m5", false), std::invalid_argument);
}

TEST(SweepOutput, CsvFieldsWithCommasAreQuoted) {
  EXPECT_EQ(csvField("0.5"), "0.5");
  EXPECT_EQ(csvField("[0, 1, 0]"), "\"[0, 1, 0]\"");
  EXPECT_EQ(csvField("a\"b"), "\"a\"\"b\"");
}

}  // namespace
}  // namespace pushsim::app
