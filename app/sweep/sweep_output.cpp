#include "app/sweep/sweep_output.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cstdio>
#include <stdexcept>

#include "engine/log/atomic_file.hpp"
#include "engine/log/json_writer.hpp"
#include "engine/scenario/input_file.hpp"

namespace pushsim::app {

std::string hexHash(std::uint64_t hash) {
  char text[32];
  std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

std::string manifestJson(const SweepManifest& m) {
  engine::JsonWriter j;
  j.beginObject();
  j.key("pushsim_version").value(m.pushsim_version);
  j.key("spec").value(m.spec);
  j.key("spec_hash").value(m.spec_hash);
  j.key("scenario").value(m.scenario);
  j.key("scenario_hash").value(m.scenario_hash);
  j.key("kind").value(m.kind);
  j.key("case_count").value(static_cast<double>(m.case_count));
  j.key("shard").value(std::to_string(m.shard_index) + "/" + std::to_string(m.shard_count));
  j.key("shard_cases").value(static_cast<double>(m.shard_cases));
  j.key("finished").value(static_cast<double>(m.finished));
  j.endObject();
  return j.str();
}

SweepManifest readManifest(const std::filesystem::path& dir) {
  const std::string path = (dir / "manifest.json").string();
  YAML::Node root;
  try {
    root = YAML::Load(engine::readInputFile(path, "manifest", 1u << 20));
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(path + ": not a sweep manifest (" + e.msg + ")");
  }
  auto text = [&](const char* key) {
    if (!root.IsMap() || !root[key] || !root[key].IsScalar()) {
      throw std::invalid_argument(path + ": " + key + ": missing; not a sweep manifest");
    }
    return root[key].Scalar();
  };
  auto count = [&](const char* key) {
    const std::string s = text(key);
    std::size_t n = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), n);
    if (ec != std::errc() || end != s.data() + s.size()) {
      throw std::invalid_argument(path + ": " + key + ": expected a count, got '" + s + "'");
    }
    return n;
  };
  SweepManifest m;
  m.pushsim_version = text("pushsim_version");
  m.spec = text("spec");
  m.spec_hash = text("spec_hash");
  m.scenario = text("scenario");
  m.scenario_hash = text("scenario_hash");
  m.kind = text("kind");
  m.case_count = count("case_count");
  const std::string shard = text("shard");
  if (std::sscanf(shard.c_str(), "%zu/%zu", &m.shard_index, &m.shard_count) != 2) {
    throw std::invalid_argument(path + ": shard: expected I/N, got '" + shard + "'");
  }
  m.shard_cases = count("shard_cases");
  m.finished = count("finished");
  return m;
}

std::string csvHeader(const std::vector<std::string>& columns) {
  std::string out;
  for (const std::string& c : columns) out += (out.empty() ? "" : ",") + c;
  return out;
}

std::filesystem::path caseFilePath(const std::filesystem::path& dir, std::size_t id) {
  return dir / "cases" / (std::to_string(id) + ".csv");
}

void writeCaseFile(const std::filesystem::path& dir, std::size_t id, const std::string& header,
                   const std::string& row) {
  const std::filesystem::path path = caseFilePath(dir, id);
  std::filesystem::create_directories(path.parent_path());
  engine::writeFileAtomic(path, header + "\n" + row + "\n");
}

std::optional<std::string> readCaseRow(const std::filesystem::path& dir, std::size_t id,
                                       const std::string& header) {
  const std::filesystem::path path = caseFilePath(dir, id);
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::nullopt;
  const std::string text = engine::readInputFile(path.string(), "case file", 1u << 20);
  const std::size_t nl = text.find('\n');
  if (nl == std::string::npos || text.substr(0, nl) != header) {
    throw std::invalid_argument(path.string() + ": the case was written by a sweep with other columns "
                                "(another spec); use another --out");
  }
  const std::string row = text.substr(nl + 1);
  if (row.empty() || row.back() != '\n' || row.find('\n') != row.size() - 1) {
    throw std::invalid_argument(path.string() + ": expected the header and one row");
  }
  const std::string line = row.substr(0, row.size() - 1);
  if (rowCaseId(line, path.string()) != id) {
    throw std::invalid_argument(path.string() + ": holds the row of another case");
  }
  return line;
}

std::size_t rowCaseId(const std::string& row, const std::string& where) {
  const std::size_t comma = row.find(',');
  const std::string field = row.substr(0, comma);
  std::size_t id = 0;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), id);
  if (field.empty() || ec != std::errc() || end != field.data() + field.size()) {
    throw std::invalid_argument(where + ": a row starts with '" + field + "', not a case id");
  }
  return id;
}

}  // namespace pushsim::app
