// A scene saved while the GUI runs in German (decimal comma) reads back under
// the C locale with exactly the same numbers: files never use the GUI locale.
#include <QLocale>
#include <QTemporaryDir>
#include <QtTest>
#include <clocale>

#include "scene/SceneIO.h"

using namespace trigrasp;

class SceneLocale : public QObject {
    Q_OBJECT
private slots:
    void germanSaveLoadsUnderC() {
        const std::string source = TRIGRASP_SOURCE_DIR "/assets/scenes/default.trigrasp.json";
        scene::Scene s = scene::loadScene(source);
        s.friction.mu0 = 0.4375;
        s.friction.safetyFactor = 0.8125;
        s.externalWrench << 1.25, -2.5, 0.125, 0.0625, -0.03125, 3.75;
        s.object.massKg = 1.0 / 3.0;
        QTemporaryDir tmp;
        QVERIFY(tmp.isValid());
        const std::string path = tmp.filePath("de.trigrasp.json").toStdString();

        QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
        QCOMPARE(QLocale().toString(1.5, 'f', 1),
                 QStringLiteral("1,5"));        // the GUI locale is really German
        std::setlocale(LC_ALL, "de_DE.UTF-8");  // also the C library's, where installed
        scene::saveScene(s, path);
        const std::string text = scene::serializeScene(s);
        QVERIFY2(text.find("0.4375") != std::string::npos, text.c_str());
        QVERIFY(text.find("0,4375") == std::string::npos);

        QLocale::setDefault(QLocale::c());
        std::setlocale(LC_ALL, "C");
        const scene::Scene back = scene::loadScene(path);
        QCOMPARE(back.friction.mu0, s.friction.mu0);
        QCOMPARE(back.friction.safetyFactor, s.friction.safetyFactor);
        QVERIFY(back.externalWrench == s.externalWrench);
        QVERIFY(back.object.massKg.has_value());
        QCOMPARE(*back.object.massKg, *s.object.massKg);
        for (int j = 0; j < 3; ++j) QVERIFY(back.contacts[j].position == s.contacts[j].position);
    }
};

QTEST_GUILESS_MAIN(SceneLocale)
#include "tst_i18n_scene_locale.moc"
