#include "viewport/Primitives.h"

#include <cmath>
#include <numbers>

namespace trigrasp::widgets::primitives {
namespace {

void vertex(Geometry& g, float x, float y, float z, float nx, float ny, float nz) {
    g.vertices.insert(g.vertices.end(), {x, y, z, nx, ny, nz});
}

unsigned count(const Geometry& g) { return static_cast<unsigned>(g.vertices.size() / 6); }

void quad(Geometry& g, unsigned a, unsigned b, unsigned c, unsigned d) {
    g.indices.insert(g.indices.end(), {a, b, c, a, c, d});
}

void cap(Geometry& g, int slices, float z, float nz) {
    const unsigned centre = count(g);
    vertex(g, 0, 0, z, 0, 0, nz);
    constexpr float tau = 2 * std::numbers::pi_v<float>;
    for (int i = 0; i <= slices; ++i) {
        const float a = tau * i / slices;
        vertex(g, std::cos(a), std::sin(a), z, 0, 0, nz);
    }
    for (int i = 0; i < slices; ++i) {
        const unsigned p = centre + 1 + i, q = centre + 2 + i;
        if (nz > 0)
            g.indices.insert(g.indices.end(), {centre, p, q});
        else
            g.indices.insert(g.indices.end(), {centre, q, p});
    }
}

}  // namespace

Geometry sphere(int slices, int stacks) {
    Geometry g;
    constexpr float pi = std::numbers::pi_v<float>;
    for (int s = 0; s <= stacks; ++s) {
        const float phi = pi * s / stacks;
        for (int i = 0; i <= slices; ++i) {
            const float th = 2 * pi * i / slices;
            const float x = std::sin(phi) * std::cos(th), y = std::sin(phi) * std::sin(th),
                        z = std::cos(phi);
            vertex(g, x, y, z, x, y, z);
        }
    }
    for (int s = 0; s < stacks; ++s)
        for (int i = 0; i < slices; ++i) {
            const unsigned a = s * (slices + 1) + i, b = a + slices + 1;
            quad(g, a, b, b + 1, a + 1);
        }
    return g;
}

Geometry cylinder(int slices) {
    Geometry g;
    constexpr float tau = 2 * std::numbers::pi_v<float>;
    for (int i = 0; i <= slices; ++i) {
        const float a = tau * i / slices, c = std::cos(a), s = std::sin(a);
        vertex(g, c, s, 0, c, s, 0);
        vertex(g, c, s, 1, c, s, 0);
    }
    for (int i = 0; i < slices; ++i) quad(g, 2 * i, 2 * i + 2, 2 * i + 3, 2 * i + 1);
    cap(g, slices, 0, -1);
    cap(g, slices, 1, 1);
    return g;
}

Geometry cone(int slices) {
    Geometry g;
    constexpr float tau = 2 * std::numbers::pi_v<float>;
    const float k = 1.0f / std::sqrt(2.0f);
    for (int i = 0; i <= slices; ++i) {
        const float a = tau * i / slices, c = std::cos(a), s = std::sin(a);
        vertex(g, 0, 0, 0, c * k, s * k, -k);
        vertex(g, c, s, 1, c * k, s * k, -k);
    }
    for (int i = 0; i < slices; ++i)
        g.indices.insert(g.indices.end(),
                         {unsigned(2 * i), unsigned(2 * i + 3), unsigned(2 * i + 1)});
    cap(g, slices, 1, 1);
    return g;
}

Geometry box() {
    Geometry g;
    const float n[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (const auto& f : n) {
        // Two axes spanning the face, ordered so that u x v = n.
        float u[3] = {f[1] != 0 || f[2] != 0 ? 1.f : 0.f, f[0] != 0 ? 1.f : 0.f, 0};
        if (f[2] != 0) {
            u[0] = 1;
            u[1] = 0;
        }
        float v[3] = {f[1] * u[2] - f[2] * u[1], f[2] * u[0] - f[0] * u[2],
                      f[0] * u[1] - f[1] * u[0]};
        const unsigned base = count(g);
        const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
        for (const auto& c : corners)
            vertex(g, f[0] + c[0] * u[0] + c[1] * v[0], f[1] + c[0] * u[1] + c[1] * v[1],
                   f[2] + c[0] * u[2] + c[1] * v[2], f[0], f[1], f[2]);
        quad(g, base, base + 1, base + 2, base + 3);
    }
    return g;
}

Geometry disc(int slices) {
    Geometry g;
    cap(g, slices, 0, 1);
    return g;
}

}  // namespace trigrasp::widgets::primitives
