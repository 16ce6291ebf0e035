//! Parameters, state and contact region together: the start state, one communication step,
//! and the quantities an FMU reports.

use serde::{Deserialize, Serialize};

use crate::integrator::{advance, Inputs, PairLaw, StepStats};
use crate::pairs::{PairOutputs, PairRegion};
use crate::state::{FullState, Rigid};
use crate::{Boundary, Contact, Error, Mesh, Params, State, SupportMotion};

/// How the run starts.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Start {
    /// Pinion angle, rad.
    pub phi1_rad: f64,
    /// Pinion speed, rad/s.
    pub w1_rad_s: f64,
    /// Gear angle, rad (ignored when `in_equilibrium`).
    pub phi2_rad: f64,
    /// Gear speed, rad/s (ignored when `in_equilibrium`).
    pub w2_rad_s: f64,
    /// Start at the static deflection under the driving torque at the start phase, the pair
    /// turning rigidly with the angular momentum of rotation at `w1_rad_s`.
    pub in_equilibrium: bool,
}

impl Default for Start {
    /// GearMesh.fmu's start values: at rest at angle 0, in equilibrium.
    fn default() -> Self {
        Self {
            phi1_rad: 0.0,
            w1_rad_s: 0.0,
            phi2_rad: 0.0,
            w2_rad_s: 0.0,
            in_equilibrium: true,
        }
    }
}

/// The gear pair: parameters (fixed), state and the contact region whose law applies.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct GearPair {
    pub params: Params,
    /// The state, translations included (0 with rigid bearings).
    pub state: FullState,
    /// The lumped law's region; with the pair law, the one `pairs` corresponds to.
    pub region: Contact,
    /// The pair law's region (unused by the lumped law).
    #[serde(default)]
    pub pairs: PairRegion,
}

/// The instantaneous quantities at the end of a step, and the step's statistics.
#[derive(Debug, Clone, Copy)]
pub struct Outputs {
    /// rad
    pub phi1: f64,
    /// rad/s
    pub w1: f64,
    /// Gear angle in the driven sense, rad.
    pub phi2: f64,
    /// Gear speed in the driven sense, rad/s.
    pub w2: f64,
    /// Mesh force F, N.
    pub mesh_force: f64,
    /// Dynamic TE x = q − e, m.
    pub dte: f64,
    /// dx/dt, m/s.
    pub dte_rate: f64,
    /// k(ψ), N/m (pair law: Σ_j k_pair(σ_j) over the pairs on the path).
    pub mesh_stiffness: f64,
    /// Static TE e, m (pair law: e(φ1) without the per-tooth deviations, which act per pair).
    pub te: f64,
    /// ψ = z1·φ1, rad.
    pub mesh_phase: f64,
    /// Per-pair quantities of the pair law (None: the lumped law).
    pub pairs: Option<PairOutputs>,
    /// Time-averaged F over the step (F itself for a step of 0 s), N.
    pub mesh_force_mean: f64,
    /// Torque the pinion's port shaft delivers to the pinion, N·m (0 without one).
    pub shaft1_torque: f64,
    /// Torque the gear delivers into its port shaft, N·m (0 without one).
    pub shaft2_torque: f64,
    /// The gears' translations and their rates (0 without lateral degrees of freedom).
    pub lateral: crate::Lateral,
    /// The force each gear exerts on its bearing, [gear][x, y], N (0 without lateral degrees
    /// of freedom).
    pub bearing_forces: [[f64; 2]; 2],
    /// Friction force on the gear's flank across the line of action (+x), N.
    pub friction_force: f64,
    /// Axial mesh force F·tan βb of a helical pair, N (0 for spur).
    pub axial_force: f64,
    pub region: Contact,
    pub stats: StepStats,
}

impl GearPair {
    /// The pair at the start under the boundary `b` then (the equilibrium start deflects the
    /// mesh by the driving torque: the torque input plus the pinion shaft's). Errors on a
    /// non-finite start state.
    pub fn start(params: Params, start: &Start, b: &Boundary) -> Result<Self, Error> {
        Self::start_on(params, start, b, &SupportMotion::FIXED)
    }

