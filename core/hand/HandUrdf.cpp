// HandModel from URDF: joints converted and checked, the link tree, the
// links' geometry with their mesh files found, and the three fingers' chains.
#include <urdf_model/joint.h>
#include <urdf_model/link.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "grasp/GraspTypes.h"
#include "hand/HandModel.h"
#include "hand/UrdfText.h"

namespace trigrasp::hand {

using grasp::formatNumber;

class HandBuilder {
public:
    HandBuilder(HandModel& m, std::string source, std::string baseDir)
        : m_(m), source_(std::move(source)), baseDir_(std::move(baseDir)) {}

    void build(const ParsedUrdf& parsed, const std::array<FingerSpec, 3>& fingers,
               const std::map<std::string, double>& torqueLimits) {
        m_.sourceName_ = source_;
        m_.robotName_ = parsed.model->getName();
        for (const std::string& name : parsed.jointOrder)
            if (auto j = parsed.model->getJoint(name)) addJoint(*j);
        for (const auto& [name, limit] : torqueLimits) applyTorqueLimit(name, limit);
        addLinks(*parsed.model);
        for (int i = 0; i < 3; ++i) addFinger(*parsed.model, i, fingers[i]);
        assignFingers();
    }

private:
    [[noreturn]] void fail(TextSource what, std::vector<Text> args) const {
        // Names quoted from the URDF are shown escaped: a message is one line.
        for (Text& a : args)
            if (a.verbatim()) {
                const std::string e = a.english();
                if (oneLine(e) != e) a = Text(oneLine(e));
            }
        args.insert(args.begin(), Text(source_));
        throw HandError(Text(what, std::move(args)));
    }

    static Eigen::Isometry3d toIsometry(const urdf::Pose& p) {
        Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
        t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
        t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                         .normalized()
                         .toRotationMatrix();
        return t;
    }

    void addJoint(const urdf::Joint& uj) {
        Joint j;
        j.name = uj.name;
        j.parentLink = uj.parent_link_name;
        j.childLink = uj.child_link_name;
        switch (uj.type) {
            case urdf::Joint::REVOLUTE:
                j.type = JointType::Revolute;
                break;
            case urdf::Joint::CONTINUOUS:
                j.type = JointType::Continuous;
                break;
            case urdf::Joint::PRISMATIC:
                j.type = JointType::Prismatic;
                break;
            case urdf::Joint::FIXED:
                j.type = JointType::Fixed;
                break;
            default:
                fail(TG_TEXT("trigrasp::hand",
                             "%1: joint '%2' is neither revolute, continuous, prismatic nor fixed "
                             "(floating and "
                             "planar joints are not supported)"),
                     {j.name});
        }
        j.parentFromJoint = toIsometry(uj.parent_to_joint_origin_transform);
        if (!j.parentFromJoint.matrix().allFinite())
            fail(TG_TEXT("trigrasp::hand", "%1: joint '%2': its origin is not finite"), {j.name});
        if (j.moving()) {
            const Eigen::Vector3d axis(uj.axis.x, uj.axis.y, uj.axis.z);
            if (!axis.allFinite() || !(axis.norm() > 0))
                fail(TG_TEXT("trigrasp::hand",
                             "%1: joint '%2': expected an axis of nonzero length, got %3"),
                     {j.name, grasp::formatVector(axis)});
            j.axis = axis.normalized();
            readLimits(uj, j);
            j.qIndex = int(m_.moving_.size());
            m_.moving_.push_back(int(m_.joints_.size()));
        }
        m_.joints_.push_back(std::move(j));
    }

    void readLimits(const urdf::Joint& uj, Joint& j) {
        if (j.type == JointType::Continuous) {
            j.lower = -std::numeric_limits<double>::infinity();
            j.upper = std::numeric_limits<double>::infinity();
        } else if (uj.limits) {
            j.lower = uj.limits->lower;
            j.upper = uj.limits->upper;
            if (!std::isfinite(j.lower) || !std::isfinite(j.upper))
                fail(TG_TEXT("trigrasp::hand",
                             "%1: joint '%2': expected finite limits, got lower %3 and upper %4"),
                     {j.name, formatNumber(j.lower), formatNumber(j.upper)});
            if (j.lower > j.upper)
                fail(TG_TEXT("trigrasp::hand",
                             "%1: joint '%2': its lower limit %3 is above its upper limit %4"),
                     {j.name, formatNumber(j.lower), formatNumber(j.upper)});
        }
        if (uj.limits && std::isfinite(uj.limits->effort) && uj.limits->effort > 0)
            j.effortLimit = uj.limits->effort;
        const int n = int(m_.lower_.size());
        m_.lower_.conservativeResize(n + 1);
        m_.upper_.conservativeResize(n + 1);
        m_.lower_[n] = j.lower;
        m_.upper_[n] = j.upper;
    }

