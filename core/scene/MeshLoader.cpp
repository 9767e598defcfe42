#include "scene/MeshLoader.h"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <assimp/ProgressHandler.hpp>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <system_error>

#include "scene/AssimpScene.h"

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
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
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
    if (ec || !fs::exists(status))
        throw MeshLoadError(
            Text(TG_TEXT("trigrasp::scene", "cannot open mesh '%1': no such file"), {path}));
    if (!fs::is_regular_file(status))
        throw MeshLoadError(
            Text(TG_TEXT("trigrasp::scene", "cannot open mesh '%1': not a regular file"), {path}));
    if (fs::file_size(path, ec) == 0 && !ec)
        throw MeshLoadError(
            Text(TG_TEXT("trigrasp::scene", "cannot read mesh '%1': the file is empty (0 bytes)"),
                 {path}));
    const std::string ext = lowerExtension(path);
    const auto known = supportedMeshExtensions();
    if (std::find(known.begin(), known.end(), ext) == known.end())
        //: %2 lists file extensions, %3 the file's own ('.txt') or "no extension".
        throw MeshLoadError(
            Text(TG_TEXT("trigrasp::scene",
                         "cannot read mesh '%1': expected a mesh file extension (%2), got %3"),
                 {path, joined({"obj", "stl", "ply", "off", "gltf", "glb", "3mf", "dae", "..."}),
                  ext.empty() ? Text(TG_TEXT("trigrasp::scene", "'no extension'"))
                              : Text("'." + ext + "'")}));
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
    if (cancelled()) throw MeshLoadCancelled();
}

MeshLoadResult MeshLoader::load(const std::string& path, Units units) {
    return loadScaled(path, units, unitScale(units));
}

MeshLoadResult MeshLoader::load(const std::string& path, double scale) {
    if (!std::isfinite(scale) || !(scale > 0))
        throw MeshLoadError(
            Text(TG_TEXT("trigrasp::scene", "%1: expected a finite positive number, got %2"),
                 {std::string("mesh scale"), scaleText(scale)}));
    const Units units =
        unitsOfScale(scale).value_or(Units::Auto);  // a custom scale has no unit name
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
            polygons = polygons || (s->mMeshes[m] &&
                                    (s->mMeshes[m]->mPrimitiveTypes & aiPrimitiveType_POLYGON));
        if (polygons) s = importer.ApplyPostProcessing(aiProcess_Triangulate);
    } catch (const std::exception& e) {
        //: %2 is the importer's own message.
        throw MeshLoadError(Text(TG_TEXT("trigrasp::scene", "cannot read mesh '%1': %2"),
                                 {path, std::string(e.what())}));
    }
    checkCancelled();
    if (!s || !s->mRootNode)
        //: %2 is a file extension; %3 the importer's (assimp's) own message.
        throw MeshLoadError(
            Text(TG_TEXT("trigrasp::scene",
                         "cannot read mesh '%1': expected a valid .%2 file, assimp says: %3"),
                 {path, lowerExtension(path), std::string(importer.GetErrorString())}));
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
        Text why(TG_TEXT("trigrasp::scene", "expected at least one usable triangle, got none"));
        if (result.report.droppedTriangles())
            why = Text(TG_TEXT("trigrasp::scene", "%1 (all %2 were degenerate or non-finite)"),
                       {why, std::to_string(result.report.inputTriangles)});
        if (counts.otherPrimitives)
            why = Text(TG_TEXT("trigrasp::scene", "%1 (%2 points/lines ignored)"),
                       {why, std::to_string(counts.otherPrimitives)});
        throw MeshLoadError(
            Text(TG_TEXT("trigrasp::scene", "cannot use mesh '%1': %2"), {path, why}));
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
        result.warnings.emplace_back(
            TG_TEXT("trigrasp::scene",
                    "dropped %1 triangles whose vertex indices are out of range"),
            std::vector<Text>{std::to_string(counts.badIndices)});
    if (counts.otherPrimitives)
        result.warnings.emplace_back(
            TG_TEXT("trigrasp::scene", "ignored %1 point and line primitives"),
            std::vector<Text>{std::to_string(counts.otherPrimitives)});
    for (auto& w : result.report.warnings()) result.warnings.push_back(std::move(w));
    result.mesh = std::move(mesh);
    report(1.0);
    return result;
}

MeshLoadResult loadMesh(const std::string& path, double scale) {
    return MeshLoader().load(path, scale);
}

MeshLoadResult loadMesh(const std::string& path, Units units) {
    return MeshLoader().load(path, units);
}

}  // namespace trigrasp::scene
