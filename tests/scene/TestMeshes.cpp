#include "TestMeshes.h"

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace trigrasp::scene::test {
namespace {

void quad(Soup& s, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    s.t.push_back({a, b, c});
    s.t.push_back({a, c, d});
}

template <class T>
void put(std::string& out, T value) {
    char b[sizeof(T)];
    std::memcpy(b, &value, sizeof(T));
    out.append(b, sizeof(T));
}

std::string binaryBuffer(const Soup& s) {
    std::string b;
    for (const auto& p : s.v)
        for (int k = 0; k < 3; ++k) put(b, static_cast<float>(p[k]));
    for (const auto& t : s.t)
        for (auto i : t) put(b, i);
    return b;
}

std::string base64(const std::string& in) {
    static const char* a = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < in.size(); i += 3) {
        std::uint32_t n = std::uint8_t(in[i]) << 16;
        if (i + 1 < in.size()) n |= std::uint8_t(in[i + 1]) << 8;
        if (i + 2 < in.size()) n |= std::uint8_t(in[i + 2]);
        out += a[(n >> 18) & 63];
        out += a[(n >> 12) & 63];
        out += i + 1 < in.size() ? a[(n >> 6) & 63] : '=';
        out += i + 2 < in.size() ? a[n & 63] : '=';
    }
    return out;
}

std::string gltfJson(const Soup& s, const std::string& uri, std::size_t bytes) {
    Eigen::Vector3d lo = s.v[0], hi = s.v[0];
    for (const auto& p : s.v) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    std::ostringstream o;
    o.precision(9);
    const std::size_t pos = 12 * s.v.size();
    o << R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
      << R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1,"mode":4}]}],)"
      << R"("buffers":[{"byteLength":)" << bytes << (uri.empty() ? "" : R"(,"uri":")" + uri + "\"")
      << "}],"
      << R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":)" << pos
      << R"(,"target":34962},)"
      << R"({"buffer":0,"byteOffset":)" << pos << R"(,"byteLength":)" << 12 * s.t.size()
      << R"(,"target":34963}],)"
      << R"("accessors":[{"bufferView":0,"componentType":5126,"count":)" << s.v.size()
      << R"(,"type":"VEC3","min":[)" << lo.x() << "," << lo.y() << "," << lo.z() << "],\"max\":["
      << hi.x() << "," << hi.y() << "," << hi.z() << "]},"
      << R"({"bufferView":1,"componentType":5125,"count":)" << 3 * s.t.size()
      << R"(,"type":"SCALAR"}]})";
    return o.str();
}

std::uint32_t crc32(const std::string& data) {
    std::uint32_t c = 0xFFFFFFFFu;
    for (unsigned char ch : data) {
        c ^= ch;
        for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
    }
    return ~c;
}

/// A zip archive with stored (uncompressed) entries.
std::string zipStored(const std::vector<std::pair<std::string, std::string>>& files) {
    std::string out, central;
    for (const auto& [name, data] : files) {
        const auto offset = static_cast<std::uint32_t>(out.size());
        const std::uint32_t crc = crc32(data), size = static_cast<std::uint32_t>(data.size());
        auto header = [&](std::string& h, bool isCentral) {
            put<std::uint32_t>(h, isCentral ? 0x02014b50u : 0x04034b50u);
            if (isCentral) put<std::uint16_t>(h, 20);
            for (std::uint16_t v : {20, 0, 0, 0, 0})
                put(h, v);  // version, flags, method, time, date
            put(h, crc), put(h, size), put(h, size);
            put<std::uint16_t>(h, static_cast<std::uint16_t>(name.size()));
            put<std::uint16_t>(h, 0);
            if (isCentral) {
                for (std::uint16_t v : {0, 0, 0}) put(h, v);
                put<std::uint32_t>(h, 0), put(h, offset);
            }
            h += name;
        };
        header(out, false);
        out += data;
        header(central, true);
    }
    const auto centralOffset = static_cast<std::uint32_t>(out.size());
    out += central;
    put<std::uint32_t>(out, 0x06054b50u);
    put<std::uint16_t>(out, 0), put<std::uint16_t>(out, 0);
    put<std::uint16_t>(out, static_cast<std::uint16_t>(files.size()));
    put<std::uint16_t>(out, static_cast<std::uint16_t>(files.size()));
    put<std::uint32_t>(out, static_cast<std::uint32_t>(central.size()));
    put(out, centralOffset);
    put<std::uint16_t>(out, 0);
    return out;
}

