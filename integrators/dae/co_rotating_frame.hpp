// The frame that follows the main satellite in a co_rotating run (docs/scenario_reference.md,
// `frame`). Its rate is a law in time that the driver re-bases when the hub drifts from it.
//
// A re-base does not jump the rate: the new law agrees with the old one in rate and acceleration
// at the re-base time t_b and blends the hub's relative spin in over a time T,
//   Ω(t_b + τ) = Ω(t_b) + Ω̇(t_b) τ + (w + a τ) S(τ/T),   S(x) = 3x² − 2x³ (x ≤ 1), 1 beyond,
// so Ω and Ω̇ are continuous (only Ω̈ jumps, by 6w/T²). The relative state is then C¹ across t_b
// and IDAS goes on with its history; a jump in Ω would change the relative velocities and need a
// restart at order 1, which at index 2 (velocities in the error test) costs thousands of small
// steps each time (docs/performance.md, "Transient: work–precision").
#pragma once

namespace spinflate::integrators {

/// One law: from `epoch` on, Ω = rate0 + acceleration τ + (blend_rate + blend_acceleration τ) S(τ/blend_time).
struct FrameLaw {
  double epoch = 0.0, rate0 = 0.0, acceleration = 0.0, angle0 = 0.0;
  double blend_rate = 0.0, blend_acceleration = 0.0, blend_time = 0.0;  ///< blend_time 0: none
  double rate(double t) const;
  double rate_derivative(double t) const;
  double angle(double t) const;  ///< angle0 + ∫_epoch^t Ω

 private:
  double blend_x(double tau) const;
};

class CoRotatingFrame {
 public:
  CoRotatingFrame() = default;
  /// A linear law from t0 (a start, or a resumed file): Ω = rate0 + acceleration (t − t0).
  void start(double t0, double rate0, double angle0, double acceleration = 0.0);
  /// Adds `da` to the current law's acceleration (the hub's at the start, measured after start).
  void add_acceleration(double da) { law_.acceleration += da; }
  /// From t_b on, blend in the relative spin w + a (t − t_b) over `blend_time` (> 0); before t_b
  /// the previous law still holds (IDAS's outputs between the last output and t_b lie there).
  void rebase(double tb, double w, double a, double blend_time);

  double rate(double t) const { return pick(t).rate(t); }
  double acceleration(double t) const { return pick(t).rate_derivative(t); }
  double angle(double t) const { return pick(t).angle(t); }

 private:
  const FrameLaw& pick(double t) const { return has_before_ && t < law_.epoch ? before_ : law_; }
  FrameLaw law_, before_;
  bool has_before_ = false;
};

}  // namespace spinflate::integrators
