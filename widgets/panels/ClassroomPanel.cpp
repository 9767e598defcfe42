#include "panels/ClassroomPanel.h"

#include <QCheckBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QListWidget>
#include <QPushButton>
#include <QScrollBar>
#include <QSplitter>
#include <QTabWidget>
#include <QTextBrowser>
#include <QVBoxLayout>

#include "document/GraspDocument.h"

namespace trigrasp::widgets {
namespace {

// In projector mode the step's title is the highlighted line of the list
// just above, so the text leaves it out and gives its lines to the formula
// and the numbers, which a 1024x768 projector then shows without scrolling.
QString stepHtml(const PipelineStep& s, bool projector) {
    auto list = [](const QStringList& items) {
        QString out = QStringLiteral("<ul>");
        for (const QString& i : items) out += QStringLiteral("<li>%1</li>").arg(i.toHtmlEscaped());
        return out + QStringLiteral("</ul>");
    };
    const QString title =
        projector ? QString() : QStringLiteral("<h2>%1</h2>").arg(s.title.toHtmlEscaped());
    const QString heading =
        projector ? QStringLiteral("<p><b>%1</b></p>") : QStringLiteral("<h3>%1</h3>");
    return title +
           QStringLiteral("<p><i>%1</i></p><p><code>%2</code></p>")
               .arg(s.equations.toHtmlEscaped(), s.formula.toHtmlEscaped()) +
           heading.arg(ClassroomPanel::tr("Inputs")) + list(s.inputs) +
           heading.arg(ClassroomPanel::tr("Numbers")) + list(s.numbers);
}

}  // namespace

ClassroomPanel::ClassroomPanel(QWidget* parent)
    : QWidget(parent),
      tabs_(new QTabWidget(this)),
      list_(new QListWidget),
      detail_(new QTextBrowser),
      prev_(new QPushButton),
      next_(new QPushButton),
      projector_(new QCheckBox) {
    list_->setObjectName("classroomSteps");
    list_->setWordWrap(true);
    list_->setTextElideMode(Qt::ElideNone);
    list_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    detail_->setObjectName("classroomDetail");
    projector_->setObjectName("projectorMode");
    split_ = new QSplitter(Qt::Horizontal);
    auto* split = split_;
    split->addWidget(list_);
    split->addWidget(detail_);
    split->setStretchFactor(1, 3);
    auto* stepsPage = new QWidget;
    auto* column = new QVBoxLayout(stepsPage);
    column->addWidget(split, 1);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(prev_);
    buttons->addWidget(next_);
    buttons->addStretch(1);
    buttons->addWidget(projector_);
    column->addLayout(buttons);
    tabs_->addTab(stepsPage, QString());
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(tabs_);
    connect(prev_, &QPushButton::clicked, this, &ClassroomPanel::previous);
    connect(next_, &QPushButton::clicked, this, &ClassroomPanel::next);
    connect(list_, &QListWidget::currentRowChanged, this, &ClassroomPanel::setCurrentStep);
    connect(projector_, &QCheckBox::toggled, this, &ClassroomPanel::setProjectorMode);
    retranslate();
}

void ClassroomPanel::changeEvent(QEvent* e) {
    if (e->type() == QEvent::LanguageChange) retranslate();
    QWidget::changeEvent(e);
}

void ClassroomPanel::retranslate() {
    prev_->setText(tr("\u25c0 Previous"));
    next_->setText(tr("Next \u25b6"));
    projector_->setText(tr("Projector mode"));
    tabs_->setTabText(0, tr("Step through"));  // the first page; addPage() appends after it
}

void ClassroomPanel::addPage(QWidget* page, const QString& title) { tabs_->addTab(page, title); }

void ClassroomPanel::showDocument(const GraspDocument* doc) {
    PipelineState st;
    if (doc) {
        st.tracker = doc->tracker();
        st.tipsNow = doc->tipsNow();
        st.wrench = doc->requiredWrench();
        st.solution = doc->hasSolution() ? &doc->solution() : nullptr;
        st.hand = doc->hand();
    }
    steps_ = pipelineSteps(st);
    const QSignalBlocker block(list_);
    list_->clear();
    for (const PipelineStep& s : steps_) list_->addItem(s.title);
    // No title is ever cut ("4. Object displacement from the fingertip..."
    // with a horizontal scroll bar helps no one): a title wider than the list
    // wraps onto a second line, and the list is at least half as wide as the
    // longest, so that in projector mode's large font it leaves the step's
    // text the room.
    list_->setMinimumWidth(list_->sizeHintForColumn(0) / 2 + 2 * list_->frameWidth() +
                           list_->verticalScrollBar()->sizeHint().width());
    current_ = std::clamp(current_, 0, int(steps_.size()) - 1);
    list_->setCurrentRow(current_);
    detail_->setHtml(stepHtml(steps_[current_], projector_->isChecked()));
    prev_->setEnabled(current_ > 0);
    next_->setEnabled(current_ + 1 < int(steps_.size()));
}

void ClassroomPanel::setCurrentStep(int index) {
    if (index < 0 || index >= int(steps_.size())) return;
    current_ = index;
    showCurrent();
}

void ClassroomPanel::showCurrent() {
    {
        const QSignalBlocker block(list_);
        list_->setCurrentRow(current_);
    }
    detail_->setHtml(stepHtml(steps_[current_], projector_->isChecked()));
    prev_->setEnabled(current_ > 0);
    next_->setEnabled(current_ + 1 < int(steps_.size()));
    emit highlightRequested(steps_[current_].highlight);
}

void ClassroomPanel::next() { setCurrentStep(current_ + 1); }
void ClassroomPanel::previous() { setCurrentStep(current_ - 1); }

QString ClassroomPanel::detailText() const { return detail_->toPlainText(); }

bool ClassroomPanel::projectorMode() const { return projector_->isChecked(); }

void ClassroomPanel::setProjectorMode(bool on) {
    if (projector_->isChecked() != on) {
        projector_->setChecked(on);  // re-enters through toggled
        return;
    }
    // The step's text is what the class reads: in the large font it gets
    // two thirds of the width (fitSplit, once the panel is shown). Off again,
    // the split is given back as it was (measured then, the list's titles
    // were still in the large font and took half the width).
    if (on) splitBeforeProjector_ = split_->sizes();
    // Beside the view the panel is tall and narrow: the steps above the
    // step's text, which gets the full width.
    split_->setOrientation(on ? Qt::Vertical : Qt::Horizontal);
    if (!on && splitBeforeProjector_.size() == 2 && split_->isVisible()) {
        split_->setSizes(splitBeforeProjector_);
        splitBeforeProjector_.clear();
    } else {
        splitPending_ = true;
        fitSplit();
    }
    if (current_ >= 0 && current_ < int(steps_.size()))
        detail_->setHtml(stepHtml(steps_[current_], on));
    emit projectorModeChanged(on);
    // The view shows what the highlighted step is about from the start (it
    // showed every force until Next and Previous were pressed).
    if (on && current_ >= 0 && current_ < int(steps_.size()))
        emit highlightRequested(steps_[current_].highlight);
}

// The list's and the text's widths, set once the panel is shown with its
// size and again on a projector toggle; a drag of the splitter stays.
void ClassroomPanel::fitSplit() {
    if (!splitPending_ || !split_->isVisible() || split_->width() < 200) return;
    splitPending_ = false;
    if (split_->orientation() == Qt::Vertical) {  // projector mode: a few titles above the text
        const int h = split_->height();
        split_->setSizes({h / 4, h - h / 4});
        return;
    }
    const int w = split_->width();
    // The longest title on one line where it fits in half the width.
    const int titles = list_->sizeHintForColumn(0) + 2 * list_->frameWidth() +
                       list_->verticalScrollBar()->sizeHint().width();
    const int left = projector_->isChecked() ? w / 3 : std::min(titles, w / 2);
    split_->setSizes({left, w - left});
}

void ClassroomPanel::resizeEvent(QResizeEvent* e) {
    QWidget::resizeEvent(e);
    fitSplit();
}

QString ClassroomPanel::projectorStyleSheet() {
    return QStringLiteral(
        "QWidget { font-size: 22pt; background: #000000; color: #ffffff; }"
        // disabled controls (Undo with nothing to undo) look disabled: they
        // were as white as the enabled ones
        "QWidget:disabled { color: #7a7a7a; }"
        "QTextBrowser, QListWidget, QTableWidget, QPlainTextEdit, QLineEdit { background: #000000; "
        "color: #ffff66; }"
        "QListWidget::item:selected, QTableWidget::item:selected { background: #ffff66; color: "
        "#000000; }"
        "QPushButton { border: 2px solid #ffffff; padding: 6px; }"
        // the step's formula and numbers whole on a 1024x768 projector
        "QTextBrowser { font-size: 18pt; }"
        "QHeaderView::section { background: #202020; color: #ffffff; }"
        // the whole tool bar on a 1024 px projector, in every language
        "QToolBar QToolButton { font-size: 14pt; }");
}

}  // namespace trigrasp::widgets
