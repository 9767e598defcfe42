#include "scene/MeshCleanup.h"

#include <Eigen/Geometry>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include "scene/Distance.h"

namespace trigrasp::scene {
namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

std::uint64_t bitsOf(double d) {
    d += 0.0;  // -0.0 and 0.0 weld
    std::uint64_t u = 0;
    std::memcpy(&u, &d, sizeof u);
    return u;
}

std::uint64_t hashPosition(const Eigen::Vector3d& p) {
    std::uint64_t h = bitsOf(p.x()) * 0x9E3779B97F4A7C15ull;
    h ^= bitsOf(p.y()) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
    h ^= bitsOf(p.z()) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
    return h ^ (h >> 29);
}

bool degenerate(const std::array<std::uint32_t, 3>& t, const std::vector<Eigen::Vector3d>& v) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return true;
    const Eigen::Vector3d e1 = v[t[1]] - v[t[0]], e2 = v[t[2]] - v[t[0]], e3 = v[t[2]] - v[t[1]];
    const double longest = std::max({e1.squaredNorm(), e2.squaredNorm(), e3.squaredNorm()});
    return e1.cross(e2).norm() <= 1e-12 * longest;  // corners collinear to rounding
}

/// Faces around each vertex, compressed rows.
struct VertexFaces {
    std::vector<std::uint32_t> start, faces;
    VertexFaces(std::size_t vertexCount, const std::vector<std::array<std::uint32_t, 3>>& tris)
        : start(vertexCount + 1, 0), faces(3 * tris.size()) {
        for (const auto& t : tris)
            for (auto i : t) ++start[i + 1];
        for (std::size_t i = 0; i < vertexCount; ++i) start[i + 1] += start[i];
        std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
        for (std::uint32_t f = 0; f < tris.size(); ++f)
            for (auto i : tris[f]) faces[fill[i]++] = f;
    }
};

int cornerOf(const std::array<std::uint32_t, 3>& t, std::uint32_t v) {
    return t[0] == v ? 0 : t[1] == v ? 1 : t[2] == v ? 2 : -1;
}

struct Topology {
    /// Per face edge (3f + e, edge from corner e to e+1): the other face, kNone
    /// on a boundary or non-manifold edge.
    std::vector<std::uint32_t> neighbour;
    std::vector<bool> manifoldClosed;  ///< per face: all three edges shared by exactly two faces
};

Topology analyse(const std::vector<std::array<std::uint32_t, 3>>& tris, std::size_t vertexCount,
                 CleanupReport& report) {
    const VertexFaces around(vertexCount, tris);
    Topology topo{std::vector<std::uint32_t>(3 * tris.size(), kNone),
                  std::vector<bool>(tris.size(), true)};
    for (std::uint32_t f = 0; f < tris.size(); ++f) {
        for (int e = 0; e < 3; ++e) {
            const std::uint32_t a = tris[f][e], b = tris[f][(e + 1) % 3];
            std::uint32_t users = 1, other = kNone, smallest = f;
            for (std::uint32_t k = around.start[a]; k < around.start[a + 1]; ++k) {
                const std::uint32_t g = around.faces[k];
                if (g == f || cornerOf(tris[g], b) < 0) continue;
                ++users;
                other = g;
                smallest = std::min(smallest, g);
            }
            if (users == 2) {
                topo.neighbour[3 * f + e] = other;
                continue;
            }
            topo.manifoldClosed[f] = false;
            if (users == 1)
                ++report.boundaryEdges;
            else if (smallest == f)
                ++report.nonManifoldEdges;
        }
    }
    return topo;
}

/// Edge a->b of face f runs the same way in face g (before any flips)?
bool sameDirection(const std::array<std::uint32_t, 3>& g, std::uint32_t a, std::uint32_t b) {
    const int ca = cornerOf(g, a);
    return g[(ca + 1) % 3] == b;
}

