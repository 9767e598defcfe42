// A scalar that wraps double and counts the arithmetic done on it, so the
// per-frame pipeline (templated on its scalar) reproduces the paper's
// Table 1 for this project's own code (docs/algorithm.md, operation counts).
// Divisions count as multiplications; subtractions and negations as
// additions; abs counts as a comparison. Counters are per thread.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace trigrasp::grasp {

struct OpCounts {
    long mul = 0, add = 0, sqrt = 0, trig = 0, cmp = 0;
    OpCounts operator-(const OpCounts& o) const {
        return {mul - o.mul, add - o.add, sqrt - o.sqrt, trig - o.trig, cmp - o.cmp};
    }
    OpCounts operator+(const OpCounts& o) const {
        return {mul + o.mul, add + o.add, sqrt + o.sqrt, trig + o.trig, cmp + o.cmp};
    }
};

inline OpCounts& opCounter() {
    thread_local OpCounts c;
    return c;
}

class Counted {
public:
    Counted() = default;
    Counted(double v) : v_(v) {}  // NOLINT: implicit, so literals mix in
    double value() const { return v_; }

    friend Counted operator+(Counted a, Counted b) {
        ++opCounter().add;
        return a.v_ + b.v_;
    }
    friend Counted operator-(Counted a, Counted b) {
        ++opCounter().add;
        return a.v_ - b.v_;
    }
    friend Counted operator*(Counted a, Counted b) {
        ++opCounter().mul;
        return a.v_ * b.v_;
    }
    friend Counted operator/(Counted a, Counted b) {
        ++opCounter().mul;
        return a.v_ / b.v_;
    }
    Counted operator-() const {
        ++opCounter().add;
        return -v_;
    }
    Counted& operator+=(Counted b) { return *this = *this + b; }
    Counted& operator-=(Counted b) { return *this = *this - b; }
    Counted& operator*=(Counted b) { return *this = *this * b; }
    Counted& operator/=(Counted b) { return *this = *this / b; }

    friend bool operator<(Counted a, Counted b) {
        ++opCounter().cmp;
        return a.v_ < b.v_;
    }
    friend bool operator>(Counted a, Counted b) {
        ++opCounter().cmp;
        return a.v_ > b.v_;
    }
    friend bool operator<=(Counted a, Counted b) {
        ++opCounter().cmp;
        return a.v_ <= b.v_;
    }
    friend bool operator>=(Counted a, Counted b) {
        ++opCounter().cmp;
        return a.v_ >= b.v_;
    }
    friend bool operator==(Counted a, Counted b) {
        ++opCounter().cmp;
        return a.v_ == b.v_;
    }
    friend bool operator!=(Counted a, Counted b) {
        ++opCounter().cmp;
        return a.v_ != b.v_;
    }

    friend Counted sqrt(Counted a) {
        ++opCounter().sqrt;
        return std::sqrt(a.v_);
    }
    friend Counted abs(Counted a) {
        ++opCounter().cmp;
        return std::abs(a.v_);
    }
    friend Counted sin(Counted a) {
        ++opCounter().trig;
        return std::sin(a.v_);
    }
    friend Counted cos(Counted a) {
        ++opCounter().trig;
        return std::cos(a.v_);
    }
    friend Counted atan(Counted a) {
        ++opCounter().trig;
        return std::atan(a.v_);
    }
    friend Counted atan2(Counted a, Counted b) {
        ++opCounter().trig;
        return std::atan2(a.v_, b.v_);
    }
    /// The per-frame atan2 (grasp/FastAtan.h for double); one trig call here.
    friend Counted fastAtan2(Counted a, Counted b) {
        ++opCounter().trig;
        return std::atan2(a.v_, b.v_);
    }

private:
    double v_ = 0.0;
};

/// Plain value of a scalar, for either double or Counted.
inline double plainValue(double x) { return x; }
inline double plainValue(Counted x) { return x.value(); }

}  // namespace trigrasp::grasp

namespace Eigen {
template <>
struct NumTraits<trigrasp::grasp::Counted> : NumTraits<double> {
    using Real = trigrasp::grasp::Counted;
    using NonInteger = trigrasp::grasp::Counted;
    using Nested = trigrasp::grasp::Counted;
    using Literal = trigrasp::grasp::Counted;
    enum {
        IsComplex = 0,
        IsInteger = 0,
        IsSigned = 1,
        RequireInitialization = 1,
        ReadCost = 1,
        AddCost = 1,
        MulCost = 1
    };
};
}  // namespace Eigen
