//! The structure stepped in time: Kv of each mesh of a `[structure]` case from the nonlinear
//! mesh law (GearMesh's own, [`super::mesh_law`]: k(ψ), TE, backlash and contact loss) on the
//! shaft–bearing structure in its modes, where the frequency domain sees only the linearised
//! mesh.
//!
//! The structure's stiffness holds each mesh at its mean stiffness k̄ (what its modes are of),
//! so the mesh law enters as the difference P = F(δ + b, δ̇, ψ) − k̄·δ − c·δ̇ on the modal
//! equations  η̈r + 2ζrωr·η̇r + ωr²·ηr = −Σm p_mr·P_m,  with mesh m's stretch
//! δm = F0m/k̄m + Σr p_mr·ηr about the static state (F0 the static mesh force, p_mr = g_mᵀφr the
//! mesh's stretch per unit modal coordinate of the mass-normalised shape φr, b the half
//! backlash towards the loaded flank). Every gear turns at its nominal speed (the meshes'
//! phases ψ as the frequency domain takes them): the rigid-body rotation carries no mesh
//! stretch, and balanced constant torques leave it unforced. The mesh and the structure are
//! one system stepped by one RK4, so the stiff coupling of hub and mesh is exact at any step.
//!
//! The modes kept are those up to [`TimeSettings::mode_span`] times the highest harmonic that
//! excites (the mesh law itself keeps every harmonic); those above it respond quasi-statically,
//! as their flexibility between the meshes (the residual flexibility of a Craig–Bampton or
//! mode-acceleration reduction), which is what holds Kv at low speed where few modes are kept.
//! The step resolves the fastest kept mode. Each run starts from the static state and steps
//! windows of the train's common period until the extremes of every mesh's force repeat.
//!
//! Where the mesh stiffness is constant the law is linear in contact and this is the
//! frequency domain's steady response (`tests/tests/ev_gearbox_time_domain.rs`: within 5e-4
//! of Kv with the default span, 1e-4 with modes to 20×); with k(ψ) it adds the parametric
//! term the frequency domain linearises away, and where the flanks part, the contact loss.
//! The motor and the load are held by constant torques (the case's PI motor acts below the
//! structure's modes and is left out, as in the frequency domain).

use serde::Serialize;

use super::frequency::{FrequencyDomain, MeshExcitation, ModalBasis};
use super::plan_error;
use super::structure::Gearbox;
use super::MeteredPlan;
use crate::Error;
use gearmesh_model::{Contact, Mesh, Params, Rigid, State};

/// How the time domain truncates and steps.
#[derive(Debug, Clone, Copy)]
pub struct TimeSettings {
    /// Modes are kept up to this many times the highest exciting harmonic's frequency, 1.
    pub mode_span: f64,
    /// A harmonic excites if its force (k̄·E_n − K_n·δ0) is at least this fraction of the
    /// largest harmonic's, 1.
    pub harmonic_floor: f64,
    /// ω·h of the fastest kept mode, at most, rad.
    pub omega_step: f64,
    /// The extremes of a window repeat when each mesh's changes by less than this fraction
    /// of its static force, 1.
    pub tolerance: f64,
    /// Windows stepped at most before the run is reported unsettled, count.
    pub max_windows: usize,
}

impl Default for TimeSettings {
    fn default() -> Self {
        Self {
            mode_span: 6.0,
            harmonic_floor: 1e-2,
            omega_step: 0.3,
            tolerance: 1e-4,
            max_windows: 200,
        }
    }
}

/// Cycles of the slowest mesh that a window spans at least, 1.
const MIN_WINDOW_CYCLES: f64 = 20.0;

/// A rigid-body mode stretches a mesh if its participation exceeds this fraction of the
/// largest flexible mode's, 1.
const RIGID_STRETCH: f64 = 1e-6;

