// The solution as files: forces as CSV and the whole solution as JSON, both
// in the C locale whatever the user's locale is.
#pragma once

#include <QImage>
#include <QJsonObject>
#include <QString>

#include "grasp/GraspTypes.h"

namespace trigrasp::widgets {

QJsonObject solutionToJson(const grasp::ForceSolution& s);
/// One row per finger: manipulation, grasping (k fg) and final force, margins, a_j.
QString forcesCsv(const grasp::ForceSolution& s);
/// Writes text to path; false with a reason naming the file.
bool writeTextFile(const QString& path, const QByteArray& bytes, QString* error);
/// An image file, its format from the suffix (PNG when there is none), replaced
/// whole or not at all like writeTextFile.
bool writeImageFile(const QImage& image, const QString& path, QString* error);

}  // namespace trigrasp::widgets