/// The file ending of a text format.
std::string textEnding(Format f) {
    static const std::map<Format, std::string> endings{{Format::Obj, ".obj"},
                                                       {Format::StlAscii, ".stl"},
                                                       {Format::PlyAscii, ".ply"},
                                                       {Format::Off, ".off"},
                                                       {Format::Collada, ".dae"}};
    return endings.at(f);
}

std::string text(const Soup& s, Format f) {
    std::ostringstream o;
    o.precision(9);
    auto facets = [&](auto&& each) {
        for (const auto& t : s.t)
            each(t, (s.v[t[1]] - s.v[t[0]]).cross(s.v[t[2]] - s.v[t[0]]).normalized());
    };
    switch (f) {
        case Format::Obj:
            for (const auto& p : s.v) o << "v " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
            for (const auto& t : s.t)
                o << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
            break;
        case Format::StlAscii:
            o << "solid test\n";
            facets([&](const auto& t, const Eigen::Vector3d& n) {
                o << "facet normal " << n.x() << ' ' << n.y() << ' ' << n.z() << "\nouter loop\n";
                for (auto i : t)
                    o << "vertex " << s.v[i].x() << ' ' << s.v[i].y() << ' ' << s.v[i].z() << '\n';
                o << "endloop\nendfacet\n";
            });
            o << "endsolid test\n";
            break;
        case Format::PlyAscii:
            o << "ply\nformat ascii 1.0\nelement vertex " << s.v.size()
              << "\nproperty float x\nproperty float y\nproperty float z\nelement face "
              << s.t.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
            for (const auto& p : s.v) o << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
            for (const auto& t : s.t) o << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
            break;
        case Format::Off:
            o << "OFF\n" << s.v.size() << ' ' << s.t.size() << " 0\n";
            for (const auto& p : s.v) o << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
            for (const auto& t : s.t) o << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
            break;
        case Format::Collada: {
            o << R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
<asset><unit meter="1"/><up_axis>Z_UP</up_axis></asset>
<library_geometries><geometry id="g"><mesh><source id="p"><float_array id="pa" count=")"
              << 3 * s.v.size() << "\">";
            for (const auto& p : s.v) o << p.x() << ' ' << p.y() << ' ' << p.z() << ' ';
            o << R"(</float_array><technique_common><accessor source="#pa" count=")" << s.v.size()
              << R"(" stride="3"><param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
<vertices id="v"><input semantic="POSITION" source="#p"/></vertices><triangles count=")"
              << s.t.size() << R"("><input semantic="VERTEX" source="#v" offset="0"/><p>)";
            for (const auto& t : s.t) o << t[0] << ' ' << t[1] << ' ' << t[2] << ' ';
            o << R"(</p></triangles></mesh></geometry></library_geometries>
<library_visual_scenes><visual_scene id="s"><node id="n"><instance_geometry url="#g"/></node></visual_scene></library_visual_scenes>
<scene><instance_visual_scene url="#s"/></scene></COLLADA>
)";
            break;
        }
        default:
            throw std::logic_error("not a text format");
    }
    return o.str();
}

std::string threeMfModel(const Soup& s) {
    std::ostringstream o;
    o.precision(9);
    o << R"(<?xml version="1.0" encoding="UTF-8"?>
<model unit="millimeter" xml:lang="en-US" xmlns="http://schemas.microsoft.com/3dmanufacturing/core/2015/02">
<resources><object id="1" type="model"><mesh><vertices>)";
    for (const auto& p : s.v)
        o << "<vertex x=\"" << p.x() << "\" y=\"" << p.y() << "\" z=\"" << p.z() << "\"/>";
    o << "</vertices><triangles>";
    for (const auto& t : s.t)
        o << "<triangle v1=\"" << t[0] << "\" v2=\"" << t[1] << "\" v3=\"" << t[2] << "\"/>";
    o << "</triangles></mesh></object></resources><build><item objectid=\"1\"/></build></model>\n";
    return o.str();
}

}  // namespace