/// Every gear turns at its nominal speed, so a rigid-body mode must carry no mesh stretch
/// (it does not where every shaft the meshes reach turns with them).
fn rigid_modes_stretch_no_mesh(basis: &ModalBasis, plan: &MeteredPlan) -> Result<(), Error> {
    let flexible = |r: usize| basis.omega_rad_s[r] > 0.0;
    let largest = basis
        .participation
        .iter()
        .flat_map(|p| p.iter().enumerate().filter(|(r, _)| flexible(*r)))
        .fold(0.0_f64, |a, (_, &b)| a.max(b.abs()));
    for (m, p) in basis.participation.iter().enumerate() {
        if let Some(r) =
            (0..p.len()).find(|&r| !flexible(r) && p[r].abs() > RIGID_STRETCH * largest)
        {
            return Err(plan_error(vec![format!(
                "{}: rigid-body mode {r} of the structure stretches this mesh (a gear free to turn or move without the train), which the time domain, turning every gear at its nominal speed, cannot step; hold it with a bearing or a shaft",
                plan.meshes[m].component
            )]));
        }
    }
    Ok(())
}

/// One mesh on the structure.
struct LawMesh {
    name: String,
    params: Params,
    excitation: MeshExcitation,
    /// Its pinion's nominal speed per rad/s of the first mesh's pinion, 1.
    w1_per_w1: f64,
    /// Its pinion's angle at t = 0, rad.
    phi1_start_rad: f64,
}

/// Stretch by which a mesh's force is probed for its slope in a contact region, m (the law
/// is affine in the stretch there, so any probe gives its slope up to rounding).
const STRETCH_PROBE_M: f64 = 1e-6;

/// One mesh at one instant: the kept modes' stretch δr (m) and its rate (m/s), its pinion's
/// speed (rad/s) and angle (rad), k(ψ) and the TE there, and the contact region taken.
struct MeshAt {
    stretch: f64,
    rate: f64,
    w1: f64,
    phi1: f64,
    excitation: (f64, gearmesh_model::TeValue),
    region: Contact,
}

impl LawMesh {
    /// The law's state at `at` with the stretch `stretch` (m): the law's relative
    /// displacement holds the half backlash towards the loaded flank too.
    fn state(&self, at: &MeshAt, stretch: f64) -> State<Rigid> {
        State {
            phi1_rad: at.phi1,
            w1_rad_s: at.w1,
            q_m: stretch + self.params.backlash_half * self.excitation.static_force_n.signum(),
            q_rate_m_s: at.rate,
            lateral: Rigid,
        }
    }

    /// The contact region at `at` with the stretch `stretch`, m.
    fn region(&self, at: &MeshAt, stretch: f64) -> Contact {
        let law = Mesh { p: &self.params };
        law.classify(self.state(at, stretch).q_m - at.excitation.1.e)
    }

    /// P = F − k̄·δ − c·δ̇ by the law of `at`'s region with the stretch `stretch` (m), N.
    fn perturbation(&self, at: &MeshAt, stretch: f64) -> f64 {
        let law = Mesh { p: &self.params };
        let f = law
            .state_with(&self.state(at, stretch), at.region, at.excitation)
            .force;
        f - self.excitation.stiffness * stretch - self.params.damping * at.rate
    }
}

/// The time-domain Kv of one mesh at one speed.
#[derive(Debug, Clone, Serialize)]
pub struct TimeKv {
    pub mesh: String,
    pub speed_rpm: f64,
    pub kv: f64,
    pub max_force_n: f64,
    pub min_force_n: f64,
    /// Fraction of the last window with the loaded flank out of contact, 1.
    pub loss_fraction: f64,
    /// Modes kept, count; the step, s; windows stepped, count.
    pub modes: usize,
    pub step_s: f64,
    pub windows: usize,
    /// The extremes' change over the last window per static force, 1: below the tolerance
    /// when the run settled.
    pub change: f64,
    pub settled: bool,
}

