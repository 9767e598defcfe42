// A cheap necessary test for force closure and a cheap upper bound on
// epsilon L1 (docs/quality.md, "Synthesis"). For any unit direction u, the
// ball about the origin inside the hull of the wrenches has a radius at most
// the hull's support h(u) = max_w u.w, and the support of a union is the
// largest of the parts' supports. So with a fixed set of directions, each
// candidate contact gets once its supports h_i(u_d), and a triple is
// bounded by min_d max_i h_i(u_d): at or below a threshold T, its epsilon is
// too. A bitmask per contact (bit d: h_i(u_d) > T) makes the test for a
// triple three ORs and a compare; T = kForceClosureTolerance is the
// force-closure test, which therefore never drops a force-closure triple.
//
// One direction per pair of contacts is better still: the moment about the
// axis through the two points. Every wrench at either point has zero
// component along it, so the hull's support along it and its opposite is the
// third contact's alone, and the smaller of the two bounds the triple.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "quality/QualityTypes.h"

namespace trigrasp::quality {

template <int Words>
struct DirectionMask {
    std::array<std::uint64_t, Words> bits{};
    /// True when every direction has some support above the threshold.
    static bool covers(const DirectionMask& a, const DirectionMask& b, const DirectionMask& c) {
        std::uint64_t all = ~std::uint64_t{0};
        for (int w = 0; w < Words; ++w) all &= a.bits[w] | b.bits[w] | c.bits[w];
        return all == ~std::uint64_t{0};
    }
};

/// 64 * WORDS fixed unit directions of 6-D wrench space: the 12 signed axes,
/// then directions drawn from a fixed seed (the same on every machine).
class DirectionSet {
public:
    explicit DirectionSet(int words);
    int size() const { return static_cast<int>(dirs_.size() / 6); }
    /// OUT[d] = max over the COUNT wrenches (rows of 6) of u_d . w.
    void support(const double* wrenches, int count, double* out) const;

private:
    std::vector<double> dirs_;
};

/// The mask of SUPPORT (size() values) at threshold T.
template <int Words>
DirectionMask<Words> maskAbove(const double* support, double threshold) {
    DirectionMask<Words> m;
    for (int d = 0; d < 64 * Words; ++d)
        if (support[d] > threshold) m.bits[d / 64] |= std::uint64_t{1} << (d % 64);
    return m;
}

/// The unit wrench direction of the moment about the axis through P and Q
/// (torques divided by LENGTH about the centre of mass C): every wrench
/// applied at P or Q has zero component along it. False when P == Q.
bool pairAxis(const Vec3& p, const Vec3& q, const Vec3& c, double length, Wrench6& u);

}  // namespace trigrasp::quality
