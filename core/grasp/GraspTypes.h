// Public value types of the fingertip-force pipeline (docs/algorithm.md).
// Everything here is plain data: the model (what the grasp is) stays apart
// from the solution (what one update computed), as GraspTracker fills a
// preallocated ForceSolution without allocating.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <stdexcept>
#include <string>

#include "grasp/Text.h"

namespace trigrasp::grasp {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Wrench = Eigen::Matrix<double, 6, 1>;  ///< [F; M], moment about the task-frame origin
using Triple = std::array<Vec3, 3>;          ///< one vector per finger, finger 1 first

/// Three zero vectors (Eigen's default constructor leaves storage uninitialised).
inline Triple zeroTriple() { return {Vec3::Zero(), Vec3::Zero(), Vec3::Zero()}; }

/// Thrown by every public entry on bad input; the message names the field,
/// what was expected and what came. what() is English; text() is the same
/// message for translation (a plain string is kept verbatim: the problem
/// reader's messages, which only the command line shows).
class InputError : public std::invalid_argument, public TextCarrier {
public:
    explicit InputError(Text text)
        : std::invalid_argument(text.english()), TextCarrier(std::move(text)) {}
};

/// A number as an error message shows it: the shortest text that reads back
/// to the same double ("1e-09", "1.0000001", "-0", "inf", "nan"), so that a
/// rejected value is shown as it came and not rounded to six decimals.
std::string formatNumber(double v);
/// A vector as "[x, y, z]", each number as formatNumber writes it.
std::string formatVector(const Vec3& v);
/// A measure as a message shows it: six significant digits ("1.23457e-13").
std::string formatSignificant(double v);

struct Friction {
    double mu0 = 0.6;           ///< assumed friction coefficient, > 0
    double safetyFactor = 0.9;  ///< sf in (0, 1); safety cone sf*mu0, grasp cone sf^2*mu0
};

struct Contact {
    Vec3 position = Vec3::Zero();       ///< task frame, metres
    Vec3 normalInward = Vec3::UnitZ();  ///< into the object; normalised by the model
};

/// What the user describes: three contacts at the initial grasp and the
/// friction model; optionally force limits and a given initial grasping force.
struct GraspSpec {
    std::array<Contact, 3> contacts;
    Friction friction;
    std::optional<std::array<double, 3>> maxForceNewton;  ///< per finger
    std::optional<Triple> initialGraspForce;              ///< used as-is after validation
};

/// Result of the once-per-grasp optimisation (docs/algorithm.md section 2).
struct InitialGrasp {
    bool feasible = false;
    Text reason;                       ///< why not, when !feasible (english() for logs and the CLI)
    int worstContact = 0;              ///< 1..3 when infeasible, 0 otherwise
    Vec3 lambda = Vec3::Zero();        ///< Fg = N lambda, |Fg| = 1
    Triple graspForce = zeroTriple();  ///< fg_j at the initial grasp
    double objective = 0.0;            ///< eq 8 at lambda
    double maxMargin = 0.0;            ///< optimum of the convex max-margin problem
};

enum class DisplacementCase {
    Translation,    ///< pure translation or no motion (eq 29)
    General,        ///< eq 26
    AxisInPlane,    ///< eqs 30-33
    AxisAlongEdge,  ///< eqs 34-35
    Triad,          ///< robust fallback: orthonormal triads (half turns, ill-conditioned screws)
};

struct Displacement {
    DisplacementCase kind = DisplacementCase::Translation;
    Mat3 rotation = Mat3::Identity();  ///< objectNow = R * objectInitial + t
    Vec3 translation = Vec3::Zero();
    bool hasAxis = false;  ///< false when stationary
    Vec3 axis =
        Vec3::Zero();       ///< unit rotation axis, or unit translation direction for Translation
    double angleRad = 0.0;  ///< in [0, pi]
    double translationAlongAxis = 0.0;  ///< screw pitch d (eq 28), metres
    bool hasAxisPoint = false;
    Vec3 axisPoint = Vec3::Zero();  ///< foot of the axis (eq 27)
};

/// Why a step is not feasible. Text is made outside the per-frame path.
enum class StepFailure {
    None,
    Slip,            ///< fingertips not rigid beyond tolerance
    NoFiniteK,       ///< a finger has no k that puts its force in the safety cone
    OverForceLimit,  ///< the force limits leave no k
    Degenerate,      ///< fingertips collinear or coincident: no manipulation force
    OutOfRange,      ///< a square or product of the step's forces or lengths left the double range
};

struct ForceSolution {
    Displacement displacement;
    double rigidityResidual = 0.0;  ///< largest change of a pairwise tip distance, metres
    bool slip = false;
    Triple graspForce = zeroTriple();         ///< N(tips) lambda
    Triple normals = zeroTriple();            ///< R n_initial
    Triple manipulationForce = zeroTriple();  ///< exact interaction-free Fm (eq 13)
    std::array<double, 3> c0{}, c1{}, c2{};
    std::array<double, 3> kLowerBounds{};  ///< raw a_j (0 where there is none)
    /// false where fg is not strictly inside the safety cone: no k puts that
    /// finger's force in its cone, it has no a_j, and kLowerBounds holds 0
    std::array<bool, 3> hasLowerBound{};
    double k = 0.0;
    /// 1..3: the finger with the largest a_j, the lowest of those within
    /// 1e-9 of it (kCriticalTie: a tie to round-off); 0 when k = 0
    int criticalFinger = 0;
    /// 1..3 when a force limit, not a cone, sets k (mu0 > 1: a larger k can
    /// lower a finger's force); 0 when the cones alone set it
    int limitFinger = 0;
    Triple finalForce = zeroTriple();
    std::array<double, 3> marginsNewton{};
    std::array<double, 3> marginsDegree{};
    bool feasible = false;
    StepFailure failure = StepFailure::None;
    int failingFinger = 0;            ///< 1..3 for the failure, 0 when none
    double failingForceNewton = 0.0;  ///< for OverForceLimit: the force the finger would need
};

}  // namespace trigrasp::grasp
