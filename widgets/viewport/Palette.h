// The colours the view's legend and the renderer share, once: a force arrow
// and the legend line that names it, the basis vectors and the screw axis
// and their lines, the failing fingertip and the line that points at it.
// The renderer shades each colour (Renderer.cpp); the legend writes its text
// in it, or, for the thin lines whose colour would be too light as text on
// the legend's white backing, in a darker tone of the same hue.
#pragma once

#include <QColor>
#include <QVector4D>

namespace trigrasp::widgets::palette {

struct Rgb {
    float r, g, b;
    QVector4D rgba(float alpha = 1.0f) const { return {r, g, b, alpha}; }
    QColor color() const { return QColor::fromRgbF(r, g, b); }
};

/// A colour in the view and the tone its legend line is written in.
struct Pair {
    Rgb view;
    QColor text;
};

inline constexpr Rgb kManipulation{0.2f, 0.45f, 0.95f};  ///< manipulation force fm
inline constexpr Rgb kInternal{0.95f, 0.6f, 0.1f};       ///< internal force k fg
inline constexpr Rgb kFinal{0.85f, 0.15f, 0.75f};        ///< final force

inline const Pair kBasis{{0.05f, 0.55f, 0.5f}, QColor(10, 110, 100)};   ///< N1, N2, N3
inline const Pair kScrewAxis{{0.9f, 0.1f, 0.1f}, QColor(180, 20, 20)};  ///< the screw axis
inline const Pair kFailingTip{{0.9f, 0.1f, 0.1f},
                              QColor(200, 20, 20)};  ///< the failing finger's tip
/// A hand's finger that cannot reach its contact, drawn at its nearest reach.
inline const Pair kOutOfReach{{0.9f, 0.1f, 0.1f}, QColor(200, 20, 20)};
/// A hand's joint whose torque exceeds its limit: a ring about its axis.
inline const Pair kOverTorque{{0.95f, 0.45f, 0.0f}, QColor(190, 80, 0)};

inline const QColor kLegendText(20, 20, 30);  ///< k and the critical finger
inline const QColor kLegendNote(60, 60, 70);  ///< the arrow scale, the cones' colours

}  // namespace trigrasp::widgets::palette
