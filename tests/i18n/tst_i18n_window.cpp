// The main window in German and in Chinese: menu titles, dock titles and the
// panels' labels are translated, Qt's own strings too, numbers use the
// language's locale, and switching at run time retranslates the open window.
#include <QCheckBox>
#include <QDockWidget>
#include <QFormLayout>
#include <QGroupBox>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QPushButton>
#include <QSettings>
#include <QSurfaceFormat>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>
#include <functional>

#include "../support/LanguageRows.h"
#include "../support/WindowFixture.h"
#include "EditController.h"
#include "Language.h"
#include "MainWindow.h"
#include "document/GraspDocument.h"
#include "hand/HandPanel.h"
#include "panels/Format.h"
#include "panels/NumberField.h"
#include "panels/ParametersPanel.h"
#include "panels/ResultsPanel.h"
#include "viewport/OffscreenView.h"

using namespace trigrasp;
using app::Language;
using test::loadDefault;

namespace {

const char* const kScene = test::kDefaultScene;

/// TEXT of each of ITEMS, in their order.
template <class Items, class Text>
QStringList textsOf(const Items& items, Text text) {
    QStringList out;
    for (const auto* i : items) out << std::invoke(text, i);
    return out;
}

QStringList menuTitles(const QMainWindow& w) {
    return textsOf(w.menuBar()->actions(), &QAction::text);
}

QStringList groupTitles(const QWidget* panel) {
    return textsOf(panel->findChildren<QGroupBox*>(), &QGroupBox::title);
}

QString dockTitle(const QMainWindow& w, const char* name) {
    const auto* d = w.findChild<QDockWidget*>(QString::fromLatin1(name));
    return d ? d->windowTitle() : QStringLiteral("<no dock %1>").arg(QString::fromLatin1(name));
}

QString itemText(const QTableWidgetItem* item) { return item ? item->text() : QString(); }

QString rowHeader(const widgets::ResultsPanel* p, int row) {
    return itemText(p->table()->verticalHeaderItem(row));
}

QString columnHeader(const widgets::ResultsPanel* p, int column) {
    return itemText(p->table()->horizontalHeaderItem(column));
}

// The caption of a parameter field: the label of its row in the group's form.
QString fieldCaption(const widgets::ParametersPanel* p, const QString& key) {
    QWidget* field = p->field(key);
    const auto* form = qobject_cast<QFormLayout*>(field->parentWidget()->layout());
    const auto* label = form ? qobject_cast<QLabel*>(form->labelForField(field)) : nullptr;
    return label ? label->text() : QStringLiteral("<no caption for %1>").arg(key);
}

QStringList texts(const QList<QLabel*>& labels) { return textsOf(labels, &QLabel::text); }

QStringList buttonTexts(const QWidget* panel) {
    return textsOf(panel->findChildren<QPushButton*>(), &QPushButton::text);
}

QStringList actionTexts(const QMainWindow& w, const char* menu) {
    const auto* m = w.findChild<QMenu*>(QString::fromLatin1(menu));
    return m ? textsOf(m->actions(), &QAction::text) : QStringList();
}

/// The accelerator letter of a menu text ("&File" -> 'f', "Zoom (&Z)" -> 'z'), or 0.
QChar accelerator(const QString& text) {
    for (int i = 0; i + 1 < text.size(); ++i) {
        if (text[i] != QLatin1Char('&')) continue;
        if (text[i + 1] == QLatin1Char('&')) {
            ++i;
            continue;
        }
        return text[i + 1].toLower();
    }
    return QChar();
}

/// "menu: letter used by A and B" for every clash inside one menu (sub-menus too).
QStringList acceleratorClashes(const QMenu* menu) {
    QStringList out;
    QHash<QChar, QString> seen;
    for (const QAction* a : menu->actions()) {
        if (a->isSeparator() || !a->isVisible()) continue;
        const QChar c = accelerator(a->text());
        if (!c.isNull()) {
            if (seen.contains(c))
                out << QStringLiteral("%1: '%2' used by %3 and %4")
                           .arg(menu->title(), c, seen[c], a->text());
            else
                seen.insert(c, a->text());
        }
        if (a->menu()) out << acceleratorClashes(a->menu());
    }
    return out;
}

void settle() {
    for (int i = 0; i < 3; ++i) QCoreApplication::processEvents();
}

}  // namespace

