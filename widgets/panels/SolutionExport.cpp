#include "panels/SolutionExport.h"

#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QImageWriter>
#include <QJsonArray>
#include <QSaveFile>

namespace trigrasp::widgets {
namespace {

QJsonArray vec(const grasp::Vec3& v) { return {v.x(), v.y(), v.z()}; }

QJsonArray triple(const grasp::Triple& t) { return {vec(t[0]), vec(t[1]), vec(t[2])}; }

QJsonArray three(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

/// a_j, null for a finger that has none
QJsonArray bounds(const grasp::ForceSolution& s) {
    QJsonArray out;
    for (int j = 0; j < 3; ++j)
        out.append(s.hasLowerBound[j] ? QJsonValue(s.kLowerBounds[j]) : QJsonValue());
    return out;
}

/// A finger 1..3, or null for none (a 0 would read as a finger).
QJsonValue finger(int f) { return f > 0 ? QJsonValue(f) : QJsonValue(); }

const char* failureKey(grasp::StepFailure f) {
    switch (f) {
        case grasp::StepFailure::None:
            return "none";
        case grasp::StepFailure::Slip:
            return "slip";
        case grasp::StepFailure::NoFiniteK:
            return "no_finite_k";
        case grasp::StepFailure::OverForceLimit:
            return "over_force_limit";
        case grasp::StepFailure::Degenerate:
            return "degenerate";
        case grasp::StepFailure::OutOfRange:
            return "out_of_range";
    }
    return "unknown";
}

const char* caseKey(grasp::DisplacementCase c) {
    switch (c) {
        case grasp::DisplacementCase::Translation:
            return "translation";
        case grasp::DisplacementCase::General:
            return "general";
        case grasp::DisplacementCase::AxisInPlane:
            return "axis_in_plane";
        case grasp::DisplacementCase::AxisAlongEdge:
            return "axis_along_edge";
        case grasp::DisplacementCase::Triad:
            return "triad";
    }
    return "unknown";
}

}  // namespace

QJsonObject solutionToJson(const grasp::ForceSolution& s) {
    const grasp::Displacement& d = s.displacement;
    QJsonArray rotation;
    for (int r = 0; r < 3; ++r)
        rotation.append(QJsonArray{d.rotation(r, 0), d.rotation(r, 1), d.rotation(r, 2)});
    grasp::Triple internal;
    for (int j = 0; j < 3; ++j) internal[j] = s.k * s.graspForce[j];
    return QJsonObject{
        {"k", s.k},
        {"feasible", s.feasible},
        {"failure", failureKey(s.failure)},
        {"failing_finger", finger(s.failingFinger)},
        {"critical_finger", finger(s.criticalFinger)},
        {"limit_finger", finger(s.limitFinger)},
        {"k_lower_bounds", bounds(s)},
        {"manipulation_force", triple(s.manipulationForce)},
        {"grasp_force", triple(s.graspForce)},
        {"internal_force", triple(internal)},
        {"final_force", triple(s.finalForce)},
        {"normals", triple(s.normals)},
        {"margins_newton", three(s.marginsNewton)},
        {"margins_degree", three(s.marginsDegree)},
        {"c0", three(s.c0)},
        {"c1", three(s.c1)},
        {"c2", three(s.c2)},
        {"rigidity_residual", s.rigidityResidual},
        {"slip", s.slip},
        {"displacement",
         QJsonObject{{"case", caseKey(d.kind)},
                     {"rotation", rotation},
                     {"translation", vec(d.translation)},
                     {"axis", d.hasAxis ? QJsonValue(vec(d.axis)) : QJsonValue()},
                     {"angle", d.angleRad},
                     {"translation_along_axis", d.translationAlongAxis},
                     {"axis_point", d.hasAxisPoint ? QJsonValue(vec(d.axisPoint)) : QJsonValue()}}},
    };
}

QString forcesCsv(const grasp::ForceSolution& s) {
    QString out = QStringLiteral(
        "finger,fm_x,fm_y,fm_z,kfg_x,kfg_y,kfg_z,ff_x,ff_y,ff_z,ff_norm_N,margin_N,margin_deg,a_j,"
        "critical\n");
    auto num = [](double v) { return QString::number(v, 'g', 12); };
    for (int j = 0; j < 3; ++j) {
        const grasp::Vec3 internal = s.k * s.graspForce[j];
        out += QString::number(j + 1);
        for (const grasp::Vec3* v : {&s.manipulationForce[j], &internal, &s.finalForce[j]})
            for (int i = 0; i < 3; ++i) out += ',' + num((*v)[i]);
        out += ',' + num(s.finalForce[j].norm()) + ',' + num(s.marginsNewton[j]) + ',' +
               num(s.marginsDegree[j]) + ',' +
               (s.hasLowerBound[j] ? num(s.kLowerBounds[j]) : QString()) + ',' +
               (s.criticalFinger == j + 1 ? "1" : "0") + '\n';
    }
    return out;
}

bool writeTextFile(const QString& path, const QByteArray& bytes, QString* error) {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit()) {
        if (error) *error = QObject::tr("cannot write %1: %2").arg(path, file.errorString());
        return false;
    }
    return true;
}

bool writeImageFile(const QImage& image, const QString& path, QString* error) {
    QSaveFile file(path);
    const QByteArray suffix = QFileInfo(path).suffix().toLower().toLatin1();
    QImageWriter writer(&file, suffix.isEmpty() ? QByteArray("png") : suffix);
    const bool opened = file.open(QIODevice::WriteOnly);
    if (!opened || image.isNull() || !writer.write(image) || !file.commit()) {
        const QString why = !opened          ? file.errorString()
                            : image.isNull() ? QObject::tr("the image is empty")
                            : writer.error() != QImageWriter::UnknownError ? writer.errorString()
                                                                           : file.errorString();
        if (error) *error = QObject::tr("cannot write %1: %2").arg(path, why);
        return false;
    }
    return true;
}

}  // namespace trigrasp::widgets