double signedVolume(const std::vector<std::uint32_t>& faces,
                    const std::vector<std::array<std::uint32_t, 3>>& tris,
                    const std::vector<std::uint8_t>& flip, const std::vector<Eigen::Vector3d>& v) {
    double six = 0;
    for (auto f : faces) {
        const auto& t = tris[f];
        const double d = v[t[0]].dot(v[t[1]].cross(v[t[2]]));
        six += flip[f] ? -d : d;
    }
    return six / 6.0;
}

/// A closed edge-connected part: its faces and bounding box.
struct Shell {
    std::vector<std::uint32_t> faces;
    Eigen::Vector3d lo, hi;
};

Shell shellOf(std::vector<std::uint32_t> faces,
              const std::vector<std::array<std::uint32_t, 3>>& tris,
              const std::vector<Eigen::Vector3d>& v) {
    Shell s;
    s.faces = std::move(faces);
    s.lo = s.hi = v[tris[s.faces.front()][0]];
    for (auto f : s.faces)
        for (auto i : tris[f]) {
            s.lo = s.lo.cwiseMin(v[i]);
            s.hi = s.hi.cwiseMax(v[i]);
        }
    return s;
}

/// Is POINT inside closed shell OUTER? Ray parity in three fixed general
/// directions, majority vote (a ray grazing an edge cannot decide alone).
bool insideShell(const Eigen::Vector3d& point, const Shell& outer,
                 const std::vector<std::array<std::uint32_t, 3>>& tris,
                 const std::vector<Eigen::Vector3d>& v) {
    static const Eigen::Vector3d dirs[3] = {Eigen::Vector3d(0.5773, 0.6412, 0.5064).normalized(),
                                            Eigen::Vector3d(-0.7123, 0.2987, -0.6352).normalized(),
                                            Eigen::Vector3d(0.1877, -0.8461, 0.4990).normalized()};
    int odd = 0;
    for (const auto& d : dirs) {
        int hits = 0;
        for (auto f : outer.faces)
            if (geom::rayTriangle(point, d, v[tris[f][0]], v[tris[f][1]], v[tris[f][2]]) > 0)
                ++hits;
        odd += hits % 2;
    }
    return odd >= 2;
}

/// How many other closed shells enclose shell A: those whose bounding box
/// strictly contains A's and that contain the centroid of A's first triangle.
int nestingDepth(std::size_t a, const std::vector<Shell>& shells,
                 const std::vector<std::array<std::uint32_t, 3>>& tris,
                 const std::vector<Eigen::Vector3d>& v) {
    const auto& t = tris[shells[a].faces.front()];
    const Eigen::Vector3d probe = (v[t[0]] + v[t[1]] + v[t[2]]) / 3.0;
    int depth = 0;
    for (std::size_t b = 0; b < shells.size(); ++b) {
        if (b == a) continue;
        const Shell& o = shells[b];
        if ((shells[a].lo.array() <= o.lo.array()).any() ||
            (shells[a].hi.array() >= o.hi.array()).any())
            continue;
        if (insideShell(probe, o, tris, v)) ++depth;
    }
    return depth;
}

