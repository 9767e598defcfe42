// Mesh import through assimp: every mesh of a file merged into one triangle
// mesh in the object frame, cleaned (MeshCleanup.h) and scaled to metres.
#pragma once

#include <atomic>
#include <functional>
#include <stdexcept>
#include <string>

#include "scene/Mesh.h"
#include "scene/MeshCleanup.h"
#include "scene/Units.h"

namespace trigrasp::scene {

/// what() is English; text() the same message for translation.
class MeshLoadError : public std::runtime_error, public TextCarrier {
public:
    explicit MeshLoadError(Text text)
        : std::runtime_error(text.english()), TextCarrier(std::move(text)) {}
};

/// Thrown by MeshLoader::load after cancel().
class MeshLoadCancelled : public MeshLoadError {
public:
    MeshLoadCancelled() : MeshLoadError(Text(TG_TEXT("trigrasp::scene", "loading cancelled"))) {}
};

struct MeshLoadResult {
    MeshPtr mesh;                ///< metres, immutable, shared with the renderer
    std::vector<Text> warnings;  ///< dropped triangles, open or non-manifold surface, ...
    Units units = Units::Metre;  ///< the unit used (guessed when Auto was asked)
    bool unitsGuessed = false;
    double scale = 1.0;       ///< file units to metres, already applied
    double fileExtent = 0.0;  ///< largest bounding-box side in file units
    CleanupReport report;
};

/// File extensions (lower case, no dot) this build can import.
std::vector<std::string> supportedMeshExtensions();

/// Loads a mesh, usable from a worker thread: progress is reported through
/// the callback (on the loading thread, fraction 0..1), and cancel() from any
/// thread makes load() throw MeshLoadCancelled soon after.
class MeshLoader {
public:
    using Progress = std::function<void(double fraction)>;

    void setProgressCallback(Progress progress) { progress_ = std::move(progress); }
    void cancel() { cancelled_.store(true); }
    bool cancelled() const { return cancelled_.load(); }

    /// UNITS Auto guesses from the size (guessUnits). Throws MeshLoadError saying why.
    MeshLoadResult load(const std::string& path, Units units = Units::Auto);
    /// Explicit scale (file units to metres, finite and positive).
    MeshLoadResult load(const std::string& path, double scale);

private:
    MeshLoadResult loadScaled(const std::string& path, Units units, double scale);
    void report(double fraction) const;
    void checkCancelled() const;

    Progress progress_;
    std::atomic<bool> cancelled_{false};
};

/// Loads FILE, multiplies coordinates by scale. Throws MeshLoadError saying why.
MeshLoadResult loadMesh(const std::string& path, double scale = 1.0);
/// Loads FILE in the given units (Auto: guessed from the size).
MeshLoadResult loadMesh(const std::string& path, Units units);

}  // namespace trigrasp::scene
