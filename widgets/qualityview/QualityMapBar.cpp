#include "qualityview/QualityMapBar.h"

#include <QEvent>
#include <QLinearGradient>
#include <QPainter>

#include "qualityview/MeasureText.h"
#include "qualityview/QualityMapController.h"
#include "viewport/FingerStyle.h"

namespace trigrasp::widgets {

QualityMapBar::QualityMapBar(QualityMapController* map, QWidget* view) : QWidget(view), map_(map) {
    setObjectName(QStringLiteral("qualityMapBar"));
    setAttribute(Qt::WA_TransparentForMouseEvents);
    view->installEventFilter(this);
    connect(map_, &QualityMapController::mapShown, this, &QualityMapBar::update);
    connect(map_, &QualityMapController::mapPosted, this, &QualityMapBar::update);
    hide();
}

QString QualityMapBar::titleText() const {
    //: the quality map's title: %1 the measure, %2 the finger (1..3) it is for
    return tr("%1, finger %2").arg(measureTitle(map_->measure())).arg(map_->finger() + 1);
}

QString QualityMapBar::lowText() const { return formatMeasure(map_->shownValues().low); }
QString QualityMapBar::highText() const { return formatMeasure(map_->shownValues().high); }

void QualityMapBar::update() {
    const bool on = map_->isEnabled() && map_->shownInput().has_value();
    setVisible(on);
    if (!on) return;
    place();
    raise();
    QWidget::update();
}

void QualityMapBar::changeEvent(QEvent* e) {
    if (e->type() == QEvent::LanguageChange) QWidget::update();
    QWidget::changeEvent(e);
}

bool QualityMapBar::eventFilter(QObject* watched, QEvent* e) {
    if (watched == parentWidget() && e->type() == QEvent::Resize && isVisible()) place();
    return QWidget::eventFilter(watched, e);
}

void QualityMapBar::place() {
    const QFontMetrics fm(font());
    const int w = std::max(fm.horizontalAdvance(titleText()) + 16, 14 * fm.height());
    const int h = 4 * fm.height() + 12;
    setFixedSize(w, h);
    move(parentWidget()->width() - w - 8, 8);
}

void QualityMapBar::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), QColor(255, 255, 255, 215));
    const QFontMetrics fm(font());
    const int line = fm.height();
    p.setPen(fingerColor(map_->finger() + 1).darker(120));
    p.drawText(QRect(8, 4, width() - 16, line), Qt::AlignLeft, titleText());
    // The scale: the map's colours from the lowest value to the highest.
    QLinearGradient g(8, 0, width() - 8, 0);
    for (int i = 0; i <= 8; ++i) {
        const auto c = mapColor(double(i), 0.0, 8.0);
        g.setColorAt(double(i) / 8.0, QColor::fromRgbF(c[0], c[1], c[2]));
    }
    const QRect bar(8, 8 + line, width() - 16, line);
    p.fillRect(bar, g);
    p.setPen(Qt::black);
    const QRect ends(8, bar.bottom() + 2, width() - 16, line);
    p.drawText(ends, Qt::AlignLeft, lowText());
    p.drawText(ends, Qt::AlignRight, highText());
    const QString note = map_->computing() ? tr("updating\u2026") : measureHint(map_->measure());
    p.setPen(QColor(70, 70, 70));
    p.drawText(QRect(8, ends.bottom() + 2, width() - 16, line), Qt::AlignLeft, note);
}

}  // namespace trigrasp::widgets
