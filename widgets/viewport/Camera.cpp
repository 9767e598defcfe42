#include "viewport/Camera.h"

#include <QtMath>
#include <algorithm>
#include <cmath>

namespace trigrasp::widgets {

QVector3D Camera::eye() const {
    const float yaw = qDegreesToRadians(yawDeg), pitch = qDegreesToRadians(pitchDeg);
    const QVector3D dir(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw),
                        std::sin(pitch));
    return target + distance * dir;
}

QVector3D Camera::right() const {
    const float yaw = qDegreesToRadians(yawDeg);
    return QVector3D(-std::sin(yaw), std::cos(yaw), 0.0f);
}

QMatrix4x4 Camera::view() const {
    QMatrix4x4 m;
    const float pitch = qDegreesToRadians(pitchDeg);
    // Up vector that stays valid when looking straight down or up.
    const QVector3D worldUp =
        std::abs(std::cos(pitch)) < 1e-4f ? -right().normalized() : QVector3D(0, 0, 1);
    m.lookAt(eye(), target, std::cos(pitch) < 0 ? -worldUp : worldUp);
    return m;
}

QMatrix4x4 Camera::projection(float aspect) const {
    QMatrix4x4 m;
    const float nearPlane = std::max(distance * 0.01f, 1e-4f);
    m.perspective(fovYDeg, aspect, nearPlane, distance * 100.0f);
    return m;
}

void Camera::orbit(float dxDeg, float dyDeg) {
    yawDeg = std::fmod(yawDeg + dxDeg, 360.0f);
    pitchDeg = std::clamp(pitchDeg + dyDeg, -89.5f, 89.5f);
}

void Camera::pan(float dxPixels, float dyPixels, int viewportHeight) {
    const float worldPerPixel =
        2.0f * distance * std::tan(qDegreesToRadians(fovYDeg) / 2) / std::max(viewportHeight, 1);
    const QVector3D r = right().normalized();
    const QVector3D u = QVector3D::crossProduct(r, forward()).normalized();
    target += (-dxPixels * r + dyPixels * u) * worldPerPixel;
}

void Camera::zoom(float steps) {
    distance = std::clamp(distance * std::pow(0.85f, steps), 1e-3f, 1e4f);
}

void Camera::frame(const QVector3D& centre, float radius) {
    target = centre;
    const float half = qDegreesToRadians(fovYDeg) / 2;
    distance = std::max(radius, 1e-3f) / std::sin(half) * 1.15f;
}

void Camera::show(const scene::CameraDesc& c, const QVector3D& centre, float radius) {
    yawDeg = float(c.yawDeg);
    pitchDeg = float(c.pitchDeg);
    if (!c.given) {
        frame(centre, radius);
        return;
    }
    target = QVector3D(float(c.target.x()), float(c.target.y()), float(c.target.z()));
    distance = float(c.distance);
}

scene::CameraDesc Camera::saved() const {
    scene::CameraDesc c;
    c.target = Eigen::Vector3d(target.x(), target.y(), target.z());
    c.distance = distance;
    c.yawDeg = yawDeg;
    c.pitchDeg = pitchDeg;
    c.given = true;
    return c;
}

void Camera::setStandardView(View v) {
    switch (v) {
        case View::Front:
            yawDeg = -90;
            pitchDeg = 0;
            break;
        case View::Back:
            yawDeg = 90;
            pitchDeg = 0;
            break;
        case View::Left:
            yawDeg = 180;
            pitchDeg = 0;
            break;
        case View::Right:
            yawDeg = 0;
            pitchDeg = 0;
            break;
        case View::Top:
            yawDeg = -90;
            pitchDeg = 89.5f;
            break;
        case View::Bottom:
            yawDeg = -90;
            pitchDeg = -89.5f;
            break;
        case View::Iso:
            yawDeg = -60;
            pitchDeg = 30;
            break;
    }
}

}  // namespace trigrasp::widgets
