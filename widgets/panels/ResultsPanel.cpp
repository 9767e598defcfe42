#include "panels/ResultsPanel.h"

#include <QEvent>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QScrollBar>
#include <QStyle>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "document/GraspDocument.h"
#include "panels/Format.h"
#include "viewport/FingerStyle.h"

namespace trigrasp::widgets {

ResultsPanel::ResultsPanel(QWidget* parent)
    : QWidget(parent), table_(new QTableWidget(RowCount, 3, this)), summaryBox_(new QWidget(this)) {
    auto* form = new QFormLayout(summaryBox_);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);  // values as wide as the column
    for (const char* key : {"k", "feasible", "case", "angle", "axis", "pitch", "residual"})
        summary(form, QString::fromLatin1(key));

    table_->setObjectName("resultsTable");
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    // A vector cell wraps at its "; " into up to three lines, and its row is
    // three lines high (the default height cut it to "(0.800; -1.386...").
    table_->setWordWrap(true);
    // In a narrow dock the row captions wrap (fitCaptions) and leave the
    // finger columns their numbers.
    table_->verticalHeader()->setDefaultAlignment(Qt::AlignLeft | Qt::AlignVCenter |
                                                  Qt::Alignment(Qt::TextWordWrap));
    table_->installEventFilter(this);
    table_->verticalHeader()->installEventFilter(this);
    for (const auto& [key, label] : summary_) label->installEventFilter(this);
    for (int r = 0; r < RowCount; ++r)
        for (int c = 0; c < 3; ++c) table_->setItem(r, c, new QTableWidgetItem);

    auto* layout = new QVBoxLayout(this);
    layout->addWidget(summaryBox_);
    layout->addWidget(table_, 1);
    retranslate();
    clear(QString());
}

void ResultsPanel::changeEvent(QEvent* e) {
    if (e->type() == QEvent::LanguageChange) retranslate();
    if (e->type() == QEvent::FontChange) sizeVectorRows();
    QWidget::changeEvent(e);
}

// The table and its header take a style sheet's font after the panel does
// (projector mode): sized on the panel's own FontChange alone, the rows and
// captions kept the other font's sizes.
bool ResultsPanel::eventFilter(QObject* watched, QEvent* e) {
    const bool font = e->type() == QEvent::FontChange || e->type() == QEvent::StyleChange;
    if (e->type() == QEvent::Resize && watched != table_ && watched != table_->verticalHeader())
        fitSummary();
    if (watched == table_ && e->type() == QEvent::Resize)
        fitCaptions();
    else if ((watched == table_ || watched == table_->verticalHeader()) && font)
        sizeVectorRows();
    return QWidget::eventFilter(watched, e);
}

void ResultsPanel::retranslate() {
    //: k: the squeeze, the magnitude of the optimal internal force, newtons
    setCaption("k", tr("Squeeze k (N)"));
    setCaption("feasible", tr("Feasible"));
    setCaption("case", tr("Displacement case"));
    setCaption("angle", tr("Rotation angle (\u00b0)"));
    setCaption("axis", tr("Screw axis"));
    //: pitch: translation along the screw axis (eq 28), millimetres
    //: the translation along the screw axis (not a pitch per radian)
    setCaption("pitch", tr("Along the axis (mm)"));
    //: largest change of a fingertip distance since the initial grasp, millimetres
    setCaption("residual", tr("Rigidity residual (mm)"));

    table_->setHorizontalHeaderLabels({tr("Finger 1"), tr("Finger 2"), tr("Finger 3")});
    for (int j = 0; j < 3; ++j) {  // each finger's column in its colour, as its label in the view
        QTableWidgetItem* h = table_->horizontalHeaderItem(j);
        h->setForeground(fingerColor(j + 1));
        QFont bold = h->font();
        bold.setBold(true);
        h->setFont(bold);
    }
    table_->setVerticalHeaderLabels(
        {tr("Manipulation force fm (N)"), tr("|fm| (N)"),
         //: the internal (grasping) force k·fg at this finger
         tr("Grasping force k·fg (N)"), tr("|k·fg| (N)"), tr("Final force ff (N)"), tr("|ff| (N)"),
         //: distance of the final force from the safety cone's surface
         tr("Cone margin (N)"), tr("Cone margin (\u00b0)"),
         //: a_j: the smallest k that puts this finger's force in its safety cone
         tr("Lower bound a\u2c7c (N)"), tr("Critical")});
    sizeVectorRows();  // the headers' widths follow the language
}

