// The scene's hand in the document: loaded with the scene, following the
// contacts on every recompute (HandTrack::follow, in the same frame as the
// tracker), its links' collisions in place of the finger capsules', and its
// base placed by the user.
#include <QLocale>

#include "document/CoreText.h"
#include "document/GraspDocument.h"
#include "scene/SceneIO.h"

namespace trigrasp::widgets {

void GraspDocument::loadHand(const scene::Scene& s, const QString& scenePath) {
    hand_.reset();
    handProblem_.clear();
    if (!s.hand) return;
    try {
        hand_ = std::make_unique<HandTrack>(scene::resolveHandPath(s, scenePath.toStdString()));
        hand_->setWorld(bullet_, s.environment);
    } catch (const std::exception& e) {
        hand_.reset();
        //: %1 why the scene's hand file could not be read
        handProblem_ = tr("the scene's hand was not loaded: %1").arg(errorText(e));
    }
    // Room for the object's pairs and every link against the object, table and boxes.
    const std::size_t links = hand_ ? std::size_t(hand_->model().linkCount()) : 0;
    withHand_.reserve(16 + links * (2 + s.environment.boxes.size()));
}

void GraspDocument::updateHand(const scene::Scene& next) {
    const bool had = scene_.hand.has_value(), has = next.hand.has_value();
    if (had != has || (has && next.hand->filePath != scene_.hand->filePath)) {
        loadHand(next, path_);
        emit handReplaced();
    }
}

Eigen::Isometry3d GraspDocument::worldFromHand() const {
    return scene_.hand ? scene_.hand->worldFromHand : Eigen::Isometry3d::Identity();
}

void GraspDocument::setHandPose(const Eigen::Isometry3d& p) {
    if (!scene_.hand) return;
    scene_.hand->worldFromHand = p;
    recompute();
}

void GraspDocument::translateHand(const Eigen::Vector3d& d) {
    Eigen::Isometry3d p = worldFromHand();
    p.pretranslate(d);
    setHandPose(p);
}

void GraspDocument::rotateHand(const Eigen::Vector3d& axis, double angle) {
    const Eigen::Isometry3d base = worldFromHand();
    const Eigen::Vector3d c = base.translation();
    setHandPose(Eigen::Translation3d(c) * Eigen::AngleAxisd(angle, axis.normalized()) *
                Eigen::Translation3d(-c) * base);
}

void GraspDocument::followHand() {
    if (!hand_ || placed_ < 3) return;
    hand_->follow(scene_, scene_.hand->worldFromHand, worldFromObject_,
                  hasSolution() ? &solution_ : nullptr);
    // The hand's fingers are the fingers: the capsules' pairs give way to the links'.
    withHand_.clear();
    for (const scene::CollisionPair& p : *collisions_)
        if (p.a.kind != scene::BodyKind::Finger && p.b.kind != scene::BodyKind::Finger)
            withHand_.push_back(p);
    for (const scene::CollisionPair& p : hand_->collisions()) withHand_.push_back(p);
    collisions_ = &withHand_;
}

QString GraspDocument::describeCollision(const scene::CollisionPair& c) const {
    if (c.a.kind != scene::BodyKind::HandLink || !hand_) return collisionText(c);
    //: %1 a link's name in the hand's URDF, %2 a body such as "the table", %3 the depth
    return tr("The hand's link %1 collides with %2 (%3 mm deep)")
        .arg(QString::fromStdString(hand_->linkName(c.a.index)), bodyName(c.b))
        .arg(QLocale().toString(c.depth * 1e3, 'f', 1));
}

}  // namespace trigrasp::widgets
