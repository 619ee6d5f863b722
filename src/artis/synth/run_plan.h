#pragma once

// Private: the run plan's helpers the renderer shares (synthetic_task.h:
// PlanRun, MotionPhase).

namespace artis::synth::internal {

// A step's time warp: phase p in [0, 1] -> p + a / pi sin(pi p) (monotone
// for |a| < 1), and its inverse (bisection).
double WarpPhase(double p, double a);
double InverseWarpPhase(double q, double a);

}  // namespace artis::synth::internal
