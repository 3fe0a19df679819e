#pragma once
/// Kochanek-Bartels (TCB) tangent weights, shared by the `tcb` orientation track and the
/// `tcb` position curve. Kochanek & Bartels, "Interpolating splines with local tension,
/// continuity, and bias control", SIGGRAPH 1984.

namespace flypath {

/// Per-key shape parameters, each in [-1, 1]; all 0 is Catmull-Rom.
struct TcbParameters {
    double tension = 0.0;     ///< 1: the curve stops at the key; -1: wider, rounder
    double continuity = 0.0;  ///< != 0 breaks the tangent's continuity (-1: a corner)
    double bias = 0.0;        ///< 1: the tangent follows the arriving chord; -1: the leaving one
};

/// A key's tangents as weights of the chords either side, D0 = v_i - v_{i-1} and
/// D1 = v_{i+1} - v_i, per unit of segment parameter when both segments are equally long:
///   leaving  = (1-t)(1+c)(1+b)/2 D0 + (1-t)(1-c)(1-b)/2 D1
///   arriving = (1-t)(1-c)(1+b)/2 D0 + (1-t)(1+c)(1-b)/2 D1
struct KochanekBartelsWeights {
    double outgoingFromPrevious, outgoingFromNext;
    double incomingFromPrevious, incomingFromNext;
};

inline KochanekBartelsWeights kochanekBartelsWeights(const TcbParameters& p) {
    const double t = 1.0 - p.tension;
    return {t * (1.0 + p.continuity) * (1.0 + p.bias) / 2.0,
            t * (1.0 - p.continuity) * (1.0 - p.bias) / 2.0,
            t * (1.0 - p.continuity) * (1.0 + p.bias) / 2.0,
            t * (1.0 + p.continuity) * (1.0 - p.bias) / 2.0};
}

}  // namespace flypath