Soup box(const Eigen::Vector3d& size) {
    Soup s;
    for (int i = 0; i < 8; ++i)
        s.v.push_back(0.5 * Eigen::Vector3d((i & 1 ? 1 : -1) * size.x(),
                                            (i & 2 ? 1 : -1) * size.y(),
                                            (i & 4 ? 1 : -1) * size.z()));
    quad(s, 0, 2, 3, 1), quad(s, 4, 5, 7, 6);  // -z, +z
    quad(s, 0, 1, 5, 4), quad(s, 2, 6, 7, 3);  // -y, +y
    quad(s, 0, 4, 6, 2), quad(s, 1, 3, 7, 5);  // -x, +x
    return s;
}

Soup cylinder(double radius, double height, int n) {
    Soup s;
    for (int k = 0; k < n; ++k) {
        const double a = 2 * std::numbers::pi * k / n;
        s.v.emplace_back(radius * std::cos(a), radius * std::sin(a), 0.0);
        s.v.emplace_back(radius * std::cos(a), radius * std::sin(a), height);
    }
    const auto bottom = static_cast<std::uint32_t>(s.v.size());
    s.v.emplace_back(0, 0, 0);
    s.v.emplace_back(0, 0, height);
    for (int k = 0; k < n; ++k) {
        const auto a = static_cast<std::uint32_t>(2 * k),
                   b = static_cast<std::uint32_t>(2 * ((k + 1) % n));
        quad(s, a, b, b + 1, a + 1);
        s.t.push_back({bottom, b, a});
        s.t.push_back({bottom + 1, a + 1, b + 1});
    }
    return s;
}

Soup uvSurface(const std::function<double(double phi, double a)>& radius, double pole, int n,
               int rings) {
    Soup s;
    s.v.emplace_back(0, 0, -pole);
    for (int i = 1; i < rings; ++i) {
        const double phi = std::numbers::pi * i / rings;
        for (int k = 0; k < n; ++k) {
            const double a = 2 * std::numbers::pi * k / n;
            const double r = radius(phi, a);
            s.v.emplace_back(r * std::sin(phi) * std::cos(a), r * std::sin(phi) * std::sin(a),
                             -r * std::cos(phi));
        }
    }
    s.v.emplace_back(0, 0, pole);
    const auto top = static_cast<std::uint32_t>(s.v.size() - 1);
    auto at = [n](int ring, int k) {
        return static_cast<std::uint32_t>(1 + (ring - 1) * n + (k % n));
    };
    for (int k = 0; k < n; ++k) {
        s.t.push_back({0, at(1, k + 1), at(1, k)});
        s.t.push_back({top, at(rings - 1, k), at(rings - 1, k + 1)});
        for (int i = 1; i < rings - 1; ++i)
            quad(s, at(i, k), at(i, k + 1), at(i + 1, k + 1), at(i + 1, k));
    }
    return s;
}

Soup uvSphere(double radius, int n, int rings) {
    return uvSurface([radius](double, double) { return radius; }, radius, n, rings);
}

Soup hollowBox(const Eigen::Vector3d& size, const Eigen::Vector3d& cavitySize) {
    Soup s = box(size);
    const Soup cavity = box(cavitySize);
    const auto base = static_cast<std::uint32_t>(s.v.size());
    s.v.insert(s.v.end(), cavity.v.begin(), cavity.v.end());
    for (const auto& tri : cavity.t) s.t.push_back({tri[0] + base, tri[2] + base, tri[1] + base});
    return s;
}

std::vector<Format> allFormats() {
    return {Format::Obj,       Format::StlAscii, Format::StlBinary,    Format::PlyAscii,
            Format::PlyBinary, Format::Off,      Format::GltfEmbedded, Format::GltfExternal,
            Format::Glb,       Format::ThreeMf,  Format::Collada};
}

std::string formatName(Format f) {
    static const char* names[] = {"obj",        "stl-ascii", "stl-binary",    "ply-ascii",
                                  "ply-binary", "off",       "gltf-embedded", "gltf-external",
                                  "glb",        "3mf",       "collada"};
    return names[static_cast<int>(f)];
}