    void applyTorqueLimit(const std::string& name, double limit) {
        const int i = m_.jointIndex(name);
        if (i < 0 || !m_.joints_[i].moving())
            fail(TG_TEXT("trigrasp::hand",
                         "%1: torque_limits names '%2', which is not a moving joint of the URDF"),
                 {name});
        if (!m_.joints_[i].effortLimit) m_.joints_[i].effortLimit = limit;
    }

    void addLinks(const urdf::ModelInterface& model) {
        std::vector<urdf::LinkConstSharedPtr> queue{model.getRoot()};
        m_.links_.push_back({queue.front()->name, -1, -1});
        for (std::size_t i = 0; i < queue.size(); ++i) {
            const urdf::Link& link = *queue[i];
            for (const auto& v : link.visual_array)
                if (v && v->geometry)
                    m_.visuals_.push_back(
                        geometry(link.name, v->origin, *v->geometry, v->material));
            for (const auto& c : link.collision_array)
                if (c && c->geometry)
                    m_.collisions_.push_back(geometry(link.name, c->origin, *c->geometry, nullptr));
            for (const auto& child : link.child_links) {
                m_.links_.push_back(
                    {child->name, int(i), m_.jointIndex(child->parent_joint->name)});
                queue.push_back(child);
            }
        }
    }

    Geometry geometry(const std::string& link, const urdf::Pose& origin, const urdf::Geometry& g,
                      const urdf::MaterialSharedPtr& material) {
        Geometry out;
        out.link = link;
        out.linkFromGeometry = toIsometry(origin);
        if (material)
            out.rgba = Eigen::Vector4d(material->color.r, material->color.g, material->color.b,
                                       material->color.a);
        switch (g.type) {
            case urdf::Geometry::BOX: {
                const auto& b = static_cast<const urdf::Box&>(g);
                out.kind = Geometry::Kind::Box;
                out.boxSize = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
                break;
            }
            case urdf::Geometry::CYLINDER: {
                const auto& c = static_cast<const urdf::Cylinder&>(g);
                out.kind = Geometry::Kind::Cylinder;
                out.radius = c.radius;
                out.length = c.length;
                break;
            }
            case urdf::Geometry::SPHERE:
                out.kind = Geometry::Kind::Sphere;
                out.radius = static_cast<const urdf::Sphere&>(g).radius;
                break;
            case urdf::Geometry::MESH: {
                const auto& mesh = static_cast<const urdf::Mesh&>(g);
                out.kind = Geometry::Kind::Mesh;
                out.meshScale = Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z);
                out.meshPath = resolveMesh(link, mesh.filename);
                break;
            }
        }
        return out;
    }

    /// "file://" and "package://NAME/" prefixes dropped; a relative path is
    /// taken against the URDF's directory.
    std::string resolveMesh(const std::string& link, const std::string& filename) const {
        std::string path = filename;
        if (path.rfind("file://", 0) == 0) {
            path = path.substr(7);
        } else if (path.rfind("package://", 0) == 0) {
            const std::size_t slash = path.find('/', 10);
            path = slash == std::string::npos ? std::string() : path.substr(slash + 1);
        }
        std::filesystem::path p(path);
        if (p.is_relative()) p = std::filesystem::path(baseDir_) / p;
        std::error_code ec;
        if (path.empty() || !std::filesystem::is_regular_file(p, ec))
            fail(TG_TEXT("trigrasp::hand",
                         "%1: link '%2' names the mesh '%3', which is not a file (looked for %4)"),
                 {link, filename, p.lexically_normal().string()});
        return p.lexically_normal().string();
    }

