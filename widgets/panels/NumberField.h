// A number entry with its rule: the text is read in the user's locale,
// checked against the rule, and either committed or refused with the reason
// shown right next to the field. An optional field also accepts empty text.
#pragma once

#include <QWidget>
#include <functional>
#include <optional>

class QLabel;
class QLineEdit;

namespace trigrasp::widgets {

class NumberField : public QWidget {
    Q_OBJECT
public:
    /// Returns an empty string when the value is acceptable, else why not.
    using Rule = std::function<QString(double)>;

    NumberField(Rule rule, int decimals, bool optional, QWidget* parent = nullptr);

    void setValue(std::optional<double> value);  ///< shows it; emits nothing
    /// Shown when the field is empty (for an optional field, instead of "none").
    void setPlaceholder(const QString& text);
    std::optional<double> value() const { return value_; }
    QString reason() const;  ///< the refusal shown, or empty
    QLineEdit* editor() const { return edit_; }

    /// Common rules, with translated reasons.
    static Rule positive();
    static Rule range(double lowExclusive, double highExclusive);
    static Rule atLeast(double low);
    static Rule any();

signals:
    void committed(std::optional<double> value);

protected:
    void changeEvent(QEvent* e) override;
    bool eventFilter(QObject* watched, QEvent* e) override;

private:
    void retranslate();
    void fitWidth();
    void commit();

    /// The value as shown: the field's decimals, more when fewer would show a
    /// value the rule refuses.
    QString textFor(double value) const;
    Rule rule_;
    int decimals_;
    bool optional_;
    QString placeholder_;
    QString shown_;  ///< the text setValue or a commit last wrote
    std::optional<double> value_;
    QLineEdit* edit_;
    QLabel* reason_;
};

}  // namespace trigrasp::widgets