// The finger columns' least width and, through fitCaptions, the row heights:
// set once and again when the font changes. ResizeToContents would lay out
// the text of every cell on every frame of a drag (3 ms a frame measured).
void ResultsPanel::sizeVectorRows() {
    const QFontMetrics fm = table_->fontMetrics();
    // The preferred width gives each finger column a vector component such as
    // "(-12.345;" and its header: narrower, the numbers were cut mid-digit
    // ("1.\n308"). A small screen may still give less.
    int column = fm.horizontalAdvance(QStringLiteral("(-00.000;")) + 12;
    for (int c = 0; c < 3; ++c)
        if (const QTableWidgetItem* h = table_->horizontalHeaderItem(c))
            column = std::max(column, fm.horizontalAdvance(h->text()) + 16);
    fingerColumn_ = column;
    table_->verticalHeader()->ensurePolished();
    const int margins =
        layout() ? layout()->contentsMargins().left() + layout()->contentsMargins().right() : 0;
    preferredWidth_ = table_->verticalHeader()->sizeHint().width() + 3 * column +
                      2 * table_->frameWidth() + table_->verticalScrollBar()->sizeHint().width() +
                      margins;
    updateGeometry();
    fitCaptions();
}

// When the table is narrower than its captions and three finger columns, the
// captions column gives up its width first, down to about ten characters, its
// captions wrapping at spaces ("Manipulation force fm (N)" over two lines);
// the rows grow to hold them. At 1024 px wide in French the finger columns
// showed "(..." before. Runs on a resize or a language or font change, not on
// a frame.
void ResultsPanel::fitCaptions() {
    QHeaderView* header = table_->verticalHeader();
    const int natural = header->sizeHint().width();
    const QFontMetrics fm = header->fontMetrics();
    const int room = table_->width() - 2 * table_->frameWidth() -
                     table_->verticalScrollBar()->sizeHint().width() - 3 * fingerColumn_;
    const int width = std::clamp(room, std::min(natural, 10 * fm.averageCharWidth()), natural);
    header->setMaximumWidth(width);
    const int textWidth =
        width - 2 * style()->pixelMetric(QStyle::PM_HeaderMargin, nullptr, header) - 4;
    const int vectorHeight = 3 * table_->fontMetrics().lineSpacing() + 8;
    for (int r = 0; r < RowCount; ++r) {
        const QTableWidgetItem* item = table_->verticalHeaderItem(r);
        const int text =
            item ? fm.boundingRect(QRect(0, 0, textWidth, 1 << 20), Qt::TextWordWrap, item->text())
                       .height()
                 : 0;
        const bool vector = r == Manipulation || r == Internal || r == Final;
        table_->setRowHeight(
            r, std::max(vector ? vectorHeight : header->defaultSectionSize(), text + 8));
    }
}

// Each summary value's least height is its wrapped lines' at its width: the
// form gave a value its one-line height, and a long reason ("no: finger 1
// needs 2.2 N, its limit is 0.5 N") lost its second line. Set when a value is
// resized and when the feasibility text changes, not on every frame.
void ResultsPanel::fitSummary() {
    // From the text itself: QLabel::heightForWidth never answers below the
    // minimum height it is given, so it could only ever grow.
    for (const auto& [key, label] : summary_) {
        const QRect text = label->contentsRect();
        if (text.width() <= 0) continue;
        const int lines =
            label->fontMetrics()
                .boundingRect(QRect(0, 0, text.width(), 1 << 20), Qt::TextWordWrap, label->text())
                .height();
        const int height = lines + (label->height() - text.height());
        if (height != label->minimumHeight()) label->setMinimumHeight(height);
    }
}

QSize ResultsPanel::sizeHint() const {
    const QSize base = QWidget::sizeHint();
    return {std::max(base.width(), preferredWidth_), base.height()};
}

QLabel* ResultsPanel::summary(QFormLayout* form, const QString& key) {
    auto* caption = new QLabel(summaryBox_);
    auto* label = new QLabel(summaryBox_);
    label->setObjectName(key);
    label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    label->setWordWrap(true);
    form->addRow(caption, label);
    captions_.emplace_back(key, caption);
    summary_.emplace_back(key, label);
    return label;
}

