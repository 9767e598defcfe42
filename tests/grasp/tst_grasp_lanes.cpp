// The packed lanes of the per-frame code against their scalar definitions:
// fastAtan2x4 (the tracker's three degree margins and rotation angle) and
// lowerBoundsK (the three a_j) give, lane by lane, the value of fastAtan2 and
// lowerBoundK, bit for bit, in every lane, with signed zeros and NaN. (With
// contracted multiply-adds the packed and scalar code may round differently;
// then the atan2 lanes are held to 2 ulp of std::atan2 instead.)
#include <QtTest>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "AtanTestUtil.h"
#include "grasp/FastAtan.h"
#include "grasp/ForceStagesT.h"

using namespace trigrasp::grasp;
using trigrasp::grasp::test::atan2Arguments;
using trigrasp::grasp::test::ulps;

namespace {

/// Same bits, or both NaN.
bool same(double a, double b) {
    if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
    return std::memcmp(&a, &b, sizeof a) == 0;
}

#if defined(__FMA__)
constexpr bool kBitExact = false;
#else
constexpr bool kBitExact = true;
#endif

QString show(double v) { return QString::number(v, 'g', 17); }

}  // namespace

class TestGraspLanes : public QObject {
    Q_OBJECT
private slots:
    void atan2LanesMatchTheScalarFunction() {
        std::mt19937 g(7);
        const double nan = std::numeric_limits<double>::quiet_NaN();
        // special values first, then random ones, near octant edges and table points too
        std::vector<double> ys = {0.0, -0.0, 1.0,  -1.0,   0.0,     -0.0, 1e-300, -1e300, nan,
                                  1.0, 3.0,  -3.0, 1e-310, -3e-320, nan,  0.0,    nan,    -0.0};
        std::vector<double> xs = {0.0, 0.0, -0.0, -0.0,   1.0,     -1.0, -1e-300, 1e300, 1.0,
                                  nan, 3.0, -3.0, 2e-310, -2e-320, 0.0,  nan,     -0.0,  nan};
        for (int i = 0; i < 400000; ++i) {
            const auto [y, x] = atan2Arguments(g, i);
            ys.push_back(y);
            xs.push_back(x);
        }
        // each value through every lane
        for (size_t i = 0; i + 4 <= ys.size(); ++i) {
            const double y[4] = {ys[i], ys[i + 1], ys[i + 2], ys[i + 3]};
            const double x[4] = {xs[i], xs[i + 1], xs[i + 2], xs[i + 3]};
            double r[4];
            fastAtan2x4(y, x, r);
            for (int l = 0; l < 4; ++l) {
                const double want = kBitExact ? fastAtan2(y[l], x[l]) : std::atan2(y[l], x[l]);
                const bool ok = kBitExact
                                    ? same(r[l], want)
                                    : (std::isnan(want) ? std::isnan(r[l]) : ulps(r[l], want) <= 2);
                if (!ok)
                    QFAIL(qPrintable(QString("lane %1: atan2(%2, %3) = %4, scalar %5")
                                         .arg(l)
                                         .arg(show(y[l]), show(x[l]), show(r[l]), show(want))));
            }
        }
    }

    void lowerBoundLanesMatchTheScalarFunction() {
        std::mt19937 g(11);
        std::uniform_real_distribution<double> u(-1, 1), e(-12, 12);
        const double nan = std::numeric_limits<double>::quiet_NaN();
        struct C {
            double c0, c1, c2;
        };
        // c0 < 0 always (fg inside its cone); c1 of both signs and both zeros;
        // c2 of both signs; discriminants rounding below zero; NaN
        std::vector<C> cs = {{-1, 0.0, 0},   {-1, -0.0, 0}, {-1, 0.0, 2},
                             {-1, -0.0, -2}, {-2, 3, 4.5},  {-1, nan, 1},
                             {-1, 1, nan},   {nan, 1, 1},   {-1e-300, 1e-300, -1e-300}};
        for (int i = 0; i < 300000; ++i) {
            const double s = std::pow(10.0, e(g));
            const double c0 = -std::abs(u(g)) * s, c1 = u(g) * s, c2 = u(g) * s;
            cs.push_back({c0, c1, c2});
            if (i % 8 == 0) cs.push_back({c0, c1, c1 * c1 / c0 * (1 + 1e-16 * u(g))});  // disc ~ 0
        }
        for (size_t i = 0; i + 3 <= cs.size(); ++i) {
            const double c0[3] = {cs[i].c0, cs[i + 1].c0, cs[i + 2].c0};
            const double c1[3] = {cs[i].c1, cs[i + 1].c1, cs[i + 2].c1};
            const double c2[3] = {cs[i].c2, cs[i + 1].c2, cs[i + 2].c2};
            double a[3];
            lowerBoundsK(c0, c1, c2, a);
            for (int l = 0; l < 3; ++l) {
                const double want = lowerBoundK(c0[l], c1[l], c2[l]);
                const bool ok = kBitExact ? same(a[l], want)
                                          : (std::isnan(want)
                                                 ? std::isnan(a[l])
                                                 : std::abs(a[l] - want) <= 1e-14 * std::abs(want));
                if (!ok)
                    QFAIL(qPrintable(
                        QString("lane %1: a(%2, %3, %4) = %5, scalar %6")
                            .arg(l)
                            .arg(show(c0[l]), show(c1[l]), show(c2[l]), show(a[l]), show(want))));
            }
        }
    }
};

QTEST_APPLESS_MAIN(TestGraspLanes)
#include "tst_grasp_lanes.moc"
