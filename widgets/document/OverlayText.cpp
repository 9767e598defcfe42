#include "document/OverlayText.h"

#include <QLocale>
#include <cmath>

#include "document/GraspDocument.h"
#include "viewport/Palette.h"

namespace trigrasp::widgets {
namespace {

/// The hand's fingers out of reach and its joints over their torque limit.
void addHandLines(const GraspDocument& doc, std::vector<OverlayLine>& legend) {
    const HandTrack* hand = doc.hand();
    if (!hand || doc.placedContacts() < 3 || !doc.viewState().options.hand) return;
    const QLocale loc;
    for (int i = 0; i < 3; ++i)
        if (!hand->fingerReached(i))
            //: a finger of the hand cannot reach its contact; %2 the distance left in mm
            legend.push_back(
                {OverlayText::tr("finger %1 out of reach: %2 mm short")
                     .arg(i + 1)
                     .arg(loc.toString(hand->frame().fingers[i].distance * 1e3, 'f', 1)),
                 palette::kOutOfReach.text});
    const hand::HandModel& m = hand->model();
    for (int q = 0; q < m.dof(); ++q)
        if (hand->overLimit(q)) {
            const hand::Joint& j = m.movingJoint(q);
            const QString unit =
                j.type == hand::JointType::Prismatic ? QStringLiteral("N") : QStringLiteral("N·m");
            //: %1 a joint's name in the hand's URDF; %2 its torque, %3 its limit, %4 the unit
            legend.push_back({OverlayText::tr("joint %1 over its torque limit: %2 %4 of %3 %4")
                                  .arg(QString::fromStdString(j.name),
                                       loc.toString(std::abs(hand->frame().torque[q]), 'f', 2),
                                       loc.toString(*j.effortLimit, 'f', 2), unit),
                              palette::kOverTorque.text});
        }
}

}  // namespace

OverlayText OverlayText::of(const GraspDocument& doc) {
    OverlayText out;
    out.banner = doc.bannerText();
    if (!doc.hasSolution()) {
        addHandLines(doc, out.legend);
        return out;
    }
    const grasp::ForceSolution& s = doc.solution();
    const ViewOptions& o = doc.viewState().options;
    const QLocale loc;
    auto add = [&](const QString& t, const QColor& c) {
        if (!t.isEmpty()) out.legend.push_back({t, c});
    };
    QString head = tr("k = %1 N").arg(loc.toString(s.k, 'f', GraspDocument::forceDecimals(s)));
    head += QStringLiteral(", ") + (s.criticalFinger > 0
                                        ? tr("critical finger: %1").arg(s.criticalFinger)
                                        : tr("no finger is critical"));
    if (s.feasible && s.limitFinger > 0)
        //: k is raised above the cones' bound by this finger's force limit (possible for mu0 > 1)
        head += tr(" (k set by the force limit of finger %1)").arg(s.limitFinger);
    add(head, palette::kLegendText);
    // Collapsed, the legend keeps its first line (and the failing finger's,
    // below): the object is then in full view on a small screen.
    if (o.legendDetails) {
        if (o.manipulationForces)
            add(tr("blue: manipulation force"), palette::kManipulation.color());
        if (o.internalForces) add(tr("orange: internal force k·fg"), palette::kInternal.color());
        if (o.finalForces) add(tr("magenta: final force"), palette::kFinal.color());
        if (o.manipulationForces || o.internalForces || o.finalForces)
            //: force arrows are drawn pointing at the contact they act on; the scale is on-screen
            //: length per newton of force
            add(tr("arrows end at the contact they push on; 1 N = %1 mm")
                    .arg(loc.toString(doc.viewState().metresPerNewton * 1e3, 'g', 3)),
                palette::kLegendNote);
        //: the friction cones open away from the object; their colour is each finger's margin
        if (o.cones)
            add(tr("cones open outward: green room to spare, amber on the safety limit, red "
                   "outside"),
                palette::kLegendNote);
        if (o.basis) {
            const auto& l = doc.tracker()->initial().lambda;
            //: the teal triangle joins the contacts; lambda are the coefficients of the internal
            //: force on the basis N1, N2, N3 along its edges (eq 6)
            add(tr("teal triangle: internal-force basis N1, N2, N3, \u03bb = (%1, %2, %3)")
                    .arg(loc.toString(l[0], 'f', 3), loc.toString(l[1], 'f', 3),
                         loc.toString(l[2], 'f', 3)),
                palette::kBasis.text);
        }
        if (o.screwAxis && s.displacement.hasAxisPoint)
            //: screw displacement of the object: rotation angle and translation along the axis
            //: (pitch)
            add(tr("screw axis: %1\u00b0, %2 mm along the axis")
                    .arg(loc.toString(s.displacement.angleRad * 180.0 / M_PI, 'f', 1),
                         loc.toString(s.displacement.translationAlongAxis * 1e3, 'f', 1)),
                palette::kScrewAxis.text);
    }
    if (!s.feasible && s.failingFinger > 0)
        //: the failing finger's tip is drawn larger and red; the banner below says why
        add(tr("red tip: finger %1, named below").arg(s.failingFinger), palette::kFailingTip.text);
    addHandLines(doc, out.legend);
    return out;
}

}  // namespace trigrasp::widgets
