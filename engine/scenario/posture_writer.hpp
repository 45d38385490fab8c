#pragma once
// Writing a named posture into a postures file (posture_file.hpp), as `pushsim pose` does.
// The file is edited as text, not re-emitted from a YAML tree, so that its comments, its
// number formats and every other posture stay as they were byte for byte: the new posture
// is a block appended at the end of the `postures:` map, or put in the place of the one of
// the same name when replacing.
#include <string>
#include <vector>

#include "control/model/model.hpp"
#include "engine/scenario/posture_file.hpp"

namespace pushsim::engine {

/// The YAML block of one posture, keyed at `indent` spaces: its support, base pose, and
/// every joint of the model in joint order, numbers in shortest round-trip form; each of
/// `comments` is a "# ..." line under the key.
std::string postureBlock(const Posture& posture, const control::Model& model,
                         const std::vector<std::string>& comments, int indent);

/// `text` (the postures file at `path`, for messages; empty: a new file) with the posture
/// added. @throws ScenarioError naming path:line:col when the text is not a postures file
///   with a block-style `postures:` map, or when a posture of that name exists and
///   `replace` is false.
std::string postureFileWithPosture(const std::string& path, const std::string& text,
                                   const Posture& posture, const control::Model& model,
                                   const std::vector<std::string>& comments, bool replace);

/// Reads the file at `path` (a missing file starts empty), adds the posture and writes it
/// back atomically (engine::writeFileAtomic). @throws ScenarioError as above, or when the
///   path exists and is not a regular file.
void writePosture(const std::string& path, const Posture& posture, const control::Model& model,
                  const std::vector<std::string>& comments, bool replace);

}  // namespace pushsim::engine
