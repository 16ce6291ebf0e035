//! Sub-stepping inside one communication step: classical RK4 on a step no larger than a
//! fraction of the mesh period and of the mesh's natural period, nor than a quarter period of
//! the highest harmonic of k or e that matters ([`StepLimit`]), with every change of the mesh
//! law's region located (Illinois regula falsi on the step fraction) so that each RK4 step
//! sees a smooth right-hand side and the scheme keeps its fourth order across the kinks.
//!
//! One step driver ([`advance`]) serves every mesh law: a law ([`MeshLaw`]) says what its
//! regions are, its force in each, and the crossing functions whose zeros are its region
//! changes. The lumped law (`lumped`) and the tooth-pair-resolved law (`pair_law`) are its two
//! implementations; a third is a new impl and a new arm where [`crate::GearPair`] chooses.

use crate::state::Translations;
use crate::tabulated::ceil;
use crate::{limits, Boundary, Contact, Error, Mesh, Params, State, SupportMotion};
use std::f64::consts::PI;

mod lumped;
mod pair_law;
pub(crate) use pair_law::PairLaw;

/// What acts on the pair from outside, as a function of time within the step being taken.
pub trait Inputs {
    /// The boundary (torque inputs, port shafts' far ends) at time `t`, s.
    fn boundary(&self, t: f64) -> Boundary;
    /// The bearings' support points at time `t`, s (asked only with lateral degrees of
    /// freedom; fixed unless overridden).
    fn supports(&self, _t: f64) -> SupportMotion {
        SupportMotion::FIXED
    }
}

/// Torques alone, as a function of time: `|t| (tau1, tau2)`.
impl<F: Fn(f64) -> (f64, f64)> Inputs for F {
    fn boundary(&self, t: f64) -> Boundary {
        let (tau1, tau2) = self(t);
        Boundary::torques(tau1, tau2)
    }
}

/// What happened within one communication step.
#[derive(Debug, Clone, Copy)]
pub struct StepStats {
    /// N
    pub force_max: f64,
    /// N
    pub force_min: f64,
    /// ∫F dt over the step, N·s.
    pub force_integral: f64,
    /// m
    pub dte_max: f64,
    /// m
    pub dte_min: f64,
    /// s
    pub time_separated: f64,
    /// s
    pub time_back: f64,
    pub contact_losses: u32,
    pub back_impacts: u32,
    pub substeps: u64,
    /// The last three force samples (t, F, region) for locating peaks between them.
    window: [(f64, f64, Contact); 3],
    filled: usize,
}

impl StepStats {
    /// Statistics seeded with the state at the start of the step.
    #[inline]
    pub fn start(t: f64, force: f64, dte: f64, region: Contact) -> Self {
        Self {
            force_max: force,
            force_min: force,
            force_integral: 0.0,
            dte_max: dte,
            dte_min: dte,
            time_separated: 0.0,
            time_back: 0.0,
            contact_losses: 0,
            back_impacts: 0,
            substeps: 0,
            window: [(t, force, region); 3],
            filled: 1,
        }
    }

    #[inline]
    fn sample(&mut self, t: f64, force: f64, dte: f64, region: Contact) {
        let (t_prev, f_prev, _) = self.window[2];
        self.force_integral += 0.5 * (force + f_prev) * (t - t_prev);
        self.force_max = self.force_max.max(force);
        self.force_min = self.force_min.min(force);
        self.dte_max = self.dte_max.max(dte);
        self.dte_min = self.dte_min.min(dte);
        self.window = [self.window[1], self.window[2], (t, force, region)];
        self.filled = (self.filled + 1).min(3);
        if self.filled == 3 {
            self.refine_peak();
        }
    }

