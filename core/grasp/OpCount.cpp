#include "grasp/OpCount.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <stdexcept>

#include "grasp/DiagnosticsT.h"
#include "grasp/DisplacementT.h"
#include "grasp/ForceStagesT.h"
#include "grasp/GraspTracker.h"
#include "grasp/ManipulationForceT.h"
#include "grasp/PaperReducedT.h"
#include "grasp/ScrewT.h"

namespace trigrasp::grasp {
namespace {

using C = Counted;

GraspSpec countingSpec() {  // a disc grasp tilted out of every coordinate plane
    GraspSpec s;
    const Mat3 tilt = Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()).toRotationMatrix();
    const double r = 0.05;
    for (int j = 0; j < 3; ++j) {
        const double a = 2 * M_PI * j / 3 + 0.1 * j;
        const Vec3 p(r * std::cos(a), r * std::sin(a), 0);
        s.contacts[j].position = tilt * p + Vec3(0.2, -0.1, 0.3);
        s.contacts[j].normalInward = -(tilt * p).normalized();
    }
    return s;
}

Tri<C> moved(const GraspTracker& t, const Vec3& axis, double angle, const Vec3& shift) {
    const Mat3 r = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
    Tri<C> out;
    for (int j = 0; j < 3; ++j) out[j] = (r * t.tipsInitial()[j] + shift).cast<C>();
    return out;
}

template <class F>
OpCounts count(F&& f) {
    const OpCounts before = opCounter();
    f();
    return opCounter() - before;
}

OpCounts rotationCount(const FrameModelT<C>& m, const Tri<C>& tips, DisplacementCase expected) {
    DisplacementT<C> d;
    const OpCounts c = count([&] { displacementT(m, tips, d); });
    if (d.kind != expected)
        throw std::logic_error("opcount: the input for displacement case " +
                               std::to_string(int(expected)) + " took case " +
                               std::to_string(int(d.kind)));
    return c;
}

const std::vector<std::pair<std::string, OpCounts>>& paperTable() {
    static const std::vector<std::pair<std::string, OpCounts>> t = {
        {"manipulation_force", {67, 69, 0, 0, 1}},
        {"rotation_general", {35, 41, 1, 3, 1}},
        {"rotation_translation", {5, 23, 0, 0, 7}},
        {"rotation_axis_in_plane", {47, 55, 1, 3, 8}},
        {"rotation_axis_along_edge", {53, 63, 1, 3, 8}},
        {"grasping_force", {27, 18, 0, 0, 0}},
        {"internal_force", {85, 65, 3, 0, 10}},
        {"total", {232, 215, 4, 3, 19}}};
    return t;
}

}  // namespace

std::vector<StageCount> measureOperationCounts() {
    const GraspTracker tracker(countingSpec());
    const FrameModelT<C> m = castFrameModel<C>(makeFrameModel(
        tracker.spec(),
        [&] {
            Triple n;
            for (int j = 0; j < 3; ++j) n[j] = tracker.spec().contacts[j].normalInward;
            return n;
        }(),
        tracker.initial()));
    const Triple& t0 = tracker.tipsInitial();
    const Vec3 plane = (t0[0] - t0[1]).cross(t0[2] - t0[1]).normalized();
    const Vec3 edge = (t0[0] - t0[1]).normalized(), inPlane = (t0[2] - t0[1]).normalized();
    const Tri<C> general = moved(tracker, Vec3(0.3, -0.5, 0.8), 0.7, Vec3(0.01, 0.02, -0.01));
    // An axis 1e-5 out of the plane: eq 26 is ill-conditioned and the in-plane
    // formulas are not exact, so the triad fit is taken.
    const Tri<C> nearPlane = moved(tracker, inPlane + 1e-5 * plane, 0.5, Vec3::Zero());
    std::vector<StageCount> rows;
    const Wrench w = (Wrench() << 0.3, -0.2, 4.9, 0.01, 0.02, -0.03).finished();
    const V3<C> f = w.head<3>().cast<C>(), mo = w.tail<3>().cast<C>();
    Tri<C> fm, fg, n;
    DisplacementT<C> d;
    displacementT(m, general, d);
    // The force stages reuse the body vectors u, v, w the displacement formed
    // and their squared lengths (counted in every rotation row).
    rows.push_back({"manipulation_force",
                    count([&] { manipulationForceT(general, d.body, d.len2, f, mo, fm); }),
                    {}});
    rows.push_back({"rotation_general", rotationCount(m, general, DisplacementCase::General), {}});
    rows.push_back({"rotation_translation",
                    rotationCount(m, moved(tracker, plane, 0, Vec3(0.01, 0.02, 0.03)),
                                  DisplacementCase::Translation),
                    {}});
    rows.push_back({"rotation_axis_in_plane",
                    rotationCount(m, moved(tracker, inPlane + 0.3 * edge, 0.6, Vec3::Zero()),
                                  DisplacementCase::AxisInPlane),
                    {}});
    rows.push_back({"rotation_axis_along_edge",
                    rotationCount(m, moved(tracker, edge, 0.6, Vec3(0, 0.01, 0)),
                                  DisplacementCase::AxisAlongEdge),
                    {}});
    rows.push_back(
        {"grasping_force", count([&] { graspForceT(m, d.body, d.rotation, fg, n); }), {}});
    InternalT<C> in;
    rows.push_back({"internal_force", count([&] { internalForceT(m, fm, fg, n, in); }), {}});
    // Each figure of the costliest rotation case, taken separately over the
    // four cases (a bound for every path, not one lucky case).
    OpCounts worstRotation = rows[1].project;
    for (int i = 2; i <= 4; ++i) {
        const OpCounts& r = rows[i].project;
        worstRotation = {std::max(worstRotation.mul, r.mul), std::max(worstRotation.add, r.add),
                         std::max(worstRotation.sqrt, r.sqrt), std::max(worstRotation.trig, r.trig),
                         std::max(worstRotation.cmp, r.cmp)};
    }
    rows.push_back(
        {"total", rows[0].project + worstRotation + rows[5].project + rows[6].project, {}});
    rows.push_back({"rotation_triad", rotationCount(m, nearPlane, DisplacementCase::Triad), {}});
    rows.push_back({"diagnostics",
                    count([&] {
                        resolveCriticalTie(in.kLowerBounds, in.criticalFinger);
                        rotationAxisT(d);
                        C mn[3], md[3];
                        diagnosticsT(m, fm, fg, in.k, n, d, mn, md);
                        ScrewT<C> sc;
                        screwParametersT(m, general, d, sc);
                        (void)rigidityResidualT(m, d.len2);
                        (void)thinTriangleT(m, d.len2);
                    }),
                    {}});
    Tri<C> fmPaper;
    rows.push_back({"paper_reduced_manipulation_force",
                    count([&] { paperReducedManipulationT(general, f, mo, fmPaper); }),
                    {}});
    for (auto& r : rows)
        for (const auto& [name, c] : paperTable())
            if (r.stage == name) r.paper = c;
    rows.back().paper = paperTable()[0].second;
    return rows;
}

}  // namespace trigrasp::grasp