/// Consistent winding per edge-connected part. Closed parts face out of the
/// solid: a shell inside an even number of others (0: an outer surface) gets
/// a positive signed volume, one inside an odd number (a cavity) a negative
/// one, so the solid's volume is outer minus cavities. Open parts keep the
/// winding most of their triangles had.
void orient(std::vector<std::array<std::uint32_t, 3>>& tris, const std::vector<Eigen::Vector3d>& v,
            const Topology& topo, CleanupReport& report) {
    std::vector<std::uint8_t> flip(tris.size(), 0), seen(tris.size(), 0);
    std::vector<std::uint32_t> part;
    std::vector<Shell> shells;
    for (std::uint32_t seed = 0; seed < tris.size(); ++seed) {
        if (seen[seed]) continue;
        ++report.components;
        part.clear();
        part.push_back(seed);
        seen[seed] = 1;
        bool closed = true;
        for (std::size_t q = 0; q < part.size(); ++q) {
            const std::uint32_t f = part[q];
            closed = closed && topo.manifoldClosed[f];
            for (int e = 0; e < 3; ++e) {
                const std::uint32_t g = topo.neighbour[3 * f + e];
                if (g == kNone) continue;
                const bool same = sameDirection(tris[g], tris[f][e], tris[f][(e + 1) % 3]);
                const std::uint8_t want = static_cast<std::uint8_t>(same ^ flip[f]);
                if (!seen[g]) {
                    seen[g] = 1;
                    flip[g] = want;
                    part.push_back(g);
                } else if (flip[g] != want) {
                    report.orientable = false;
                }
            }
        }
        if (closed) {
            shells.push_back(shellOf(part, tris, v));
            continue;
        }
        std::size_t flipped = 0;
        for (auto f : part) flipped += flip[f];
        if (2 * flipped > part.size())
            for (auto f : part) flip[f] ^= 1;
    }
    for (std::size_t a = 0; a < shells.size(); ++a) {
        const bool cavity = shells.size() > 1 && nestingDepth(a, shells, tris, v) % 2 == 1;
        report.cavities += cavity;
        const bool negative = signedVolume(shells[a].faces, tris, flip, v) < 0;
        if (negative != cavity)
            for (auto f : shells[a].faces) flip[f] ^= 1;
    }
    for (std::size_t f = 0; f < tris.size(); ++f) {
        if (!flip[f]) continue;
        std::swap(tris[f][1], tris[f][2]);
        ++report.flippedTriangles;
    }
}

}  // namespace

// Open addressing, kept at most half full. The table starts at a quarter of
// the expected input, as files that repeat corners (STL) share each about six
// times, and grows when needed: a small table stays in cache.
PositionWelder::PositionWelder(std::vector<Eigen::Vector3d>& out, std::size_t expectedInput)
    : out_(out) {
    table_.assign(std::bit_ceil(std::max<std::size_t>(64, expectedInput / 4)), kNone);
    mask_ = table_.size() - 1;
    for (std::uint32_t i = 0; i < out_.size(); ++i) {
        std::size_t slot = hashPosition(out_[i]) & mask_;
        while (table_[slot] != kNone) slot = (slot + 1) & mask_;
        table_[slot] = i;
    }
}

void PositionWelder::grow() {
    table_.assign(2 * table_.size(), kNone);
    mask_ = table_.size() - 1;
    for (std::uint32_t i = 0; i < out_.size(); ++i) {
        if (!out_[i].allFinite()) continue;
        std::size_t slot = hashPosition(out_[i]) & mask_;
        while (table_[slot] != kNone) slot = (slot + 1) & mask_;
        table_[slot] = i;
    }
}

std::uint32_t PositionWelder::add(const Eigen::Vector3d& p) {
    const auto next = static_cast<std::uint32_t>(out_.size());
    if (!p.allFinite()) {
        out_.push_back(p);
        return next;
    }
    std::size_t slot = hashPosition(p) & mask_;
    while (table_[slot] != kNone) {
        if (out_[table_[slot]] == p) return table_[slot];
        slot = (slot + 1) & mask_;
    }
    table_[slot] = next;
    out_.push_back(p);
    if (2 * out_.size() > table_.size()) grow();
    return next;
}

