#pragma once
// The files of a sweep's output folder:
//   cases/<id>.csv   one finished case: the header and its row, each written atomically, so a
//                    killed sweep loses only the cases in flight and --resume skips the rest
//   results.csv      the header and every finished case's row, by case id
//   manifest.json    what the rows are results of: the spec's and the scenario's hashes,
//                    the pushsim version, the case count and the shard
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace pushsim::app {

struct SweepManifest {
  std::string pushsim_version;
  std::string spec;             // the spec file, as given
  std::string spec_hash;        // 16 hex digits, FNV-1a of the spec's bytes
  std::string scenario;         // the base scenario file
  std::string scenario_hash;    // 16 hex digits, the loader's hash of it and its files
  std::string kind;             // run or max_impulse
  std::size_t case_count = 0;   // cases of the whole sweep
  std::size_t shard_index = 0;  // this folder's shard; a merge is 0 of 1
  std::size_t shard_count = 1;
  std::size_t shard_cases = 0;  // cases of the shard
  std::size_t finished = 0;     // rows in results.csv
};

/// The manifest as JSON.
std::string manifestJson(const SweepManifest& m);

/// Reads dir/manifest.json. @throws std::invalid_argument naming the file and the field.
SweepManifest readManifest(const std::filesystem::path& dir);

/// "%016llx" of a hash.
std::string hexHash(std::uint64_t hash);

/// The header line of results.csv for these columns.
std::string csvHeader(const std::vector<std::string>& columns);

/// dir/cases/<id>.csv
std::filesystem::path caseFilePath(const std::filesystem::path& dir, std::size_t id);

/// Writes one case's file atomically.
void writeCaseFile(const std::filesystem::path& dir, std::size_t id, const std::string& header,
                   const std::string& row);

/// The row of a finished case, or nothing if its file does not exist.
/// @throws std::invalid_argument naming the file when it holds another header (another
///   spec's case) or is not one row.
std::optional<std::string> readCaseRow(const std::filesystem::path& dir, std::size_t id,
                                       const std::string& header);

/// The case id that starts a results.csv row. @throws std::invalid_argument naming `where`.
std::size_t rowCaseId(const std::string& row, const std::string& where);

}  // namespace pushsim::app
