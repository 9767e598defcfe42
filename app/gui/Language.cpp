#include "Language.h"

#include <QActionGroup>
#include <QCoreApplication>
#include <QEvent>
#include <QLibraryInfo>
#include <QLocale>
#include <QMenu>
#include <QSettings>
#include <QTranslator>

namespace trigrasp::app {
namespace {

constexpr auto kSettingsKey = "prefs/language";

QLocale localeFor(const QString& code) {
    return code == QLatin1String("en") ? QLocale(QLocale::English, QLocale::UnitedStates)
                                       : QLocale(code);
}

// Keeps the Language menu's title in the current language.
class MenuTitle : public QObject {
public:
    explicit MenuTitle(QMenu* menu) : QObject(menu), menu_(menu) {
        retranslate();
        menu->installEventFilter(this);
    }
    bool eventFilter(QObject* watched, QEvent* e) override {
        if (watched == menu_ && e->type() == QEvent::LanguageChange) retranslate();
        return QObject::eventFilter(watched, e);
    }

private:
    void retranslate() { menu_->setTitle(Language::tr("&Language")); }
    QMenu* menu_;
};

}  // namespace

Language::Language(QObject* parent) : QObject(parent) {}
Language::~Language() = default;

Language& Language::instance() {
    static Language* one = nullptr;
    if (!one) {
        one = new Language(QCoreApplication::instance());
        QObject::connect(one, &QObject::destroyed, [] { one = nullptr; });
    }
    return *one;
}

QStringList Language::available() {
    return {QStringLiteral("en"), QStringLiteral("de"), QStringLiteral("es"), QStringLiteral("fr"),
            QStringLiteral("zh_CN")};
}

QString Language::nativeName(const QString& code) {
    if (code == QLatin1String("en")) return QStringLiteral("English");
    if (code == QLatin1String("de")) return QStringLiteral("Deutsch");
    if (code == QLatin1String("es")) return QStringLiteral("Espa\u00f1ol");
    if (code == QLatin1String("fr")) return QStringLiteral("Fran\u00e7ais");
    if (code == QLatin1String("zh_CN"))
        return QStringLiteral("\u4e2d\u6587\uff08\u7b80\u4f53\uff09");
    return code;
}

QString Language::pick(const QLocale& locale) {
    for (QString ui : locale.uiLanguages()) {
        ui.replace(QLatin1Char('-'), QLatin1Char('_'));
        // Simplified Chinese: zh_CN, zh_Hans, zh_Hans_CN, zh_SG; plain zh too.
        if (ui.startsWith(QLatin1String("zh"))) {
            if (ui.contains(QLatin1String("Hant")) || ui.endsWith(QLatin1String("TW")) ||
                ui.endsWith(QLatin1String("HK")) || ui.endsWith(QLatin1String("MO")))
                continue;
            return QStringLiteral("zh_CN");
        }
        const QString base = ui.section(QLatin1Char('_'), 0, 0);
        if (available().contains(base)) return base;
    }
    return QStringLiteral("en");
}

QString Language::directory() { return QStringLiteral(":/i18n"); }

bool Language::apply(const QString& code) {
    if (!available().contains(code)) return false;
    std::unique_ptr<QTranslator> app;
    std::unique_ptr<QTranslator> qt;
    if (code != QLatin1String("en")) {
        app = std::make_unique<QTranslator>();
        if (!app->load(QStringLiteral("trigrasp_") + code, directory())) return false;
        qt = std::make_unique<QTranslator>();
        // Qt's own strings (standard dialogs and buttons); absent on some installs, which is fine.
        if (!qt->load(QStringLiteral("qtbase_") + code,
                      QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
            qt.reset();
    }
    QLocale::setDefault(localeFor(code));
    // Removing and installing each send QEvent::LanguageChange; windows retranslate on it.
    if (qt_) QCoreApplication::removeTranslator(qt_.get());
    if (app_) QCoreApplication::removeTranslator(app_.get());
    app_ = std::move(app);
    qt_ = std::move(qt);
    if (qt_) QCoreApplication::installTranslator(qt_.get());
    if (app_) QCoreApplication::installTranslator(app_.get());
    applied_ = true;
    const bool switched = current_ != code;
    current_ = code;
    if (switched) emit changed(code);
    return true;
}

bool Language::choose(const QString& code) {
    if (!apply(code)) return false;
    QSettings().setValue(kSettingsKey, code);
    return true;
}

QString Language::saved() const {
    const QString code = QSettings().value(kSettingsKey).toString();
    return available().contains(code) ? code : pick(QLocale::system());
}

void Language::restore() {
    if (!applied_) apply(saved());
}

QMenu* Language::createMenu(QWidget* parent) {
    auto* menu = new QMenu(parent);
    menu->setObjectName(QStringLiteral("languageMenu"));
    new MenuTitle(menu);
    auto* group = new QActionGroup(menu);
    for (const QString& code : available()) {
        QAction* a = menu->addAction(nativeName(code), this, [this, code] { choose(code); });
        a->setObjectName(QStringLiteral("language_") + code);
        a->setCheckable(true);
        a->setChecked(code == current_);
        group->addAction(a);
        connect(this, &Language::changed, a,
                [a, code](const QString& now) { a->setChecked(now == code); });
    }
    return menu;
}

}  // namespace trigrasp::app
