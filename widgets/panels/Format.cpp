#include "panels/Format.h"

#include <QLocale>
#include <QStringList>
#include <cmath>

namespace trigrasp::widgets {

QString formatNumber(double value, int decimals) {
    if (!std::isfinite(value)) return QStringLiteral("\u2014");
    // A value that rounds to zero is shown as 0, not -0.000: the sign of a
    // round-off residue (-3e-17 N) is noise, not information.
    if (std::abs(value) < 0.5 * std::pow(10.0, -decimals)) value = 0.0;
    return QLocale().toString(value, 'f', decimals);
}

QString formatVector(const Eigen::Vector3d& v, int decimals) {
    //: a 3-vector as shown in the panels; %1, %2, %3 are the x, y, z components
    return QObject::tr("(%1; %2; %3)")
        .arg(formatNumber(v.x(), decimals), formatNumber(v.y(), decimals),
             formatNumber(v.z(), decimals));
}

QString formatMatrix(const Eigen::MatrixXd& m, int decimals) {
    QStringList cells;
    int width = 1;
    for (Eigen::Index r = 0; r < m.rows(); ++r)
        for (Eigen::Index c = 0; c < m.cols(); ++c) {
            cells << formatNumber(m(r, c), decimals);
            width = std::max(width, int(cells.back().size()));
        }
    QString out;
    for (Eigen::Index r = 0; r < m.rows(); ++r) {
        out += QStringLiteral("[ ");
        for (Eigen::Index c = 0; c < m.cols(); ++c)
            out += cells[int(r * m.cols() + c)].rightJustified(width) + QLatin1Char(' ');
        out += QStringLiteral("]\n");
    }
    return out;
}

}  // namespace trigrasp::widgets