    /// A peak between samples: the vertex of the parabola through the last three samples
    /// when the middle one is a local extremum and all three share a smooth region.
    #[inline]
    fn refine_peak(&mut self) {
        let [(t0, f0, r0), (t1, f1, r1), (t2, f2, r2)] = self.window;
        if r0 != r1 || r1 != r2 || t1 <= t0 || t2 <= t1 {
            return;
        }
        let is_max = f1 >= f0 && f1 >= f2;
        let is_min = f1 <= f0 && f1 <= f2;
        if !(is_max || is_min) {
            return;
        }
        // Divided differences of the interpolating parabola.
        let d01 = (f1 - f0) / (t1 - t0);
        let d12 = (f2 - f1) / (t2 - t1);
        let a = (d12 - d01) / (t2 - t0);
        if a == 0.0 {
            return;
        }
        let b = d01 - a * (t0 + t1);
        let tv = -b / (2.0 * a);
        if !(t0..=t2).contains(&tv) {
            return;
        }
        let fv = f0 + d01 * (tv - t0) + a * (tv - t0) * (tv - t1);
        if is_max {
            self.force_max = self.force_max.max(fv);
        } else {
            self.force_min = self.force_min.min(fv);
        }
    }

    /// Time-averaged force over a step of `h` s, N.
    #[inline]
    pub fn force_mean(&self, h: f64) -> f64 {
        self.force_integral / h
    }
}

/// A mesh law as the step driver sees it: smooth within each region (and extended smoothly
/// beyond it), so that RK4 steps a whole region at full order, the region changes being the
/// zeros of crossing functions that the driver locates. Both laws step the same [`State`];
/// a law with a state of its own would add it here.
pub(crate) trait MeshLaw {
    /// Where the law is smooth.
    type Region: Copy + PartialEq;
    /// The law's constants while a region holds: what each RK4 stage evaluates.
    type Piece: Copy;
    /// The excitation at a pinion angle, as far as the law needs it.
    type Excitation: Copy;
    /// The mesh at one state under one piece.
    type At: Copy;
    /// A change of region, carrying what its crossing function needs.
    type Event: Copy;

    /// The equations of motion the law's force enters.
    fn mesh(&self) -> &Mesh<'_>;
    fn piece(&self, r: &Self::Region) -> Self::Piece;
    fn excitation(&self, phi1_rad: f64) -> Self::Excitation;
    fn at<L: Translations>(
        &self,
        piece: &Self::Piece,
        y: &State<L>,
        ex: Self::Excitation,
    ) -> Self::At;
    /// Mesh force F (N) and dynamic TE x (m).
    fn force_dte(m: &Self::At) -> (f64, f64);
    /// The lumped region it corresponds to (statistics, contact state).
    fn contact(r: &Self::Region) -> Contact;
    /// The changes of region `r` whose crossing function is past its boundary at `end`, the
    /// end of a trial step.
    fn crossed(&self, r: &Self::Region, end: &Self::At) -> impl Iterator<Item = Self::Event>;
    /// The crossing function of `e` at `m`: zero on the boundary.
    fn crossing(e: &Self::Event, m: &Self::At) -> f64;
    /// How `e` is located, `end` being the trial step's end.
    fn location(e: &Self::Event, end: &Self::At) -> Location;
    /// The region after `e` from `r`, the mesh being `m` (still under `r`) there.
    fn enter(&self, r: &mut Self::Region, e: Self::Event, m: &Self::At);
    /// What the change from `before` to `after` counts as.
    fn transition(before: &Self::Region, after: &Self::Region) -> Option<Transition>;
    /// The region after a trial step from `r` accepted without a located change, `end`
    /// being its end (a law may locate nothing where its laws coincide).
    fn settled(&self, r: Self::Region, end: &Self::At) -> Self::Region;
    /// The region of `y` reached without location (chattering), `end` being the mesh there
    /// under the region left.
    fn classify<L: Translations>(&self, y: &State<L>, end: &Self::At) -> Self::Region;
}

/// A counted change of contact.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Transition {
    /// The drive flanks part.
    ContactLoss,
    /// The back flanks take up load.
    BackImpact,
}

/// How a crossing is located by [`bracket`] on the step fraction.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Location {
    /// Stop at the iterate once |g| ≤ this, whichever side it lies on.
    pub at_point: f64,
    /// Stop at the bracket's crossed end once |g| < this after an update.
    pub at_end: f64,
    /// The fraction taken when g does not change sign over the step (a graze inside it: 1,
    /// at its end; or a change due at once: 0).
    pub graze: f64,
}