/// The meshes of a structure case in time.
pub struct TimeDomain {
    basis: ModalBasis,
    meshes: Vec<LawMesh>,
    /// Each mesh's frequency as a multiple of the train's common one (None: not within
    /// [`super::frequency::MAX_COMMON_ORDER`]).
    orders: Option<Vec<u64>>,
    /// The highest harmonic of any mesh whose force reaches the settings' floor, 1.
    top_harmonic: usize,
    settings: TimeSettings,
}

impl TimeDomain {
    /// The structure `model` of `gearbox` (its 6-DOF model or the torsional-only
    /// restriction) in its modes `modes`, with `plan`'s meshes on it by their own law.
    pub fn on_structure(
        plan: &MeteredPlan,
        gearbox: &Gearbox,
        model: &gear_structure::Model,
        modes: &[gear_structure::Mode],
        settings: TimeSettings,
    ) -> Result<Self, Error> {
        let excitations = FrequencyDomain::structure_excitations(plan, gearbox, model)?;
        let basis = ModalBasis::of(model, modes, gearbox.modal_damping_ratio, &excitations);
        rigid_modes_stretch_no_mesh(&basis, plan)?;
        let w1 = plan.meshes[0].w1_rad_s;
        let mut meshes = Vec::new();
        for (m, excitation) in plan.meshes.iter().zip(excitations) {
            let params = super::mesh_law::params(plan, &m.component)?;
            if params.pair_law.is_some() {
                return Err(plan_error(vec![format!(
                    "{}: the structure's time domain steps the lumped mesh law; use --set mesh.law=lumped",
                    m.component
                )]));
            }
            // The structure holds the mesh at the linearised train's stiffness; on the lumped
            // law that is the law's own mean, which P's split relies on.
            let law_mean = params.excitation.stiffness.mean;
            if (law_mean - excitation.stiffness).abs() > 1e-9 * law_mean.abs() {
                return Err(plan_error(vec![format!(
                    "{}: the structure's mean mesh stiffness {} N/m is not the mesh law's {} N/m",
                    m.component, excitation.stiffness, law_mean
                )]));
            }
            let c = plan.component(&m.component).expect("a metered mesh");
            meshes.push(LawMesh {
                name: m.component.clone(),
                params,
                excitation,
                w1_per_w1: m.w1_rad_s / w1,
                phi1_start_rad: super::modal::pinion_start_angle(c),
            });
        }
        let hz: Vec<f64> = plan
            .meshes
            .iter()
            .map(|m| m.mesh_frequency_hz.abs())
            .collect();
        let orders = super::frequency::common_orders(&hz, super::frequency::MAX_COMMON_ORDER);
        Ok(Self {
            top_harmonic: highest_exciting_harmonic(&meshes, settings.harmonic_floor),
            basis,
            meshes,
            orders,
            settings,
        })
    }

