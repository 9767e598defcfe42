// Mesh import through assimp: every mesh of a file merged into one.
#pragma once

#include "scene/Mesh.h"

#include <stdexcept>
#include <string>

namespace trigrasp::scene {

class MeshLoadError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct MeshLoadResult {
    MeshPtr mesh;
    std::vector<std::string> warnings;
};

/// Loads FILE, multiplies coordinates by scale. Throws MeshLoadError saying why.
MeshLoadResult loadMesh(const std::string& path, double scale = 1.0);

}  // namespace trigrasp::scene
