// The inline atan2 of the per-frame diagnostics (grasp/FastAtan.h) against
// std::atan2: at most 2 ulp apart over every quadrant and scale, the same
// signed zeros and axes, NaN propagated.
#include <QtTest>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

#include "AtanTestUtil.h"
#include "grasp/FastAtan.h"

using namespace trigrasp::grasp;
using trigrasp::grasp::test::atan2Arguments;
using trigrasp::grasp::test::ulps;

class TestGraspAtan : public QObject {
    Q_OBJECT
private slots:
    void withinTwoUlpOfStdAtan2() {
        int64_t worst = 0;
        std::mt19937 g(31);
        for (int i = 0; i < 2000000; ++i) {
            const auto [y, x] = atan2Arguments(g, i);
            const int64_t d = ulps(fastAtan2(y, x), std::atan2(y, x));
            worst = std::max(worst, d);
            if (d > 2)
                QFAIL(qPrintable(
                    QString("atan2(%1, %2): %3 ulp").arg(y, 0, 'g', 17).arg(x, 0, 'g', 17).arg(d)));
        }
        qInfo("largest difference to std::atan2: %lld ulp", static_cast<long long>(worst));
    }

    void subnormalArgumentsKeepTheirPrecision() {
        // Below 2^-600 the octant ratio is formed from arguments scaled by
        // 2^600; a floor at DBL_MIN would turn atan2(1e-310, 2e-310) into
        // atan(0.0045).
        std::mt19937 g(5);
        std::uniform_real_distribution<double> u(-1, 1), e(-323, -290);
        for (int i = 0; i < 200000; ++i) {
            const double y = u(g) * std::pow(10.0, e(g)),
                         x = (i % 3 == 0 ? u(g) : u(g) * std::pow(10.0, e(g)));
            const int64_t d = ulps(fastAtan2(y, x), std::atan2(y, x));
            if (d > 2)
                QFAIL(qPrintable(
                    QString("atan2(%1, %2): %3 ulp").arg(y, 0, 'g', 17).arg(x, 0, 'g', 17).arg(d)));
        }
        QCOMPARE(fastAtan2(1e-310, 2e-310), std::atan2(1e-310, 2e-310));
    }

    void tableIsCorrectlyRounded() {
        for (int k = 0; k <= 32; ++k) QCOMPARE(fastAtan2(k, 32), std::atan2(double(k), 32.0));
    }

    void axesZerosAndNaN() {
        const double z = 0.0, nz = -0.0, nan = std::numeric_limits<double>::quiet_NaN();
        for (double y : {z, nz, 1.0, -1.0, 1e-300, -1e300})
            for (double x : {z, nz, 1.0, -1.0, 1e-300, -1e300}) {
                const double a = fastAtan2(y, x), b = std::atan2(y, x);
                QVERIFY2(
                    ulps(a, b) <= 2 && std::signbit(a) == std::signbit(b),
                    qPrintable(QString("atan2(%1, %2) = %3, std %4").arg(y).arg(x).arg(a).arg(b)));
            }
        for (double other : {1.0, 0.0, -0.0, -1e-310}) {
            QVERIFY(std::isnan(fastAtan2(nan, other)));
            QVERIFY(std::isnan(fastAtan2(other, nan)));
        }
    }
};

QTEST_APPLESS_MAIN(TestGraspAtan)
#include "tst_grasp_atan.moc"