class I18nWindow : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;

private slots:
    void initTestCase() {
        TRIGRASP_WINDOW_SUITE("TriGraspI18nTest");
        QSettings().clear();
    }

    void systemLocalePicksTheLanguage() {
        QCOMPARE(Language::pick(QLocale(QLocale::German, QLocale::Austria)), QStringLiteral("de"));
        QCOMPARE(Language::pick(QLocale(QLocale::French, QLocale::Canada)), QStringLiteral("fr"));
        QCOMPARE(Language::pick(QLocale(QLocale::Spanish, QLocale::Mexico)), QStringLiteral("es"));
        QCOMPARE(
            Language::pick(QLocale(QLocale::Chinese, QLocale::SimplifiedHanScript, QLocale::China)),
            QStringLiteral("zh_CN"));
        QCOMPARE(Language::pick(
                     QLocale(QLocale::Chinese, QLocale::TraditionalHanScript, QLocale::Taiwan)),
                 QStringLiteral("en"));
        QCOMPARE(Language::pick(QLocale(QLocale::Japanese, QLocale::Japan)), QStringLiteral("en"));
        QVERIFY(!Language::instance().apply(QStringLiteral("xx")));
    }

    void german() {
        QVERIFY(Language::instance().choose(QStringLiteral("de")));
        QCOMPARE(QSettings().value("prefs/language").toString(), QStringLiteral("de"));
        QCOMPARE(Language::instance().saved(), QStringLiteral("de"));
        auto doc = loadDefault();
        app::MainWindow w(doc.get(), nullptr, tmp_.filePath("recovery-de"));
        w.show();
        settle();
        const QStringList menus = menuTitles(w);
        for (const char* t : {"&Datei", "&Bearbeiten", "&Ansicht", "&Sprache"})
            QVERIFY2(menus.contains(QString::fromUtf8(t)), qPrintable(menus.join(", ")));
        QCOMPARE(dockTitle(w, "parametersDock"), QStringLiteral("Parameter"));
        QCOMPARE(dockTitle(w, "resultsDock"), QStringLiteral("Ergebnisse"));
        QVERIFY2(groupTitles(w.parameters()).contains(QStringLiteral("Reibung")),
                 qPrintable(groupTitles(w.parameters()).join(", ")));
        QCOMPARE(w.parameters()->toggle("cones")->text(), QStringLiteral("Reibkegel"));
        QCOMPARE(w.parameters()->toggle("screwAxis")->text(), QStringLiteral("Schraubenachse"));
        QCOMPARE(rowHeader(w.results(), 0), QStringLiteral("Manipulationskraft fm (N)"));
        QCOMPARE(rowHeader(w.results(), 2), QString::fromUtf8("Greifkraft k·fg (N)"));
        // Qt's own translations are loaded too.
        QCOMPARE(QCoreApplication::translate("QPlatformTheme", "Cancel"),
                 QStringLiteral("Abbrechen"));
        // Numbers: decimal comma on screen, and the fields take it.
        QCOMPARE(widgets::formatNumber(1.5, 2), QStringLiteral("1,50"));
        QLineEdit* mu = w.parameters()->field("mu0")->editor();
        QVERIFY(mu->text().contains(QLatin1Char(',')));
        mu->setText(QStringLiteral("0,45"));
        emit mu->editingFinished();
        QCOMPARE(doc->scene().friction.mu0, 0.45);

        // Switch at run time: the open window follows.
        QVERIFY(Language::instance().choose(QStringLiteral("zh_CN")));
        settle();
        const QStringList zh = menuTitles(w);
        for (const char* t : {"文件(&F)", "编辑(&E)", "视图(&V)", "语言(&L)"})
            QVERIFY2(zh.contains(QString::fromUtf8(t)), qPrintable(zh.join(", ")));
        QCOMPARE(dockTitle(w, "parametersDock"), QString::fromUtf8("参数"));
        QCOMPARE(dockTitle(w, "matricesDock"), QString::fromUtf8("矩阵"));
        QCOMPARE(widgets::formatNumber(1.5, 2), QStringLiteral("1.50"));
        w.undoStack()->setClean();
    }

    void chinese() {
        QVERIFY(Language::instance().choose(QStringLiteral("zh_CN")));
        auto doc = loadDefault();
        app::MainWindow w(doc.get(), nullptr, tmp_.filePath("recovery-zh"));
        w.show();
        settle();
        const QStringList menus = menuTitles(w);
        for (const char* t : {"文件(&F)", "编辑(&E)", "视图(&V)", "语言(&L)"})
            QVERIFY2(menus.contains(QString::fromUtf8(t)), qPrintable(menus.join(", ")));
        QCOMPARE(dockTitle(w, "plotsDock"), QString::fromUtf8("图表"));
        QVERIFY2(groupTitles(w.parameters()).contains(QString::fromUtf8("摩擦")),
                 qPrintable(groupTitles(w.parameters()).join(", ")));
        QCOMPARE(w.parameters()->toggle("cones")->text(), QString::fromUtf8("摩擦锥"));
        QCOMPARE(w.parameters()->toggle("internalForces")->text(), QString::fromUtf8("内力"));
        QCOMPARE(rowHeader(w.results(), 0), QString::fromUtf8("操作力 fm (N)"));
        QCOMPARE(QCoreApplication::translate("QPlatformTheme", "Cancel"),
                 QString::fromUtf8("取消"));

        // Back to English: the source texts return.
        QVERIFY(Language::instance().choose(QStringLiteral("en")));
        settle();
        QVERIFY2(menuTitles(w).contains(QStringLiteral("&File")),
                 qPrintable(menuTitles(w).join(", ")));
        QCOMPARE(dockTitle(w, "parametersDock"), QStringLiteral("Parameters"));
        QCOMPARE(QCoreApplication::translate("QPlatformTheme", "Cancel"), QStringLiteral("Cancel"));
        w.undoStack()->setClean();
    }

    // A window built in English follows a run-time switch to German: the
    // panels' own texts set at construction, not only menus and docks.
    void acceleratorsAreUniqueInEveryMenu_data() { test::languageRows(); }
    void acceleratorsAreUniqueInEveryMenu() {
        QFETCH(QString, language);
        QVERIFY(Language::instance().choose(language));
        auto doc = loadDefault();
        app::MainWindow w(doc.get(), nullptr, tmp_.filePath("recovery-acc-" + language));
        w.show();
        settle();
        QStringList clashes, bar;
        QHash<QChar, QString> titles;
        for (const QAction* a : w.menuBar()->actions()) {
            const QChar c = accelerator(a->text());
            if (!c.isNull() && titles.contains(c)) bar << a->text();
            if (!c.isNull()) titles.insert(c, a->text());
            if (a->menu()) clashes << acceleratorClashes(a->menu());
        }
        QVERIFY2(bar.isEmpty(), qPrintable(bar.join(", ")));
        QVERIFY2(clashes.isEmpty(), qPrintable(clashes.join("; ")));
        QVERIFY(Language::instance().choose(QStringLiteral("en")));
    }

    // After a switch from German to English the fields show their numbers
    // in English, so that Enter reads back the same value: "1,500" left in
    // the Fz field was read as 1500 N. The view's legend is redrawn too, and
    // the undo history is named in English (Edit > Undo said "Undo Fz (N)
    // ändern").
    void numbersFollowARunTimeSwitch() {
        QVERIFY(Language::instance().choose(QStringLiteral("de")));
        auto doc = loadDefault();
        app::MainWindow w(doc.get(), nullptr, tmp_.filePath("recovery-numbers"));
        w.show();
        settle();
        widgets::NumberField* fz = w.parameters()->field("wrench.2");
        QVERIFY(fz);
        fz->editor()->setText(QStringLiteral("1,5"));
        emit fz->editor()->editingFinished();
        settle();
        QCOMPARE(doc->scene().externalWrench[2], 1.5);
        const int legend = doc->viewState().legend.version;
        w.edits()->translate(Eigen::Vector3d(0.01, 0, 0));
        w.edits()->dragFinished();
        QCOMPARE(w.undoStack()->count(), 2);
        const QString germanFz = w.undoStack()->text(0);
        QVERIFY2(
            germanFz.contains(QStringLiteral("Fz")) && germanFz != QStringLiteral("Change Fz (N)"),
            qPrintable(germanFz));

        QVERIFY(Language::instance().choose(QStringLiteral("en")));
        settle();
        QCOMPARE(w.undoStack()->text(0), QStringLiteral("Change Fz (N)"));
        QCOMPARE(w.undoStack()->text(1), QStringLiteral("Move object"));
        QCOMPARE(actionTexts(w, "editMenu").first(), QStringLiteral("&Undo Move object"));
        QCOMPARE(fz->editor()->text(), QStringLiteral("1.500"));
        QCOMPARE(w.parameters()->field("mu0")->editor()->text(), QStringLiteral("0.800"));
        emit fz->editor()->editingFinished();  // Enter on the shown text changes nothing
        settle();
        QCOMPARE(doc->scene().externalWrench[2], 1.5);
        QVERIFY(fz->reason().isEmpty());
        QVERIFY2(doc->viewState().legend.version != legend,
                 "the legend kept its German text and decimals");
        w.undoStack()->undo();
        settle();
        QCOMPARE(actionTexts(w, "editMenu").first(), QStringLiteral("&Undo Change Fz (N)"));
        QCOMPARE(actionTexts(w, "editMenu").at(1), QStringLiteral("&Redo Move object"));
        w.undoStack()->setClean();
    }

    void panelsFollowARunTimeSwitch() {
        QVERIFY(Language::instance().choose(QStringLiteral("en")));
        auto doc = loadDefault();
        app::MainWindow w(doc.get(), nullptr, tmp_.filePath("recovery-switch"));
        w.show();
        settle();
        const auto* hand = w.findChild<widgets::HandPanel*>();
        QVERIFY(hand);
        QCOMPARE(fieldCaption(w.parameters(), "mass"), QStringLiteral("Mass (kg)"));
        QCOMPARE(rowHeader(w.results(), 0), QStringLiteral("Manipulation force fm (N)"));
        QVERIFY2(buttonTexts(hand).contains(QStringLiteral("Stream")),
                 qPrintable(buttonTexts(hand).join(", ")));
        QVERIFY2(
            actionTexts(w, "editMenu").contains(QStringLiteral("Place Contacts &Automatically")),
            qPrintable(actionTexts(w, "editMenu").join(", ")));

        QVERIFY(Language::instance().choose(QStringLiteral("de")));
        settle();
        // Parameters: group title, field caption, check boxes.
        QVERIFY2(groupTitles(w.parameters()).contains(QStringLiteral("Reibung")),
                 qPrintable(groupTitles(w.parameters()).join(", ")));
        QCOMPARE(fieldCaption(w.parameters(), "mass"), QStringLiteral("Masse (kg)"));
        QCOMPARE(w.parameters()->findChild<QCheckBox*>("comOverride")->text(),
                 QStringLiteral("Schwerpunkt vorgeben"));
        QCOMPARE(w.parameters()->toggle("cones")->text(), QStringLiteral("Reibkegel"));
        QCOMPARE(w.parameters()->field("mass")->editor()->placeholderText(),
                 QStringLiteral("keine"));
        // Results: table headers and the summary captions.
        QCOMPARE(rowHeader(w.results(), 0), QStringLiteral("Manipulationskraft fm (N)"));
        QCOMPARE(rowHeader(w.results(), 2), QString::fromUtf8("Greifkraft k·fg (N)"));
        QCOMPARE(columnHeader(w.results(), 0), QStringLiteral("Finger 1"));
        const QStringList captions = texts(w.results()->findChildren<QLabel*>());
        QVERIFY2(captions.contains(QStringLiteral("Klemmkraft k (N)")),
                 qPrintable(captions.join(", ")));
        // Hand panel: buttons, including the one whose text follows the connection state.
        const QStringList buttons = buttonTexts(hand);
        for (const char* t : {"Senden", "Verbinden", "NOT-HALT (Esc)", "Aktualisieren"})
            QVERIFY2(buttons.contains(QString::fromUtf8(t)), qPrintable(buttons.join(", ")));
        // The Edit menu's automatic placement.
        QVERIFY2(
            actionTexts(w, "editMenu").contains(QStringLiteral("Kontakte &automatisch platzieren")),
            qPrintable(actionTexts(w, "editMenu").join(", ")));

        QVERIFY(Language::instance().choose(QStringLiteral("en")));
        settle();
        QCOMPARE(fieldCaption(w.parameters(), "mass"), QStringLiteral("Mass (kg)"));
        QVERIFY2(buttonTexts(hand).contains(QStringLiteral("Stream")),
                 qPrintable(buttonTexts(hand).join(", ")));
        w.undoStack()->setClean();
    }
    // The core's messages (scene reader, grasp checks, contact warnings) are
    // shown in the window's language, and rendered when shown: a switch at
    // run time applies without reloading.
    void coreMessagesFollowTheLanguage() {
        QFile in(kScene);
        QVERIFY(in.open(QIODevice::ReadOnly));
        QJsonObject root = QJsonDocument::fromJson(in.readAll()).object();
        QJsonObject object = root["object"].toObject();
        object["mesh"] = QStringLiteral(TRIGRASP_SOURCE_DIR "/assets/meshes/can.obj");
        root["object"] = object;
        auto write = [&](const QString& name, const QJsonObject& o) {
            QFile out(tmp_.filePath(name));
            if (!out.open(QIODevice::WriteOnly))
                qFatal("cannot write %s", qPrintable(out.fileName()));
            out.write(QJsonDocument(o).toJson());
            return out.fileName();
        };
        QJsonObject bad = root;
        bad["friction"] = QJsonObject{{"mu0", -1}, {"safety_factor", 0.9}};
        const QString badPath = write("negative-mu.json", bad);
        // Three contacts on a line through the can's axis: the middle one is
        // inside the can, and no grasp can be made of them.
        QJsonObject line = root;
        QJsonArray contacts;
        for (double x : {0.035, 0.0, -0.035})
            contacts.append(QJsonObject{{"position", QJsonArray{x, 0.0, 0.06}},
                                        {"normal", QJsonArray{-x, 0.0, 0.0}}});
        contacts[1] = QJsonObject{{"position", QJsonArray{0.0, 0.0, 0.06}},
                                  {"normal", QJsonArray{0.0, 1.0, 0.0}}};
        line["contacts"] = contacts;
        const QString linePath = write("collinear.json", line);

        QVERIFY(Language::instance().choose(QStringLiteral("de")));
        widgets::GraspDocument doc;
        QString error;
        QVERIFY(!doc.loadScene(badPath, &error));
        QCOMPARE(error, QString::fromUtf8("friction.mu0: positive Zahl erwartet, erhalten: -1"));
        QStringList warnings;
        QVERIFY2(doc.loadScene(linePath, &error, &warnings), qPrintable(error));
        QCOMPARE(
            warnings.value(0),
            QString::fromUtf8(
                "Finger 2 (contacts[1].position): Punkt auf der Oberfläche erwartet (innerhalb von "
                "0.0016 m, 1% der Objektgröße), erhalten: ein Punkt 0.035 m "
                "davon entfernt"));
        QCOMPARE(
            doc.graspError(),
            QString::fromUtf8(
                "contacts: drei verschiedene Punkte erwartet, die nicht auf einer Geraden liegen, "
                "erhalten: Punkte auf einer Geraden oder zusammenfallende Punkte "
                "(2*area/longest_edge^2 = 0, benötigt > 1e-06)"));

        QVERIFY(Language::instance().choose(QStringLiteral("en")));
        QCOMPARE(
            doc.graspError(),
            QStringLiteral("contacts: expected three non-collinear, distinct points, got collinear "
                           "or coincident ones (2*area/longest_edge^2 = 0, needs > 1e-06)"));
        QVERIFY(!doc.loadScene(badPath, &error));
        QCOMPARE(error, QStringLiteral("friction.mu0: expected a positive number, got -1"));
    }
};

TRIGRASP_WINDOW_MAIN(I18nWindow)
#include "tst_i18n_window.moc"
