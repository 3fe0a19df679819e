#include "rotation/squad_control_points.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "rotation/segment_tracks.h"

namespace flypath {
namespace {

/// The largest alpha in [0, 1] with |alpha a - b| <= cap, given |b| < cap (so alpha = 0
/// qualifies and the feasible alphas form an interval containing it).
double largestScaleWithin(const Vec3& a, const Vec3& b, double cap) {
    const double aa = glm::dot(a, a);
    if (aa == 0.0)
        return 1.0;
    const double ab = glm::dot(a, b);
    const double discriminant = ab * ab - aa * (glm::dot(b, b) - cap * cap);
    return std::clamp((ab + std::sqrt(std::max(0.0, discriminant))) / aa, 0.0, 1.0);
}

/// What a key's tangent depends on: the log chords to its neighbours, L0 = log(q_{i-1}
/// q_i^-1) and L1 = log(q_{i+1} q_i^-1), and the intervals either side. Interior keys only;
/// on a closed track the first and last keys (the same pose) are interior too, with the
/// second-last and the second key as neighbours.
struct KeyContext {
    bool interior = false;
    Vec3 l0{0.0}, l1{0.0};
    double d0 = 1.0, d1 = 1.0;
};

std::vector<KeyContext> keyContexts(const std::vector<double>& t, const std::vector<Quat>& q,
                                    TrackEnds ends) {
    const std::size_t n = q.size();
    std::vector<KeyContext> keys(n);
    const auto chord = [](const Quat& from, Quat to) {
        if (dot(from, to) < 0.0)
            to = -to;  // only at the seam: the aligned keys already agree in sign
        return vectorPart(log(to * conjugate(from)));
    };
    for (std::size_t i = 0; i < n; ++i) {
        const bool seam = ends == TrackEnds::Closed && n >= 3 && (i == 0 || i + 1 == n);
        if (!seam && (i == 0 || i + 1 == n))
            continue;
        const std::size_t previous = i == 0 ? n - 2 : i - 1;
        const std::size_t next = i + 1 == n ? 1 : i + 1;
        KeyContext& k = keys[i];
        k.interior = true;
        k.l0 = chord(q[i], q[previous]);
        k.l1 = chord(q[i], q[next]);
        k.d0 = i == 0 ? t[n - 1] - t[n - 2] : t[i] - t[i - 1];
        k.d1 = i + 1 == n ? t[1] - t[0] : t[i + 1] - t[i];
    }
    return keys;
}

/// SQUAD control points that give each interior key i the half angular velocities (log
/// rates per second) outRate[i] leaving it and inRate[i] arriving, each scaled by the
/// largest alpha_i in [0, 1] that keeps the control rotations within the limit (see
/// TimedControlPoints). On a closed track the seam's two keys share one alpha.
TimedControlPoints controlPointsForRates(const std::vector<Quat>& q,
                                         const std::vector<KeyContext>& keys,
                                         const std::vector<Vec3>& outRate,
                                         const std::vector<Vec3>& inRate) {
    const std::size_t n = q.size();
    TimedControlPoints c;
    c.outgoing = q;
    c.incoming = q;
    c.target.assign(n, Vec3(0.0));
    c.achieved.assign(n, Vec3(0.0));
    std::vector<double>& alpha = c.scale;
    alpha.assign(n, 1.0);
    for (std::size_t i = 0; i < n; ++i) {
        const KeyContext& k = keys[i];
        if (!k.interior)
            continue;
        // The control rotations X+ = (alpha v+ d1 - L1) / 2 and X- = (-alpha v- d0 - L0) / 2
        // must stay within the principal range of log; alpha < 1 is the fallback.
        alpha[i] = std::min(
            largestScaleWithin(outRate[i] * k.d1 / 2.0, k.l1 / 2.0, kSquadTimedControlLimit),
            largestScaleWithin(-inRate[i] * k.d0 / 2.0, k.l0 / 2.0, kSquadTimedControlLimit));
        c.target[i] = 2.0 * outRate[i];
    }
    const bool closed = keys.front().interior;
    if (closed)
        alpha.front() = alpha.back() = std::min(alpha.front(), alpha.back());
    const auto place = [&](std::size_t i) {
        const KeyContext& k = keys[i];
        c.achieved[i] = 2.0 * alpha[i] * outRate[i];
        c.outgoing[i] = exp(pure((alpha[i] * outRate[i] * k.d1 - k.l1) / 2.0)) * q[i];
        c.incoming[i] = exp(pure((-alpha[i] * inRate[i] * k.d0 - k.l0) / 2.0)) * q[i];
    };
    for (std::size_t i = 0; i < n; ++i) {
        if (keys[i].interior)
            place(i);
    }
    // Inside a segment the outer blend slerps from the key arc to the control arc as given;
    // if the two came antipodal the blend would turn round there and the curve jump. Keep
    // them within the same limit across each segment, shrinking the tangents at its keys.
    const auto segmentStaysWithin = [&](std::size_t i) {
        const Arc keyArc(q[i], q[i + 1]), controlArc(c.outgoing[i], c.incoming[i + 1]);
        // The probes need not run when the two arcs' points at the same h cannot be that
        // far apart. The angle on the unit sphere is a metric, so at h they are at most
        // h (theta_k + theta_c) + |q_i s_i+| apart (through the segment's start) and
        // (1 - h) (theta_k + theta_c) + |q_i+1 s_i+1-| (through its end): never more than
        // the mean of the two. Arcs near a half turn are left to the probes (their points
        // are the least exact). On a long path of close keys this skips almost every
        // segment, with the probes' own answer: the probes were most of the time to build
        // squad-timed's and tcb's tracks, a tenth of `check`'s.
        if (keyArc.theta < 0.5 * kPi && controlArc.theta < 0.5 * kPi) {
            const double bound =
                0.5 * (arcAngle(q[i], c.outgoing[i]) + arcAngle(q[i + 1], c.incoming[i + 1]) +
                       keyArc.theta + controlArc.theta);
            if (bound < kSquadTimedControlLimit - 1e-6)
                return true;
        }
        constexpr int kProbes = 64;
        for (int j = 1; j < kProbes; ++j) {
            const double h = static_cast<double>(j) / kProbes;
            if (arcAngle(keyArc.at(h), controlArc.at(h)) > kSquadTimedControlLimit)
                return false;
        }
        return true;
    };
    // Each pass shrinks by 0.8 the tangents at both keys of every segment that leaves the
    // limit (which also changes the neighbouring segments, hence the passes); after 40
    // passes (0.8^40 ~ 1e-4) the keys still involved get alpha = 0, where the control
    // points lie on the key arcs' great circles, well within the limit.
    constexpr int kPasses = 40;
    for (int pass = 0; pass <= kPasses; ++pass) {
        bool changed = false;
        for (std::size_t i = 0; i + 1 < n; ++i) {
            if (segmentStaysWithin(i))
                continue;
            for (std::size_t k : {i, i + 1}) {
                if (!keys[k].interior)
                    continue;
                alpha[k] = pass == kPasses ? 0.0 : 0.8 * alpha[k];
                if (closed && (k == 0 || k + 1 == n)) {
                    alpha.front() = alpha.back() = alpha[k];
                    place(0);
                    place(n - 1);
                } else {
                    place(k);
                }
                changed = true;
            }
        }
        if (!changed)
            break;
    }
    return c;
}

}  // namespace

std::vector<Quat> squadControlPoints(const std::vector<double>& times,
                                     const std::vector<Quat>& aligned, TrackEnds ends) {
    std::vector<Quat> s = squadControlPoints(aligned);
    const std::vector<KeyContext> contexts = keyContexts(times, aligned, ends);
    for (std::size_t i : {std::size_t{0}, aligned.size() - 1}) {
        if (contexts[i].interior)
            s[i] = exp(pure((contexts[i].l0 + contexts[i].l1) * -0.25)) * aligned[i];
    }
    return s;
}

TimedControlPoints squadTimedControlPoints(const std::vector<double>& t, const std::vector<Quat>& q,
                                           TrackEnds ends) {
    const std::vector<KeyContext> keys = keyContexts(t, q, ends);
    std::vector<Vec3> rate(q.size(), Vec3(0.0));
    for (std::size_t i = 0; i < q.size(); ++i) {
        const KeyContext& k = keys[i];
        // Half the Bessel angular velocity (log rate per second) at the key.
        if (k.interior)
            rate[i] = (k.d1 * (-k.l0) / k.d0 + k.d0 * k.l1 / k.d1) / (k.d0 + k.d1);
    }
    return controlPointsForRates(q, keys, rate, rate);
}

TimedControlPoints tcbControlPoints(const std::vector<double>& t, const std::vector<Quat>& q,
                                    const std::vector<TcbParameters>& tcb, TrackEnds ends) {
    const std::size_t n = q.size();
    const std::vector<KeyContext> keys = keyContexts(t, q, ends);
    std::vector<Vec3> out(n, Vec3(0.0)), in(n, Vec3(0.0));
    for (std::size_t i = 0; i < n; ++i) {
        const KeyContext& k = keys[i];
        if (!k.interior)
            continue;
        // On a closed track the last key is the first: it takes the first key's parameters.
        const std::size_t own = k.interior && i + 1 == n && keys.front().interior ? 0 : i;
        const TcbParameters p = own < tcb.size() ? tcb[own] : TcbParameters{};
        const double d0 = k.d0, d1 = k.d1;
        const Vec3 chord0 = -k.l0;  // D0
        const Vec3 chord1 = k.l1;   // D1
        const KochanekBartelsWeights w = kochanekBartelsWeights(p);
        // Per-segment tangents (log change per unit h) scaled to each side's interval
        // (Kochanek & Bartels' adjustment for uneven spacing), then per second.
        out[i] = (w.outgoingFromPrevious * chord0 + w.outgoingFromNext * chord1) * 2.0 / (d0 + d1);
        in[i] = (w.incomingFromPrevious * chord0 + w.incomingFromNext * chord1) * 2.0 / (d0 + d1);
    }
    return controlPointsForRates(q, keys, out, in);
}

TimedControlPoints tcbControlPoints(const OrientationKeys& keys,
                                    const std::vector<TcbParameters>& tcb, TrackEnds ends) {
    validateKeys(keys.times, keys.rotations.size());
    return tcbControlPoints(keys.times, alignedKeys(keys.rotations), tcb, ends);
}

TimedControlPoints squadTimedControlPoints(const OrientationKeys& keys, TrackEnds ends) {
    validateKeys(keys.times, keys.rotations.size());
    return squadTimedControlPoints(keys.times, alignedKeys(keys.rotations), ends);
}

std::unique_ptr<OrientationTrack> makeTcbTrack(const OrientationKeys& keys,
                                               const std::vector<TcbParameters>& tcb,
                                               TrackEnds ends) {
    validateKeys(keys.times, keys.rotations.size());
    if (!tcb.empty() && tcb.size() != keys.rotations.size())
        throw std::invalid_argument("tcb parameters and keys differ in count");
    const std::vector<Quat> aligned = alignedKeys(keys.rotations);
    const TimedControlPoints c = tcbControlPoints(keys.times, aligned, tcb, ends);
    return makeSquadTrack(keys.times, aligned, c.outgoing, c.incoming);
}

}  // namespace flypath
