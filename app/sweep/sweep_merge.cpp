#include "app/sweep/sweep_merge.hpp"

#include <map>
#include <sstream>
#include <stdexcept>
#include <string>

#include "app/sweep/sweep_output.hpp"
#include "engine/log/atomic_file.hpp"
#include "engine/log/output_path.hpp"
#include "engine/scenario/input_file.hpp"

namespace pushsim::app {

MergeReport mergeSweeps(const std::vector<std::filesystem::path>& shards, const std::filesystem::path& out,
                        bool allow_partial) {
  if (shards.empty()) throw std::invalid_argument("sweep-merge: give at least one output folder");
  engine::prepareOutputFolder(out, "--out");
  SweepManifest first;
  std::string header;
  std::map<std::size_t, std::pair<std::string, std::string>> rows;  // id -> row, folder
  for (std::size_t k = 0; k < shards.size(); ++k) {
    const std::filesystem::path& dir = shards[k];
    const SweepManifest m = readManifest(dir);
    if (k == 0) {
      first = m;
    } else if (m.spec_hash != first.spec_hash || m.scenario_hash != first.scenario_hash ||
               m.case_count != first.case_count || m.kind != first.kind) {
      throw std::invalid_argument("sweep-merge: '" + dir.string() + "' holds the results of another spec or scenario than '" +
                                  shards[0].string() + "' (spec hash " + m.spec_hash + " vs " + first.spec_hash +
                                  ", scenario hash " + m.scenario_hash + " vs " + first.scenario_hash + ")");
    }
    const std::string path = (dir / "results.csv").string();
    std::istringstream in(engine::readInputFile(path, "sweep results", 1u << 30));
    std::string line;
    if (!std::getline(in, line)) throw std::invalid_argument(path + ": empty, expected the header row");
    if (k == 0) {
      header = line;
    } else if (line != header) {
      throw std::invalid_argument(path + ": other columns than '" + shards[0].string() + "/results.csv'");
    }
    int n = 1;
    while (std::getline(in, line)) {
      ++n;
      if (line.empty()) continue;
      const std::size_t id = rowCaseId(line, path + ":" + std::to_string(n));
      if (id >= first.case_count) {
        throw std::invalid_argument(path + ":" + std::to_string(n) + ": case " + std::to_string(id) +
                                    " is beyond the sweep's " + std::to_string(first.case_count) + " cases");
      }
      const auto [it, fresh] = rows.emplace(id, std::make_pair(line, dir.string()));
      if (!fresh) {
        throw std::invalid_argument("sweep-merge: case " + std::to_string(id) + " is in both '" + it->second.second +
                                    "' and '" + dir.string() + "'");
      }
    }
  }
  if (!allow_partial && rows.size() != first.case_count) {
    std::size_t missing = 0;
    std::size_t example = 0;
    for (std::size_t id = first.case_count; id-- > 0;) {
      if (rows.count(id) == 0) {
        ++missing;
        example = id;
      }
    }
    throw std::invalid_argument("sweep-merge: " + std::to_string(missing) + " of " + std::to_string(first.case_count) +
                                " cases are in no folder (the first: case " + std::to_string(example) +
                                "); give every shard, or --partial");
  }
  std::string csv = header + "\n";
  for (const auto& [id, row] : rows) csv += row.first + "\n";
  SweepManifest merged = first;
  merged.shard_index = 0;
  merged.shard_count = 1;
  merged.shard_cases = first.case_count;
  merged.finished = rows.size();
  engine::writeFileAtomic(out / "results.csv", csv);
  engine::writeFileAtomic(out / "manifest.json", manifestJson(merged));
  return {rows.size(), first.case_count};
}

}  // namespace pushsim::app
