// Loads a mesh on a worker thread behind a progress dialog with Cancel.
// Cancelling returns at once; the abandoned load finishes in the background
// and its result is dropped.
#pragma once

#include "scene/Mesh.h"
#include "scene/Units.h"

#include <QString>
#include <QStringList>
#include <optional>

class QWidget;

namespace trigrasp::app {

struct MeshLoadOutcome {
    scene::MeshPtr mesh;  ///< null when cancelled or failed
    bool cancelled = false;
    QString error;
    QStringList warnings;  ///< what the loader repaired or could not (an open surface, dropped triangles)
    scene::Units units = scene::Units::Metre;  ///< guessed when no scale was given
    double scale = 1.0;                        ///< file units to metres, applied
    double fileExtent = 0.0;                   ///< largest bounding-box side, file units
};

/// SCALE converts file units to metres; without one the unit is guessed from
/// the object's size (scene::guessUnits). PARENT may be null (no dialog).
MeshLoadOutcome loadMeshInWorker(const QString& path, std::optional<double> scale, QWidget* parent);

}  // namespace trigrasp::app
