// Reading URDF text for HandModel: a parse through urdfdom that keeps its
// reason for a refusal, and the joints' names in the order the file lists
// them (urdfdom keeps them sorted by name). No Qt here.
#pragma once

#include <urdf_model/model.h>
#include <urdf_world/types.h>

#include <string>
#include <vector>

namespace trigrasp::hand {

struct ParsedUrdf {
    urdf::ModelInterfaceSharedPtr model;
    std::vector<std::string> jointOrder;  ///< <joint name> as the file lists them
};

/// Throws HandError "SOURCE: the URDF does not parse: REASON".
ParsedUrdf parseUrdf(const std::string& xml, const std::string& sourceName);

/// A file's whole text; throws HandError naming the file when it cannot be read.
std::string readTextFile(const std::string& path);

/// text with control characters written as escapes (a newline as \n), so that
/// a name or a library's reason quoted in a message keeps it on one line.
std::string oneLine(const std::string& text);

}  // namespace trigrasp::hand
