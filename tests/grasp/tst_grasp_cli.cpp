// trigrasp-cli solve on the files under tests/data/grasp: the JSON contract,
// and every bad input rejected with exit 2, one line naming the field.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

namespace {

const QString kData = QStringLiteral(TRIGRASP_SOURCE_DIR "/tests/data/grasp/");
const QString kCli = QStringLiteral(TRIGRASP_BINARY_DIR "/bin/trigrasp-cli");

struct Run {
    int code = -1;
    QByteArray out, err;
};

Run solve(const QStringList& args, const QByteArray& stdinData = {}) {
    QProcess p;
    p.start(kCli, QStringList{"solve"} + args);
    if (!stdinData.isEmpty()) p.write(stdinData);
    p.closeWriteChannel();
    p.waitForFinished(60000);
    return {p.exitCode(), p.readAllStandardOutput(), p.readAllStandardError()};
}

QByteArray discProblem() {
    QFile f(kData + "disc.problem.json");
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

/// The disc problem with the first `from` replaced by `to` (empty when
/// `from` is not in it).
QByteArray editedDisc(const QByteArray& from, const QByteArray& to) {
    QByteArray text = discProblem();
    const qsizetype at = text.indexOf(from);
    return at < 0 ? QByteArray() : text.replace(at, from.size(), to);
}

double at(const QJsonValue& v, int i, int j) { return v.toArray()[i].toArray()[j].toDouble(); }

}  // namespace

class TestGraspCli : public QObject {
    Q_OBJECT
private slots:
    void solvesTheDiscProblem_data() {
        QTest::addColumn<QString>("file");
        QTest::newRow("computed initial") << "disc.problem.json";
        QTest::newRow("limits, mu0 > 1") << "disc-limits-high-friction.problem.json";
        QTest::newRow("given initial force") << "disc-given-force.problem.json";
        QTest::newRow("screwdriver scene (was reported infeasible)") << "screwdriver.problem.json";
        // mu0 = 2 and finger 1 limited to 1.65 N: every a_j < 0, the limit alone raises k
        QTest::newRow("a limit raises k from 0") << "disc-limit-raises-k.problem.json";
    }
    void solvesTheDiscProblem() {
        QFETCH(QString, file);
        const Run r = solve({"--input", kData + file});
        QCOMPARE(r.code, 0);
        QVERIFY(r.err.isEmpty());
        const QJsonObject sol = QJsonDocument::fromJson(r.out).object();
        QFile f(kData + file);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject prob = QJsonDocument::fromJson(f.readAll()).object();
        QCOMPARE(sol["format"].toString(), QString("trigrasp.solution/1"));
        QVERIFY(sol["feasible"].toBool());
        const QJsonArray steps = sol["steps"].toArray(), in = prob["steps"].toArray();
        QCOMPARE(steps.size(), in.size());
        for (qsizetype i = 0; i < steps.size(); ++i) {
            const QJsonObject s = steps[i].toObject();
            QVERIFY(s["feasible"].toBool());
            const QJsonArray w = in[i].toObject()["wrench"].toArray();
            for (int c = 0; c < 3;
                 ++c) {  // the final forces carry the wrench (forces of ~5 N: 1e-12 N)
                const double sum = at(s["final_force"], 0, c) + at(s["final_force"], 1, c) +
                                   at(s["final_force"], 2, c);
                QVERIFY(std::abs(sum - w[c].toDouble()) < 1e-12);
            }
            const double k = s["k"].toDouble();
            const QJsonArray a = s["k_lower_bounds"].toArray();
            const double amax = std::max({a[0].toDouble(), a[1].toDouble(), a[2].toDouble()});
            if (!prob.contains("max_force"))
                QVERIFY(std::abs(k - std::max(0.0, amax)) <= 1e-12 * (1 + k));
            // limit_finger: named exactly when a force limit, not a cone, raised k.
            const bool raised = k > std::max(0.0, amax) + 1e-12 * (1 + k);
            QCOMPARE(!s["limit_finger"].isNull(), raised);
            if (file == "disc-limit-raises-k.problem.json") QVERIFY(raised);
            QCOMPARE(s["critical_finger"].isNull(), k == 0);
            if (k > 0) {  // the largest a_j, the lowest index on a tie (to 1e-9), whatever raised k
                int largest = 0;
                while (a[largest].toDouble() < amax - 1e-9 * std::abs(amax)) ++largest;
                QCOMPARE(s["critical_finger"].toInt(), largest + 1);
                if (file == "disc-given-force.problem.json" && i == 0) {
                    // The symmetric disc under its weight: the three a_j are equal, and
                    // their round-off made finger 2 critical before.
                    QVERIFY(a[1].toDouble() > a[0].toDouble());
                    QCOMPARE(s["critical_finger"].toInt(), 1);
                }
            }
            const QString kase = s["displacement"].toObject()["case"].toString();
            QVERIFY(
                QStringList({"translation", "general", "axis_in_plane", "axis_along_edge", "triad"})
                    .contains(kase));
            const double angle = s["displacement"].toObject()["angle"].toDouble();
            QVERIFY(angle >= 0 && angle <= M_PI);
        }
        if (prob.contains(
                "initial_grasp_force"))  // lambda solves N lambda = Fg: lambda_j = 1/3 for -r_j
            for (int j = 0; j < 3; ++j)
                QVERIFY(std::abs(sol["initial"].toObject()["lambda"].toArray()[j].toDouble() -
                                 1.0 / 3) < 1e-12);
    }

