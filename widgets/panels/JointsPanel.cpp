#include "panels/JointsPanel.h"

#include <QEvent>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QProgressBar>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>

#include "document/GraspDocument.h"
#include "document/HandTrack.h"

namespace trigrasp::widgets {
namespace {

const QColor kOverLimitRow(255, 210, 190);    ///< a joint over its torque limit
const QColor kOutOfReachCell(255, 190, 190);  ///< the finger cell of a finger out of reach
constexpr int kBarSteps = 1000;

bool prismatic(const hand::Joint& j) { return j.type == hand::JointType::Prismatic; }

/// A joint value for people: degrees, or millimetres for a prismatic joint.
QString valueText(const hand::Joint& j, double q) {
    const QLocale loc;
    return prismatic(j) ? QStringLiteral("%1 mm").arg(loc.toString(q * 1e3, 'f', 1))
                        : QStringLiteral("%1°").arg(loc.toString(q * 180.0 / M_PI, 'f', 1));
}

QString torqueUnit(const hand::Joint& j) {
    return prismatic(j) ? QStringLiteral("N") : QStringLiteral("N·m");
}

QProgressBar* bar(QWidget* parent) {
    auto* b = new QProgressBar(parent);
    b->setTextVisible(true);
    b->setAlignment(Qt::AlignCenter);
    return b;
}

}  // namespace

JointsPanel::JointsPanel(QWidget* parent)
    : QWidget(parent), status_(new QLabel(this)), table_(new QTableWidget(0, ColumnCount, this)) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    status_->setObjectName(QStringLiteral("jointsStatus"));
    status_->setWordWrap(true);
    table_->setObjectName(QStringLiteral("jointsTable"));
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setSelectionMode(QAbstractItemView::NoSelection);
    table_->verticalHeader()->setVisible(false);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setStretchLastSection(true);
    layout->addWidget(status_);
    layout->addWidget(table_, 1);
    retranslate();
    rebuild(nullptr);
}

QString JointsPanel::statusText() const { return status_->text(); }

void JointsPanel::changeEvent(QEvent* e) {
    if (e->type() == QEvent::LanguageChange) {
        retranslate();
        if (document_) {
            shown_ = nullptr;  // the rows' texts anew
            showDocument(document_);
        }
    }
    QWidget::changeEvent(e);
}

void JointsPanel::retranslate() {
    table_->setHorizontalHeaderLabels({tr("Joint"), tr("Finger"),
                                       //: a joint's angle (or a prismatic joint's position)
                                       tr("Value"), tr("Limits"),
                                       //: the torque tau = J^T ff the joint's motor needs
                                       tr("Torque"), tr("Torque limit"),
                                       //: the torque as a share of its limit
                                       tr("Load")});
}

void JointsPanel::rebuild(const HandTrack* hand) {
    shown_ = hand;
    table_->setRowCount(0);
    if (!hand) return;
    const hand::HandModel& m = hand->model();
    table_->setRowCount(m.dof());
    for (int q = 0; q < m.dof(); ++q) {
        const hand::Joint& j = m.movingJoint(q);
        for (int c = 0; c < ColumnCount; ++c) table_->setItem(q, c, new QTableWidgetItem);
        table_->item(q, Name)->setText(QString::fromStdString(j.name));
        table_->item(q, Finger)->setText(j.finger >= 0 ? QString::number(j.finger + 1)
                                                       : QStringLiteral("–"));
        table_->item(q, Finger)->setTextAlignment(Qt::AlignCenter);
        for (int c : {int(Value), int(Torque), int(Limit)})
            table_->item(q, c)->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        table_->item(q, Limit)->setText(
            j.effortLimit ? QStringLiteral("%1 %2").arg(QLocale().toString(*j.effortLimit, 'f', 2),
                                                        torqueUnit(j))
                          //: a joint without a torque limit
                          : tr("none"));
        QProgressBar* range = bar(table_);
        range->setRange(0, kBarSteps);
        if (std::isfinite(j.lower) && std::isfinite(j.upper) && j.upper > j.lower)
            range->setFormat(
                QStringLiteral("%1 … %2").arg(valueText(j, j.lower), valueText(j, j.upper)));
        else
            //: a continuous joint: it turns without limits
            range->setFormat(tr("no limits"));
        table_->setCellWidget(q, Range, range);
        QProgressBar* load = bar(table_);
        load->setRange(0, 100);
        table_->setCellWidget(q, Load, load);
    }
}

void JointsPanel::showDocument(const GraspDocument* document) {
    if (document != document_) {
        if (document_) disconnect(document_, nullptr, this, nullptr);
        document_ = document;
        shown_ = nullptr;
        if (document_)
            connect(document_, &GraspDocument::handReplaced, this, [this] { shown_ = nullptr; });
    }
    const HandTrack* hand = document ? document->hand() : nullptr;
    if (hand != shown_ || !hand) rebuild(hand);
    if (!hand) {
        status_->setText(document && !document->handProblem().isEmpty()
                             ? document->handProblem()
                             //: the Joints panel without a hand
                             : tr("This scene has no hand. A scene's \"hand\" key names one "
                                  "(docs/hand-format.md)."));
        return;
    }
    const hand::HandModel& m = hand->model();
    const QLocale loc;
    QStringList lines;
    //: %1 the hand's name (from its URDF), %2 the number of moving joints
    lines << tr("%1: %2 joints, torques for the final forces")
                 .arg(QString::fromStdString(m.robotName()), QString::number(m.dof()));
    for (int i = 0; i < 3; ++i)
        if (!hand->fingerReached(i))
            //: %1 a finger (1..3), %2 how far its tip stays from its contact, in mm
            lines << tr("Finger %1 is out of reach: %2 mm short")
                         .arg(i + 1)
                         .arg(loc.toString(hand->frame().fingers[i].distance * 1e3, 'f', 1));
    status_->setText(lines.join(QLatin1Char('\n')));
    for (int q = 0; q < m.dof(); ++q) {
        const hand::Joint& j = m.movingJoint(q);
        const double value = hand->frame().q[q], tau = hand->frame().torque[q];
        table_->item(q, Value)->setText(valueText(j, value));
        table_->item(q, Torque)->setText(
            QStringLiteral("%1 %2").arg(loc.toString(tau, 'f', 3), torqueUnit(j)));
        auto* range = static_cast<QProgressBar*>(table_->cellWidget(q, Range));
        if (std::isfinite(j.lower) && std::isfinite(j.upper) && j.upper > j.lower)
            range->setValue(int(std::lround(kBarSteps * (value - j.lower) / (j.upper - j.lower))));
        auto* load = static_cast<QProgressBar*>(table_->cellWidget(q, Load));
        const double ratio = hand->torqueRatio(q);
        load->setValue(std::isfinite(ratio) ? int(std::lround(std::min(ratio, 1.0) * 100)) : 0);
        load->setFormat(std::isfinite(ratio)
                            ? QStringLiteral("%1 %").arg(loc.toString(ratio * 100, 'f', 0))
                            : QStringLiteral("–"));
        const bool over = hand->overLimit(q);
        for (int c = 0; c < ColumnCount; ++c)
            table_->item(q, c)->setBackground(over ? QBrush(kOverLimitRow) : QBrush());
        if (j.finger >= 0 && !hand->fingerReached(j.finger))
            table_->item(q, Finger)->setBackground(kOutOfReachCell);
    }
}

}  // namespace trigrasp::widgets
