// What a loaded mesh and scene are checked for: one list of mesh warnings,
// and contacts that lie on the surface with normals into the object. The CLI
// prints these warnings; the window should show them.
#pragma once

#include <string>
#include <vector>

#include "scene/BulletMesh.h"
#include "scene/MassProperties.h"
#include "scene/MeshLoader.h"
#include "scene/Scene.h"

namespace trigrasp::scene {

/// The load's warnings, then those of the mass properties that add to them:
/// "the mesh is not closed" is left out when the load already said why the
/// mesh is not watertight (open, non-manifold or without a consistent winding).
std::vector<Text> meshWarnings(const MeshLoadResult& load, const MassProperties& props);

struct ContactCheckSettings {
    /// A contact farther from the surface than this fraction of the mesh's
    /// bounding-box diagonal is off the surface. 1 %: a contact typed to the
    /// millimetre on a 10 cm object is within 0.5 mm (0.4 % of its 14 cm
    /// diagonal), a 64-sided can deviates from its circle by 0.12 % of the
    /// radius, while a contact meant for another object or typed in the wrong
    /// unit is off by the object's size or more.
    double maxDistanceFraction = 0.01;
    /// A normal more than this many degrees from the inward surface normal
    /// (the closest of the triangles nearest the contact) is tilted. 60: at a
    /// cube's corner a valid normal is 54.7 degrees from each face, at a
    /// right-angled edge up to 45, so anything within 60 can be a normal of
    /// the surface there. Beyond 90 it points out of the object.
    double maxNormalAngleDeg = 60.0;
};

/// Warnings, one per finding, each naming the contact's field:
///   "contacts[0].position: expected a point on the surface (within 0.0014 m,
///    1% of the object's size), got one 0.69 m from it"
///   "contacts[1].normal: expected a normal pointing into the object, got one
///    pointing out of it (180 degrees from the surface normal)"
///   "contacts[2].normal: expected a normal within 60 degrees of the surface
///    normal, got one 75 degrees from it"
/// Empty when every contact is on the surface with a plausible normal. The
/// normal is checked only for a contact on the surface of a watertight mesh
/// (an open mesh's winding, and so its inward side, is a guess).
std::vector<Text> checkContacts(const Scene& scene, const BulletMesh& mesh,
                                const ContactCheckSettings& settings = {});

}  // namespace trigrasp::scene