/// One classical RK4 step of `h` s from (t, y) with the lumped law of `region`.
pub fn rk4<L: Translations>(
    mesh: &Mesh,
    inputs: &impl Inputs,
    t: f64,
    y: &State<L>,
    h: f64,
    region: Contact,
) -> State<L> {
    let force = mesh.state(y, region).force;
    rk4_from(mesh, &region, inputs, t, y, force, h).0
}

/// One RK4 step of `h` s from (t, y) under the law of `piece`, with the mesh force at (t, y)
/// already known, `force` N (the previous step's end); returns the end state and the mesh
/// there.
///
/// The excitation depends on the angle alone, and each stage's angle is known a stage before
/// its force: stage 3's angle needs only stage 2's speed, the end's only stage 4's. So the
/// excitations of stages 2 and 3, and of stage 4 and the end, are evaluated in pairs, two
/// independent computations the processor overlaps, rather than one after another.
#[inline]
fn rk4_from<W: MeshLaw, L: Translations>(
    law: &W,
    piece: &W::Piece,
    inputs: &impl Inputs,
    t: f64,
    y: &State<L>,
    force: f64,
    h: f64,
) -> (State<L>, W::At) {
    let mesh = law.mesh();
    let at = |phi1: f64| law.excitation(phi1);
    let stage_force = |y: &State<L>, ex| W::force_dte(&law.at(piece, y, ex)).0;
    let half = 0.5 * h;
    let (b1, b2, b4) = (
        inputs.boundary(t),
        inputs.boundary(t + half),
        inputs.boundary(t + h),
    );
    let (s1, s2, s4) = supports_at::<L>(inputs, t, half, h);
    let k1 = mesh.rhs_with_force(y, &b1, &s1, force);
    let y2 = y.axpy(half, &k1);
    // y3's angle, φ1 + h/2·(dφ1/dt at y2), as `axpy` forms it.
    let phi3 = y.phi1_rad + half * y2.w1_rad_s;
    let (ex2, ex3) = (at(y2.phi1_rad), at(phi3));
    let k2 = mesh.rhs_with_force(&y2, &b2, &s2, stage_force(&y2, ex2));
    let y3 = y.axpy(half, &k2);
    let k3 = mesh.rhs_with_force(&y3, &b2, &s2, stage_force(&y3, ex3));
    let y4 = y.axpy(h, &k3);
    // The end's angle as `rk4_update` forms it, stage 4's angle rate being y4's speed.
    let phi_end =
        y.phi1_rad + h / 6.0 * (k1.phi1_rad + 2.0 * k2.phi1_rad + 2.0 * k3.phi1_rad + y4.w1_rad_s);
    let (ex4, ex_end) = (at(y4.phi1_rad), at(phi_end));
    let k4 = mesh.rhs_with_force(&y4, &b4, &s4, stage_force(&y4, ex4));
    let end = y.rk4_update(h, [&k1, &k2, &k3, &k4]);
    debug_assert!(y3.phi1_rad == phi3 && end.phi1_rad == phi_end);
    (end, law.at(piece, &end, ex_end))
}

/// The support points at an RK4 step's start, middle and end (from `t` over `h` s, `half` =
/// h/2): asked of the inputs only with lateral degrees of freedom.
#[inline(always)]
fn supports_at<L: Translations>(
    inputs: &impl Inputs,
    t: f64,
    half: f64,
    h: f64,
) -> (SupportMotion, SupportMotion, SupportMotion) {
    if L::ON {
        (
            inputs.supports(t),
            inputs.supports(t + half),
            inputs.supports(t + h),
        )
    } else {
        (
            SupportMotion::FIXED,
            SupportMotion::FIXED,
            SupportMotion::FIXED,
        )
    }
}

/// The largest internal step: a time from the natural, damping and port rates, and a pinion
/// angle from the mesh period and the highest harmonic resolved.
#[derive(Debug, Clone, Copy)]
pub struct StepLimit {
    /// s
    time_s: f64,
    /// rad
    angle_rad: f64,
    /// 1/time_s, 1/s.
    per_s: f64,
    /// 1/angle_rad, 1/rad.
    per_rad: f64,
}

