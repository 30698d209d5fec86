#pragma once
// Deterministic random points over the ranges the issue names for the cross-checks.
#include <array>
#include <random>

#include "f15/model/types.hpp"

namespace f15::checks {

struct ModelPoint {
    model::StateVector u;
    model::ParamVector p;
};

// alpha [-20, 90] deg, beta [-30, 30], p q r [-3, 3] rad/s, theta phi [-85, 85] deg,
// V [150, 1000] ft/s; elevator [-30, 15], rudder [-30, 30], aileron [-25, 25] deg; each engine
// [0, 30] klbf; vector angles [-20, 20] deg; total thrust [0, 60] klbf.
class PointSampler {
public:
    explicit PointSampler(std::uint64_t seed) : rng_(seed) {}
    ModelPoint next() {
        ModelPoint pt;
        pt.u << uniform(-20, 90), uniform(-30, 30), uniform(-3, 3), uniform(-3, 3), uniform(-3, 3),
            uniform(-85, 85), uniform(-85, 85), uniform(0.150, 1.000);
        pt.p << uniform(-30, 15), uniform(-30, 30), uniform(-25, 25), uniform(0, 30), uniform(0, 30),
            uniform(-20, 20), uniform(-20, 20), uniform(0, 60);
        return pt;
    }
    double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }

private:
    std::mt19937_64 rng_;
};

// The thesis's Table I equilibrium as found by the spec's independent evaluator (MODEL-SPEC.md
// section 14(c)): elevator -19.14 deg, 8300 lbf split evenly.
inline ModelPoint table_one_spin() {
    ModelPoint pt;
    pt.u << 72.43843412478859, -4.675371345589031, 0.6120368284381247, -0.08750059351416796,
        1.932091299093236, -17.559971492681406, -2.593040719284811, 0.23292346721337218;
    pt.p << -19.14, 0, 0, 4.15, 4.15, 0, 0, 8.3;
    return pt;
}

}  // namespace f15::checks
