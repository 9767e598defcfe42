// A test soup as the picker and the scene checks take it: cleaned up, then
// handed to Bullet.
#pragma once

#include <memory>

#include "TestMeshes.h"
#include "scene/BulletMesh.h"
#include "scene/MeshCleanup.h"

namespace trigrasp::scene::test {

inline BulletMeshPtr bulletOf(const Soup& s) {
    CleanupReport r;
    return std::make_shared<BulletMesh>(
        std::make_shared<TriangleMesh>(cleanupMesh(RawMesh{s.v, s.t}, r)));
}

}  // namespace trigrasp::scene::test
