#include <cmath>

#include "grasp/PaperReducedT.h"

namespace trigrasp::grasp {

template void paperReducedManipulationT<double>(const Tri<double>&, const V3<double>&,
                                                const V3<double>&, Tri<double>&);

PaperK paperLiteralK(const Triple& fm, const Triple& fg, const Triple& n, double mu) {
    const double m = 1 + mu * mu;
    PaperK r;
    for (int j = 0; j < 3; ++j) {
        const double fgn = fg[j].dot(n[j]), fmn = fm[j].dot(n[j]);
        const double c0 = fg[j].squaredNorm() - m * fgn * fgn;
        const double c1 = fg[j].dot(fm[j]) - m * fgn * fmn;
        const double c2 = fm[j].squaredNorm() - m * fmn * fmn;
        r.bounds[j] =
            c2 < 0 ? 0.0 : (c1 + std::sqrt(std::max(0.0, c1 * c1 - c0 * c2))) / (-c0);  // eq 41
        r.k = std::max({r.k, r.bounds[j], -fmn / fgn});                                 // eq 40
    }
    return r;
}

namespace {

Mat3 appendixB(const Vec3& s, double phi) {  // Rodrigues with sin and cos
    const double c = std::cos(phi), sn = std::sin(phi), v = 1 - c;
    Mat3 r;
    r << (s.x() * s.x() - 1) * v + 1, s.x() * s.y() * v - s.z() * sn,
        s.x() * s.z() * v + s.y() * sn, s.y() * s.x() * v + s.z() * sn, (s.y() * s.y() - 1) * v + 1,
        s.y() * s.z() * v - s.x() * sn, s.z() * s.x() * v - s.y() * sn,
        s.z() * s.y() * v + s.x() * sn, (s.z() * s.z() - 1) * v + 1;
    return r;
}

}  // namespace

Displacement paperScrewDisplacement(const Triple& t0, const Triple& t, double absEps) {
    Displacement d;
    const Vec3 u1 = t0[2] - t0[1], v1 = t0[0] - t0[1], u2 = t[2] - t[1], v2 = t[0] - t[1];
    const Vec3 du = u2 - u1, dv = v2 - v1, sv = v2 + v1, su = u2 + u1;
    d.translation = t[0] - t0[0];
    if (du.cwiseAbs().maxCoeff() <= absEps && dv.cwiseAbs().maxCoeff() <= absEps)
        return d;  // eq 29
    Vec3 b;
    const double den = du.dot(sv);
    const Vec3 n = v1.cross(u1);
    if (std::abs(den) > absEps) {
        d.kind = DisplacementCase::General;  // eq 26
        b = du.cross(dv) / den;
    } else if (std::abs(n.dot(sv)) > absEps) {
        d.kind = DisplacementCase::AxisInPlane;  // eqs 30-33
        b = n.cross(dv) / n.dot(sv);
    } else {
        d.kind = DisplacementCase::AxisAlongEdge;  // eqs 34-35 with w = p - r
        const Vec3 dw = dv - du, sw = sv - su;
        b = n.cross(dw) / n.dot(sw);
    }
    const double tanHalf = b.norm();
    d.angleRad = 2 * std::atan(tanHalf);
    d.hasAxis = tanHalf > 0;
    d.axis = d.hasAxis ? Vec3(b / tanHalf) : Vec3::Zero();
    d.rotation = appendixB(d.axis, d.angleRad);
    d.translation = t[0] - d.rotation * t0[0];
    d.translationAlongAxis = d.axis.dot(t[0] - t0[0]);
    return d;
}

}  // namespace trigrasp::grasp