std::vector<Text> CleanupReport::warnings() const {
    std::vector<Text> w;
    const std::string of = std::to_string(inputTriangles);
    if (nonFiniteTriangles)
        w.emplace_back(TG_TEXT("trigrasp::scene",
                               "dropped %1 of %2 triangles with a NaN or infinite coordinate"),
                       std::vector<Text>{std::to_string(nonFiniteTriangles), of});
    if (degenerateTriangles)
        w.emplace_back(
            TG_TEXT("trigrasp::scene", "dropped %1 of %2 degenerate triangles (zero area)"),
            std::vector<Text>{std::to_string(degenerateTriangles), of});
    if (boundaryEdges)
        w.emplace_back(
            TG_TEXT("trigrasp::scene",
                    "the mesh is open (%1 boundary edges): volume, centre of mass and inertia are "
                    "not those of a solid"),
            std::vector<Text>{std::to_string(boundaryEdges)});
    if (nonManifoldEdges)
        w.emplace_back(
            TG_TEXT(
                "trigrasp::scene",
                "%1 non-manifold edges (shared by three or more triangles): mass properties are "
                "unreliable"),
            std::vector<Text>{std::to_string(nonManifoldEdges)});
    if (!orientable)
        w.emplace_back(
            TG_TEXT("trigrasp::scene",
                    "the surface has no consistent winding: mass properties are unreliable"));
    if (flippedTriangles)
        w.emplace_back(
            TG_TEXT("trigrasp::scene", "re-wound %1 triangles to a consistent outward winding"),
            std::vector<Text>{std::to_string(flippedTriangles)});
    return w;
}

TriangleMesh cleanupMesh(RawMesh raw, CleanupReport& report) {
    report = CleanupReport{};
    report.inputTriangles = raw.triangles.size();
    std::vector<Eigen::Vector3d> welded;
    std::vector<std::uint32_t> remap(raw.positions.size(), kNone);
    if (raw.welded) {
        welded = std::move(raw.positions);
        for (std::uint32_t i = 0; i < welded.size(); ++i)
            if (welded[i].allFinite()) remap[i] = i;
    } else {
        welded.reserve(raw.positions.size());
        PositionWelder welder(welded, raw.positions.size());
        for (std::size_t i = 0; i < raw.positions.size(); ++i)
            if (raw.positions[i].allFinite()) remap[i] = welder.add(raw.positions[i]);
    }
    raw.positions = {};

    // Filtered in place: the kept triangles reuse the input's storage.
    std::vector<std::array<std::uint32_t, 3>> kept = std::move(raw.triangles);
    std::size_t keep = 0;
    for (std::size_t k = 0; k < kept.size(); ++k) {
        const auto t = kept[k];
        std::array<std::uint32_t, 3> m{};
        bool finite = true;
        for (int c = 0; c < 3; ++c) {
            m[c] = t[c] < remap.size() ? remap[t[c]] : kNone;
            finite = finite && m[c] != kNone;
        }
        if (!finite)
            ++report.nonFiniteTriangles;
        else if (degenerate(m, welded))
            ++report.degenerateTriangles;
        else
            kept[keep++] = m;
    }
    kept.resize(keep);
    raw.triangles = {};

    TriangleMesh mesh;
    mesh.vertices.reserve(welded.size());
    std::vector<std::uint32_t> compact(welded.size(), kNone);
    for (auto& t : kept)
        for (auto& i : t) {
            if (compact[i] == kNone) {
                compact[i] = static_cast<std::uint32_t>(mesh.vertices.size());
                mesh.vertices.push_back(welded[i]);
            }
            i = compact[i];
        }
    mesh.triangles = std::move(kept);
    const Topology topo = analyse(mesh.triangles, mesh.vertices.size(), report);
    orient(mesh.triangles, mesh.vertices, topo, report);
    mesh.watertight = report.watertight() && !mesh.triangles.empty();
    finishMesh(mesh);
    return mesh;
}

void finishMesh(TriangleMesh& mesh) {
    mesh.boundsMin = mesh.boundsMax =
        mesh.vertices.empty() ? Eigen::Vector3d::Zero() : mesh.vertices.front();
    for (const auto& v : mesh.vertices) {
        mesh.boundsMin = mesh.boundsMin.cwiseMin(v);
        mesh.boundsMax = mesh.boundsMax.cwiseMax(v);
    }
}

}  // namespace trigrasp::scene
