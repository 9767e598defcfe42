// trigrasp-cli opcount: operation counts of the per-frame pipeline measured
// on the counting scalar, beside the paper's Table 1.
#include <QJsonDocument>
#include <QJsonObject>
#include <cstdio>

#include "CliJson.h"
#include "grasp/OpCount.h"

namespace trigrasp::cli {
namespace {

QJsonObject countsJson(const grasp::OpCounts& c) {
    QJsonObject o;
    o["mul"] = qint64(c.mul);
    o["add"] = qint64(c.add);
    o["sqrt"] = qint64(c.sqrt);
    o["trig"] = qint64(c.trig);
    o["cmp"] = qint64(c.cmp);
    return o;
}

void printTable(const std::vector<grasp::StageCount>& rows) {
    std::printf("%-34s %28s   %28s\n", "", "project (measured)", "paper (Table 1)");
    std::printf("%-34s %5s %5s %5s %5s %5s   %5s %5s %5s %5s %5s\n", "stage", "mul", "add", "sqrt",
                "trig", "cmp", "mul", "add", "sqrt", "trig", "cmp");
    for (const auto& r : rows) {
        const auto& p = r.project;
        std::printf("%-34s %5ld %5ld %5ld %5ld %5ld", r.stage.c_str(), p.mul, p.add, p.sqrt, p.trig,
                    p.cmp);
        if (r.paper)
            std::printf("   %5ld %5ld %5ld %5ld %5ld\n", r.paper->mul, r.paper->add, r.paper->sqrt,
                        r.paper->trig, r.paper->cmp);
        else
            std::printf("   %5s\n", "-");
    }
    std::printf(
        "\nDivisions count as mul, subtractions/negations as add, abs as cmp; trig = sin, cos, "
        "atan.\n"
        "total = manipulation + rotation (each figure the largest of the four cases) + grasping + "
        "internal\n"
        "(the paper's worst path, bounded figure by figure). The force stages reuse the body "
        "vectors\n"
        "u, v, w and their squared lengths that every rotation row counts. The paper's 2 abs are "
        "in its cmp.\n"
        "rotation_triad (data not rigid to round-off, or an axis near the contact plane) is "
        "beyond\n"
        "the paper's four cases and not in total.\n");
}

int run(const QStringList& args) {
    bool json = false;
    for (const QString& a : args) {
        if (a == "--json")
            json = true;
        else if (a == "--help" || a == "-h") {
            std::puts("Usage: trigrasp-cli opcount [--json]");
            return kOk;
        } else {
            std::fprintf(stderr,
                         "trigrasp-cli opcount: unexpected argument '%s'; expected [--json]\n",
                         qPrintable(a));
            return kBadInput;
        }
    }
    std::vector<grasp::StageCount> rows;
    try {
        rows = grasp::measureOperationCounts();
    } catch (const std::exception& e) {
        return reportError("opcount", e, kFailure);
    }
    if (!json) {
        printTable(rows);
        return finishStdout("opcount");
    }
    QJsonObject project, paper;
    for (const auto& r : rows) {
        project[QString::fromStdString(r.stage)] = countsJson(r.project);
        if (r.paper && r.stage != "paper_reduced_manipulation_force")
            paper[QString::fromStdString(r.stage)] = countsJson(*r.paper);
    }
    QJsonObject root;
    root["project"] = project;
    root["paper"] = paper;
    return printJson(root, "opcount");
}

const CommandRegistration kRegistration{
    {"opcount", "operation counts per stage vs the paper's Table 1", run}};

}  // namespace
}  // namespace trigrasp::cli
