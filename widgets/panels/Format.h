// Numbers for people: the user's locale, fixed decimals, vectors as
// "(x, y, z)". Files and JSON never use these (they use the C locale).
#pragma once

#include <Eigen/Core>
#include <QString>

namespace trigrasp::widgets {

QString formatNumber(double value, int decimals = 3);
QString formatVector(const Eigen::Vector3d& v, int decimals = 3);
/// A matrix as aligned monospace rows, for the matrices view.
QString formatMatrix(const Eigen::MatrixXd& m, int decimals = 3);

}  // namespace trigrasp::widgets
