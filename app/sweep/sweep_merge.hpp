#pragma once
// `pushsim sweep-merge`: the results of a sweep's shards (or of runs on several machines) in
// one results.csv, rows by case id, so that the layout a sweep ran in leaves no trace but
// the timing column.
#include <cstddef>
#include <filesystem>
#include <vector>

namespace pushsim::app {

struct MergeReport {
  std::size_t rows = 0;
  std::size_t case_count = 0;  // of the sweep
};

/// Merges the output folders `shards` into `out` (results.csv and manifest.json).
/// @throws std::invalid_argument naming the folder: a manifest of another spec or scenario
///   than the first folder's, other columns, a case in two folders, or (unless
///   allow_partial) a case in none.
MergeReport mergeSweeps(const std::vector<std::filesystem::path>& shards, const std::filesystem::path& out,
                        bool allow_partial);

}  // namespace pushsim::app
