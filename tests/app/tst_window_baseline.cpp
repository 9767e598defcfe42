// The classroom window's baseline, in this process: the same window as
// `trigrasp --classroom --screenshot-window` (app/gui/main.cpp) on the default
// scene at 1280x800, compared with baselines/window-classroom.png within the
// pixel tolerance, and its visible texts exactly with window-classroom.texts.txt
// (a renamed label fails naming the widget and both strings, whatever few
// pixels it changes). ./dev baselines regenerates both.
#include <QApplication>
#include <QDir>
#include <QLabel>
#include <QSurfaceFormat>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QThread>
#include <QUndoStack>
#include <QVBoxLayout>
#include <QtTest>

#include "../support/Baselines.h"
#include "../support/ImageCompare.h"
#include "../support/WidgetTexts.h"
#include "Language.h"
#include "MainWindow.h"
#include "document/GraspDocument.h"
#include "panels/ClassroomPanel.h"
#include "viewport/OffscreenView.h"
#include "viewport/Viewport.h"

using namespace trigrasp;

namespace {

// Settings, recovery files and caches of this run only, inside the build directory.
QTemporaryDir& home() {
    static QTemporaryDir dir(QStringLiteral(TRIGRASP_BINARY_DIR "/test-output/window-home-XXXXXX"));
    return dir;
}

}  // namespace

class WindowBaseline : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        if (!app::MainWindow::platformCanShowWindow())
            QSKIP("the main window needs a display platform: run under xvfb-run");
        QVERIFY(home().isValid());
    }

    // The text baseline's comparison can fail, and says where and what.
    void textComparisonNamesTheWidget() {
        QWidget panel;
        panel.setObjectName("results");
        auto* layout = new QVBoxLayout(&panel);
        auto* row = new QLabel(QStringLiteral("Pitch (mm)"));
        row->setObjectName("axisRow");
        layout->addWidget(row);
        auto* table = new QTableWidget(1, 1);
        table->setVerticalHeaderItem(0, new QTableWidgetItem(QStringLiteral("k (N)")));
        table->setItem(0, 0, new QTableWidgetItem(QStringLiteral("1.25")));
        layout->addWidget(table);
        auto* hidden = new QLabel(QStringLiteral("not shown"));
        layout->addWidget(hidden);
        hidden->hide();
        panel.show();
        const QStringList before = test::widgetTexts(&panel);
        QVERIFY2(before.contains(QStringLiteral("QWidget#results/QLabel#axisRow\tPitch (mm)")),
                 qPrintable(before.join('\n')));
        QVERIFY2(
            before.contains(QStringLiteral("QWidget#results/QTableWidget/row-header[0]\tk (N)")),
            qPrintable(before.join('\n')));
        QVERIFY2(before.contains(QStringLiteral("QWidget#results/QTableWidget/cell[0,0]\t1.25")),
                 qPrintable(before.join('\n')));
        QVERIFY(!before.join('\n').contains(QStringLiteral("not shown")));
        QVERIFY(test::textDifferences(before, before).isEmpty());
        row->setText(QStringLiteral("Along the axis (mm)"));
        const QStringList diffs = test::textDifferences(before, test::widgetTexts(&panel));
        QCOMPARE(diffs, QStringList{QStringLiteral("QWidget#results/QLabel#axisRow: expected "
                                                   "\"Pitch (mm)\", got \"Along the axis (mm)\"")});
    }

    void classroomWindow() {
        widgets::GraspDocument document;
        QString error;
        QVERIFY2(
            document.loadScene(
                QStringLiteral(TRIGRASP_SOURCE_DIR "/assets/scenes/default.trigrasp.json"), &error),
            qPrintable(error));
        // As main.cpp: the window, classroom mode at step 3 (index 2), resized, laid out, painted.
        app::MainWindow window(&document, nullptr, home().filePath("recovery"));
        window.show();
        window.setClassroomMode(true);
        window.classroom()->setCurrentStep(2);
        window.resize(1280, 800);
        for (int i = 0; i < 5; ++i) {
            QCoreApplication::processEvents();
            QThread::msleep(20);
        }
        window.viewport()->showSceneView(document.scene().camera);
        QCoreApplication::processEvents();
        const QImage image = window.grab().toImage();
        QVERIFY(!image.isNull());

        QStringList texts = test::widgetTexts(&window);
        // Paths of this checkout are not part of the interface.
        texts.replaceInStrings(QStringLiteral(TRIGRASP_SOURCE_DIR), QStringLiteral("$SOURCE"));
        const QString textFailure = test::checkTextBaseline(texts, "window-classroom");
        const QString imageFailure = test::checkBaseline(image, "window-classroom");
        window.undoStack()->setClean();
        QVERIFY2(textFailure.isEmpty(), qPrintable(textFailure));
        QVERIFY2(imageFailure.isEmpty(), qPrintable(imageFailure));
    }
};

int main(int argc, char** argv) {
    // What main.cpp sets before its window exists, in a home of this run.
    for (const char* var : {"HOME", "XDG_CONFIG_HOME", "XDG_DATA_HOME", "XDG_CACHE_HOME"})
        qputenv(var, QDir(home().path()).filePath(QString::fromLatin1(var)).toLocal8Bit());
    QSurfaceFormat::setDefaultFormat(widgets::defaultSurfaceFormat());
    QApplication application(argc, argv);
    QApplication::setApplicationName("TriGrasp");
    QApplication::setOrganizationName("TriGrasp");
    app::Language::instance().apply(QStringLiteral("en"));
    WindowBaseline t;
    return QTest::qExec(&t, argc, argv);
}
#include "tst_window_baseline.moc"
