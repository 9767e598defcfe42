// The user interface language: installs TriGrasp's translator and Qt's own
// (qtbase, so standard dialogs match), sets the default QLocale so numbers
// follow the language, and remembers the choice in QSettings. The first start
// picks the system locale's language when TriGrasp has it, else English.
// Installing a translator sends QEvent::LanguageChange to every widget; each
// window and panel retranslates itself from its changeEvent.
#pragma once

#include <QObject>
#include <QStringList>
#include <memory>

class QLocale;
class QMenu;
class QTranslator;
class QWidget;

namespace trigrasp::app {

class Language : public QObject {
    Q_OBJECT
public:
    /// The one instance of the application (a child of qApp).
    static Language& instance();

    /// Codes TriGrasp speaks: "en" (the source language), "de", "es", "fr", "zh_CN".
    static QStringList available();
    /// The language's name in itself ("Deutsch", "中文（简体）"), for the menu.
    static QString nativeName(const QString& code);
    /// The best of available() for LOCALE (its UI languages in order), "en" if none.
    static QString pick(const QLocale& locale);
    /// Where the compiled translations are (":/i18n" unless changed for a test).
    static QString directory();

    QString current() const { return current_; }
    /// Installs CODE's translators and default locale; false (nothing changed) for an unknown code
    /// or a missing translation. Does not persist; see choose().
    bool apply(const QString& code);
    /// apply() and remember CODE in QSettings ("prefs/language").
    bool choose(const QString& code);
    /// The remembered language, or pick(QLocale::system()) on first start.
    QString saved() const;
    /// Applies saved() once per process, unless a language was applied already.
    void restore();
    /// A "Language" menu with one checkable entry per language; it follows current().
    QMenu* createMenu(QWidget* parent);

signals:
    void changed(const QString& code);

private:
    explicit Language(QObject* parent);
    ~Language() override;

    std::unique_ptr<QTranslator> app_;
    std::unique_ptr<QTranslator> qt_;
    QString current_ = QStringLiteral("en");
    bool applied_ = false;
};

}  // namespace trigrasp::app
