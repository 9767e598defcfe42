// Every translation file is complete (no unfinished, obsolete or vanished
// entry, every numerus form filled, placeholders kept) and current: a fresh
// lupdate over core/, app/, widgets/ and hw/ into a copy adds and drops nothing.
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QXmlStreamReader>
#include <QtTest>

namespace {

const QStringList kLanguages = {"de", "es", "fr", "zh_CN"};

struct Entry {
    QString context, source, type;
    QStringList forms;  // the translation, or its numerus forms
    bool numerus = false;
};

QList<Entry> readTs(const QString& path, QString* error) {
    QFile f(path);
    QList<Entry> out;
    if (!f.open(QIODevice::ReadOnly)) {
        *error = QStringLiteral("cannot read %1").arg(path);
        return out;
    }
    QXmlStreamReader xml(&f);
    QString context;
    Entry e;
    while (!xml.atEnd()) {
        xml.readNext();
        if (xml.isEndElement() && xml.name() == QLatin1String("message")) out << e;
        if (!xml.isStartElement()) continue;
        const auto name = xml.name();
        if (name == QLatin1String("name"))
            context = xml.readElementText();
        else if (name == QLatin1String("message"))
            e = Entry{
                context, {}, {}, {}, xml.attributes().value("numerus") == QLatin1String("yes")};
        else if (name == QLatin1String("source"))
            e.source = xml.readElementText();
        else if (name == QLatin1String("translation")) {
            e.type = xml.attributes().value("type").toString();
            if (!e.numerus) e.forms << xml.readElementText();
        } else if (name == QLatin1String("numerusform"))
            e.forms << xml.readElementText();
    }
    if (xml.hasError()) *error = xml.errorString();
    return out;
}

QStringList placeholders(const QString& s) {
    QStringList out;
    static const QRegularExpression re(QStringLiteral("%(\\d+|n)"));
    for (auto it = re.globalMatch(s); it.hasNext();) out << it.next().captured(0);
    out.removeDuplicates();
    out.sort();
    return out;
}

QString tsPath(const QString& lang) {
    return QStringLiteral(TRIGRASP_SOURCE_DIR "/translations/trigrasp_%1.ts").arg(lang);
}

}  // namespace

