#include "viewport/FingerStyle.h"

#include <QFont>
#include <QPainter>

namespace trigrasp::widgets {

QColor fingerColor(int finger) {
    switch (finger) {
        case 1:
            return QColor(118, 62, 170);  // violet
        case 2:
            return QColor(150, 90, 30);  // brown
        case 3:
            return QColor(60, 75, 95);  // slate
        default:
            return QColor(128, 128, 128);
    }
}

QImage fingerLabelImage(int finger, int pixels) {
    QImage img(pixels, pixels, QImage::Format_RGBA8888);
    img.fill(Qt::transparent);
    QPainter p(&img);
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(QPen(Qt::white, std::max(1, pixels / 12)));
    p.setBrush(fingerColor(finger));
    const int m = std::max(1, pixels / 16);
    p.drawEllipse(QRect(m, m, pixels - 2 * m, pixels - 2 * m));
    QFont font;
    font.setBold(true);
    font.setPixelSize(pixels * 5 / 8);
    p.setFont(font);
    p.setPen(Qt::white);
    p.drawText(QRect(0, 0, pixels, pixels), Qt::AlignCenter, QString::number(finger));
    p.end();
    return img;
}

}  // namespace trigrasp::widgets
