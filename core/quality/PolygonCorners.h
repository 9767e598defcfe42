// The corners of a contact's polygon of edge wrenches (WrenchSpace.h,
// ContactPolygon): corner j is a + cos(2 pi j/m) b + sin(2 pi j/m) c, so the
// polygon's support along a direction u is u.a plus the largest of
// cos_j (u.b) + sin_j (u.c). Tables once per edge count; no allocation.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "quality/QualityTypes.h"

namespace trigrasp::quality {

class PolygonCorners {
public:
    explicit PolygonCorners(int m) : m_(m) {
        for (int j = 0; j < m; ++j) {
            const double a = 2.0 * std::numbers::pi * j / m;
            cosines_[j] = std::cos(a);
            sines_[j] = std::sin(a);
            const double mid = 2.0 * std::numbers::pi * (j + 0.5) / m;
            outward_[j] = {std::cos(mid), std::sin(mid)};
        }
    }
    int m() const { return m_; }
    double cosine(int j) const { return cosines_[j]; }
    double sine(int j) const { return sines_[j]; }
    /// The outward normal of edge j (corner j to j + 1) in the (b, c) plane.
    const std::array<double, 2>& outward(int j) const { return outward_[j]; }

    /// Largest (HI) and smallest (LO) of cos_j beta + sin_j gamma over the
    /// corners. An even polygon is symmetric about its centre, one of 4k
    /// corners also under a quarter turn: only a half or a quarter is visited.
    void extent(double beta, double gamma, double& hi, double& lo) const {
        double h = 0.0;
        if (m_ % 4 == 0) {
            for (int j = 0; j < m_ / 4; ++j)
                h = std::max({h, std::abs(cosines_[j] * beta + sines_[j] * gamma),
                              std::abs(cosines_[j] * gamma - sines_[j] * beta)});
        } else if (m_ % 2 == 0) {
            for (int j = 0; j < m_ / 2; ++j)
                h = std::max(h, std::abs(cosines_[j] * beta + sines_[j] * gamma));
        } else {
            hi = -std::numeric_limits<double>::infinity();
            lo = -hi;
            for (int j = 0; j < m_; ++j) {
                const double v = cosines_[j] * beta + sines_[j] * gamma;
                hi = std::max(hi, v);
                lo = std::min(lo, v);
            }
            return;
        }
        hi = h;
        lo = -h;
    }

    /// The smaller of one polygon's supports along u and -u, from
    /// S = u.a, BETA = u.b, GAMMA = u.c.
    double both(double s, double beta, double gamma) const {
        double hi = 0.0, lo = 0.0;
        extent(beta, gamma, hi, lo);
        return std::min(s + hi, -s - lo);
    }

private:
    int m_;
    std::array<double, kMaxEdges> cosines_{}, sines_{};
    std::array<std::array<double, 2>, kMaxEdges> outward_{};
};

}  // namespace trigrasp::quality
