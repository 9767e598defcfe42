#include "grasp/PlaneGrasp.h"

#include <Eigen/Geometry>
#include <cmath>

namespace trigrasp::grasp {

PlaneGrasp planeGrasp(const Triple& positions, const Triple& normals, double mu) {
    PlaneGrasp g;
    g.mu = mu;
    g.basis = nullBasis(positions);
    g.columns = g.basis.colwise().norm().transpose();
    const NullBasis scaled = g.basis * g.columns.cwiseInverse().asDiagonal();
    const Vec3 e0 = (positions[1] - positions[0]).normalized();
    const Vec3 e2 = e0.cross(positions[2] - positions[0]).normalized();
    const Vec3 e1 = e2.cross(e0);
    Eigen::Matrix<double, 2, 3> toPlane;
    toPlane.row(0) = e0.transpose();
    toPlane.row(1) = e1.transpose();
    const Vec3 centroid = (positions[0] + positions[1] + positions[2]) / 3;
    const double s = std::sqrt(1 + mu * mu);
    g.hasWedges = true;
    for (int j = 0; j < 3; ++j) {
        g.force[j] = toPlane * scaled.block<3, 3>(3 * j, 0);
        g.points[j] = toPlane * (positions[j] - centroid);
        const Vec2 p = toPlane * normals[j];
        g.inPlaneNormal[j] = p;
        g.outOfPlane[j] = std::abs(normals[j].dot(e2));
        const double len = p.norm();
        const Vec2 along = len > 0 ? Vec2(p / len) : Vec2(1, 0);
        g.tangentAxis[j] = Vec2(-along.y(), along.x());
        // The cone |f| <= s f.n meets the plane in the wedge of half-angle
        // theta about p: cos(angle(f, p)) >= 1 / (s |p|).
        const double cosTheta = 1 / (s * len);
        if (!(cosTheta < 1)) {
            g.hasWedges = false;
            continue;
        }
        const double sinTheta = std::sqrt((1 - cosTheta) * (1 + cosTheta));
        const Vec2 left = sinTheta * along - cosTheta * g.tangentAxis[j];
        const Vec2 right = sinTheta * along + cosTheta * g.tangentAxis[j];
        g.wedge.row(2 * j) = (g.force[j].transpose() * left).transpose();
        g.wedge.row(2 * j + 1) = (g.force[j].transpose() * right).transpose();
    }
    return g;
}

double equalityRatio(const PlaneGrasp& g, const Vec3& l) {
    const double m0 = planeForce(g, 0, l).norm(), m1 = planeForce(g, 1, l).norm(),
                 m2 = planeForce(g, 2, l).norm();
    const double d1 = m0 - m1, d2 = m0 - m2;
    return (d1 * d1 + d2 * d2) / (m0 * m0 + m1 * m1 + m2 * m2);
}

Vec3 unscaledUnitLambda(const PlaneGrasp& g, const Vec3& scaledLambda) {
    const Vec3 lambda = scaledLambda.cwiseQuotient(g.columns);
    return lambda / (g.basis * lambda).norm();
}

}  // namespace trigrasp::grasp