    void infeasibleInitialGraspExitsZero() {
        const Run r = solve({"--input", kData + "infeasible.problem.json"});
        QCOMPARE(r.code, 0);
        const QJsonObject sol = QJsonDocument::fromJson(r.out).object();
        QVERIFY(!sol["feasible"].toBool());
        QVERIFY(sol["reason"].toString().contains("grasp cones"));
        // every normal leans 45 degrees out of the plane, the cones are 9.2 degrees wide
        QVERIFY2(sol["reason"].toString().contains(
                     "finger 1: its cone axis leaves the contact plane by 45 degrees, more "
                     "than the cone half-angle of 9.2"),
                 qPrintable(sol["reason"].toString()));
        QVERIFY(sol["steps"].toArray().isEmpty());
        QVERIFY(sol.contains("initial") && sol["initial"].isNull());
        // only contact 1 leans (30 degrees, over the 25.9-degree half-angle): it is named, though
        // the max-margin problem's worst contact is another
        const Run one = solve({"--input", kData + "infeasible-one-steep.problem.json"});
        QCOMPARE(one.code, 0);
        const QString steep = QJsonDocument::fromJson(one.out).object()["reason"].toString();
        QVERIFY2(steep.contains("finger 1: its cone axis leaves the contact plane by 30 degrees"),
                 qPrintable(steep));
        // normals in the plane, turned 27 degrees from the centre: the cause is not the plane
        const Run p = solve({"--input", kData + "infeasible-in-plane.problem.json"});
        QCOMPARE(p.code, 0);
        const QString why = QJsonDocument::fromJson(p.out).object()["reason"].toString();
        QVERIFY2(why.contains("within its half-angle (25.9") &&
                     why.contains("at most 0 degrees out of it") &&
                     why.contains("all three cones at once"),
                 qPrintable(why));
    }

    // A step whose tips slipped so far that finger 3's grasping force left its
    // safety cone: that finger has no a_j, written null (a 0 read as "inside
    // already"), and the reason names it.
    void fingerWithoutBoundIsNull() {
        const Run r = solve({"--input", kData + "no-finite-k-step.problem.json"});
        QCOMPARE(r.code, 0);
        const QJsonObject step =
            QJsonDocument::fromJson(r.out).object()["steps"].toArray()[0].toObject();
        QVERIFY(!step["feasible"].toBool());
        QVERIFY2(step["reason"].toString().startsWith("no finite k at finger 3"),
                 qPrintable(step["reason"].toString()));
        const QJsonArray a = step["k_lower_bounds"].toArray();
        QCOMPARE(a.size(), 3);
        QVERIFY(a[0].isDouble() && a[1].isDouble() && a[0].toDouble() > 0 && a[1].toDouble() > 0);
        QVERIFY(a[2].isNull());
    }

    // The solution is written a step at a time; the text is the one Qt writes
    // for the whole document (the same keys, order, indentation and numbers).
    void streamedSolutionIsTheWholeDocument() {
        int files = 0;
        for (const QString& name : QDir(kData).entryList({"*.problem.json"})) {
            if (name.startsWith("bad-")) continue;
            const Run r = solve({"--input", kData + name});
            QVERIFY2(r.code == 0, qPrintable(name + ": " + r.err));
            QJsonParseError e;
            const QJsonDocument doc = QJsonDocument::fromJson(r.out, &e);
            QVERIFY2(e.error == QJsonParseError::NoError,
                     qPrintable(name + ": " + e.errorString()));
            QCOMPARE(doc.toJson(QJsonDocument::Indented), r.out);
            ++files;
        }
        QVERIFY(files >= 8);
    }

