// A scene's contacts against its mesh: on the surface (relative to the
// object's size), normals into the object (against the nearest faces, edges
// and corners included, cavities too); the scene's mesh names object.mesh.
#include <QtTest>
#include <cmath>

#include "BulletOf.h"
#include "TestMeshes.h"
#include "scene/SceneChecks.h"
#include "scene/SceneIO.h"

using namespace trigrasp::scene;
namespace t = trigrasp::scene::test;
using t::bulletOf;

namespace {

/// 60 x 50 x 100 mm box centred on the origin (diagonal 0.1269 m: 1 % is 1.27 mm),
/// with three contacts on its faces and inward normals.
Scene boxScene() {
    Scene s;
    s.contacts[0] = {{0.03, 0.01, 0.02}, {-1, 0, 0}};
    s.contacts[1] = {{-0.03, -0.01, 0.0}, {1, 0, 0}};
    s.contacts[2] = {{0.0, 0.025, 0.01}, {0, -1, 0}};
    return s;
}

QStringList toList(const std::vector<trigrasp::Text>& w) {
    QStringList l;
    for (const auto& s : w) l << QString::fromStdString(s.english());
    return l;
}

}  // namespace

class TestSceneChecks : public QObject {
    Q_OBJECT
    BulletMeshPtr box_ = bulletOf(t::box({0.06, 0.05, 0.10}));

private slots:
    void contactsOnTheSurfaceAreQuiet() {
        QCOMPARE(toList(checkContacts(boxScene(), *box_)), QStringList());
    }

    void contactOffTheSurface() {
        Scene s = boxScene();
        s.contacts[0].position = {0.5, 0.5, 0.5};     // 0.806 m from the corner (0.03, 0.025, 0.05)
        s.contacts[2].position = {0.02, 0.01, 0.02};  // inside, 10 mm behind the +x face
        QCOMPARE(toList(checkContacts(s, *box_)),
                 QStringList({"finger 1 (contacts[0].position): expected a point on the surface "
                              "(within 0.0013 m, 1% of the "
                              "object's size), got one 0.81 m from it",
                              "finger 3 (contacts[2].position): expected a point on the surface "
                              "(within 0.0013 m, 1% of the "
                              "object's size), got one 0.01 m from it"}));
    }

    void distanceThresholdIsOnePercentOfTheSize() {
        Scene s = boxScene();
        s.contacts[0].position.x() = 0.0305;  // 0.5 mm out: typed to the millimetre
        QCOMPARE(toList(checkContacts(s, *box_)), QStringList());
        s.contacts[0].position.x() = 0.032;  // 2 mm, above 1.27 mm
        QCOMPARE(toList(checkContacts(s, *box_)),
                 QStringList({"finger 1 (contacts[0].position): expected a point on the surface "
                              "(within 0.0013 m, 1% of the "
                              "object's size), got one 0.002 m from it"}));
    }

    void normalsOutOfTheObject() {
        Scene s = boxScene();
        for (auto& c : s.contacts) c.normalInward = -c.normalInward;
        QStringList expected;
        for (int i = 0; i < 3; ++i)
            expected << QString(
                            "finger %2 (contacts[%1].normal): expected a normal pointing into the "
                            "object, got one pointing out "
                            "of it (180 degrees from the surface normal)")
                            .arg(i)
                            .arg(i + 1);
        QCOMPARE(toList(checkContacts(s, *box_)), expected);
    }

    void tiltedNormal() {
        Scene s = boxScene();
        const double a = 75 * M_PI / 180;
        s.contacts[2].normalInward = {0, -std::cos(a), std::sin(a)};
        QCOMPARE(toList(checkContacts(s, *box_)),
                 QStringList({"finger 3 (contacts[2].normal): expected a normal within 60 degrees "
                              "of the surface normal, got one "
                              "75 degrees from it"}));
        const double b = 59 * M_PI / 180;
        s.contacts[2].normalInward = {0, -std::cos(b), std::sin(b)};
        QCOMPARE(toList(checkContacts(s, *box_)), QStringList());
    }

    void edgesAndCornersTakeTheirFacesNormals() {
        Scene s = boxScene();
        s.contacts[1] = {{0.03, 0.025, 0.0},
                         Eigen::Vector3d(-1, -1, 0).normalized()};  // an edge, the bisector
        s.contacts[2] = {{-0.03, -0.025, 0.05},
                         Eigen::Vector3d(1, 1, -1).normalized()};  // a corner, its diagonal
        QCOMPARE(toList(checkContacts(s, *box_)), QStringList());
        s.contacts[1].normalInward =
            Eigen::Vector3d(1, -1, 0).normalized();  // out of the +x face, 45 deg from +y's
        QCOMPARE(toList(checkContacts(s, *box_)), QStringList());
        s.contacts[1].normalInward = Eigen::Vector3d(1, 1, 0).normalized();  // out of both faces
        QCOMPARE(toList(checkContacts(s, *box_)),
                 QStringList({"finger 2 (contacts[1].normal): expected a normal pointing into the "
                              "object, got one pointing out "
                              "of it (135 degrees from the surface normal)"}));
    }

    void cavityWallNormalPointsIntoTheMaterial() {
        // 40 x 30 x 20 mm with a 20 x 10 x 10 mm cavity wound into the cavity.
        const t::Soup s = t::hollowBox({0.04, 0.03, 0.02}, {0.02, 0.01, 0.01});
        const BulletMeshPtr hollow = bulletOf(s);
        Scene scene;
        scene.contacts[0] = {{0.02, 0.0, 0.0}, {-1, 0, 0}};
        scene.contacts[1] = {{-0.02, 0.0, 0.0}, {1, 0, 0}};
        scene.contacts[2] = {{0.01, 0.001, 0.002},
                             {1, 0, 0}};  // on the cavity's +x wall, pushing into the material
        QCOMPARE(toList(checkContacts(scene, *hollow)), QStringList());
        scene.contacts[2].normalInward = {-1, 0, 0};  // into the cavity
        QCOMPARE(toList(checkContacts(scene, *hollow)),
                 QStringList({"finger 3 (contacts[2].normal): expected a normal pointing into the "
                              "object, got one pointing out "
                              "of it (180 degrees from the surface normal)"}));
    }

    void missingMeshNamesTheField() {
        Scene s;
        s.object.meshPath = "gone.obj";
        try {
            loadSceneMesh(s, "/nonexistent-dir/a.trigrasp.json");
            QFAIL("expected a MeshLoadError");
        } catch (const MeshLoadError& e) {
            QCOMPARE(
                QString(e.what()),
                QString("object.mesh: cannot open mesh '/nonexistent-dir/gone.obj': no such file"));
        }
    }
};

QTEST_GUILESS_MAIN(TestSceneChecks)
#include "tst_scene_checks.moc"