impl StepLimit {
    pub fn new(p: &Params) -> Self {
        let natural = p.step_fraction_natural * 2.0 * PI / p.natural_rate_max();
        // Heavy damping is a faster rate than the natural frequency: keep RK4 well inside its
        // stability region for it too.
        let damping_rate = p.damping_rate_max().max(p.port_damping_rate);
        let damped = if damping_rate > 0.0 {
            0.5 / damping_rate
        } else {
            f64::INFINITY
        };
        let port = if p.port_natural_rate > 0.0 {
            p.step_fraction_natural * 2.0 * PI / p.port_natural_rate
        } else {
            f64::INFINITY
        };
        // The mesh period's fraction, and HARMONIC_STEPS_MIN steps per period of the highest
        // harmonic resolved.
        let n = p.excitation.highest_resolved_harmonic();
        let fraction = if n > 0 {
            p.step_fraction_mesh
                .min(1.0 / (limits::HARMONIC_STEPS_MIN * n as f64))
        } else {
            p.step_fraction_mesh
        };
        let time_s = natural.min(damped).min(port);
        let angle_rad = fraction * 2.0 * PI / f64::from(p.excitation.z1);
        Self {
            time_s,
            angle_rad,
            per_s: 1.0 / time_s,
            per_rad: 1.0 / angle_rad,
        }
    }

    /// The largest internal step at pinion speed `w1` (rad/s), s.
    #[inline]
    pub fn at(&self, w1: f64) -> f64 {
        // At rest the angle bounds nothing (angle / 0 = ∞).
        self.time_s.min(self.angle_rad / w1.abs())
    }

    /// The number of equal internal steps that cover `span` s at pinion speed `w1` (rad/s)
    /// within the limit, ⌈span/limit⌉ (at least 1), without the divisions of [`Self::at`]:
    /// span·max(1/time, |w1|/angle).
    #[inline]
    pub fn steps(&self, span: f64, w1: f64) -> f64 {
        let per_s = self.per_s.max(w1.abs() * self.per_rad);
        ceil(span * per_s).max(1.0)
    }
}

/// The largest internal step at pinion speed `w1` (rad/s), s.
pub fn max_substep(mesh: &Mesh, w1: f64) -> f64 {
    StepLimit::new(mesh.p).at(w1)
}

/// Most transitions located within one internal step before it is accepted as it is.
const MAX_EVENTS_PER_SUBSTEP: usize = 16;

/// Integrates from `t` over `h` s under `law`, updating `y`, `region` and `stats` (seeded
/// with the state at `t`: [`StepStats::start`]), as internal steps no longer than the step
/// limit allows. Errors on a step that would need more than `max_substeps` internal steps,
/// before or while taking them, or on a state that becomes non-finite.
pub(crate) fn advance<W: MeshLaw, L: Translations>(
    law: &W,
    inputs: &impl Inputs,
    t: f64,
    h: f64,
    y: &mut State<L>,
    region: &mut W::Region,
    stats: &mut StepStats,
) -> Result<(), Error> {
    let p = law.mesh().p;
    let limit = StepLimit::new(p);
    let estimate = limit.steps(h, y.w1_rad_s);
    if estimate > p.max_substeps as f64 {
        return Err(Error::StepTooLong {
            step_s: h,
            estimate,
            max_substeps: p.max_substeps,
        });
    }
    let t_end = t + h;
    let mut now = t;
    // The last sample is the force at (now, y), which each internal step's first stage
    // needs: kept from the step before rather than evaluated again.
    let mut force = stats.window[2].1;
    let mut pieces = Pieces::default();
    while now < t_end {
        let remaining = t_end - now;
        let n = limit.steps(remaining, y.w1_rad_s);
        let dt = if n <= 1.0 { remaining } else { remaining / n };
        force = substep(law, &mut pieces, inputs, now, dt, y, region, force, stats);
        now = if n <= 1.0 { t_end } else { now + dt };
        stats.substeps += 1;
        if stats.substeps > p.max_substeps {
            return Err(Error::TooManySubsteps {
                max_substeps: p.max_substeps,
            });
        }
        if !y.is_finite() {
            return Err(Error::NonFinite {
                t_s: now,
                state: y.with(y.lateral.get()),
            });
        }
    }
    Ok(())
}