    void stdinAndOutputFile() {
        QTemporaryDir dir;
        const QString out = dir.filePath("out.json");
        const QByteArray problem = discProblem();
        QVERIFY(!problem.isEmpty());
        const Run r = solve({"--input", "-", "--output", out}, problem);
        QCOMPARE(r.code, 0);
        QVERIFY(r.out.isEmpty());
        QFile o(out);
        QVERIFY(o.open(QIODevice::ReadOnly));
        QCOMPARE(QJsonDocument::fromJson(o.readAll()).object()["format"].toString(),
                 QString("trigrasp.solution/1"));
    }

    // An output path that is not a file (a FIFO here; /dev/null, a shell's
    // /dev/fd/63) is written to, not replaced by a renamed regular file: run
    // as root, --output /dev/null replaced the system's /dev/null.
    void outputToAFifoWritesThroughIt() {
        QTemporaryDir dir;
        const QByteArray fifo = QFile::encodeName(dir.filePath("pipe"));
        QCOMPARE(::mkfifo(fifo.constData(), 0600), 0);
        const int reader =
            ::open(fifo.constData(), O_RDONLY | O_NONBLOCK);  // the writer's open needs a reader
        QVERIFY(reader >= 0);
        const Run r = solve(
            {"--input", kData + "disc.problem.json", "--output", QString::fromLocal8Bit(fifo)});
        QByteArray got;
        char buffer[4096];
        for (ssize_t n; (n = ::read(reader, buffer, sizeof buffer)) > 0;) got.append(buffer, n);
        ::close(reader);
        QVERIFY2(r.code == 0, r.err.constData());
        struct stat st {};
        QCOMPARE(::lstat(fifo.constData(), &st), 0);
        QVERIFY2(S_ISFIFO(st.st_mode), "the FIFO was replaced");
        QCOMPARE(got, solve({"--input", kData + "disc.problem.json"}).out);
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::System), QStringList{"pipe"});
    }

    // An option given twice, or with an empty name, is bad input: one of the
    // two files would otherwise be dropped without a word.
    void repeatedOrEmptyOptionsAreBadInput() {
        const QString disc = kData + "disc.problem.json";
        for (const QStringList& args :
             {QStringList{"--input", disc, "--input", disc},
              QStringList{"--input", disc, "--output", "-", "--output", "-"}}) {
            const Run r = solve(args);
            QCOMPARE(r.code, 2);
            QVERIFY(r.out.isEmpty());
            QVERIFY2(r.err.contains("given twice"), r.err.constData());
        }
        for (const QStringList& args :
             {QStringList{"--input", ""}, QStringList{"--input", disc, "--output", ""}}) {
            const Run r = solve(args);
            QCOMPARE(r.code, 2);
            QVERIFY2(r.err.contains("got an empty name"), r.err.constData());
        }
        // A directory cannot be written: said with the reason, status 1 (not bad input).
        QTemporaryDir dir;
        const Run d = solve({"--input", disc, "--output", dir.path()});
        QCOMPARE(d.code, 1);
        QVERIFY2(d.err.contains("cannot write '" + dir.path().toUtf8() + "': "), d.err.constData());
    }

    // Bad input writes nothing: an existing output file keeps its contents.
    void badInputLeavesTheOutputFile() {
        QTemporaryDir dir;
        const QString out = dir.filePath("out.json");
        QFile before(out);
        QVERIFY(before.open(QIODevice::WriteOnly));
        before.write("previous solution\n");
        before.close();
        const Run r = solve({"--input", kData + "bad-mu0.problem.json", "--output", out});
        QCOMPARE(r.code, 2);
        QFile after(out);
        QVERIFY(after.open(QIODevice::ReadOnly));
        QCOMPARE(after.readAll(), QByteArray("previous solution\n"));
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files),
                 QStringList{"out.json"});  // no temporary left
    }

    void rejectsBadInput_data() {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("field");
        const std::pair<const char*, const char*> cases[] = {
            {"bad-malformed", "document"},
            {"bad-nan-literal", "friction.mu0"},
            {"bad-infinity-literal", "friction.safety_factor"},
            {"bad-overflow", "friction.mu0"},
            {"bad-overflow-in-step", "steps[2].fingertips[1][2]"},
            {"bad-underflow", "friction.mu0"},
            {"bad-duplicate-key", "friction.mu0"},
            {"bad-format", "format"},
            {"bad-missing-friction", "friction"},
            {"bad-missing-steps", "steps"},
            {"bad-normal-length", "contacts[1].normal"},
            {"bad-string-number", "contacts[0].position[0]"},
            {"bad-zero-normal", "contacts[2].normal"},
            {"bad-mu0", "friction.mu0"},
            {"bad-safety-factor", "friction.safety_factor"},
            {"bad-collinear", "contacts"},
            {"bad-coincident", "contacts"},
            {"bad-collinear-step", "steps[0].fingertips"},
            {"bad-fingertip-count", "steps[1].fingertips"},
            {"bad-wrench-length", "steps[0].wrench"},
            {"bad-initial-unbalanced", "initial_grasp_force"},
            {"bad-initial-outside-cone", "initial_grasp_force[0]"},
            {"bad-max-force", "max_force[1]"},
            {"does-not-exist", "--input"}};
        for (const auto& [file, field] : cases)
            QTest::newRow(file) << QString(file) + ".problem.json" << QString(field);
    }
    void rejectsBadInput() {
        QFETCH(QString, file);
        QFETCH(QString, field);
        const Run r = solve({"--input", kData + file});
        QCOMPARE(r.code, 2);
        QVERIFY(r.out.isEmpty());
        const QByteArray err = r.err.trimmed();
        QVERIFY2(!err.contains('\n'), err.constData());
        QVERIFY2(err.startsWith("trigrasp-cli solve: " + field.toUtf8() + ":"), err.constData());
        QVERIFY2(err.contains("expected") || err.contains("missing"), err.constData());
    }

    // What came is shown as it came: the literal text of a number the parser
    // cannot hold, the shortest round-trip form of one the model rejects
    // (not six decimals: 1.0000001 must not read as 1.000000), and the line
    // and column of a syntax error.
    void errorsShowWhatCame_data() {
        QTest::addColumn<QByteArray>("from");
        QTest::addColumn<QByteArray>("to");
        QTest::addColumn<QByteArray>("shown");
        struct Row {
            const char *name, *from, *to, *shown;
        };
        const Row rows[] = {
            {"overflow", "\"mu0\": 0.6", "\"mu0\": -2.5E+400",
             "friction.mu0: expected a finite number, got -2.5E+400"},
            {"underflow", "\"mu0\": 0.6", "\"mu0\": 0.0001e-320",
             "friction.mu0: expected a number a double can hold, "
             "got 0.0001e-320"},
            {"safety factor just above 1", "\"safety_factor\": 0.9", "\"safety_factor\": 1.0000001",
             "friction.safety_factor: expected a number in (0, 1), got 1.0000001"},
            {"tiny negative mu0", "\"mu0\": 0.6", "\"mu0\": -1e-9",
             "friction.mu0: expected a finite number > 0, got -1e-09"},
            {"missing comma", "\"mu0\": 0.6,", "\"mu0\": 0.6",
             "document: expected valid JSON, got "},
            // a word that starts like a literal is a syntax error, not NaN
            {"not a literal", "\"mu0\": 0.6", "\"mu0\": nanmat",
             "document: expected valid JSON, got "},
            {"missing comma, where", "\"mu0\": 0.6,", "\"mu0\": 0.6", " at line 5, column "},
            {"missing comma, field", "\"mu0\": 0.6,", "\"mu0\": 0.6", "(in friction.mu0)"},
            // A misspelt key is an error, not a setting silently dropped.
            {"unknown key, top", "\"steps\"", "\"max_forces\": [1, 1, 1], \"steps\"",
             "solve: max_forces: expected one of"},
            {"unknown key, friction", "\"mu0\"", "\"mu\": 0.5, \"mu0\"",
             "solve: friction.mu: expected one of the keys"},
            {"unknown key, contact", "\"normal\"", "\"normals\": 1, \"normal\"",
             "solve: contacts[0].normals: expected one"},
            {"unknown key, step", "\"wrench\"", "\"torque\": 1, \"wrench\"",
             "solve: steps[0].torque: expected one of"},
            {"repeated key", "\"safety_factor\": 0.9",
             "\"safety_factor\": 0.9, \"safety_factor\": 0.9",
             "friction.safety_factor: expected each key once"},
            // JSON numbers have a digit before the point and no plus sign (Qt takes both)
            {"no leading digit", "\"mu0\": 0.6", "\"mu0\": .6",
             "friction.mu0: expected a JSON number, got .6"},
            {"plus sign", "\"mu0\": 0.6", "\"mu0\": +0.6",
             "friction.mu0: expected a JSON number, got +0.6"},
            {"leading zero", "\"mu0\": 0.6", "\"mu0\": 00.6",
             "friction.mu0: expected a JSON number, got 00.6"},
            // the same key written with an escape is still the same key
            {"repeated key, escaped", "\"safety_factor\": 0.9",
             "\"safety_factor\": 0.9, \"safety\\u005ffactor\": 0.9",
             "friction.safety_factor: expected each key once"},
            // a key that is no text is shown as its escape (it was "?")
            {"lone surrogate key", "\"mu0\"", "\"\\ud800\": 1, \"mu0\"",
             "solve: friction.\\ud800: expected one of the keys"},
        };
        for (const Row& r : rows)
            QTest::newRow(r.name) << QByteArray(r.from) << QByteArray(r.to) << QByteArray(r.shown);
    }
    void errorsShowWhatCame() {
        QFETCH(QByteArray, from);
        QFETCH(QByteArray, to);
        QFETCH(QByteArray, shown);
        const QByteArray text = editedDisc(from, to);
        QVERIFY(!text.isEmpty());
        const Run r = solve({"--input", "-"}, text);
        QCOMPARE(r.code, 2);
        QVERIFY(r.out.isEmpty());
        QVERIFY2(r.err.startsWith("trigrasp-cli solve: "), r.err.constData());
        QVERIFY2(r.err.contains(shown), r.err.constData());
    }

    // The walk that names fields skips strings (escaped quotes, braces and
    // NaN inside one are text) and reads exponents in every form: a problem
    // written that way solves to the same answer as the plain one, and a
    // string holding "NaN, 1e999" is reported for what it is.
    void walkReadsValidJson() {
        const QByteArray plain = discProblem();
        QByteArray odd = plain;
        odd.replace("\"mu0\": 0.6", "\"mu0\" : 6E-1");
        odd.replace("\"safety_factor\": 0.9", "\"safety_factor\":0.09e+1");
        odd.replace("\"contacts\"", "\"con\\u0074acts\"");  // an escaped key is the key
        QVERIFY(odd != plain);
        const Run a = solve({"--input", "-"}, plain), b = solve({"--input", "-"}, odd);
        QCOMPARE(a.code, 0);
        QVERIFY2(b.code == 0, b.err.constData());
        QCOMPARE(b.out, a.out);

        const Run c = solve(
            {"--input", "-"},
            editedDisc("\"trigrasp.problem/1\"", "\"a \\\"quoted\\\" {brace} [x] NaN, 1e999\""));
        QCOMPARE(c.code, 2);
        QVERIFY2(c.err.contains("format: expected \"trigrasp.problem/1\""), c.err.constData());

        // a UTF-8 byte-order mark is not part of the text
        const Run bom = solve({"--input", "-"}, "\xEF\xBB\xBF" + plain);
        QVERIFY2(bom.code == 0, bom.err.constData());
        QCOMPARE(bom.out, a.out);

        // valid JSON, but not an object: said so, not "illegal value"
        for (const QByteArray& top :
             {QByteArray(" null\n"), QByteArray("\"x\""), QByteArray("0.5")}) {
            const Run d = solve({"--input", "-"}, top);
            QCOMPARE(d.code, 2);
            QVERIFY2(d.err.contains("document: expected a JSON object, got " + top.trimmed()),
                     d.err.constData());
        }
        const Run arr = solve({"--input", "-"}, "[1, 2]");
        QCOMPARE(arr.code, 2);
        QVERIFY2(arr.err.contains("document: expected a JSON object, got an array"),
                 arr.err.constData());
        for (const QByteArray& blank : {QByteArray(""), QByteArray(" \n\t")}) {
            const Run e = solve({"--input", "-"}, blank);
            QCOMPARE(e.code, 2);
            QVERIFY2(e.err.contains("document: expected a JSON object, got no text"),
                     e.err.constData());
        }
    }
};

QTEST_GUILESS_MAIN(TestGraspCli)
#include "tst_grasp_cli.moc"
