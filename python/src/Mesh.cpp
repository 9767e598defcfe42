#include "Mesh.h"

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>

#include "Arrays.h"
#include "Files.h"
#include "scene/SceneChecks.h"

namespace trigrasp::python {

Mesh::Mesh(std::string file, scene::MeshLoadResult loaded)
    : path(std::move(file)),
      load(std::move(loaded)),
      props(scene::computeMassProperties(*load.mesh)) {}

const scene::RayPicker& Mesh::pickerOf() {
    if (!picker)
        picker = std::make_shared<scene::RayPicker>(std::make_shared<scene::BulletMesh>(load.mesh));
    return *picker;
}

namespace {

constexpr const char* kUnitsExpected = "auto, mm, cm, m, in or a scale in metres per file unit";

// units="auto" | "mm" | "cm" | "m" | "in", or a positive number (metres per file unit).
std::shared_ptr<Mesh> loadMeshFile(py::handle file, py::handle units) {
    const std::string path = pathOf(file, "path");
    std::optional<scene::Units> named;
    double scale = 0;
    if (py::isinstance<py::str>(units)) {
        named = scene::parseUnits(units.cast<std::string>());
        if (!named)
            throw py::value_error("units: expected " + std::string(kUnitsExpected) + ", got '" +
                                  units.cast<std::string>() + "'");
    } else if (py::isinstance<py::float_>(units) || py::isinstance<py::int_>(units)) {
        scale = units.cast<double>();
        if (!(std::isfinite(scale) && scale > 0))
            throw py::value_error("units: expected " + std::string(kUnitsExpected) + ", got " +
                                  grasp::formatNumber(scale));
    } else {
        throw py::value_error("units: expected " + std::string(kUnitsExpected) + ", got a " +
                              std::string(py::str(py::type::handle_of(units).attr("__name__"))));
    }
    requireReadableFile(path);
    py::gil_scoped_release released;
    return std::make_shared<Mesh>(
        path, named ? scene::loadMesh(path, *named) : scene::loadMesh(path, scale));
}

/// The area-weighted mean of the normals of the triangles at each vertex,
/// outward, unit (+z for a vertex of no triangle).
std::vector<Eigen::Vector3d> vertexNormals(const scene::TriangleMesh& m) {
    std::vector<Eigen::Vector3d> n(m.vertices.size(), Eigen::Vector3d::Zero());
    for (const auto& t : m.triangles) {
        const Eigen::Vector3d area2 =
            (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]);
        for (auto i : t) n[i] += area2;
    }
    for (auto& v : n) v = v.norm() > 0 ? Eigen::Vector3d(v.normalized()) : Eigen::Vector3d::UnitZ();
    return n;
}

py::array_t<double> vertices(const scene::TriangleMesh& m, bool normals) {
    const std::vector<Eigen::Vector3d> computed =
        normals ? vertexNormals(m) : std::vector<Eigen::Vector3d>{};
    const auto& v = normals ? computed : m.vertices;
    py::array_t<double> out({py::ssize_t(v.size()), py::ssize_t(3)});
    double* d = out.mutable_data();
    for (std::size_t i = 0; i < v.size(); ++i)
        for (int k = 0; k < 3; ++k) d[3 * i + k] = v[i][k];
    return out;
}

py::array_t<std::uint32_t> triangles(const scene::TriangleMesh& m) {
    py::array_t<std::uint32_t> out({py::ssize_t(m.triangles.size()), py::ssize_t(3)});
    if (!m.triangles.empty())
        std::memcpy(out.mutable_data(), m.triangles.data(),
                    m.triangles.size() * sizeof m.triangles[0]);
    return out;
}

py::object pick(Mesh& mesh, py::handle origin, py::handle direction, bool smooth) {
    const grasp::Vec3 o =
        vec3Of(asArray(origin, "origin", {3}, "a point in the object frame, metres"));
    const grasp::Vec3 d = vec3Of(asArray(direction, "direction", {3}, "the ray's direction"));
    // RayPicker throws std::invalid_argument (ValueError) for a zero or non-finite ray.
    const auto hit =
        mesh.pickerOf().pick(o, d, smooth ? scene::NormalMode::Smooth : scene::NormalMode::Flat);
    return hit ? py::cast(*hit) : py::object(py::none());
}

}  // namespace

