#include "panels/PipelineSteps.h"

#include <QCoreApplication>
#include <cmath>

#include "panels/Format.h"
#include "panels/HandStep.h"
#include "panels/ResultsPanel.h"

namespace trigrasp::widgets {
namespace {

// unit: the SI symbol after each value ("m", "N"), or none for a dimensionless one.
QString perFinger(const QString& name, const grasp::Triple& t, const char* unit = nullptr,
                  int decimals = 4) {
    QStringList parts;
    for (int j = 0; j < 3; ++j)
        parts
            << QStringLiteral("%1%2 = %3").arg(name).arg(j + 1).arg(formatVector(t[j], decimals)) +
                   (unit ? QStringLiteral(" ") + QString::fromUtf8(unit) : QString());
    return parts.join(QStringLiteral(",  "));
}

QString perFinger(const QString& name, const std::array<double, 3>& a, const char* unit = nullptr,
                  int decimals = 4) {
    QStringList parts;
    for (int j = 0; j < 3; ++j)
        parts
            << QStringLiteral("%1%2 = %3").arg(name).arg(j + 1).arg(formatNumber(a[j], decimals)) +
                   (unit ? QStringLiteral(" ") + QString::fromUtf8(unit) : QString());
    return parts.join(QStringLiteral(",  "));
}

// a_j per finger; "none" for a finger whose grasping force is outside its
// safety cone (no k puts it inside).
QString boundsPerFinger(const grasp::ForceSolution& s) {
    QStringList parts;
    for (int j = 0; j < 3; ++j)
        parts << (s.hasLowerBound[j]
                      ? QStringLiteral("a%1 = %2 N")
                            .arg(j + 1)
                            .arg(formatNumber(s.kLowerBounds[j], 4))
                      : QCoreApplication::translate("PipelineSteps", "a%1: none").arg(j + 1));
    return parts.join(QStringLiteral(",  "));
}

ViewOptions only(bool ViewOptions::*a, bool ViewOptions::*b = nullptr) {
    ViewOptions o;
    o.cones = o.manipulationForces = o.internalForces = o.finalForces = o.basis = o.screwAxis =
        false;
    o.*a = true;
    if (b) o.*b = true;
    return o;
}

class StepBuilder {
    Q_DECLARE_TR_FUNCTIONS(PipelineSteps)
public:
    static PipelineStep basisStep(const PipelineState& st) {
        return {
            tr("1. Grasp matrix and internal-force basis"),
            tr("eqs 1, 2, 5"),
            tr("W = [I I I; [r1]\u00d7 [r2]\u00d7 [r3]\u00d7],  N1 = [r2\u2212r1; r1\u2212r2; 0], "
               "N2 = [r3\u2212r1; 0; r1\u2212r3], N3 = [0; r3\u2212r2; r2\u2212r3]"),
            {perFinger(QStringLiteral("r"), st.tipsNow, "m")},
            {tr("W N = 0: the three pairs push along the lines joining the contacts")},
            only(&ViewOptions::basis)};
    }

    static PipelineStep initialStep(const PipelineState& st) {
        const grasp::InitialGrasp& g = st.tracker->initial();
        const grasp::Friction& f = st.tracker->spec().friction;
        return {tr("2. Initial grasping force"),
                tr("eqs 7–11"),
                tr("minimise (|fg1|\u2212|fg2|)\u00b2 + (|fg1|\u2212|fg3|)\u00b2 with fg = N\u03bb "
                   "in the grasp cones "
                   "(sf\u00b2\u00b7\u03bc\u2080) and \u03bb\u1d40N\u1d40N\u03bb = 1"),
                {tr("\u03bc\u2080 = %1, sf = %2, grasp cone sf\u00b2\u03bc\u2080 = %3")
                     .arg(formatNumber(f.mu0), formatNumber(f.safetyFactor),
                          formatNumber(f.safetyFactor * f.safetyFactor * f.mu0))},
                // No feasible grasp has no grasping force: zeros would read as a perfect optimum.
                g.feasible
                    ? QStringList{tr("\u03bb = %1").arg(formatVector(g.lambda, 5)),
                                  perFinger(QStringLiteral("fg"), g.graspForce),
                                  tr("objective (eq 8) = %1").arg(formatNumber(g.objective, 6)),
                                  tr("largest smallest grasp-cone margin = %1")
                                      .arg(formatNumber(g.maxMargin, 5))}
                    : QStringList{tr("no feasible initial grasp: no internal force lies inside all "
                                     "three grasp "
                                     "cones (worst at finger %1)")
                                      .arg(g.worstContact),
                                  tr("largest smallest grasp-cone margin = %1 (not positive)")
                                      .arg(formatNumber(g.maxMargin, 5))},
                only(&ViewOptions::cones, &ViewOptions::internalForces)};
    }

    static PipelineStep manipulationStep(const PipelineState& st) {
        const grasp::ForceSolution& s = *st.solution;
        return {tr("3. Manipulation force"),
                tr("eqs 12, 13"),
                tr("Fm = W\u1d40(WW\u1d40)\u207b\u00b9 Fe, equivalently fm\u2c7c = F/3 + "
                   "(J\u207b\u00b9M_c) \u00d7 \u03c1\u2c7c"),
                {tr("Fe: F = %1 N").arg(formatVector(st.wrench.head<3>())),
                 tr("Fe: M = %1 N\u00b7m").arg(formatVector(st.wrench.tail<3>()))},
                {perFinger(QStringLiteral("fm"), s.manipulationForce, "N")},
                only(&ViewOptions::manipulationForces)};
    }

