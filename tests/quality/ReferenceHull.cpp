#include "ReferenceHull.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

namespace trigrasp::quality::reference {

namespace {

constexpr double kOnPlane = 1e-9;

// Calls F(indices) for every K-subset of 0..N-1.
template <class F>
void forEachSubset(int n, int k, F&& f) {
    std::vector<int> idx(static_cast<std::size_t>(k));
    for (int i = 0; i < k; ++i) idx[i] = i;
    for (;;) {
        f(idx);
        int i = k - 1;
        while (i >= 0 && idx[i] == n - k + i) --i;
        if (i < 0) return;
        ++idx[i];
        for (int j = i + 1; j < k; ++j) idx[j] = idx[j - 1] + 1;
    }
}

// The unit normal of the hyperplane spanned by the rows of D ((d-1) x d), or
// a zero vector when they are dependent.
VecX normalOf(const Eigen::MatrixXd& d) {
    Eigen::FullPivLU<Eigen::MatrixXd> lu(d);
    lu.setThreshold(1e-10);
    if (lu.rank() != d.rows()) return VecX::Zero(d.cols());
    const Eigen::MatrixXd k = lu.kernel();
    return k.col(0).normalized();
}

struct Facet {
    VecX n;  ///< unit outward normal
    double b;
};

// Every supporting hyperplane through D affinely independent points.
std::vector<Facet> facets(const std::vector<VecX>& pts) {
    const int dim = static_cast<int>(pts[0].size()), n = static_cast<int>(pts.size());
    std::vector<Facet> out;
    forEachSubset(n, dim, [&](const std::vector<int>& idx) {
        Eigen::MatrixXd d(dim - 1, dim);
        for (int r = 1; r < dim; ++r) d.row(r - 1) = (pts[idx[r]] - pts[idx[0]]).transpose();
        VecX u = normalOf(d);
        if (u.squaredNorm() == 0.0) return;
        const double b = u.dot(pts[idx[0]]);
        double lo = 0.0, hi = 0.0;
        for (const VecX& p : pts) {
            lo = std::min(lo, u.dot(p) - b);
            hi = std::max(hi, u.dot(p) - b);
        }
        if (hi > kOnPlane && lo < -kOnPlane) return;  // not supporting
        Facet f{hi > kOnPlane ? VecX(-u) : u, hi > kOnPlane ? -b : b};
        for (const Facet& g : out)
            if ((g.n - f.n).norm() < 1e-9 && std::abs(g.b - f.b) < 1e-9) return;
        out.push_back(f);
    });
    return out;
}

std::vector<VecX> asX(const std::vector<Eigen::Matrix<double, 6, 1>>& w) {
    std::vector<VecX> out;
    for (const auto& x : w) out.emplace_back(x);
    return out;
}

}  // namespace

std::vector<Eigen::Matrix<double, 6, 1>> edgeWrenches(const RefGrasp& g) {
    std::vector<Eigen::Matrix<double, 6, 1>> out;
    for (int i = 0; i < 3; ++i) {
        const Eigen::Vector3d t2 = g.n[i].cross(g.t1[i]);
        for (int j = 0; j < g.m; ++j) {
            const double a = 2.0 * M_PI * j / g.m;
            const Eigen::Vector3d f = g.n[i] + g.mu * (std::cos(a) * g.t1[i] + std::sin(a) * t2);
            Eigen::Matrix<double, 6, 1> w;
            w << f, (g.p[i] - g.c).cross(f) / g.length;
            out.push_back(w);
        }
    }
    return out;
}

double insideDistanceL1(const RefGrasp& g) {
    const auto f = facets(asX(edgeWrenches(g)));
    if (f.empty()) return -std::numeric_limits<double>::infinity();
    double d = std::numeric_limits<double>::infinity();
    for (const Facet& x : f) d = std::min(d, x.b);
    return d;
}

double insideDistanceLinf(const RefGrasp& g) {
    const auto w = edgeWrenches(g);
    // Edge directions of the three polygons: every facet of the sum is
    // spanned by some five of them, so its normal is among the normals below.
    std::vector<VecX> edges;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < g.m; ++j)
            edges.emplace_back(w[i * g.m + (j + 1) % g.m] - w[i * g.m + j]);
    const auto support = [&](const VecX& u) {
        double h = 0.0;
        for (int i = 0; i < 3; ++i) {
            double best = -std::numeric_limits<double>::infinity();
            for (int j = 0; j < g.m; ++j) best = std::max(best, u.dot(w[i * g.m + j]));
            h += best;
        }
        return h;
    };
    double d = std::numeric_limits<double>::infinity();
    bool any = false;
    forEachSubset(static_cast<int>(edges.size()), 5, [&](const std::vector<int>& idx) {
        Eigen::MatrixXd m(5, 6);
        for (int r = 0; r < 5; ++r) m.row(r) = edges[idx[r]].transpose();
        const VecX u = normalOf(m);
        if (u.squaredNorm() == 0.0) return;
        any = true;
        d = std::min({d, support(u), support(-u)});
    });
    return any ? d : -std::numeric_limits<double>::infinity();
}

double hullVolume(const std::vector<VecX>& pts) {
    const int dim = static_cast<int>(pts[0].size());
    if (dim == 1) {
        double lo = pts[0][0], hi = pts[0][0];
        for (const VecX& p : pts) {
            lo = std::min(lo, p[0]);
            hi = std::max(hi, p[0]);
        }
        return hi - lo;
    }
    VecX c = VecX::Zero(dim);
    for (const VecX& p : pts) c += p;
    c /= static_cast<double>(pts.size());
    double v = 0.0;
    for (const Facet& f : facets(pts)) {
        // The facet's points in coordinates of its hyperplane.
        std::vector<VecX> on;
        for (const VecX& p : pts)
            if (std::abs(f.n.dot(p) - f.b) <= kOnPlane) on.push_back(p);
        Eigen::MatrixXd basis = Eigen::MatrixXd::Identity(dim, dim) - f.n * f.n.transpose();
        Eigen::JacobiSVD<Eigen::MatrixXd> svd(basis, Eigen::ComputeFullU);
        const Eigen::MatrixXd frame = svd.matrixU().leftCols(dim - 1);
        std::vector<VecX> projected;
        for (const VecX& p : on) projected.emplace_back(frame.transpose() * (p - on[0]));
        if (static_cast<int>(projected.size()) < dim) continue;
        v += (f.b - f.n.dot(c)) * hullVolume(projected) / dim;
    }
    return v;
}

double sigmaMin(const RefGrasp& g, double* isotropy) {
    Eigen::MatrixXd G = Eigen::MatrixXd::Zero(6, 9);
    for (int i = 0; i < 3; ++i) {
        const Eigen::Vector3d r = (g.p[i] - g.c) / g.length;
        for (int k = 0; k < 3; ++k) {
            G(k, 3 * i + k) = 1.0;
            // column 3i+k: torque of the unit force e_k, r x e_k
            G.block<3, 1>(3, 3 * i + k) = r.cross(Eigen::Vector3d::Unit(k));
        }
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(G * G.transpose());
    const double lo = std::sqrt(std::max(0.0, eig.eigenvalues()[0]));
    const double hi = std::sqrt(eig.eigenvalues()[5]);
    if (isotropy) *isotropy = lo / hi;
    return lo;
}

}  // namespace trigrasp::quality::reference
