// Loads a mesh on a worker thread behind a progress dialog with Cancel.
// Cancelling returns at once; the abandoned load finishes in the background
// and its result is dropped.
#pragma once

#include "scene/Mesh.h"

#include <QString>

class QWidget;

namespace trigrasp::app {

struct MeshLoadOutcome {
    scene::MeshPtr mesh;  ///< null when cancelled or failed
    bool cancelled = false;
    QString error;
};

/// SCALE converts file units to metres. PARENT may be null (no dialog).
MeshLoadOutcome loadMeshInWorker(const QString& path, double scale, QWidget* parent);

}  // namespace trigrasp::app