void ResultsPanel::setCaption(const QString& key, const QString& text) {
    for (const auto& [k, caption] : captions_)
        if (k == key) caption->setText(text);
}

QString ResultsPanel::summaryText(const QString& key) const {
    for (const auto& [k, label] : summary_)
        if (k == key) return label->text();
    return {};
}

QString ResultsPanel::caseName(grasp::DisplacementCase c) {
    switch (c) {
        case grasp::DisplacementCase::Translation:
            return tr("translation or none (eq 29)");
        case grasp::DisplacementCase::General:
            return tr("general (eq 26)");
        case grasp::DisplacementCase::AxisInPlane:
            return tr("axis parallel to the contact plane (eqs 30–33)");
        case grasp::DisplacementCase::AxisAlongEdge:
            return tr("axis parallel to an edge (eqs 34–35)");
        case grasp::DisplacementCase::Triad:
            return tr("orthonormal triads (robust fallback)");
    }
    return {};
}

void ResultsPanel::clear(const QString& reason) {
    for (const auto& [key, label] : summary_)
        label->setText(key == "feasible" ? reason : tr("\u2014"));
    for (int r = 0; r < RowCount; ++r)
        for (int c = 0; c < 3; ++c) table_->item(r, c)->setText(QString());
    fitSummary();
}

void ResultsPanel::showDocument(const GraspDocument* doc) {
    if (!doc || !doc->hasSolution()) {
        clear(doc ? tr("no: %1").arg(doc->graspError()) : QString());
        return;
    }
    const grasp::ForceSolution& s = doc->solution();
    auto set = [this](int row, int col, const QString& text) {
        table_->item(row, col)->setText(text);
    };
    const int n = GraspDocument::forceDecimals(s);  // three, more for a light object
    for (int j = 0; j < 3; ++j) {
        const grasp::Vec3 internal = s.k * s.graspForce[j];
        set(Manipulation, j, formatVector(s.manipulationForce[j], n));
        set(ManipulationNorm, j, formatNumber(s.manipulationForce[j].norm(), n));
        set(Internal, j, formatVector(internal, n));
        set(InternalNorm, j, formatNumber(internal.norm(), n));
        set(Final, j, formatVector(s.finalForce[j], n));
        set(FinalNorm, j, formatNumber(s.finalForce[j].norm(), n));
        set(MarginNewton, j, formatNumber(s.marginsNewton[j], n));
        set(MarginDegree, j, formatNumber(s.marginsDegree[j], 2));
        //: no a_j: this finger's grasping force is outside its safety cone, no k helps
        set(LowerBound, j, s.hasLowerBound[j] ? formatNumber(s.kLowerBounds[j]) : tr("none"));
        set(Critical, j, s.criticalFinger == j + 1 ? tr("yes") : tr("no"));
    }
    auto put = [this](const QString& key, const QString& text) {
        for (const auto& [k, label] : summary_)
            if (k == key) label->setText(text);
    };
    put("k", formatNumber(s.k, n));
    QString feasible = s.feasible ? tr("yes") : tr("no: %1").arg(doc->failureText());
    if (s.feasible && !doc->collisions().empty()) {
        const scene::CollisionPair c = GraspDocument::fingerFirst(doc->collisions().front());
        //: the forces are feasible but two bodies overlap: %1, %2 such as "finger 1", "the object";
        //: %3 the depth
        feasible = tr("yes, but %1 collides with %2 (%3 mm deep)")
                       .arg(GraspDocument::bodyName(c.a), GraspDocument::bodyName(c.b))
                       .arg(QLocale().toString(c.depth * 1e3, 'f', 1));
    }
    const bool refit = feasible != summaryText("feasible");
    put("feasible", feasible);
    const grasp::Displacement& d = s.displacement;
    put("case", caseName(d.kind));
    put("angle", formatNumber(d.angleRad * 180.0 / M_PI, 2));
    put("axis", d.hasAxis ? formatVector(d.axis) : tr("none (stationary)"));
    put("pitch", formatNumber(d.translationAlongAxis * 1e3, 2));
    put("residual", formatNumber(s.rigidityResidual * 1e3, 4));
    if (refit) fitSummary();
}

}  // namespace trigrasp::widgets
