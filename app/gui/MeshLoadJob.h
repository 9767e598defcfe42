// Loads a mesh on a worker thread behind a progress dialog with Cancel.
// Cancelling returns at once; the abandoned load finishes in the background
// and its result is dropped.
#pragma once

#include <QString>
#include <QStringList>
#include <optional>

#include "scene/Mesh.h"
#include "scene/MeshLoader.h"
#include "scene/Units.h"

class QWidget;

namespace trigrasp::app {

struct MeshLoadOutcome {
    scene::MeshPtr mesh;  ///< null when cancelled or failed
    bool cancelled = false;
    QString error;
    /// The loader's result: the unit (guessed when no scale was given), the
    /// scale applied, the file's extent, what was repaired or could not be
    /// (GraspDocument::openWarnings says it).
    scene::MeshLoadResult result;
};

/// SCALE converts file units to metres; without one the unit is guessed from
/// the object's size (scene::guessUnits). PARENT may be null (no dialog).
MeshLoadOutcome loadMeshInWorker(const QString& path, std::optional<double> scale, QWidget* parent);

}  // namespace trigrasp::app
