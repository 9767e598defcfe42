// The fonts every test renders with (tests/fonts/fonts.conf.in, FONTCONFIG_FILE
// set by trigrasp_add_test): only the project's chosen families are visible,
// whatever else the machine has, and they have a glyph for every character
// the interface uses in all five languages. The step-through (PipelineSteps,
// ClassroomPanel) is rendered for every scene of assets/scenes in every
// language, projector mode too: each character is checked with
// QFontMetrics::inFontUcs4 against the chosen fonts, and the laid-out text's
// glyph runs are checked to come from them with no missing glyph (index 0,
// drawn as a box).
#include <QAbstractTextDocumentLayout>
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QFontDatabase>
#include <QFontInfo>
#include <QFontMetrics>
#include <QGlyphRun>
#include <QListWidget>
#include <QRawFont>
#include <QTextBlock>
#include <QTextBrowser>
#include <QTextDocument>
#include <QTextLayout>
#include <QXmlStreamReader>
#include <QtTest>

#include "../support/LanguageRows.h"
#include "../support/WidgetTexts.h"
#include "Language.h"
#include "document/GraspDocument.h"
#include "panels/ClassroomPanel.h"
#include "panels/PipelineSteps.h"

using namespace trigrasp;

namespace {

// The families of the files tests/fonts/fonts.conf.in accepts.
const QStringList kChosen = {"DejaVu Sans", "DejaVu Sans Mono", "DejaVu Serif",
                             "WenQuanYi Micro Hei", "WenQuanYi Micro Hei Mono"};

// What the interface's text is drawn in: the proportional face (labels,
// titles, bold headings) and the fixed one (the step's formula is <code>),
// each with its fallback for Chinese. A character must be in one font of
// every group.
QList<QList<QFont>> fontGroups() {
    QFont bold("DejaVu Sans");
    bold.setBold(true);
    return {{QFont("DejaVu Sans"), QFont("WenQuanYi Micro Hei")},
            {bold, QFont("WenQuanYi Micro Hei")},
            {QFont("DejaVu Sans Mono"), QFont("WenQuanYi Micro Hei Mono")}};
}

/// "U+2C7C 'ⱼ' in "fmⱼ = …"" for every printable character of TEXT that no font of some group has.
QStringList missingCharacters(const QString& text, const QString& where) {
    QStringList out;
    const QList<QList<QFont>> groups = fontGroups();
    for (const char32_t c : text.toUcs4()) {
        if (QChar::isSpace(c) || QChar::category(c) == QChar::Other_Control ||
            QChar::category(c) == QChar::Other_Format)
            continue;
        for (const QList<QFont>& group : groups) {
            bool found = false;
            for (const QFont& f : group) found = found || QFontMetrics(f).inFontUcs4(c);
            if (!found) {
                out << QStringLiteral("U+%1 '%2' (not in %3) in %4: \"%5\"")
                           .arg(uint(c), 4, 16, QLatin1Char('0'))
                           .arg(QString::fromUcs4(&c, 1))
                           .arg(group.first().family() + (group.first().bold() ? " Bold" : ""),
                                where, text);
                break;
            }
        }
    }
    return out;
}

/// The runs a laid-out block was drawn with: a glyph index 0 (the box) or a font not chosen is
/// reported.
QStringList badGlyphs(const QList<QGlyphRun>& runs, const QString& text, const QString& where) {
    QStringList out;
    for (const QGlyphRun& run : runs) {
        const QString family = run.rawFont().familyName();
        if (!kChosen.contains(family))
            out << QStringLiteral("%1: drawn in '%2', not a chosen font: \"%3\"")
                       .arg(where, family, text);
        if (run.glyphIndexes().contains(0u))
            out << QStringLiteral("%1: a missing glyph (box) in '%2': \"%3\"")
                       .arg(where, family, text);
    }
    return out;
}

QStringList badGlyphs(const QString& text, const QFont& font, const QString& where) {
    QTextLayout layout(text, font);
    layout.beginLayout();
    while (layout.createLine().isValid()) {
    }
    layout.endLayout();
    return badGlyphs(layout.glyphRuns(), text, where);
}

QStringList scenes() {
    QStringList out;
    const QDir dir(QStringLiteral(TRIGRASP_SOURCE_DIR "/assets/scenes"));
    for (const QString& f : dir.entryList({"*.trigrasp.json"}, QDir::Files, QDir::Name))
        out << dir.filePath(f);
    return out;
}

}  // namespace

