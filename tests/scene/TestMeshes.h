// Test data made at test time: closed meshes with known closed forms and
// writers for every import format (files go to a temporary directory).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace trigrasp::scene::test {

struct Soup {
    std::vector<Eigen::Vector3d> v;
    std::vector<std::array<std::uint32_t, 3>> t;  ///< outward, counter-clockwise
};

Soup box(const Eigen::Vector3d& size);  ///< centred on the origin
Soup cylinder(double radius, double height,
              int segments);  ///< axis z, base at z = 0, inscribed polygon
Soup uvSphere(double radius, int segments,
              int rings);  ///< centred on the origin, vertices on the sphere
/// A closed surface on a UV sphere's grid of SEGMENTS by RINGS: the vertex at
/// polar angle phi (from -z) and azimuth a lies RADIUS(phi, a) from the
/// origin, the poles at (0, 0, -POLE) and (0, 0, POLE).
Soup uvSurface(const std::function<double(double phi, double a)>& radius, double pole, int segments,
               int rings);
/// A box of SIZE with a box of CAVITYSIZE inside it, wound into the cavity
/// (its faces turned towards the material); both centred on the origin.
Soup hollowBox(const Eigen::Vector3d& size, const Eigen::Vector3d& cavitySize);

enum class Format {
    Obj,
    StlAscii,
    StlBinary,
    PlyAscii,
    PlyBinary,
    Off,
    GltfEmbedded,
    GltfExternal,
    Glb,
    ThreeMf,
    Collada
};
std::vector<Format> allFormats();
std::string formatName(Format f);
/// Writes SOUP as DIR/BASENAME.<ext>; returns the path.
std::string write(const Soup& soup, Format f, const std::string& dir, const std::string& baseName);
void writeBytes(const std::string& path, const std::string& bytes);

}  // namespace trigrasp::scene::test
