#include "control/model/package_lookup.hpp"

#include <tinyxml.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace pushsim::control {
namespace {

namespace fs = std::filesystem;

// the <name> of dir/package.xml, or nullopt without a readable one
std::optional<std::string> manifestName(const fs::path& dir) {
  const fs::path manifest = dir / "package.xml";
  std::error_code ec;
  if (!fs::is_regular_file(manifest, ec)) return std::nullopt;
  TiXmlDocument doc(manifest.string());
  if (!doc.LoadFile()) return std::nullopt;
  const TiXmlElement* package = doc.FirstChildElement("package");
  const TiXmlElement* name = package != nullptr ? package->FirstChildElement("name") : nullptr;
  if (name == nullptr || name->GetText() == nullptr) return std::nullopt;
  return std::string(name->GetText());
}

bool isPackage(const fs::path& dir, const std::string& name) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return false;
  const std::optional<std::string> manifest = manifestName(dir);
  if (manifest) return *manifest == name;
  return dir.filename() == name;
}

}  // namespace

std::optional<std::string> findPackage(const std::vector<PackagePaths>& lists,
                                       const std::string& name) {
  for (const PackagePaths& list : lists) {
    for (const std::string& d : list.dirs) {
      const fs::path dir(d);
      if (isPackage(dir, name)) return dir.lexically_normal().string();
      std::error_code ec;
      if (!fs::is_directory(dir, ec)) continue;
      // the folder named like the package first, then any other (sorted: reproducible)
      if (isPackage(dir / name, name)) return (dir / name).lexically_normal().string();
      std::vector<fs::path> subs;
      for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
        if (e.is_directory(ec)) subs.push_back(e.path());
      }
      std::sort(subs.begin(), subs.end());
      for (const fs::path& sub : subs) {
        if (manifestName(sub) == name) return sub.lexically_normal().string();
      }
    }
  }
  return std::nullopt;
}

std::optional<std::string> resolvePackageUri(const std::vector<PackagePaths>& lists,
                                             const std::string& uri) {
  const std::string prefix = "package://";
  if (uri.rfind(prefix, 0) != 0) throw std::invalid_argument("not a package:// URI: '" + uri + "'");
  const std::string rest = uri.substr(prefix.size());
  const std::size_t slash = rest.find('/');
  const std::string name = rest.substr(0, slash);
  if (name.empty()) throw std::invalid_argument("package:// URI without a package name: '" + uri + "'");
  const std::optional<std::string> dir = findPackage(lists, name);
  if (!dir) return std::nullopt;
  if (slash == std::string::npos) return *dir;
  return (fs::path(*dir) / rest.substr(slash + 1)).lexically_normal().string();
}

std::string describePackagePaths(const std::vector<PackagePaths>& lists) {
  std::string out;
  for (const PackagePaths& list : lists) {
    if (!out.empty()) out += "; ";
    out += list.origin + " (";
    if (list.dirs.empty()) out += "empty or unset";
    for (std::size_t i = 0; i < list.dirs.size(); ++i) out += (i > 0 ? ", " : "") + list.dirs[i];
    out += ")";
  }
  return out.empty() ? "no package paths" : out;
}

PackagePaths rosPackagePath(const char* value) {
  PackagePaths out;
  out.origin = "ROS_PACKAGE_PATH";
  if (value == nullptr) return out;
  const std::string text(value);
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t end = std::min(text.find(':', begin), text.size());
    if (end > begin) out.dirs.push_back(text.substr(begin, end - begin));
    begin = end + 1;
  }
  return out;
}

}  // namespace pushsim::control