    void addFinger(const urdf::ModelInterface& model, int i, const FingerSpec& spec) {
        const std::string finger = std::to_string(i + 1);
        if (!std::isfinite(spec.radius) || spec.radius < 0)
            fail(TG_TEXT("trigrasp::hand",
                         "%1: finger %2: expected a radius of at least 0 m, got %3"),
                 {finger, formatNumber(spec.radius)});
        const urdf::LinkConstSharedPtr tip = model.getLink(spec.tipLink);
        if (!tip)
            fail(TG_TEXT("trigrasp::hand",
                         "%1: finger %2: the tip link '%3' is not a link of the URDF"),
                 {finger, spec.tipLink});
        if (tip == model.getRoot())
            fail(TG_TEXT("trigrasp::hand",
                         "%1: finger %2: the tip link '%3' is the root link, not below it"),
                 {finger, spec.tipLink});
        for (int k = 0; k < i; ++k)
            if (m_.fingers_[k].spec.tipLink == spec.tipLink)
                fail(TG_TEXT("trigrasp::hand",
                             "%1: finger %2: the tip link '%3' is finger %4's too"),
                     {finger, spec.tipLink, std::to_string(k + 1)});
        std::vector<int> path;  // joints_ indices, tip to root
        for (urdf::LinkConstSharedPtr l = tip; l && l->parent_joint;
             l = model.getLink(l->parent_joint->parent_link_name)) {
            // More steps than joints: the parents go round in a loop.
            if (path.size() > m_.joints_.size())
                fail(TG_TEXT("trigrasp::hand",
                             "%1: finger %2: the links above the tip link '%3' form a loop"),
                     {finger, spec.tipLink});
            path.push_back(m_.jointIndex(l->parent_joint->name));
        }
        paths_[i] = path;
        HandModel::Finger& f = m_.fingers_[i];
        f.spec = spec;
        Eigen::Isometry3d pending = Eigen::Isometry3d::Identity();
        for (auto it = path.rbegin(); it != path.rend(); ++it) {
            const Joint& j = m_.joints_[*it];
            pending = pending * j.parentFromJoint;
            if (!j.moving()) continue;
            if (int(f.steps.size()) == kMaxFingerJoints)
                fail(TG_TEXT("trigrasp::hand",
                             "%1: finger %2: more than %3 moving joints between the root and '%4'"),
                     {finger, std::to_string(kMaxFingerJoints), spec.tipLink});
            HandModel::ChainStep s;
            s.rotation = pending.linear();
            s.translation = pending.translation();
            s.axis = j.axis;
            s.prismatic = j.type == JointType::Prismatic;
            s.qIndex = j.qIndex;
            f.steps.push_back(s);
            f.chain.push_back(j.qIndex);
            pending = Eigen::Isometry3d::Identity();
        }
        f.tipRotation = pending.linear();
        f.tipTranslation = pending.translation();
    }

    /// A joint belongs to a finger when only that finger's chain holds it.
    void assignFingers() {
        std::vector<int> owner(m_.joints_.size(), -1);
        std::vector<int> count(m_.joints_.size(), 0);
        for (int i = 0; i < 3; ++i)
            for (int j : paths_[i]) {
                owner[j] = i;
                ++count[j];
            }
        for (std::size_t j = 0; j < m_.joints_.size(); ++j)
            if (count[j] == 1) m_.joints_[j].finger = owner[j];
        for (int i = 0; i < 3; ++i) {
            HandModel::Finger& f = m_.fingers_[i];
            for (HandModel::ChainStep& s : f.steps) {
                s.own = count[m_.moving_[s.qIndex]] == 1;
                if (s.own) f.own.push_back(s.qIndex);
            }
        }
    }

    HandModel& m_;
    std::array<std::vector<int>, 3> paths_;  ///< joints_ indices from each tip to the root
    std::string source_;
    std::string baseDir_;
};

HandModel HandModel::fromUrdfText(const std::string& xml, const std::string& sourceName,
                                  const std::string& baseDir,
                                  const std::array<FingerSpec, 3>& fingers,
                                  const std::map<std::string, double>& torqueLimits) {
    const ParsedUrdf parsed = parseUrdf(xml, sourceName);
    HandModel m;
    HandBuilder(m, sourceName, baseDir).build(parsed, fingers, torqueLimits);
    return m;
}

HandModel HandModel::fromUrdfFile(const std::string& urdfPath,
                                  const std::array<FingerSpec, 3>& fingers,
                                  const std::map<std::string, double>& torqueLimits) {
    const std::string dir = std::filesystem::path(urdfPath).parent_path().string();
    return fromUrdfText(readTextFile(urdfPath), urdfPath, dir.empty() ? "." : dir, fingers,
                        torqueLimits);
}

}  // namespace trigrasp::hand