/// One internal step of `dt` s, split at every change of region inside it (the earliest of
/// those crossed, each located on the step from its start), from the mesh force `force` (N)
/// at (t, y) in `region`; returns the force at its end.
#[allow(clippy::too_many_arguments)]
fn substep<W: MeshLaw, L: Translations>(
    law: &W,
    pieces: &mut Pieces<W>,
    inputs: &impl Inputs,
    t: f64,
    dt: f64,
    y: &mut State<L>,
    region: &mut W::Region,
    mut force: f64,
    stats: &mut StepStats,
) -> f64 {
    let mut now = t;
    let mut left = dt;
    for _ in 0..MAX_EVENTS_PER_SUBSTEP {
        let piece = pieces.of(law, region);
        let (trial, end) = rk4_from(law, &piece, inputs, now, y, force, left);
        let mut first: Option<(f64, W::Event)> = None;
        let mut start: Option<W::At> = None;
        for e in law.crossed(region, &end) {
            let m0 = *start.get_or_insert_with(|| law.at(&piece, y, law.excitation(y.phi1_rad)));
            let theta = locate(
                W::crossing(&e, &m0),
                W::crossing(&e, &end),
                W::location(&e, &end),
                |th| {
                    let m = rk4_from(law, &piece, inputs, now, y, force, th * left).1;
                    W::crossing(&e, &m)
                },
            );
            if first.is_none_or(|(t0, _)| theta < t0) {
                first = Some((theta, e));
            }
        }
        let Some((theta, event)) = first else {
            account(stats, W::contact(region), left);
            *y = trial;
            *region = law.settled(*region, &end);
            let (force, dte) = W::force_dte(&end);
            stats.sample(now + left, force, dte, W::contact(region));
            return force;
        };
        let step = theta * left;
        let (at_event, m) = rk4_from(law, &piece, inputs, now, y, force, step);
        *y = at_event;
        account(stats, W::contact(region), step);
        now += step;
        left -= step;
        let (force_m, dte) = W::force_dte(&m);
        stats.sample(now, force_m, dte, W::contact(region));
        let before = *region;
        law.enter(region, event, &m);
        match W::transition(&before, region) {
            Some(Transition::ContactLoss) => stats.contact_losses += 1,
            Some(Transition::BackImpact) => stats.back_impacts += 1,
            None => {}
        }
        force = record(law, &pieces.of(law, region), stats, now, y, region);
        if left <= 1e-15 * dt {
            return force;
        }
    }
    // Chattering: accept the rest of the step as it comes.
    let piece = pieces.of(law, region);
    let (trial, end) = rk4_from(law, &piece, inputs, now, y, force, left);
    account(stats, W::contact(region), left);
    *y = trial;
    *region = law.classify(y, &end);
    record(law, &pieces.of(law, region), stats, now + left, y, region)
}

/// The piece of the region last asked for, kept while the region holds: a region lasts many
/// internal steps, and a piece costs the per-tooth look-ups of the pairs on the path.
struct Pieces<W: MeshLaw>(Option<(W::Region, W::Piece)>);

impl<W: MeshLaw> Default for Pieces<W> {
    fn default() -> Self {
        Self(None)
    }
}

impl<W: MeshLaw> Pieces<W> {
    #[inline]
    fn of(&mut self, law: &W, r: &W::Region) -> W::Piece {
        match &self.0 {
            Some((held, piece)) if held == r => *piece,
            _ => {
                let piece = law.piece(r);
                self.0 = Some((*r, piece));
                piece
            }
        }
    }
}

#[inline]
fn account(stats: &mut StepStats, region: Contact, dt: f64) {
    match region {
        Contact::Separated => stats.time_separated += dt,
        Contact::Back => stats.time_back += dt,
        Contact::Drive => {}
    }
}