    /// The modal equations with the first mesh's pinion at `w1` (rad/s): the flexible modes
    /// up to `cutoff` (rad/s) and the flexibility of those above it.
    fn stepped(&self, w1: f64, cutoff: f64) -> Stepped<'_> {
        let b = &self.basis;
        let kept: Vec<usize> = (0..b.omega_rad_s.len())
            .filter(|&r| b.omega_rad_s[r] > 0.0 && b.omega_rad_s[r] <= cutoff)
            .collect();
        let count = self.meshes.len();
        // The modes left out respond quasi-statically: their flexibility between the meshes,
        // Σr p_mr·p_m'r/ωr² over the modes above the cut-off (m/N).
        let residual = nalgebra::DMatrix::from_fn(count, count, |i, j| {
            (0..b.omega_rad_s.len())
                .filter(|&r| b.omega_rad_s[r] > cutoff)
                .map(|r| b.participation[i][r] * b.participation[j][r] / b.omega_rad_s[r].powi(2))
                .sum()
        });
        Stepped {
            meshes: &self.meshes,
            omega: kept.iter().map(|&r| b.omega_rad_s[r]).collect(),
            zeta: kept.iter().map(|&r| b.zeta[r]).collect(),
            part: b
                .participation
                .iter()
                .map(|p| kept.iter().map(|&r| p[r]).collect())
                .collect(),
            residual,
            w1,
        }
    }

    /// Kv of every mesh with the first mesh's pinion at `rpm`.
    pub fn kv_at(&self, rpm: f64) -> Result<Vec<TimeKv>, Error> {
        let w1 = rpm * std::f64::consts::PI / 30.0;
        let s = &self.settings;
        let mesh_hz: Vec<f64> = self
            .meshes
            .iter()
            .map(|m| (m.excitation.mesh_hz_per_w1 * w1).abs())
            .collect();
        let fastest = mesh_hz.iter().fold(0.0_f64, |a, &b| a.max(b));
        let slowest = mesh_hz.iter().fold(f64::INFINITY, |a, &b| a.min(b));
        if !(slowest > 0.0 && slowest.is_finite()) {
            return Err(Error::Usage(format!(
                "the structure's time domain needs a speed > 0 r/min, got {rpm}"
            )));
        }
        let top_harmonic_hz = fastest * self.top_harmonic as f64;
        let system = self.stepped(
            w1,
            2.0 * std::f64::consts::PI * s.mode_span * top_harmonic_hz,
        );
        // One window: the train's common period (or the slowest mesh's cycle), repeated to
        // MIN_WINDOW_CYCLES of the slowest mesh at least; the step resolves the fastest mode
        // kept, or the fastest mesh if it is faster.
        let common_s = match &self.orders {
            Some(o) => o[0] as f64 / mesh_hz[0],
            None => 1.0 / slowest,
        };
        let window_s = common_s * (MIN_WINDOW_CYCLES / (common_s * slowest)).ceil().max(1.0);
        let top = system
            .omega
            .last()
            .copied()
            .unwrap_or(0.0)
            .max(2.0 * std::f64::consts::PI * fastest);
        let steps = (window_s * top / s.omega_step).ceil() as usize;
        Ok(self.settle(&system, steps, window_s / steps as f64, rpm))
    }

    /// Steps `system` from the static state by windows of `steps` steps of `h` (s) until the
    /// extremes of every mesh's force repeat, or [`TimeSettings::max_windows`] have passed.
    fn settle(&self, system: &Stepped, steps: usize, h: f64, rpm: f64) -> Vec<TimeKv> {
        let s = &self.settings;
        let n = system.omega.len();
        let mut y = vec![0.0; 2 * n];
        let mut work = Work::new(2 * n, self.meshes.len());
        let loaded: Vec<Contact> = self
            .meshes
            .iter()
            .map(|m| match m.excitation.static_force_n < 0.0 {
                true => Contact::Back,
                false => Contact::Drive,
            })
            .collect();
        let mut t = 0.0;
        system.forces(t, &y, &mut work.at);
        let mut last: Option<Vec<(f64, f64)>> = None;
        let mut windows = 0;
        loop {
            windows += 1;
            let mut ext = vec![(f64::NEG_INFINITY, f64::INFINITY); self.meshes.len()];
            let mut lost = vec![0usize; self.meshes.len()];
            for _ in 0..steps {
                system.rk4(t, h, &mut y, &mut work);
                t += h;
                // The forces at the new state: sampled here, and the next step's first stage.
                system.forces(t, &y, &mut work.at);
                for m in 0..self.meshes.len() {
                    let f = work.at.force[m];
                    ext[m] = (ext[m].0.max(f), ext[m].1.min(f));
                    lost[m] += usize::from(work.at.contact[m] != loaded[m]);
                }
            }
            let change = last.as_ref().map_or(f64::INFINITY, |prev| {
                self.meshes
                    .iter()
                    .zip(prev.iter().zip(&ext))
                    .map(|(m, (a, b))| {
                        (a.0 - b.0).abs().max((a.1 - b.1).abs()) / m.excitation.static_force_n.abs()
                    })
                    .fold(0.0, f64::max)
            });
            let settled = change < s.tolerance;
            if settled || windows >= s.max_windows {
                return self
                    .meshes
                    .iter()
                    .zip(&ext)
                    .zip(&lost)
                    .map(|((m, &(hi, lo)), &lost)| TimeKv {
                        mesh: m.name.clone(),
                        speed_rpm: rpm,
                        kv: super::kv_meter::kv_on_loaded_flank(
                            hi,
                            lo,
                            m.excitation.static_force_n,
                        )
                        .0,
                        max_force_n: hi,
                        min_force_n: lo,
                        loss_fraction: lost as f64 / steps as f64,
                        modes: n,
                        step_s: h,
                        windows,
                        change,
                        settled,
                    })
                    .collect();
            }
            last = Some(ext);
        }
    }
}

