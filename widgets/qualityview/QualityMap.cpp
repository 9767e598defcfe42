#include "qualityview/QualityMap.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>

namespace trigrasp::widgets {

double mapValueAt(const QualityMapInput& input, std::size_t i, quality::WrenchSpace& space) {
    quality::WrenchGrasp g = input.grasp;
    const quality::SurfacePoint& p = (*input.samples)[i];
    g.contacts[std::size_t(input.finger)] = {p.position, p.normalInward};
    try {
        const quality::WrenchQuality q = space.evaluate(g, quality::measuresFor(input.measure));
        return quality::wrenchValue(q, input.measure);
    } catch (const std::exception&) {
        return std::numeric_limits<double>::quiet_NaN();  // e.g. a sample on a fixed contact
    }
}

QualityMapComputer::QualityMapComputer(int threads) : spaces_(std::size_t(std::max(threads, 1))) {}

QualityMapValues QualityMapComputer::compute(const QualityMapInput& input) {
    QualityMapValues out;
    const std::size_t n = input.samples ? input.samples->size() : 0;
    out.values.resize(n);
    // Interleaved shares: neighbouring samples cost alike, so do the threads.
    const std::size_t t = spaces_.size();
    const auto share = [&](std::size_t k) {
        for (std::size_t i = k; i < n; i += t) out.values[i] = mapValueAt(input, i, spaces_[k]);
    };
    std::vector<std::thread> helpers;
    helpers.reserve(t - 1);
    for (std::size_t k = 1; k < t; ++k) helpers.emplace_back(share, k);
    share(0);
    for (std::thread& h : helpers) h.join();
    double low = std::numeric_limits<double>::infinity(), high = -low;
    for (double v : out.values)
        if (std::isfinite(v)) {
            low = std::min(low, v);
            high = std::max(high, v);
        }
    if (low > high) low = high = 0.0;  // nothing finite
    out.low = low;
    out.high = high;
    return out;
}

std::array<float, 3> mapColor(double value, double low, double high) {
    if (!std::isfinite(value)) return {0.55f, 0.55f, 0.55f};
    // Five stops of a viridis-like scale, linearly between them.
    static constexpr std::array<std::array<float, 3>, 5> kStops{{{0.27f, 0.00f, 0.33f},
                                                                 {0.23f, 0.32f, 0.55f},
                                                                 {0.13f, 0.57f, 0.55f},
                                                                 {0.37f, 0.79f, 0.38f},
                                                                 {0.99f, 0.91f, 0.14f}}};
    const double span = high - low;
    const double t = span > 0.0 ? std::clamp((value - low) / span, 0.0, 1.0) : 1.0;
    const double x = t * double(kStops.size() - 1);
    const std::size_t i = std::min(std::size_t(x), kStops.size() - 2);
    const float f = float(x - double(i));
    std::array<float, 3> c{};
    for (int k = 0; k < 3; ++k) c[k] = kStops[i][k] * (1.0f - f) + kStops[i + 1][k] * f;
    return c;
}

std::shared_ptr<const std::vector<float>> mapPoints(const std::vector<quality::SurfacePoint>& s,
                                                    const QualityMapValues& v, double offset) {
    auto points = std::make_shared<std::vector<float>>(s.size() * 6);
    for (std::size_t i = 0; i < s.size(); ++i) {
        const quality::Vec3 p = s[i].position - offset * s[i].normalInward;
        const auto c = mapColor(v.values[i], v.low, v.high);
        float* o = points->data() + 6 * i;
        o[0] = float(p.x());
        o[1] = float(p.y());
        o[2] = float(p.z());
        o[3] = c[0];
        o[4] = c[1];
        o[5] = c[2];
    }
    return points;
}

}  // namespace trigrasp::widgets