    /// [`Self::start`] with the bearings' supports at `supports` (lateral degrees of freedom).
    pub fn start_on(
        params: Params,
        start: &Start,
        b: &Boundary,
        supports: &SupportMotion,
    ) -> Result<Self, Error> {
        let p = &params;
        let phi1 = start.phi1_rad;
        let w1 = start.w1_rad_s;
        let tau1_n_m = b.tau1_nm
            + p.shaft1
                .torque(b.phi1_drive_rad - phi1, b.w1_drive_rad_s - w1);
        let (k, te) = p.excitation.at(phi1);
        let (w1, q, q_rate) = if start.in_equilibrium {
            // The static deflection under the driving torque at the start phase, with no
            // relative motion other than following the TE: q̇ = de/dt. That relative speed is
            // shared between the gears so that the pair's angular momentum is that of rigid
            // rotation at w1_start (else a steep TE flank at the start phase would shift the
            // free pair's mean speed).
            let force = tau1_n_m / p.rb1;
            let b = p.backlash_half;
            let x = if let Some(pm) = &p.pair_law {
                pm.static_deflection(pm.cycles(phi1), force, b)
            } else if force > 0.0 {
                b + force / k
            } else if force < 0.0 {
                -b + force / k
            } else {
                0.0
            };
            // Solve rb1·ω1 − rb2·ω2 = de/dφ1·ω1 and J1·ω1 + J2·ω2·rb1/rb2 = (J1 + J2·(rb1/rb2)²)·w1_start.
            let r = p.rb1 / p.rb2;
            let momentum = (p.j1 + p.j2 * r * r) * w1;
            let w1_split = momentum / (p.j1 + p.j2 * r * (r - te.de / p.rb2));
            (w1_split, x + te.e, te.de * w1_split)
        } else {
            let (phi2, w2) = (start.phi2_rad, start.w2_rad_s);
            (w1, p.rb1 * phi1 - p.rb2 * phi2, p.rb1 * w1 - p.rb2 * w2)
        };
        // On their bearings the gears start where the static mesh force (and the friction
        // at the start phase) puts them; q is the mesh deflection whatever they translate.
        let lateral = match &p.supports {
            Some(s) if start.in_equilibrium => {
                let force = tau1_n_m / p.rb1;
                let friction = p
                    .friction
                    .map_or(0.0, |f| f.loads(force, phi1, w1).friction_force_n);
                s.statics(supports, force, friction)
            }
            _ => crate::Lateral::default(),
        };
        let state = State {
            phi1_rad: phi1,
            w1_rad_s: w1,
            q_m: q,
            q_rate_m_s: q_rate,
            lateral,
        };
        if !state.is_finite() {
            return Err(Error::NonFiniteStart { state });
        }
        let mesh = Mesh { p };
        let m = mesh.state(&state, Contact::Drive);
        let (region, pairs) = match &p.pair_law {
            Some(pm) => {
                let r = pm.classify(p, &state, te);
                (r.contact(), r)
            }
            None => (mesh.classify_moving(m.x, m.x_rate), PairRegion::default()),
        };
        Ok(Self {
            params,
            state,
            region,
            pairs,
        })
    }

    /// Statistics seeded with the current state at time `t` (s).
    pub fn stats_now(&self, t: f64) -> StepStats {
        let p = &self.params;
        if let Some(pm) = &p.pair_law {
            let te = p.excitation.at(self.state.phi1_rad).1;
            let m = pm.state(&pm.piece(&self.pairs, p), p, &self.state, te);
            return StepStats::start(t, m.force, m.x, self.pairs.contact());
        }
        let m = Mesh { p }.state(&self.state, self.region);
        StepStats::start(t, m.force, m.x, self.region)
    }

    /// Integrates from `t` over `h` s under `inputs`; the state is left unchanged on error.
    pub fn step(&mut self, inputs: &impl Inputs, t: f64, h: f64) -> Result<StepStats, Error> {
        if self.params.supports.is_some() {
            let mut y = self.state;
            let stats = self.advance(inputs, t, h, &mut y)?;
            self.state = y;
            Ok(stats)
        } else {
            // Rigid bearings: the integrator steps the state without translations.
            let mut y = self.state.with(Rigid);
            let stats = self.advance(inputs, t, h, &mut y)?;
            self.state = y.with(crate::Lateral::default());
            Ok(stats)
        }
    }

