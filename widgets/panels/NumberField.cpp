#include "panels/NumberField.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <algorithm>
#include <cmath>

#include "panels/Format.h"

namespace trigrasp::widgets {
namespace {

// Narrow enough for a side column, wide enough for a number with its sign and
// decimals, or for the placeholder that says which value is in use; from the
// font it has now. (A width fixed at a font change went stale: a style sheet
// gives the field its font after its parent, and after projector mode the
// fields kept their large-font widths.)
class FieldEdit : public QLineEdit {
public:
    using QLineEdit::QLineEdit;
    QSize minimumSizeHint() const override {
        const QFontMetrics fm = fontMetrics();
        const int text = std::max(fm.horizontalAdvance(QStringLiteral("-0000.0000")),
                                  fm.horizontalAdvance(placeholderText()));
        const QSize base = QLineEdit::minimumSizeHint();
        return {std::max(base.width(), text + 2 * fm.averageCharWidth()), base.height()};
    }
    QSize sizeHint() const override { return QLineEdit::sizeHint().expandedTo(minimumSizeHint()); }
};

}  // namespace

NumberField::NumberField(Rule rule, int decimals, bool optional, QWidget* parent)
    : QWidget(parent),
      rule_(std::move(rule)),
      decimals_(decimals),
      optional_(optional),
      edit_(new FieldEdit(this)),
      reason_(new QLabel(this)) {
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(edit_, 1);
    layout->addWidget(reason_, 1);
    reason_->setStyleSheet(QStringLiteral("color: #b00020;"));
    reason_->setWordWrap(true);
    reason_->hide();
    connect(edit_, &QLineEdit::editingFinished, this, &NumberField::commit);
    edit_->installEventFilter(this);
    retranslate();
}

// Ctrl+Z and Ctrl+Shift+Z in a field that shows its committed value undo and
// redo the document's edits, as everywhere else in the window: the focus
// stays in the field after Enter, and the keys undid nothing there. While a
// new number is being typed they undo the typing, as in any text field.
bool NumberField::eventFilter(QObject* watched, QEvent* e) {
    if (watched == edit_ && e->type() == QEvent::ShortcutOverride) {
        auto* key = static_cast<QKeyEvent*>(e);
        if ((key->matches(QKeySequence::Undo) || key->matches(QKeySequence::Redo)) &&
            edit_->text() == shown_) {
            e->ignore();  // not the field's: the window's Undo and Redo take the keys
            return true;
        }
    }
    return QWidget::eventFilter(watched, e);
}

void NumberField::changeEvent(QEvent* e) {
    if (e->type() == QEvent::LanguageChange) retranslate();
    if (e->type() == QEvent::FontChange) fitWidth();
    QWidget::changeEvent(e);
}

void NumberField::retranslate() {
    // The value follows the new locale. Left as "0,900" after a switch from
    // German to English, the text was read back as 900 on the next Enter
    // (and "1,5" N as 1500 N). Text the user is still typing is left alone.
    if (edit_->text() == shown_) {
        shown_ = value_ ? textFor(*value_) : QString();
        edit_->setText(shown_);
    }
    edit_->setPlaceholderText(!placeholder_.isEmpty() ? placeholder_
                              : optional_             ? tr("none")
                                                      : QString());
    fitWidth();
}

// The least width is the editor's own (FieldEdit); a new placeholder or
// font changes it.
void NumberField::fitWidth() { edit_->updateGeometry(); }

void NumberField::setPlaceholder(const QString& text) {
    placeholder_ = text;
    retranslate();
}

QString NumberField::textFor(double value) const {
    // Rounded to the field's decimals, unless the rounding crosses a bound:
    // a safety factor of 0.9996 showed "1.000", a value the field refuses.
    const bool valid = rule_(value).isEmpty();
    for (int d = decimals_;; ++d) {
        const QString text = formatNumber(value, d);
        bool ok = false;
        const double shown = QLocale().toDouble(text, &ok);
        if (d >= 9 || !valid || (ok && rule_(shown).isEmpty())) return text;
    }
}

void NumberField::setValue(std::optional<double> value) {
    value_ = value;
    shown_ = value ? textFor(*value) : QString();
    edit_->setText(shown_);
    reason_->clear();
    reason_->hide();
}

QString NumberField::reason() const { return reason_->text(); }

void NumberField::commit() {
    if (edit_->text() == shown_) {
        // Enter on the text as shown: nothing changed, and the value keeps
        // its digits (the shown text is rounded: 0.41234567 kg shows 0.4123).
        reason_->clear();
        reason_->hide();
        return;
    }
    const QString text = edit_->text().trimmed();
    QString why;
    std::optional<double> parsed;
    if (text.isEmpty()) {
        if (!optional_) why = tr("a number is needed here");
    } else {
        bool ok = false;
        const double v = QLocale().toDouble(text, &ok);
        if (!ok || !std::isfinite(v))
            why = tr("expected a number, got \u201c%1\u201d").arg(text);
        else if (const QString r = rule_(v); !r.isEmpty())
            why = r;
        else
            parsed = v;
    }
    reason_->setText(why);
    reason_->setVisible(!why.isEmpty());
    if (!why.isEmpty()) return;
    shown_ = edit_->text();  // accepted as typed ("1,5"): the locale's own
    if (parsed == value_) return;
    value_ = parsed;
    emit committed(value_);
}

NumberField::Rule NumberField::positive() {
    return [](double v) {
        return v > 0 ? QString() : tr("must be greater than 0, got %1").arg(formatNumber(v));
    };
}

NumberField::Rule NumberField::range(double lo, double hi) {
    return [lo, hi](double v) {
        return v > lo && v < hi
                   ? QString()
                   : tr("must lie strictly between %1 and %2, got %3")
                         .arg(formatNumber(lo, 2), formatNumber(hi, 2), formatNumber(v));
    };
}

NumberField::Rule NumberField::atLeast(double low) {
    return [low](double v) {
        return v >= low
                   ? QString()
                   : tr("must be at least %1, got %2").arg(formatNumber(low, 2), formatNumber(v));
    };
}

NumberField::Rule NumberField::any() {
    return [](double) { return QString(); };
}

}  // namespace trigrasp::widgets