class Fonts : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QCOMPARE(qEnvironmentVariable("FONTCONFIG_FILE"),
                 QStringLiteral(TRIGRASP_BINARY_DIR "/fontconfig/fonts.conf"));
    }

    // Fontconfig offers the chosen families and nothing else: with more fonts
    // installed (fonts-noto-core, fonts-urw-base35), none of them shows up.
    void onlyTheChosenFontsAreSeen() {
        const QStringList families = QFontDatabase::families();
        // Qt's fontconfig database adds the generic names, which fontconfig resolves to the chosen
        // families.
        const QStringList generic = {"Serif", "Sans Serif", "Monospace"};
        for (const QString& f : families)
            QVERIFY2(kChosen.contains(f) || generic.contains(f),
                     qPrintable("not a chosen font: " + f));
        for (const QString& f : kChosen)
            QVERIFY2(families.contains(f), qPrintable("chosen font missing: " + f));
        // The application's font and the generic families resolve to them.
        QCOMPARE(QFontInfo(QApplication::font()).family(), QStringLiteral("DejaVu Sans"));
        QFont mono("Courier New");
        mono.setStyleHint(QFont::TypeWriter);
        QVERIFY2(kChosen.contains(QFontInfo(mono).family()), qPrintable(QFontInfo(mono).family()));
        QCOMPARE(QFontInfo(QFontDatabase::systemFont(QFontDatabase::FixedFont)).family(),
                 QStringLiteral("DejaVu Sans Mono"));
    }

    // The checks themselves can fail: a hieroglyph is in no chosen font.
    void checksFindAMissingGlyph() {
        const QString text = QStringLiteral("fm") + QString::fromUcs4(U"\U00013000");
        QCOMPARE(missingCharacters(text, "probe").size(), 1);
        QVERIFY(!badGlyphs(text, QFont("DejaVu Sans"), "probe").isEmpty());
        QVERIFY(
            missingCharacters(QString::fromUtf8("fmⱼ = F/3 + ρⱼ, λ, μ₀ 抓取"), "probe").isEmpty());
    }

    // Every string of the interface, in the source and in every translation.
    void everyTranslatedStringHasItsGlyphs() {
        QStringList missing;
        for (const char* lang : {"de", "es", "fr", "zh_CN"}) {
            QFile f(QStringLiteral(TRIGRASP_SOURCE_DIR "/translations/trigrasp_%1.ts").arg(lang));
            QVERIFY2(f.open(QIODevice::ReadOnly), qPrintable(f.fileName()));
            QXmlStreamReader xml(&f);
            int strings = 0;
            while (!xml.atEnd()) {
                if (xml.readNext() != QXmlStreamReader::StartElement) continue;
                const QString name = xml.name().toString();
                if (name != "source" && name != "translation" && name != "numerusform") continue;
                const QString text = xml.readElementText(QXmlStreamReader::IncludeChildElements);
                missing << missingCharacters(text, f.fileName());
                ++strings;
            }
            QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
            QVERIFY2(strings > 500, qPrintable(QString::number(strings)));
        }
        QVERIFY2(missing.isEmpty(), qPrintable(missing.join('\n')));
    }

    void stepThroughRendersInEveryLanguage_data() { test::languageRows(); }
    void stepThroughRendersInEveryLanguage() {
        QFETCH(QString, language);
        QVERIFY(app::Language::instance().apply(language));
        QStringList problems;
        int steps = 0, longest = 0;
        for (const QString& scene : scenes()) {
            widgets::GraspDocument doc;
            QString error;
            QVERIFY2(doc.loadScene(scene, &error), qPrintable(error));
            widgets::ClassroomPanel panel;
            panel.resize(1000, 700);
            panel.show();
            panel.showDocument(&doc);
            const auto* detail = panel.findChild<QTextBrowser*>("classroomDetail");
            const auto* list = panel.findChild<QListWidget*>("classroomSteps");
            QVERIFY(detail && list);
            longest = std::max(longest, panel.stepCount());
            const QString where = QFileInfo(scene).fileName() + " " + language;
            for (const bool projector : {false, true}) {
                panel.setProjectorMode(projector);
                panel.setStyleSheet(projector ? widgets::ClassroomPanel::projectorStyleSheet()
                                              : QString());
                for (int i = 0; i < panel.stepCount(); ++i) {
                    panel.setCurrentStep(i);
                    QCoreApplication::processEvents();
                    const widgets::PipelineStep& s = panel.steps()[size_t(i)];
                    const QString at = QStringLiteral("%1 step %2%3")
                                           .arg(where)
                                           .arg(i + 1)
                                           .arg(projector ? " projector" : "");
                    for (const QString& t :
                         QStringList{s.title, s.equations, s.formula} + s.inputs + s.numbers)
                        problems << missingCharacters(t, at);
                    problems << missingCharacters(panel.detailText(), at);
                    // The step as the text browser laid it out: headings bold, the formula
                    // fixed-pitch.
                    QTextDocument* d = detail->document();
                    d->documentLayout()->documentSize();
                    for (QTextBlock b = d->begin(); b.isValid(); b = b.next())
                        if (b.layout())
                            problems << badGlyphs(b.layout()->glyphRuns(), b.text(), at);
                    ++steps;
                }
                for (int i = 0; i < list->count(); ++i)
                    problems << badGlyphs(list->item(i)->text(), list->font(),
                                          where + " step list");
                for (const QString& line : test::widgetTexts(&panel)) {
                    const QString text = line.section('\t', 1);
                    problems << missingCharacters(text, where + " " + line.section('\t', 0, 0))
                             << badGlyphs(text, panel.font(),
                                          where + " " + line.section('\t', 0, 0));
                }
            }
            panel.setProjectorMode(false);
        }
        // Every stage of the pipeline was shown (a scene with a solution has all
        // seven, and the default scene's hand an eighth: its joint torques).
        QCOMPARE(longest, 8);
        QVERIFY(steps >= 2 * 2 * int(scenes().size()));
        problems.removeDuplicates();
        QVERIFY2(problems.isEmpty(), qPrintable(problems.join('\n')));
    }
};

int main(int argc, char** argv) {
    QApplication application(argc, argv);
    Fonts t;
    return QTest::qExec(&t, argc, argv);
}
#include "tst_fonts.moc"