void writeBytes(const std::string& path, const std::string& bytes) {
    std::ofstream f(path, std::ios::binary);
    f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!f) throw std::runtime_error("cannot write " + path);
}

std::string write(const Soup& s, Format f, const std::string& dir, const std::string& base) {
    const std::string stem = dir + "/" + base;
    switch (f) {
        case Format::Obj:
        case Format::StlAscii:
        case Format::PlyAscii:
        case Format::Off:
        case Format::Collada: {
            const std::string path = stem + textEnding(f);
            writeBytes(path, text(s, f));
            return path;
        }
        case Format::StlBinary: {
            std::string b(80, ' ');
            put(b, static_cast<std::uint32_t>(s.t.size()));
            for (const auto& t : s.t) {
                const Eigen::Vector3d n =
                    (s.v[t[1]] - s.v[t[0]]).cross(s.v[t[2]] - s.v[t[0]]).normalized();
                for (int k = 0; k < 3; ++k) put(b, static_cast<float>(n[k]));
                for (auto i : t)
                    for (int k = 0; k < 3; ++k) put(b, static_cast<float>(s.v[i][k]));
                put<std::uint16_t>(b, 0);
            }
            writeBytes(stem + ".stl", b);
            return stem + ".stl";
        }
        case Format::PlyBinary: {
            std::string b =
                "ply\nformat binary_little_endian 1.0\nelement vertex " +
                std::to_string(s.v.size()) +
                "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
                std::to_string(s.t.size()) +
                "\nproperty list uchar int vertex_indices\nend_header\n";
            for (const auto& p : s.v)
                for (int k = 0; k < 3; ++k) put(b, static_cast<float>(p[k]));
            for (const auto& t : s.t) {
                put<std::uint8_t>(b, 3);
                for (auto i : t) put(b, static_cast<std::int32_t>(i));
            }
            writeBytes(stem + ".ply", b);
            return stem + ".ply";
        }
        case Format::GltfEmbedded: {
            const std::string buf = binaryBuffer(s);
            writeBytes(
                stem + ".gltf",
                gltfJson(s, "data:application/octet-stream;base64," + base64(buf), buf.size()));
            return stem + ".gltf";
        }
        case Format::GltfExternal: {
            const std::string buf = binaryBuffer(s);
            writeBytes(stem + ".bin", buf);
            writeBytes(stem + ".gltf", gltfJson(s, base + ".bin", buf.size()));
            return stem + ".gltf";
        }
        case Format::Glb: {
            std::string js = gltfJson(s, "", binaryBuffer(s).size()), buf = binaryBuffer(s);
            js.append((4 - js.size() % 4) % 4, ' ');
            buf.append((4 - buf.size() % 4) % 4, '\0');
            std::string b = "glTF";
            put<std::uint32_t>(b, 2);
            put(b, static_cast<std::uint32_t>(12 + 8 + js.size() + 8 + buf.size()));
            put(b, static_cast<std::uint32_t>(js.size()));
            b += "JSON" + js;
            put(b, static_cast<std::uint32_t>(buf.size()));
            b += std::string("BIN\0", 4) + buf;
            writeBytes(stem + ".glb", b);
            return stem + ".glb";
        }
        case Format::ThreeMf: {
            const std::string types = R"(<?xml version="1.0" encoding="UTF-8"?>
<Types xmlns="http://schemas.openxmlformats.org/package/2006/content-types"><Default Extension="rels" ContentType="application/vnd.openxmlformats-package.relationships+xml"/><Default Extension="model" ContentType="application/vnd.ms-package.3dmanufacturing-3dmodel+xml"/></Types>)";
            const std::string rels = R"(<?xml version="1.0" encoding="UTF-8"?>
<Relationships xmlns="http://schemas.openxmlformats.org/package/2006/relationships"><Relationship Target="/3D/3dmodel.model" Id="rel0" Type="http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel"/></Relationships>)";
            writeBytes(stem + ".3mf", zipStored({{"[Content_Types].xml", types},
                                                 {"_rels/.rels", rels},
                                                 {"3D/3dmodel.model", threeMfModel(s)}}));
            return stem + ".3mf";
        }
    }
    throw std::logic_error("unknown format");
}

}  // namespace trigrasp::scene::test