class TranslationFiles : public QObject {
    Q_OBJECT
private slots:
    void complete_data() {
        QTest::addColumn<QString>("lang");
        for (const QString& l : kLanguages) QTest::newRow(qPrintable(l)) << l;
    }
    void complete() {
        QFETCH(QString, lang);
        QString error;
        const QList<Entry> entries = readTs(tsPath(lang), &error);
        QVERIFY2(error.isEmpty(), qPrintable(error));
        QVERIFY2(entries.size() > 300, qPrintable(QString::number(entries.size())));
        const int forms = lang == QLatin1String("zh_CN") ? 1 : 2;
        for (const Entry& e : entries) {
            const QString where = e.context + QStringLiteral(": ") + e.source;
            QVERIFY2(e.type.isEmpty(), qPrintable(e.type + QStringLiteral(" entry ") + where));
            if (e.numerus) QVERIFY2(e.forms.size() == forms, qPrintable(where));
            for (const QString& t : e.forms) {
                QVERIFY2(!t.trimmed().isEmpty(),
                         qPrintable(QStringLiteral("empty translation of ") + where));
                QCOMPARE(placeholders(t), placeholders(e.source));
                // An accelerator in the source needs one in the translation.
                if (e.source.contains(QRegularExpression(QStringLiteral("&[^&\\s]"))))
                    QVERIFY2(t.contains(QLatin1Char('&')),
                             qPrintable(QStringLiteral("no accelerator: ") + where));
            }
        }
    }
    // The vocabulary the classroom depends on.
    void vocabulary_data() {
        QTest::addColumn<QString>("lang");
        QTest::addColumn<QString>("source");
        QTest::addColumn<QString>("expected");
        // A term of the classroom, its source text, and what its translations
        // must contain in de, fr, es and zh_CN.
        const char* const terms[] = {
            "cone|Friction cones|Reibkegel|Cônes de frottement|Conos de fricción|摩擦锥",
            "W|W, grasp matrix (eq 1), 6×9:|Greifmatrix|matrice de préhension|matriz de agarre|"
            "抓取矩阵",
            "internal|Internal forces|Innere Kräfte|Forces internes|Fuerzas internas|内力",
            "screw|Screw axis|Schraubenachse|Axe de vissage|Eje helicoidal|螺旋轴"};
        const QStringList langs{"de", "fr", "es", "zh_CN"};
        for (const char* term : terms) {
            const QStringList f = QString::fromUtf8(term).split(QLatin1Char('|'));
            for (int l = 0; l < langs.size(); ++l)
                QTest::addRow("%s %s", qPrintable(langs[l].left(2)), qPrintable(f[0]))
                    << langs[l] << f[1] << f[2 + l];
        }
    }
    void vocabulary() {
        QFETCH(QString, lang);
        QFETCH(QString, source);
        QFETCH(QString, expected);
        QString error;
        bool found = false;
        for (const Entry& e : readTs(tsPath(lang), &error))
            if (e.source == source) {
                found = true;
                QVERIFY2(e.forms.value(0).contains(expected), qPrintable(e.forms.value(0)));
            }
        QVERIFY2(found, qPrintable(source));
    }
    void current_data() { complete_data(); }
    void current() {
        QFETCH(QString, lang);
        QTemporaryDir tmp;
        QVERIFY(tmp.isValid());
        const QString copy = tmp.filePath(QStringLiteral("trigrasp_%1.ts").arg(lang));
        QVERIFY(QFile::copy(tsPath(lang), copy));
        // The options and directories of the update_translations target.
        QStringList args = QStringLiteral(TRIGRASP_LUPDATE_OPTIONS).split('|', Qt::SkipEmptyParts);
        for (const QString& inc :
             QStringLiteral(TRIGRASP_I18N_INCLUDES).split('|', Qt::SkipEmptyParts))
            args << QStringLiteral("-I") + inc;
        args << "-recursive";
        for (const char* dir : {"core", "app", "widgets", "hw"})
            args << QStringLiteral(TRIGRASP_SOURCE_DIR "/") + dir;
        args << "-ts" << copy;
        QProcess lupdate;
        lupdate.start(QStringLiteral(TRIGRASP_LUPDATE), args);
        QVERIFY(lupdate.waitForFinished(120000));
        const QString log = QString::fromLocal8Bit(lupdate.readAllStandardOutput() +
                                                   lupdate.readAllStandardError());
        QVERIFY2(lupdate.exitCode() == 0, qPrintable(log));
        QString error;
        const QList<Entry> before = readTs(tsPath(lang), &error);
        const QList<Entry> after = readTs(copy, &error);
        QVERIFY2(error.isEmpty(), qPrintable(error));
        QStringList added, dropped;
        auto key = [](const Entry& e) { return e.context + QStringLiteral(" | ") + e.source; };
        QStringList b, a;
        for (const Entry& e : before) b << key(e);
        for (const Entry& e : after) {
            a << key(e);
            if (!e.type.isEmpty()) added << key(e);
        }
        for (const QString& k : b)
            if (!a.contains(k)) dropped << k;
        QVERIFY2(added.isEmpty(),
                 qPrintable(QStringLiteral("not translated yet:\n") + added.join('\n')));
        QVERIFY2(dropped.isEmpty(),
                 qPrintable(QStringLiteral("no longer in the sources:\n") + dropped.join('\n')));
        QCOMPARE(after.size(), before.size());
    }
};

QTEST_GUILESS_MAIN(TranslationFiles)
#include "tst_i18n_ts.moc"
