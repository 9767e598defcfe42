#include "TeleopDynamixel.h"

#include <QCoreApplication>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTimer>
#include <cmath>
#include <cstdio>

#include "Command.h"
#include "hw/dxlhand/HandServos.h"
#include "hw/dxllink/DxlSession.h"
#include "hw/teleop/DxlCsvLog.h"
#include "scene/SceneIO.h"

namespace trigrasp::cli {
namespace {

const char* kUsage =
    "Usage: trigrasp-cli teleop --backend dynamixel --port PATH --baud B --hand HAND.hand.json "
    "--scene FILE\n"
    "                           [--rate HZ] [--duration S] [--log FILE.csv] [--mode follow|drive]\n"
    "                           [--approach-timeout S] [--settle-tolerance MM]\n"
    "Drives a hand of DYNAMIXEL X-series servos (Protocol 2.0) on one bus: goal positions from "
    "inverse\n"
    "kinematics, goal currents from the grasp's forces (docs/dynamixel.md). --baud 57600 to "
    "4000000\n"
    "(default 1000000); --rate (default 100) frames per second, each one SYNC READ and one SYNC "
    "WRITE.\n"
    "--duration 0 runs until SIGINT; SIGINT, SIGTERM and SIGHUP set every goal current to 0 and "
    "torque off.\n"
    "Prints a JSON summary on stdout. Exit 0 after a run that sent forces, 1 when none was sent or "
    "the\n"
    "approach failed, 2 on bad input, 128 + N after signal N.\n";

void printSummary(const hw::DxlSession& s, const QString& state) {
    const hw::DxlStats& st = s.stats();
    const hw::dxl::DecoderStats& d = s.decoderStats();
    QJsonObject o{{"backend", "dynamixel"},
                  {"state", state},
                  {"sync_reads", double(st.syncReads)},
                  {"sync_writes", double(st.syncWrites)},
                  {"force_frames", double(st.forceFrames)},
                  {"position_frames", double(st.positionFrames)},
                  {"statuses", double(st.statuses)},
                  {"missing_statuses", double(st.missingStatuses)},
                  {"incomplete_frames", double(st.incompleteFrames)},
                  {"late_frames", double(st.lateFrames)},
                  {"error_statuses", double(st.errorStatuses)},
                  {"hardware_errors", double(st.hardwareErrors)},
                  {"reconnects", double(st.reconnects)},
                  {"withheld", double(st.withheld)},
                  {"unreached", double(st.unreached)},
                  {"bad_packets", double(d.badPackets())},
                  {"crc_errors", double(d.badCrc)},
                  {"junk_bytes", double(d.junkBytes)},
                  {"reply_to_write_median_us", st.replyToWriteUs.median()},
                  {"reply_to_write_max_us", st.replyToWriteUs.max()}};
    std::printf("%s\n", QJsonDocument(o).toJson(QJsonDocument::Compact).constData());
}

}  // namespace

int runDynamixelTeleop(const QStringList& args, const TeleopLoopFactory& makeLoop) {
    if (args.contains("--help") || args.contains("-h")) {
        std::fputs(kUsage, stdout);
        return kOk;
    }
    TeleopOptions o;
    o.baud = 1000000;
    QString error;
    TeleopRules rules;
    rules.minBaud = hw::DxlPort::kMinBaud;
    rules.maxBaud = hw::DxlPort::kMaxBaud;
    rules.maxRateHz = 1000;
    rules.takesHand = true;
    rules.portWanted = "the servo bus's serial device (a U2D2, say)";
    if (!parseTeleopOptions(args, rules, o, error)) return teleopBadInput(error);
    const std::unique_ptr<hw::TeleopLoop> loop = loadTeleopLoop(o, makeLoop, error);
    if (!loop) return teleopBadInput(error);
    std::unique_ptr<hand::LoadedHand> hand;
    std::vector<hw::ServoChannel> servos;
    std::uint8_t mode = hw::dxl::opmode::CurrentBasedPosition;
    try {
        hand = std::make_unique<hand::LoadedHand>(hand::loadHand(o.hand.toStdString()));
        if (hand->file.servos.empty())
            return teleopBadInput(
                QString("--hand %1: servos: missing; the DYNAMIXEL backend needs a servo "
                        "for every finger "
                        "joint (docs/dynamixel.md)")
                    .arg(o.hand));
        servos = hw::servoChannels(*hand);
        mode = hw::operatingModeOf(hand->file);
    } catch (const std::exception& e) {
        return teleopBadInput(QString("--hand %1").arg(QString::fromUtf8(e.what())));
    }
    std::array<grasp::Vec3, 3> normals;
    for (int j = 0; j < 3; ++j) normals[j] = loop->planned().spec().contacts[j].normalInward;
    // Where the scene puts the hand; else above the grasp, palm down, at a
    // height from which it reaches all three contacts (docs/dynamixel.md).
    std::optional<Eigen::Isometry3d> mount;
    try {
        const scene::Scene sc = scene::loadScene(o.scene.toStdString());
        if (sc.hand) mount = sc.hand->worldFromHand;
    } catch (const std::exception&) {
        // makeLoop read it already; nothing new to say
    }
    if (!mount) mount = hw::palmDownMount(hand->model, loop->planned().spec());
    if (!mount)
        return teleopBadInput(
            QString("--hand %1: palm down above the contacts of %2, at no height from 1 to "
                    "30 cm do the "
                    "fingers reach all three")
                .arg(o.hand, o.scene));
    hw::HandServoKinematics kinematics(hand->model, *mount, normals);
    std::fprintf(stderr, "trigrasp-cli teleop: the hand's root is at (%.4f, %.4f, %.4f) m\n",
                 mount->translation().x(), mount->translation().y(), mount->translation().z());
    hw::DxlSession session(*loop, kinematics, servos);
    hw::DxlCsvLog log;
    if (!o.log.isEmpty() && !log.open(o.log, servos, error))
        return teleopBadInput("--log: " + error);
    log.attach(session);
    int status = kOk;
    QObject::connect(&session, &hw::DxlSession::notice, [](hw::NoticeLevel, const QString& text) {
        std::fprintf(stderr, "trigrasp-cli teleop: %s\n", qPrintable(text));
    });
    QObject::connect(&session, &hw::DxlSession::firstConnectFailed, [&] {
        status = kFailure;  // the reason is out already
        QCoreApplication::exit(kFailure);
    });
    QObject::connect(&session, &hw::DxlSession::approachFailed, [&] {
        status = kFailure;
        QCoreApplication::exit(kFailure);
    });
    catchTeleopStopSignals();
    QTimer poll;
    QObject::connect(&poll, &QTimer::timeout, [&] {
        if (!teleopStopSignal()) return;
        session.emergencyStop();
        status = 128 + teleopStopSignal();
        QCoreApplication::exit(status);
    });
    poll.start(5);
    if (o.durationS > 0)
        QTimer::singleShot(int(std::lround(o.durationS * 1000.0)),
                           [] { QCoreApplication::exit(0); });
    hw::DxlConfig config;
    config.port = o.port;
    config.baud = o.baud;
    config.rateHz = o.rateHz;
    config.operatingMode = mode;
    config.approachTimeoutMs = int(std::lround(o.approachTimeoutS * 1000.0));
    config.settleToleranceM = o.settleToleranceMm * 1e-3;
    if (!session.start(config)) return kFailure;
    QCoreApplication::exec();
    const QString state = hw::DxlSession::stateName(session.state());
    session.close();
    log.close();
    printSummary(session, state);
    if (status == kOk && session.stats().forceFrames == 0) {
        std::fprintf(stderr, "trigrasp-cli teleop: no frame with forces was sent in this run\n");
        status = kFailure;
    }
    return status;
}

}  // namespace trigrasp::cli
