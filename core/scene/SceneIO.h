// Reading and writing the scene document; see docs/scene-format.md.
#pragma once

#include <stdexcept>
#include <string>

#include "grasp/Text.h"
#include "scene/MeshLoader.h"
#include "scene/Scene.h"

namespace trigrasp::scene {

/// what() is English; text() the same message for translation.
class SceneError : public std::runtime_error, public TextCarrier {
public:
    explicit SceneError(Text text)
        : std::runtime_error(text.english()), TextCarrier(std::move(text)) {}
};

/// Parses and validates; errors name the field, what was expected and what came.
Scene loadScene(const std::string& path);
Scene parseScene(const std::string& jsonText, const std::string& sourceName);
std::string serializeScene(const Scene& scene);
/// Atomic write: temporary file in the same directory, then rename.
void saveScene(const Scene& scene, const std::string& path);
/// The mesh path resolved against the scene file's directory.
std::string resolveMeshPath(const Scene& scene, const std::string& scenePath);
/// The hand file's path resolved against the scene file's directory; "" for
/// a scene without a hand.
std::string resolveHandPath(const Scene& scene, const std::string& scenePath);
/// The scene's mesh: resolveMeshPath, scaled by unit_scale. Throws
/// MeshLoadError whose message names the field: "object.mesh: cannot open
/// mesh '/a/gone.obj': no such file".
MeshLoadResult loadSceneMesh(const Scene& scene, const std::string& scenePath);

}  // namespace trigrasp::scene
