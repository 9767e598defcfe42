// The renderer's finger marks (viewport/FingerStyle.h): each placed
// finger's number at its contact and its safety cone's rim in its colour.
#include <cmath>

#include "viewport/FingerStyle.h"
#include "viewport/Renderer.h"

namespace trigrasp::widgets {

void Renderer::drawConeRims(const ViewState& s) {
    if (!s.options.cones) return;
    constexpr int kRim = 32;
    QVector3D rim[kRim];
    glLineWidth(2.0f);
    for (int j = 0; j < 3; ++j) {
        const FingerItem& f = s.fingers[std::size_t(j)];
        if (!f.placed) continue;
        const QVector3D z = -f.normalInward.normalized();
        const QVector3D helper = std::abs(z.z()) < 0.9f ? QVector3D(0, 0, 1) : QVector3D(1, 0, 0);
        const QVector3D x = QVector3D::crossProduct(helper, z).normalized(),
                        y = QVector3D::crossProduct(z, x);
        const float r = s.coneHeight * s.muSafety;
        for (int i = 0; i < kRim; ++i) {
            const float a = 2.0f * float(M_PI) * float(i) / kRim;
            rim[i] = f.tip + s.coneHeight * z + r * (std::cos(a) * x + std::sin(a) * y);
        }
        const QColor c = fingerColor(j + 1);
        drawLines(rim, kRim, QVector4D(c.redF(), c.greenF(), c.blueF(), 1.0f), GL_LINE_LOOP);
    }
    glLineWidth(1.0f);
}

void Renderer::drawFingerLabels(const ViewState& s, int w, int h) {
    const int pixels = std::max(12, int(std::lround(s.labelPixels)));
    for (int j = 0; j < 3; ++j) {
        const FingerItem& f = s.fingers[std::size_t(j)];
        OverlayTexture& t = labelTextures_[std::size_t(j)];
        if (!f.placed || !t.texture) continue;
        if (t.size.width() != pixels) {  // made once per size, not per frame
            const QImage img = fingerLabelImage(j + 1, pixels);
            if (!t.texture->isCreated()) t.texture->create();
            t.texture->bind();
            glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, img.width(), img.height(), 0, GL_RGBA,
                         GL_UNSIGNED_BYTE, img.constBits());
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
            t.size = img.size();
        }
        // Beside the contact, a little outside the object along its normal.
        const QVector4D p =
            viewProj_ * QVector4D(f.tip - 0.35f * s.coneHeight * f.normalInward.normalized(), 1.0f);
        if (!(p.w() > 0)) continue;  // behind the eye
        // Pixel-aligned, so the digit stays sharp.
        const float cx = std::round((p.x() / p.w() * 0.5f + 0.5f) * float(w));
        const float cy = std::round((p.y() / p.w() * 0.5f + 0.5f) * float(h));
        const float x0 = cx - float(pixels / 2), y0 = cy - float(pixels / 2);
        const QVector4D rect(2.0f * x0 / float(w) - 1.0f, 2.0f * y0 / float(h) - 1.0f,
                             2.0f * (x0 + float(pixels)) / float(w) - 1.0f,
                             2.0f * (y0 + float(pixels)) / float(h) - 1.0f);
        drawTexturedRect(t, rect);
    }
}

}  // namespace trigrasp::widgets
