// Unit shapes built once at start-up: positions and normals interleaved.
#pragma once

#include <vector>

namespace trigrasp::widgets::primitives {

struct Geometry {
    std::vector<float> vertices;  ///< x y z nx ny nz per vertex
    std::vector<unsigned> indices;
};

Geometry sphere(int slices, int stacks);  ///< radius 1 at the origin
Geometry cylinder(int slices);            ///< radius 1, z from 0 to 1, capped
Geometry cone(int slices);                ///< apex at the origin, base radius 1 at z = 1
Geometry box();                           ///< half extents 1
Geometry disc(int slices);                ///< radius 1 in z = 0, normal +z

}  // namespace trigrasp::widgets::primitives