    static PipelineStep displacementStep(const PipelineState& st) {
        const grasp::ForceSolution& s = *st.solution;
        const grasp::Displacement& d = s.displacement;
        return {tr("4. Object displacement from the fingertips"),
                tr("eqs 25–35"),
                tr("b = tan(\u03c6/2) s from x2 \u2212 x1 = b \u00d7 (x2 + x1); \u03c6 = 2 "
                   "atan|b|; d = s\u00b7(p2\u2212p1); "
                   "S = \u00bd[(p2+p1) \u2212 (s\u00b7(p2+p1)) s + s \u00d7 (p2\u2212p1) / "
                   "tan(\u03c6/2)]"),
                {perFinger(QStringLiteral("tip"), st.tipsNow, "m"),
                 perFinger(QStringLiteral("tip\u2080"), st.tracker->tipsInitial(), "m")},
                {tr("case: %1").arg(ResultsPanel::caseName(d.kind)),
                 tr("\u03c6 = %1\u00b0").arg(formatNumber(d.angleRad * 180.0 / M_PI, 3)),
                 tr("s = %1").arg(d.hasAxis ? formatVector(d.axis) : tr("none")),
                 tr("d = %1 mm").arg(formatNumber(d.translationAlongAxis * 1e3, 3)),
                 tr("rigidity residual = %1 mm").arg(formatNumber(s.rigidityResidual * 1e3, 4))},
                only(&ViewOptions::screwAxis)};
    }

    static PipelineStep graspForceStep(const PipelineState& st) {
        const grasp::ForceSolution& s = *st.solution;
        return {tr("5. Current grasping force and normals"),
                tr("eqs 36, 38"),
                tr("Fg = N(tips now) \u03bb,  n\u2c7c = R n\u2c7c,initial"),
                {tr("\u03bb = %1").arg(formatVector(st.tracker->initial().lambda, 5))},
                {perFinger(QStringLiteral("fg"), s.graspForce),
                 perFinger(QStringLiteral("n"), s.normals)},
                only(&ViewOptions::internalForces, &ViewOptions::cones)};
    }

    static PipelineStep boundsStep(const PipelineState& st) {
        const grasp::ForceSolution& s = *st.solution;
        const grasp::Friction& f = st.tracker->spec().friction;
        const double mu = f.mu0 * f.safetyFactor;
        return {tr("6. Per-finger bounds on k"),
                tr("eqs 37, 39–41"),
                tr("c0 = |fg|\u00b2 \u2212 m(fg\u00b7n)\u00b2, c1 = fg·fm \u2212 "
                   "m(fg\u00b7n)(fm\u00b7n), "
                   "c2 = |fm|\u00b2 \u2212 m(fm\u00b7n)\u00b2, a\u2c7c = (c1 + \u221a(c1\u00b2 "
                   "\u2212 c0c2)) / (−c0)"),
                {tr("m = 1 + \u03bc\u00b2 = %1 (\u03bc = sf\u00b7\u03bc\u2080 = %2)")
                     .arg(formatNumber(1 + mu * mu, 4), formatNumber(mu, 4))},
                {perFinger(QStringLiteral("c0_"), s.c0, nullptr, 5),
                 perFinger(QStringLiteral("c1_"), s.c1, "N", 5),
                 perFinger(QStringLiteral("c2_"), s.c2, "N\u00b2", 5), boundsPerFinger(s)},
                only(&ViewOptions::cones)};
    }

    static PipelineStep squeezeStep(const PipelineState& st) {
        const grasp::ForceSolution& s = *st.solution;
        QStringList numbers{
            tr("k = %1 N").arg(formatNumber(s.k)),
            s.criticalFinger ? tr("critical finger: %1").arg(s.criticalFinger)
                             : tr("no finger is critical"),
            perFinger(QStringLiteral("ff"), s.finalForce, "N"),
            perFinger(QStringLiteral("margin (N) "), s.marginsNewton),
            perFinger(QStringLiteral("margin (\u00b0) "), s.marginsDegree, nullptr, 2)};
        numbers << (s.feasible ? tr("feasible") : tr("not feasible"));
        return {tr("7. Optimal squeeze and final forces"),
                tr("eqs 37, 41"),
                tr("k* = max(0, a1, a2, a3),  ff\u2c7c = fm\u2c7c + k* fg\u2c7c"),
                {boundsPerFinger(s)},
                numbers,
                only(&ViewOptions::finalForces, &ViewOptions::cones)};
    }
};

}  // namespace

std::vector<PipelineStep> pipelineSteps(const PipelineState& st) {
    std::vector<PipelineStep> steps{StepBuilder::basisStep(st)};
    if (!st.tracker) return steps;
    steps.push_back(StepBuilder::initialStep(st));
    if (!st.solution || !st.tracker->initial().feasible) return steps;
    for (auto make :
         {StepBuilder::manipulationStep, StepBuilder::displacementStep, StepBuilder::graspForceStep,
          StepBuilder::boundsStep, StepBuilder::squeezeStep})
        steps.push_back(make(st));
    if (st.hand) steps.push_back(jointTorqueStep(*st.hand, *st.solution));
    return steps;
}

}  // namespace trigrasp::widgets