void bindMesh(py::module_& m) {
    py::class_<scene::PickHit>(m, "Hit", "The first surface point along a ray (object frame).")
        .def_property_readonly("position",
                               [](const scene::PickHit& h) { return toArray(h.position); })
        .def_property_readonly("normal",
                               [](const scene::PickHit& h) { return toArray(h.normalInward); })
        .def_readonly("triangle", &scene::PickHit::triangle)
        .def_readonly("distance", &scene::PickHit::distance)
        .def("__repr__", [](const scene::PickHit& h) {
            return "<trigrasp.Hit position=" + grasp::formatVector(h.position) +
                   " normal=" + grasp::formatVector(h.normalInward) + ">";
        });

    py::class_<Mesh, std::shared_ptr<Mesh>>(
        m, "Mesh", "A triangle mesh in metres (object frame) with its mass properties.")
        .def_readonly("path", &Mesh::path)
        .def_property_readonly("vertices",
                               [](const Mesh& s) { return vertices(*s.load.mesh, false); })
        .def_property_readonly("vertex_normals",
                               [](const Mesh& s) { return vertices(*s.load.mesh, true); })
        .def_property_readonly("triangles", [](const Mesh& s) { return triangles(*s.load.mesh); })
        .def_property_readonly("bounds",
                               [](const Mesh& s) {
                                   return py::make_tuple(toArray(s.load.mesh->boundsMin),
                                                         toArray(s.load.mesh->boundsMax));
                               })
        .def_property_readonly("watertight", [](const Mesh& s) { return s.load.mesh->watertight; })
        .def_property_readonly("volume", [](const Mesh& s) { return s.props.volume; })
        .def_property_readonly("center_of_mass",
                               [](const Mesh& s) {
                                   return s.props.enclosesVolume
                                              ? py::object(toArray(s.props.centerOfMass))
                                              : py::object(py::none());
                               })
        .def_property_readonly("inertia_unit_density",
                               [](const Mesh& s) {
                                   return s.props.enclosesVolume
                                              ? py::object(matrixArray(s.props.inertiaUnitDensity))
                                              : py::object(py::none());
                               })
        .def_property_readonly("units",
                               [](const Mesh& s) {
                                   return s.load.units == scene::Units::Auto
                                              ? std::string("custom")
                                              : scene::unitName(s.load.units);
                               })
        .def_property_readonly("units_guessed", [](const Mesh& s) { return s.load.unitsGuessed; })
        .def_property_readonly("scale", [](const Mesh& s) { return s.load.scale; })
        .def_property_readonly("warnings",
                               [](const Mesh& s) {
                                   py::list out;
                                   for (const Text& w : scene::meshWarnings(s.load, s.props))
                                       out.append(w.english());
                                   return out;
                               })
        .def("pick", &pick, py::arg("origin"), py::arg("direction"), py::arg("smooth") = false,
             "The first surface point along the ray (object frame, m) as a Hit, or None. smooth: "
             "the "
             "interpolated normal that keeps creases, as the window picks; else the face's.")
        .def("__repr__", [](const Mesh& s) {
            return "<trigrasp.Mesh '" + s.path + "' " +
                   std::to_string(s.load.mesh->triangles.size()) + " triangles>";
        });

    m.def("load_mesh", &loadMeshFile, py::arg("path"), py::arg("units") = "auto",
          "Loads a mesh file (STL, OBJ, PLY, OFF, glTF ...) in metres. units: auto (guessed from "
          "the size), "
          "mm, cm, m, in, or a number of metres per file unit.");
}

}  // namespace trigrasp::python