/// Samples the state `y` in `region` (its piece `piece`) at `t`; returns its mesh force, N.
#[inline]
fn record<W: MeshLaw, L: Translations>(
    law: &W,
    piece: &W::Piece,
    stats: &mut StepStats,
    t: f64,
    y: &State<L>,
    region: &W::Region,
) -> f64 {
    let m = law.at(piece, y, law.excitation(y.phi1_rad));
    let (force, dte) = W::force_dte(&m);
    stats.sample(t, force, dte, W::contact(region));
    force
}

/// The fraction in [0, 1] of the step where a crossing function with `g(0) = g0`,
/// `g(1) = g1` (g1 past the boundary) is zero, by [`bracket`] under `how`: 0 if g0 is 0, the
/// graze fraction if g does not change sign.
#[inline]
fn locate(g0: f64, g1: f64, how: Location, g: impl Fn(f64) -> f64) -> f64 {
    if g0 == 0.0 {
        return 0.0;
    }
    if g0.signum() == g1.signum() {
        return how.graze;
    }
    bracket(0.0, g0, 1.0, g1, g, how.at_point, how.at_end)
}

/// The Illinois iteration on a bracket [a, b] with g(a) = `ga`, g(b) = `gb` of opposite signs:
/// returns the point reached once |g| ≤ `tol_at_point` there or the bracket is narrower than
/// 1e-12, the bracket's `b` end once |g| < `tol_at_end` after an update (or after 60
/// iterations).
#[inline]
fn bracket(
    mut a: f64,
    mut ga: f64,
    mut b: f64,
    mut gb: f64,
    g: impl Fn(f64) -> f64,
    tol_at_point: f64,
    tol_at_end: f64,
) -> f64 {
    let mut side = 0i8;
    for _ in 0..60 {
        let c = (a * gb - b * ga) / (gb - ga);
        let gc = g(c);
        if gc.abs() <= tol_at_point || (b - a) < 1e-12 {
            return c;
        }
        if gc.signum() == gb.signum() {
            b = c;
            gb = gc;
            if side == 1 {
                ga *= 0.5;
            }
            side = 1;
        } else {
            a = c;
            ga = gc;
            if side == -1 {
                gb *= 0.5;
            }
            side = -1;
        }
        if gc.abs() < tol_at_end {
            return b;
        }
    }
    b
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ParamsInput;

    /// Steps per mesh period at a pinion speed where the mesh bounds the step.
    fn steps_per_mesh_period(raw: &ParamsInput) -> f64 {
        let p = Params::new(raw).unwrap();
        let w1 = 5000.0;
        let mesh_period = 2.0 * PI / (f64::from(p.excitation.z1) * w1);
        mesh_period / StepLimit::new(&p).at(w1)
    }

    #[test]
    fn the_step_resolves_the_highest_harmonic_that_matters() {
        let k = 5e7;
        // No harmonics: 1/step_fraction_mesh steps per mesh period.
        let mut raw = ParamsInput::default();
        assert!((steps_per_mesh_period(&raw) - 50.0).abs() < 1e-9);
        // A TE sawtooth of 32 harmonics: 4 steps per period of the 32nd.
        raw.te_harmonics = 32;
        for n in 1..=32 {
            raw.te_sin_m[n - 1] = -1e-6 / n as f64;
        }
        assert!((steps_per_mesh_period(&raw) - 128.0).abs() < 1e-9);
        // 12 TE harmonics, and stiffness harmonics up to 32 of which only those up to 16 reach
        // 1e-3 of k_mean: the 16th sets the step.
        raw.te_harmonics = 12;
        raw.te_sin_m[12..].fill(0.0);
        raw.k_harmonics = 32;
        for n in 1..=32 {
            raw.k_cos_n_per_m[n - 1] = if n <= 16 { 2e-3 * k } else { 5e-4 * k };
        }
        assert!((steps_per_mesh_period(&raw) - 64.0).abs() < 1e-9);
    }
}
