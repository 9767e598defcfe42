#include "scene/MeshLoader.h"

#include "scene/AssimpScene.h"

#include <assimp/Importer.hpp>
#include <assimp/ProgressHandler.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <system_error>

namespace trigrasp::scene {
namespace {

/// Forwards assimp's progress (import share: 0 .. 0.7) and aborts on cancel.
class Handler : public Assimp::ProgressHandler {
public:
    Handler(const MeshLoader::Progress& progress, const MeshLoader& loader)
        : progress_(progress), loader_(loader) {}
    bool Update(float percentage) override {
        if (progress_ && percentage >= 0) progress_(0.7 * std::clamp(double(percentage), 0.0, 1.0));
        return !loader_.cancelled();
    }

private:
    const MeshLoader::Progress& progress_;
    const MeshLoader& loader_;
};

std::string lowerExtension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    if (!ext.empty()) ext.erase(0, 1);
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    return ext;
}

std::string joined(const std::vector<std::string>& items) {
    std::string s;
    for (const auto& i : items) s += (s.empty() ? "" : ", ") + i;
    return s;
}

void checkFile(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const auto status = fs::status(path, ec);
    if (ec || !fs::exists(status)) throw MeshLoadError("cannot open mesh '" + path + "': no such file");
    if (!fs::is_regular_file(status)) throw MeshLoadError("cannot open mesh '" + path + "': not a regular file");
    if (fs::file_size(path, ec) == 0 && !ec)
        throw MeshLoadError("cannot read mesh '" + path + "': the file is empty (0 bytes)");
    const std::string ext = lowerExtension(path);
    const auto known = supportedMeshExtensions();
    if (std::find(known.begin(), known.end(), ext) == known.end())
        throw MeshLoadError("cannot read mesh '" + path + "': expected a mesh file extension (" +
                            joined({"obj", "stl", "ply", "off", "gltf", "glb", "3mf", "dae", "..."}) +
                            "), got '" + (ext.empty() ? std::string("no extension") : "." + ext) + "'");
}

std::string scaleText(double s) {
    std::ostringstream o;
    o << s;
    return o.str();
}

}  // namespace

std::vector<std::string> supportedMeshExtensions() {
    static const std::vector<std::string> list = [] {
        Assimp::Importer importer;
        std::string all;
        importer.GetExtensionList(all);  // "*.3ds;*.obj;..."
        std::vector<std::string> out;
        std::stringstream ss(all);
        for (std::string item; std::getline(ss, item, ';');)
            if (item.size() > 2) out.push_back(item.substr(2));
        return out;
    }();
    return list;
}

void MeshLoader::report(double fraction) const {
    if (progress_) progress_(fraction);
}

void MeshLoader::checkCancelled() const {
    if (cancelled()) throw MeshLoadCancelled("loading cancelled");
}

MeshLoadResult MeshLoader::load(const std::string& path, Units units) {
    return loadScaled(path, units, unitScale(units));
}

MeshLoadResult MeshLoader::load(const std::string& path, double scale) {
    if (!std::isfinite(scale) || !(scale > 0))
        throw MeshLoadError("mesh scale: expected a finite positive number, got " + scaleText(scale));
    Units units = Units::Auto;  // a custom scale has no unit name
    for (Units u : {Units::Millimetre, Units::Centimetre, Units::Metre})
        if (unitScale(u) == scale) units = u;
    MeshLoadResult r = loadScaled(path, units == Units::Auto ? Units::Metre : units, scale);
    r.units = units;
    return r;
}

MeshLoadResult MeshLoader::loadScaled(const std::string& path, Units units, double scale) {
    checkFile(path);
    checkCancelled();
    Assimp::Importer importer;
    importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);  // keep file axes
    importer.SetProgressHandler(new Handler(progress_, *this));  // owned by the importer
    const aiScene* s = nullptr;
    try {
        // No post-processing unless the file needs it: polygons are triangulated
        // afterwards, a triangle-only file (STL, most others) is used as read.
        s = importer.ReadFile(path, 0);
        bool polygons = false;
        for (unsigned m = 0; s && m < s->mNumMeshes; ++m)
            polygons = polygons || (s->mMeshes[m] && (s->mMeshes[m]->mPrimitiveTypes & aiPrimitiveType_POLYGON));
        if (polygons) s = importer.ApplyPostProcessing(aiProcess_Triangulate);
    } catch (const std::exception& e) {
        throw MeshLoadError("cannot read mesh '" + path + "': " + e.what());
    }
    checkCancelled();
    if (!s || !s->mRootNode)
        throw MeshLoadError("cannot read mesh '" + path + "': expected a valid ." + lowerExtension(path) +
                            " file, assimp says: " + importer.GetErrorString());
    RawMesh raw;
    CollectCounts counts;
    collectTriangles(*s, raw, counts);
    importer.FreeScene();
    report(0.75);
    checkCancelled();

    MeshLoadResult result;
    auto mesh = std::make_shared<TriangleMesh>(cleanupMesh(std::move(raw), result.report));
    report(0.95);
    if (mesh->triangles.empty()) {
        std::string why = "expected at least one usable triangle, got none";
        if (result.report.droppedTriangles())
            why += " (all " + std::to_string(result.report.inputTriangles) + " were degenerate or non-finite)";
        if (counts.otherPrimitives) why += " (" + std::to_string(counts.otherPrimitives) + " points/lines ignored)";
        throw MeshLoadError("cannot use mesh '" + path + "': " + why);
    }
    const Eigen::Vector3d extent = mesh->boundsMax - mesh->boundsMin;
    result.fileExtent = extent.maxCoeff();
    if (units == Units::Auto) {
        units = guessUnits(result.fileExtent);
        scale = unitScale(units);
        result.unitsGuessed = true;
    }
    result.units = units;
    result.scale = scale;
    if (scale != 1.0) {
        for (auto& v : mesh->vertices) v *= scale;
        mesh->boundsMin *= scale;
        mesh->boundsMax *= scale;
    }
    if (counts.badIndices)
        result.warnings.push_back("dropped " + std::to_string(counts.badIndices) +
                                  " triangles whose vertex indices are out of range");
    if (counts.otherPrimitives)
        result.warnings.push_back("ignored " + std::to_string(counts.otherPrimitives) + " point and line primitives");
    for (auto& w : result.report.warnings()) result.warnings.push_back(std::move(w));
    result.mesh = std::move(mesh);
    report(1.0);
    return result;
}

MeshLoadResult loadMesh(const std::string& path, double scale) { return MeshLoader().load(path, scale); }

MeshLoadResult loadMesh(const std::string& path, Units units) { return MeshLoader().load(path, units); }

}  // namespace trigrasp::scene
