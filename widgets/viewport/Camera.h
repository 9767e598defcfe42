// Orbit camera around a target: yaw about world z, pitch above the horizon.
#pragma once

#include <QMatrix4x4>
#include <QVector3D>

#include "scene/Scene.h"

namespace trigrasp::widgets {

struct Camera {
    QVector3D target{0, 0, 0};
    float distance = 0.4f;  ///< metres from the target
    float yawDeg = 30.0f;
    float pitchDeg = 25.0f;
    float fovYDeg = 35.0f;

    QVector3D eye() const;
    QVector3D forward() const { return (target - eye()).normalized(); }
    QVector3D right() const;
    QVector3D up() const { return QVector3D::crossProduct(right(), forward()); }
    QMatrix4x4 view() const;
    QMatrix4x4 projection(float aspect) const;

    void orbit(float dxDeg, float dyDeg);
    void pan(float dxPixels, float dyPixels, int viewportHeight);
    void zoom(float steps);  ///< positive moves closer
    /// Looks at a sphere so that it fills the view.
    void frame(const QVector3D& centre, float radius);
    /// The view a scene saved; a scene without one is seen from its yaw and
    /// pitch (the defaults) and framed on the sphere CENTRE, RADIUS.
    void show(const scene::CameraDesc& saved, const QVector3D& centre, float radius);
    /// This view as a scene saves it.
    scene::CameraDesc saved() const;

    enum class View { Front, Back, Left, Right, Top, Bottom, Iso };
    void setStandardView(View v);
};

}  // namespace trigrasp::widgets
