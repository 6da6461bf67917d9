#pragma once
// The stick/slip mode logic of one friction component, shared by coulomb_friction (a mass) and robot_dynamics
// (each drive of the plant), so that both decide sticking, reversing and breaking away by the same rules.
//
// A component moves at velocity v; f is what friction has to cancel to hold it (for a mass, the applied force
// other than friction; for a drive, the torque that would accelerate the joint if it were free). Friction
// holds it while lo <= f <= hi (lo <= 0 <= hi: the static limits in the negative and positive direction).
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "blocks/framework/block.hpp"

namespace blocksim::stick_slip {

// Modes, held as doubles. Undecided is the mode before the first major step: it is decided there from v and
// f, as a fixed-step solver decides it at every major step.
inline constexpr double kUndecided = 0, kSlipPositive = 1, kSlipNegative = -1, kStuck = 2;

// The static limits: friction holds f in [lo, hi]. A symmetric limit fs is {-fs, fs}.
struct Limits {
  double lo = 0, hi = 0;
};

inline bool holds(double f, Limits l) {
  return l.lo <= f && f <= l.hi;
}

// How far f is past the limits (> 0 outside, <= 0 inside): the break-away surface of a stuck component. For
// {-fs, fs} it is |f| - fs to the bit (-fs - f is -(fs + f), and -|f| - fs the same sum).
inline double excess(double f, Limits l) {
  return std::max(f - l.hi, l.lo - f);
}

// A component that slips starts in the direction f pushes it.
inline double direction_of(double f) {
  return f >= 0 ? kSlipPositive : kSlipNegative;
}

// A component at rest: it sticks if friction holds f, else it slips in the direction of f.
inline double at_rest(double f, Limits l) {
  return holds(f, l) ? kStuck : direction_of(f);
}

// At a major step, is the component to be treated as at rest? Stuck, slower than v_stick, or reversed since
// the last major step (its slip mode says it was moving the other way).
inline bool resting(double mode, double v, double v_stick) {
  return mode == kStuck || std::abs(v) <= v_stick || (mode == kSlipPositive && v <= 0) ||
         (mode == kSlipNegative && v >= 0);
}

// The mode at a major step from v and f and the mode held: resting (above) it sticks when friction holds f
// and else slips in the direction of f; otherwise it slips with v.
inline double decide(double mode, double v, double f, double v_stick, Limits l) {
  if (resting(mode, v, v_stick)) return at_rest(f, l);
  return v > 0 ? kSlipPositive : kSlipNegative;
}

// Three surfaces per component, in this order and with these directions. A surface that is not watched in
// the current mode holds a constant that never crosses (as do all three when `on` is false: the solver does
// not locate events and modes are decided at major steps instead).
inline constexpr Crossing kDirections[3] = {Crossing::Falling,  // v, slipping positive: it comes to zero
                                            Crossing::Rising,   // v, slipping negative
                                            Crossing::Rising};  // excess(f), stuck: break away

// The constants of the surfaces not watched. Away from zero (1, -1, -1: on the side the surface comes
// from) suits a component whose velocity is never exactly 0 as it starts to slip. Zero suits one whose
// velocity is exactly 0 at a break-away (a plant that held its joint's rate at 0): a crossing needs a
// value strictly on one side before it, so a surface that starts watching at 0 is not taken for one that
// crossed, and each mode that stops being watched has just fired or stayed on its own side of zero.
enum class Idle { AwayFromZero, AtZero };

inline void surfaces(bool on, double mode, double v, double f, Limits l, double* g,
                     Idle idle = Idle::AwayFromZero) {
  const double k = idle == Idle::AtZero ? 0.0 : 1.0;
  g[0] = on && mode == kSlipPositive ? v : k;
  g[1] = on && mode == kSlipNegative ? v : -k;
  g[2] = on && mode == kStuck ? excess(f, l) : -k;
}

// What an event did to a component whose surfaces are fired[k], fired[k + 1], fired[k + 2].
enum class Change { None, Stopped, BrokeAway };

inline Change change(double mode, Fired fired, std::size_t k) {
  if ((mode == kSlipPositive && fired[k] < 0) || (mode == kSlipNegative && fired[k + 1] > 0))
    return Change::Stopped;
  if (mode == kStuck && fired[k + 2] > 0) return Change::BrokeAway;
  return Change::None;
}

// The mode after the change: v reached zero, so the component is at rest (with |f| past the limit it could
// not have been slowing down in the direction f pushes, so it slips the other way); f reached the limit, so
// it breaks away in the direction of f.
inline double after(Change c, double mode, double f, Limits l) {
  if (c == Change::Stopped) return at_rest(f, l);
  if (c == Change::BrokeAway) return direction_of(f);
  return mode;
}

}  // namespace blocksim::stick_slip
