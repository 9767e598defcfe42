#include "Baselines.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QMap>
#include <QSaveFile>

namespace trigrasp::test {

QString baselineDir() { return QStringLiteral(TRIGRASP_SOURCE_DIR "/tests/render/baselines"); }

QString outputDir() { return QStringLiteral(TRIGRASP_BINARY_DIR "/test-output/baselines"); }

bool updatingBaselines() {
    return qEnvironmentVariable("TRIGRASP_UPDATE_BASELINES") == QLatin1String("1");
}

namespace {

bool writeLines(const QString& path, const QStringList& lines) {
    QDir().mkpath(QFileInfo(path).absolutePath());
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly)) return false;
    for (const QString& l : lines) f.write(l.toUtf8() + '\n');
    return f.commit();
}

QStringList readLines(const QString& path, bool* ok) {
    QFile f(path);
    *ok = f.open(QIODevice::ReadOnly);
    if (!*ok) return {};
    QStringList out = QString::fromUtf8(f.readAll()).split(QLatin1Char('\n'));
    if (!out.isEmpty() && out.last().isEmpty()) out.removeLast();
    return out;
}

/// path -> text; a path that occurs twice keeps both, numbered in order.
QMap<QString, QString> byPath(const QStringList& lines) {
    QMap<QString, QString> out;
    for (const QString& l : lines) {
        const qsizetype tab = l.indexOf(QLatin1Char('\t'));
        QString key = tab < 0 ? l : l.left(tab);
        const QString base = key;
        for (int n = 2; out.contains(key); ++n) key = QStringLiteral("%1 (#%2)").arg(base).arg(n);
        out.insert(key, tab < 0 ? QString() : l.mid(tab + 1));
    }
    return out;
}

}  // namespace

QStringList textDifferences(const QStringList& expected, const QStringList& actual) {
    const QMap<QString, QString> want = byPath(expected), got = byPath(actual);
    QStringList diffs;
    for (auto it = want.cbegin(); it != want.cend(); ++it) {
        if (!got.contains(it.key()))
            diffs << QStringLiteral("%1: expected \"%2\", the widget is gone")
                         .arg(it.key(), it.value());
        else if (got.value(it.key()) != it.value())
            diffs << QStringLiteral("%1: expected \"%2\", got \"%3\"")
                         .arg(it.key(), it.value(), got.value(it.key()));
    }
    for (auto it = got.cbegin(); it != got.cend(); ++it)
        if (!want.contains(it.key()))
            diffs << QStringLiteral("%1: new, \"%2\"").arg(it.key(), it.value());
    return diffs;
}

QString checkTextBaseline(const QStringList& lines, const QString& name) {
    const QString path = baselineDir() + "/" + name + ".texts.txt";
    bool ok = false;
    const QStringList expected = readLines(path, &ok);
    // The order of siblings in the widget tree is not something a user sees:
    // only a text that changed, came or went is a difference.
    if (ok && textDifferences(expected, lines).isEmpty()) return {};
    if (updatingBaselines()) {
        if (!writeLines(path, lines)) return QStringLiteral("cannot write %1").arg(path);
        std::fprintf(stderr, "updated baseline %s\n", qPrintable(path));
        return {};
    }
    const QString actualPath = outputDir() + "/" + name + ".texts.actual.txt";
    writeLines(actualPath, lines);
    if (!ok)
        return QStringLiteral(
                   "no text baseline %1 (the current texts are in %2): run ./dev baselines, "
                   "review and commit it")
            .arg(path, actualPath);
    const QStringList diffs = textDifferences(expected, lines);
    return QStringLiteral(
               "%1 visible text(s) differ from %2 (actual in %3; ./dev baselines regenerates "
               "it):\n  %4")
        .arg(diffs.size())
        .arg(path, actualPath, diffs.join(QStringLiteral("\n  ")));
}

}  // namespace trigrasp::test