/// The highest harmonic of any of `meshes` whose force (k̄·E_n − K_n·δ0) is at least `floor`
/// of the largest harmonic's, 1.
fn highest_exciting_harmonic(meshes: &[LawMesh], floor: f64) -> usize {
    let forces: Vec<Vec<f64>> = meshes
        .iter()
        .map(|m| {
            let x = &m.excitation;
            let delta0 = x.static_force_n / x.stiffness;
            (0..x.te.len().max(x.k.len()))
                .map(|n| {
                    let e = x.te.get(n).copied().unwrap_or_default();
                    let k = x.k.get(n).copied().unwrap_or_default();
                    (e * x.stiffness - k * delta0).norm()
                })
                .collect()
        })
        .collect();
    let largest = forces.iter().flatten().fold(0.0_f64, |a, &b| a.max(b));
    forces
        .iter()
        .filter_map(|f| f.iter().rposition(|&x| x >= floor * largest))
        .max()
        .map_or(1, |n| n + 1)
}

/// Each mesh's force (N), its part beyond the structure's linear mesh spring and damper
/// P = F − k̄·δ − c·δ̇ (N), and its contact, at one state.
struct MeshForces {
    force: Vec<f64>,
    perturbation: Vec<f64>,
    contact: Vec<Contact>,
}

/// Buffers of one run: the RK4 stages and the stage state.
struct Work {
    k: [Vec<f64>; 4],
    stage: Vec<f64>,
    at: MeshForces,
}

impl Work {
    fn new(dim: usize, meshes: usize) -> Self {
        Self {
            k: std::array::from_fn(|_| vec![0.0; dim]),
            stage: vec![0.0; dim],
            at: MeshForces {
                force: vec![0.0; meshes],
                perturbation: vec![0.0; meshes],
                contact: vec![Contact::Drive; meshes],
            },
        }
    }
}

/// The modal equations at one speed: y = [η, η̇] of the kept modes, each with its ωr
/// (rad/s), ζr (1) and each mesh's participation p_mr.
struct Stepped<'a> {
    meshes: &'a [LawMesh],
    omega: Vec<f64>,
    zeta: Vec<f64>,
    part: Vec<Vec<f64>>,
    /// The truncated modes' flexibility between the meshes, m/N.
    residual: nalgebra::DMatrix<f64>,
    /// The first mesh's pinion speed, rad/s.
    w1: f64,
}

