// The wrench-space measures of three contacts (docs/quality.md): the cone
// edges' wrenches, their L1 and L-infinity hulls by Qhull, the hull volume
// and the scaled grasp matrix's singular values.
#pragma once

#include <vector>

#include "quality/MinkowskiEpsilon.h"
#include "quality/QualityTypes.h"
#include "quality/WrenchHull.h"

namespace trigrasp::quality {

/// Wrench [f; (p - c) x f / L] of force F at point P.
inline Wrench6 contactWrench(const Vec3& f, const Vec3& p, const Vec3& c, double length) {
    Wrench6 w;
    w.head<3>() = f;
    w.tail<3>() = (p - c).cross(f) / length;
    return w;
}

/// One contact's polygon of edge wrenches: corner j is a + cos(2 pi j/m) b + sin(2 pi j/m) c.
struct ContactPolygon {
    Wrench6 a, b, c;
};
ContactPolygon contactPolygon(const Vec3& position, const Vec3& normal, double mu, const Vec3& c,
                              double length);
/// The three contacts' polygons of G.
ConePolygons conePolygons(const WrenchGrasp& g);

/// The largest distance from C to the vertices: the default characteristic length.
double characteristicLength(const std::vector<Vec3>& vertices, const Vec3& c);

/// Throws InputError unless the grasp can be evaluated: finite positions,
/// non-zero finite normals, mu > 0, a positive finite length, edges in range.
void checkWrenchGrasp(const WrenchGrasp& g);

/// Evaluates the wrench-space measures. Keeps its buffers and its Qhull
/// context between calls: after the first call at a given edge count, the
/// only allocation is Qhull's own. One evaluator per thread.
class WrenchSpace {
public:
    WrenchSpace();
    /// Validates G (checkWrenchGrasp), then computes what WHICH asks for.
    WrenchQuality evaluate(const WrenchGrasp& g, const MeasureSet& which = {});
    /// The L1 wrenches of the last evaluate(): 3m rows of 6, contact by contact.
    const std::vector<double>& l1Points() const { return l1_; }
    /// Epsilon L-infinity of the last evaluate() by Qhull on the m^3 sums of
    /// one edge wrench per contact (the fallback, and the tests' cross-check).
    double epsilonLinfHull(int m);

private:
    void buildEdges(const WrenchGrasp& g, WrenchQuality& q);
    double epsilonLinf(const WrenchGrasp& g);
    void buildSums(int m);

    WrenchHull hull_;
    std::vector<double> l1_, linf_;
};

/// sigma_min and sigma_min / sigma_max of G = [I I I; [r_i]x / L] (6 x 9),
/// r_i = p_i - c.
void graspMatrixSingularValues(const WrenchGrasp& g, double& sigmaMin, double& isotropy);

}  // namespace trigrasp::quality