    /// The step of [`Self::step`] on the state `y` (with or without translations); the
    /// regions are updated on success.
    fn advance<L: crate::state::Translations>(
        &mut self,
        inputs: &impl Inputs,
        t: f64,
        h: f64,
        y: &mut State<L>,
    ) -> Result<StepStats, Error> {
        let mesh = Mesh { p: &self.params };
        let mut stats = self.stats_now(t);
        let mut region = self.region;
        if let Some(pm) = &self.params.pair_law {
            let mut pairs = self.pairs;
            let law = PairLaw { mesh, pm };
            advance(&law, inputs, t, h, y, &mut pairs, &mut stats)?;
            if let Some(law) = &pm.impact {
                // The step was sized for penetrations up to penetration_max: a deeper pair
                // means the step limit no longer holds.
                let te = self.params.excitation.at(y.phi1_rad).1;
                let m = pm.state(&pm.piece(&pairs, &self.params), &self.params, y, te);
                let deepest = m.gap[..usize::from(pairs.on_path)]
                    .iter()
                    .chain(&m.back_gap[..usize::from(pairs.on_path)])
                    .fold(0.0_f64, |a, &g| a.max(g));
                if deepest > law.penetration_max_m {
                    return Err(Error::TooDeep {
                        depth_m: deepest,
                        t_s: t + h,
                        max_m: law.penetration_max_m,
                    });
                }
            }
            self.pairs = pairs;
            region = pairs.contact();
        } else {
            advance(&mesh, inputs, t, h, y, &mut region, &mut stats)?;
        }
        self.region = region;
        Ok(stats)
    }

    /// The outputs after a step of `h` s (0 at the start) with statistics `stats`, the
    /// boundary being `b` at the step's end.
    pub fn outputs(&self, stats: &StepStats, h: f64, b: &Boundary) -> Outputs {
        self.outputs_on(stats, h, b, &SupportMotion::FIXED)
    }

    /// [`Self::outputs`] with the bearings' supports at `supports` then.
    pub fn outputs_on(
        &self,
        stats: &StepStats,
        h: f64,
        b: &Boundary,
        supports: &SupportMotion,
    ) -> Outputs {
        let p = &self.params;
        let mesh = Mesh { p };
        let mut m = mesh.state(&self.state, self.region);
        let pairs = p.pair_law.as_ref().map(|pm| {
            let pm_state = pm.state(&pm.piece(&self.pairs, p), p, &self.state, m.te);
            m.k = pm_state.k_path;
            m.x = pm_state.x;
            m.x_rate = pm_state.x_rate;
            m.force = pm_state.force;
            PairOutputs::new(self.pairs, &pm_state)
        });
        let (tau1, tau2) = mesh.torques(&self.state, b);
        let y = &self.state;
        let (phi1, w1) = (y.phi1_rad, y.w1_rad_s);
        Outputs {
            phi1,
            w1,
            phi2: y.phi2_rad(p.rb1, p.rb2),
            w2: y.w2_rad_s(p.rb1, p.rb2),
            mesh_force: m.force,
            dte: m.x,
            dte_rate: m.x_rate,
            mesh_stiffness: m.k,
            te: m.te.e,
            mesh_phase: f64::from(p.excitation.z1) * phi1,
            mesh_force_mean: if h > 0.0 {
                stats.force_mean(h)
            } else {
                m.force
            },
            shaft1_torque: tau1 - b.tau1_nm,
            shaft2_torque: tau2 - b.tau2_nm,
            lateral: y.lateral,
            bearing_forces: p
                .supports
                .map_or([[0.0; 2]; 2], |s| s.bearing_forces(&y.lateral, supports)),
            friction_force: p
                .friction
                .map_or(0.0, |f| f.loads(m.force, phi1, w1).friction_force_n),
            axial_force: m.force * p.tan_helix_base,
            region: self.region,
            pairs,
            stats: *stats,
        }
    }
}