impl Stepped<'_> {
    /// Each mesh's forces at time `t` (s) in the state `y`. The truncated modes add
    /// −R·P to the stretches, so P solves (I + diag(a)·R)·P = P(δr), a = ∂P/∂δ of each mesh's
    /// contact region (the law is affine in δ there), δr the kept modes' stretch; a region
    /// the corrected stretch leaves is taken again with the one it enters.
    fn forces(&self, t: f64, y: &[f64], out: &mut MeshForces) {
        let n = self.omega.len();
        let count = self.meshes.len();
        let mut at: Vec<MeshAt> = self
            .meshes
            .iter()
            .zip(&self.part)
            .map(|(mesh, p)| {
                let x = &mesh.excitation;
                let stretch = x.static_force_n / x.stiffness
                    + p.iter().zip(&y[..n]).map(|(a, b)| a * b).sum::<f64>();
                let rate = p.iter().zip(&y[n..]).map(|(a, b)| a * b).sum();
                let w1 = mesh.w1_per_w1 * self.w1;
                let phi1 = mesh.phi1_start_rad + w1 * t;
                MeshAt {
                    stretch,
                    rate,
                    w1,
                    phi1,
                    excitation: mesh.params.excitation.at(phi1),
                    region: Contact::Drive,
                }
            })
            .collect();
        for (m, a) in at.iter_mut().enumerate() {
            a.region = self.meshes[m].region(a, a.stretch);
        }
        let mut p = nalgebra::DVector::zeros(count);
        let mut shift = nalgebra::DVector::zeros(count);
        for _ in 0..=count {
            let (p0, slope): (Vec<f64>, Vec<f64>) = self
                .meshes
                .iter()
                .zip(&at)
                .map(|(mesh, a)| {
                    let p0 = mesh.perturbation(a, a.stretch);
                    let d = STRETCH_PROBE_M;
                    (p0, (mesh.perturbation(a, a.stretch + d) - p0) / d)
                })
                .unzip();
            let lhs = nalgebra::DMatrix::from_fn(count, count, |i, j| {
                f64::from(u8::from(i == j)) + slope[i] * self.residual[(i, j)]
            });
            p = lhs
                .lu()
                .solve(&nalgebra::DVector::from_vec(p0.clone()))
                .unwrap_or_else(|| nalgebra::DVector::from_vec(p0));
            shift = -(&self.residual * &p);
            let mut moved = false;
            for (m, a) in at.iter_mut().enumerate() {
                let region = self.meshes[m].region(a, a.stretch + shift[m]);
                moved |= region != a.region;
                a.region = region;
            }
            if !moved {
                break;
            }
        }
        for (m, (mesh, a)) in self.meshes.iter().zip(&at).enumerate() {
            let x = &mesh.excitation;
            let stretch = a.stretch + shift[m];
            out.perturbation[m] = p[m];
            out.force[m] = p[m] + x.stiffness * stretch + mesh.params.damping * a.rate;
            out.contact[m] = a.region;
        }
    }

    /// dy/dt at `t` into `dy`.
    fn rhs(&self, t: f64, y: &[f64], dy: &mut [f64], at: &mut MeshForces) {
        self.forces(t, y, at);
        self.accelerations(y, at, dy);
    }

    /// dy/dt into `dy` in the state `y` with the meshes' forces `at` there.
    fn accelerations(&self, y: &[f64], at: &MeshForces, dy: &mut [f64]) {
        let n = self.omega.len();
        for r in 0..n {
            let (eta, v) = (y[r], y[n + r]);
            let load: f64 = self
                .part
                .iter()
                .zip(&at.perturbation)
                .map(|(p, f)| p[r] * f)
                .sum();
            dy[r] = v;
            dy[n + r] = -2.0 * self.zeta[r] * self.omega[r] * v
                - self.omega[r] * self.omega[r] * eta
                - load;
        }
    }

    /// One classical RK4 step of `h` (s) from `t`, `work.at` holding the forces at (t, y)
    /// (its first stage's, which the caller has already evaluated); after it, the forces of
    /// the last stage.
    fn rk4(&self, t: f64, h: f64, y: &mut [f64], work: &mut Work) {
        let Work { k, stage, at } = work;
        let [k1, k2, k3, k4] = k;
        self.accelerations(y, at, k1);
        for i in 0..y.len() {
            stage[i] = y[i] + 0.5 * h * k1[i];
        }
        self.rhs(t + 0.5 * h, stage, k2, at);
        for i in 0..y.len() {
            stage[i] = y[i] + 0.5 * h * k2[i];
        }
        self.rhs(t + 0.5 * h, stage, k3, at);
        for i in 0..y.len() {
            stage[i] = y[i] + h * k3[i];
        }
        self.rhs(t + h, stage, k4, at);
        for i in 0..y.len() {
            y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
    }
}
