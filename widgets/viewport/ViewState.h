// What the renderer draws in one frame: plain data with fixed capacity, so
// that painting allocates nothing. Filled by the document when the grasp
// changes, read by Renderer::render.
#pragma once

#include <QImage>
#include <QMatrix4x4>
#include <QVector3D>
#include <QVector4D>
#include <array>
#include <limits>
#include <memory>
#include <vector>

#include "scene/Mesh.h"
#include "scene/SmoothNormals.h"
#include "viewport/HandView.h"

namespace trigrasp::widgets {

struct FingerItem {
    bool placed = false;
    QVector3D tip;           ///< world frame
    QVector3D normalInward;  ///< world frame, unit
    float capsuleRadius = 0.008f;
    float capsuleLength = 0.08f;
    bool colliding = false;
    /// Margin over the safety cone's half-angle: < 0 outside it (red), 0 on its
    /// surface (amber) .. 1 comfortable (green); NaN without a solution (grey).
    float marginRatio = std::numeric_limits<float>::quiet_NaN();
    bool hasForces = false;
    QVector3D manipulation, internal, final;  ///< newtons, world frame
    bool critical = false;
    bool failing = false;  ///< the finger the failure banner names (force limit, no finite k)
};

struct BoxItem {
    QMatrix4x4 worldFromBox;
    QVector3D halfExtents;
    bool colliding = false;
};

/// The quality map (docs/quality.md, "In the window"): the measure the
/// dragged contact would give at each surface sample, drawn as splats of
/// the sample's colour on the object.
struct QualityMapItem {
    bool shown = false;
    /// Per sample x y z (object frame, just off the surface) and r g b. Set
    /// whole by the map's owner and never written after; the renderer
    /// uploads it when the version changes.
    std::shared_ptr<const std::vector<float>> points;
    int version = 0;
    float splatRadius = 0.002f;  ///< metres: a splat covers about its sample's share of the surface
};

/// A grasp shown without being applied (Find Grasps, on hover): its three
/// contacts in the object frame, drawn in the fingers' colours.
struct GraspPreviewItem {
    bool shown = false;
    std::array<QVector3D, 3> position{};
    std::array<QVector3D, 3> normalInward{};
};

struct ViewOptions {
    bool cones = true;
    bool manipulationForces = true;
    bool internalForces = true;
    bool finalForces = true;
    bool basis = true;
    bool screwAxis = true;
    bool grid = true;
    bool axes = true;
    bool fingers = true;
    bool gizmo = false;
    bool hand = true;           ///< the scene's hand, when it has one
    bool legendDetails = true;  ///< the legend's colour and shape explanations, not only k
};

struct ViewState {
    scene::MeshPtr mesh;
    double creaseDeg = scene::kDefaultCreaseDeg;  ///< smooth shading keeps creases sharper than
                                                  ///< this (scene/SmoothNormals.h)
    QMatrix4x4 worldFromObject;
    bool objectColliding = false;
    QVector3D objectCentre;  ///< world, for the trackball gizmo
    float objectRadius = 0.1f;

    bool hasTable = true;
    float tableZ = 0.0f;
    QVector3D
        tableCentre;  ///< under the object at its starting pose; the table stays put during a drag
    bool tableColliding = false;
    std::array<BoxItem, 8> boxes{};
    int boxCount = 0;

    std::array<FingerItem, 3> fingers{};
    float mu0 = 0.6f;
    float muSafety = 0.54f;
    float coneHeight = 0.03f;  ///< metres, sized to the object
    float metresPerNewton = 0.01f;
    float labelPixels = 22.0f;  ///< the fingers' number labels, framebuffer pixels across

    bool hasScrewAxis = false;
    QVector3D screwPoint, screwDirection;

    HandView hand;  ///< the scene's hand; hand.shown false without one

    QualityMapItem qualityMap;  ///< set by its owner (widgets/qualityview), not by buildViewState
    GraspPreviewItem preview;   ///< likewise

    ViewOptions options;
    /// Text drawn over the 3D view, painted into images outside the paint
    /// path: the legend at the top left, the failure banner along the bottom.
    struct Overlay {
        QImage image;  ///< Format_RGBA8888, straight alpha; null when empty
        int version = 0;
    };
    Overlay legend;
    Overlay banner;
};

}  // namespace trigrasp::widgets
