//! Kv in the frequency domain: the steady response of the linearised train (mean mesh
//! stiffnesses, viscous mesh and shaft damping, prescribed motions held) to each mesh's
//! excitation harmonics through its frequency response, the frequency-domain method of the
//! multibody-gearbox seed — many times faster than time stepping, and blind to what only a
//! nonlinear or time-varying model shows (contact loss, parametric resonances, one mesh
//! exciting another's mode through the time-varying stiffness).
//!
//! Mesh m's force is F = k(ψ)·(δ − e) + c·(δ̇ − ė) with δ the stretch along its line of action.
//! Linearised about the static deflection δ0 = F0/k_mean, harmonic n of the excitation at n·ωm
//! enters as the force g·[(k_mean + i·nωm·c)·E_n − K_n·δ0] on the train, E_n = te_cos[n] −
//! i·te_sin[n] and K_n = k_cos[n] − i·k_sin[n] (so that Re(X·e^{inψ}) is the series' term);
//! the dynamic mesh force follows from the response.
//!
//! Every mesh's harmonics are phase-locked to the train's rotation: with rigid gears mesh s's
//! phase is ψs = z1s·φ1s(0) + ωs·t, and the mesh frequencies of a train of whole tooth counts
//! are whole multiples Ns·Ω of one common frequency Ω (the train's mesh-frequency greatest
//! common divisor: one revolution of the intermediate shaft in a two-stage reduction). Each
//! mesh's force is then the coherent sum F(τ) = F0 + Σs gs(ψs(0) + Ns·τ) of every source's
//! periodic contribution gs (its harmonics summed as complex amplitudes with their phases, so
//! harmonics of two meshes at one frequency add as phasors), and its extremes are those of
//! this real signal over the common period τ ∈ [0, 2π). Where the common period exceeds
//! [`MAX_COMMON_ORDER`] cycles of the fastest mesh (or the frequencies are not commensurate),
//! the relative phases come within 2π/max Ns of every value, and the extremes are the sums of
//! each contribution's own. Runouts and pitch deviations (not mesh-periodic) are left out.

use nalgebra::{Complex, DMatrix, DVector};
use serde::Serialize;

use super::modal::LinearTrain;
use cosim_engine::plan::Value;

use super::plan_error;
use super::MeteredPlan;
use crate::Error;
use model_description::gearmesh as g;

/// One mesh's excitation, from its component's start values.
#[derive(Debug, Clone)]
pub(super) struct MeshExcitation {
    /// Its line of action in the free degrees of freedom: stretch = g·φ, m/rad.
    pub(super) g: DVector<f64>,
    /// Mean stiffness N/m and damping N·s/m.
    pub(super) stiffness: f64,
    pub(super) damping: f64,
    pub(super) static_force_n: f64,
    /// Mesh frequency per rad/s of the first mesh's pinion, Hz·s/rad.
    pub(super) mesh_hz_per_w1: f64,
    /// Its mesh phase z1·φ1 at t = 0, rad (the pinion's start angle in the plan).
    pub(super) phase_rad: f64,
    /// E_n, m, and K_n, N/m, n = 1….
    pub(super) te: Vec<Complex<f64>>,
    pub(super) k: Vec<Complex<f64>>,
}

/// A structure in its undamped modes: mode r's natural angular frequency ωr (rad/s), its
/// damping ratio ζr (1), and each mesh's stretch per unit modal coordinate of the
/// mass-normalised shape, g_mᵀφr (m/(kg^½·m)).
#[derive(Debug, Clone)]
pub(super) struct ModalBasis {
    pub(super) omega_rad_s: Vec<f64>,
    pub(super) zeta: Vec<f64>,
    pub(super) participation: Vec<Vec<f64>>,
}

impl ModalBasis {
    /// The modes `modes` of `model` with the meshes `meshes` on them: each mode damped by
    /// the case's modal damping ratio, else by the diagonal of the element dampers in modal
    /// coordinates, ζr = φrᵀCφr/(2ωr) for a mass-normalised φr (the usual proportional
    /// approximation: the meshes' and bearings' dampers are not proportional).
    pub(super) fn of(
        model: &gear_structure::Model,
        modes: &[gear_structure::Mode],
        modal_damping_ratio: Option<f64>,
        meshes: &[MeshExcitation],
    ) -> Self {
        let (mut omega_rad_s, mut zeta) = (Vec::new(), Vec::new());
        let mut participation = vec![Vec::new(); meshes.len()];
        for mode in modes {
            let phi = DVector::from_column_slice(&mode.shape);
            let phi = &phi / (phi.dot(&(&model.mass * &phi))).sqrt();
            let w = 2.0 * std::f64::consts::PI * mode.frequency_hz;
            omega_rad_s.push(w);
            zeta.push(match modal_damping_ratio {
                _ if w == 0.0 => 0.0,
                Some(z) => z,
                None => phi.dot(&(&model.damping * &phi)) / (2.0 * w),
            });
            for (p, m) in participation.iter_mut().zip(meshes) {
                p.push(m.g.dot(&phi));
            }
        }
        Self {
            omega_rad_s,
            zeta,
            participation,
        }
    }
}

/// The largest multiple of the common frequency that the coherent sum samples over one common
/// period (512 samples per cycle of the fastest mesh): beyond it the extremes are the sums of
/// each contribution's own (see the module's documentation), 1.
pub const MAX_COMMON_ORDER: u64 = 1024;

/// The relative distance of an excitation harmonic from a mode's natural frequency within
/// which it resonates there ([`FrequencyDomain::dominant_mode`]), at least; 1.
const RESONANCE_BAND: f64 = 0.05;

/// Samples per cycle of the fastest mesh over the common period, 1.
const SAMPLES: usize = 512;

/// Samples per cycle of one mesh's tabulated contribution gs(ψ), interpolated linearly, 1.
const TABLE: usize = 2 * SAMPLES;

/// Relative tolerance within which a ratio of two mesh frequencies is a fraction, 1.
const RATIO_TOLERANCE: f64 = 1e-9;

pub(crate) fn gcd(a: u64, b: u64) -> u64 {
    if b == 0 {
        a
    } else {
        gcd(b, a % b)
    }
}

/// The fraction p/q nearest `x` > 0 with q ≤ `max_q` (continued fractions), if it is within
/// [`RATIO_TOLERANCE`] of `x`.
fn fraction(x: f64, max_q: u64) -> Option<(u64, u64)> {
    let (mut p0, mut q0, mut p1, mut q1) = (0u64, 1u64, 1u64, 0u64);
    let mut r = x;
    for _ in 0..64 {
        let a = r.floor();
        if a > 1e12 {
            break;
        }
        let a = a as u64;
        let (p2, q2) = (
            a.checked_mul(p1)?.checked_add(p0)?,
            a.checked_mul(q1)?.checked_add(q0)?,
        );
        if q2 > max_q {
            break;
        }
        (p0, q0, p1, q1) = (p1, q1, p2, q2);
        if (x - p1 as f64 / q1 as f64).abs() <= RATIO_TOLERANCE * x {
            return Some((p1, q1));
        }
        let frac = r - a as f64;
        if frac <= 0.0 {
            break;
        }
        r = 1.0 / frac;
    }
    None
}

/// Each frequency of `hz` (all > 0) as a whole multiple Ns of their greatest common divisor,
/// if every Ns ≤ `max`; None if they are not commensurate within it.
pub(crate) fn common_orders(hz: &[f64], max: u64) -> Option<Vec<u64>> {
    let first = *hz.first()?;
    let fractions: Vec<(u64, u64)> = hz
        .iter()
        .map(|&f| fraction(f / first, max))
        .collect::<Option<_>>()?;
    let mut lcm = 1u64;
    for &(_, q) in &fractions {
        lcm = (lcm / gcd(lcm, q)).checked_mul(q)?;
    }
    let orders: Vec<u64> = fractions
        .iter()
        .map(|&(p, q)| p.checked_mul(lcm / q))
        .collect::<Option<_>>()?;
    let common = orders.iter().fold(0, |g, &n| gcd(g, n));
    let orders: Vec<u64> = orders.iter().map(|n| n / common).collect();
    (orders.iter().all(|&n| (1..=max).contains(&n))).then_some(orders)
}

/// gs(ψ) = Σn Re(A_n·e^{inψ}) of the harmonics `a` (n = 1…) on [`TABLE`] points of a cycle.
fn tabulate(a: &[Complex<f64>], unit: &[Complex<f64>]) -> Vec<f64> {
    (0..TABLE)
        .map(|j| {
            a.iter()
                .enumerate()
                .map(|(n, x)| (x * unit[((n + 1) * j) % TABLE]).re)
                .sum()
        })
        .collect()
}

/// Adds the tabulated g at the phase positions `start` + j·`step` (in table points, `step` ≥ 0),
/// linearly interpolated, to `sum[j]` for every j.
fn add_sampled(g: &[f64], start: f64, step: f64, sum: &mut [f64]) {
    let table = TABLE as f64;
    let mut pos = start.rem_euclid(table);
    for x in sum.iter_mut() {
        // pos < TABLE; a round-off up to it wraps to 0.
        let i = (pos as usize).min(TABLE - 1);
        let t = pos - i as f64;
        *x += g[i] * (1.0 - t) + g[(i + 1) % TABLE] * t;
        pos += step;
        if pos >= table {
            pos -= table;
        }
    }
}

/// The frequency-domain Kv of every mesh of a plan, at any speed.
pub struct FrequencyDomain {
    dynamics: Dynamics,
    meshes: Vec<MeshExcitation>,
    names: Vec<String>,
    /// Each mesh's frequency as a whole multiple of the train's common frequency (see the
    /// module's documentation), or None if there is none within [`MAX_COMMON_ORDER`].
    orders: Option<Vec<u64>>,
    /// e^{2πij/TABLE}, j < [`TABLE`].
    unit: Vec<Complex<f64>>,
}

/// Harmonic n of one mesh's excitation: at n·ωm (rad/s), its TE E_n (m), the force it puts on
/// the train along the mesh's line of action, q = (k_mean + i·nωm·c)·E_n − K_n·δ0 (N), and the
/// stiffness variation's own force K_n·δ0 in the spring (N).
struct Harmonic {
    n: u32,
    omega: f64,
    e: Complex<f64>,
    q: Complex<f64>,
    stiffness_force: Complex<f64>,
}

/// How the train responds to a force on a mesh's line of action.
enum Dynamics {
    /// The linearised train's stiffness N·m/rad, damping N·m·s/rad and inertias kg·m² on its
    /// free degrees of freedom (prescribed motions held), from which Z(ω) = K + iωC − ω²M is
    /// solved at each frequency.
    Full {
        stiffness: DMatrix<f64>,
        damping: DMatrix<f64>,
        inertia: DVector<f64>,
    },
    /// A structure in its undamped modes, each with a damping ratio.
    Modal(ModalBasis),
}

/// The frequency-domain result of one mesh at one speed.
#[derive(Debug, Clone, Serialize)]
pub struct FrequencyKv {
    pub mesh: String,
    pub speed_rpm: f64,
    pub kv: f64,
    pub max_force_n: f64,
    pub min_force_n: f64,
}

/// X_n = cos[n] − i·sin[n] of the start values of the arrays `cos` and `sin` (so that
/// Re(X_n·e^{inψ}) is the series' term), as many as are set.
fn harmonics(
    start: &std::collections::BTreeMap<String, Value>,
    cos: model_description::VarRef,
    sin: model_description::VarRef,
) -> Vec<Complex<f64>> {
    let get = |array: model_description::VarRef, i: u32| match start
        .get(&g::VARIABLES[array.index].element_name(i))
    {
        Some(Value::Real(x)) => Some(*x),
        _ => None,
    };
    (0..cos.count)
        .map_while(|i| match (get(cos, i), get(sin, i)) {
            (None, None) => None,
            (c, s) => Some(Complex::new(c.unwrap_or(0.0), -s.unwrap_or(0.0))),
        })
        .collect()
}

fn mesh_names(plan: &MeteredPlan) -> Vec<String> {
    plan.meshes.iter().map(|m| m.component.clone()).collect()
}

impl FrequencyDomain {
    /// The linearised train and the meshes' excitations of `plan`.
    pub fn of(plan: &MeteredPlan) -> Result<Self, Error> {
        let (train, first, free) = LinearTrain::metered(plan)?;
        let n = free.len();
        let direction = |s: &crate::analysis::modal::Spring| LinearTrain::direction(s, &free);
        let (mut stiffness, mut damping) = (DMatrix::zeros(n, n), DMatrix::zeros(n, n));
        for s in &train.springs {
            let g = direction(s);
            stiffness += &g * g.transpose() * s.stiffness;
            damping += &g * g.transpose() * s.damping;
        }
        let meshes = Self::excitations(plan, &train, first.w1_rad_s, &free)?;
        let inertia = DVector::from_iterator(n, free.iter().map(|&d| train.inertia_kg_m2[d]));
        Ok(Self::new(
            mesh_names(plan),
            Dynamics::Full {
                stiffness,
                damping,
                inertia,
            },
            meshes,
        ))
    }

    /// The structure `model` (the gearbox's, or its torsional-only restriction) in its
    /// undamped modes `modes` ([`gear_structure::Model::modes`]), with the excitations of
    /// `plan`'s meshes on it, damped as [`ModalBasis::of`] says.
    pub fn on_structure(
        plan: &MeteredPlan,
        gearbox: &super::structure::Gearbox,
        model: &gear_structure::Model,
        modes: &[gear_structure::Mode],
    ) -> Result<Self, Error> {
        let meshes = Self::structure_excitations(plan, gearbox, model)?;
        Ok(Self::new(
            mesh_names(plan),
            Dynamics::Modal(ModalBasis::of(
                model,
                modes,
                gearbox.modal_damping_ratio,
                &meshes,
            )),
            meshes,
        ))
    }

    /// Each metered mesh's excitation with its line of action on the structure `model`
    /// ([`super::structure::Gearbox::transverse_directions`]).
    pub(super) fn structure_excitations(
        plan: &MeteredPlan,
        gearbox: &super::structure::Gearbox,
        model: &gear_structure::Model,
    ) -> Result<Vec<MeshExcitation>, Error> {
        let (train, first, free) = LinearTrain::metered(plan)?;
        let mut meshes = Self::excitations(plan, &train, first.w1_rad_s, &free)?;
        for (m, g) in meshes.iter_mut().zip(gearbox.transverse_directions(model)) {
            m.g = g;
        }
        Ok(meshes)
    }

    /// Each metered mesh's excitation from its component's start values, its line of action
    /// on the train's free degrees of freedom `free`.
    fn excitations(
        plan: &MeteredPlan,
        train: &LinearTrain,
        w1_rad_s: f64,
        free: &[usize],
    ) -> Result<Vec<MeshExcitation>, Error> {
        let direction = |s: &crate::analysis::modal::Spring| LinearTrain::direction(s, free);
        let mut meshes = Vec::new();
        for m in &plan.meshes {
            let c = plan
                .component(&m.component)
                .ok_or_else(|| plan_error(vec![format!("no component {}", m.component)]))?;
            let spring = train.mesh_spring(&m.component).ok_or_else(|| {
                plan_error(vec![format!("{}: not a mesh of the train", m.component)])
            })?;
            if !(spring.stiffness.is_finite() && spring.stiffness > 0.0) {
                return Err(plan_error(vec![format!(
                    "{}: the linearised mean mesh stiffness is {} N/m at the static mesh force {:.2} N; the frequency domain needs a positive one",
                    m.component, spring.stiffness, m.static_force_n
                )]));
            }
            let phi1_start = crate::analysis::modal::pinion_start_angle(c);
            meshes.push(MeshExcitation {
                g: direction(spring),
                phase_rad: f64::from(m.z1) * phi1_start,
                stiffness: spring.stiffness,
                damping: spring.damping,
                static_force_n: m.static_force_n,
                mesh_hz_per_w1: m.mesh_frequency_hz / w1_rad_s,
                te: harmonics(&c.start, g::TE_COS, g::TE_SIN),
                k: harmonics(&c.start, g::K_COS, g::K_SIN),
            });
        }
        Ok(meshes)
    }

    fn new(names: Vec<String>, dynamics: Dynamics, meshes: Vec<MeshExcitation>) -> Self {
        let hz: Vec<f64> = meshes.iter().map(|m| m.mesh_hz_per_w1.abs()).collect();
        let orders = if hz.iter().all(|&f| f > 0.0 && f.is_finite()) {
            common_orders(&hz, MAX_COMMON_ORDER)
        } else {
            None
        };
        Self {
            orders,
            unit: (0..TABLE)
                .map(|j| {
                    Complex::from_polar(1.0, 2.0 * std::f64::consts::PI * j as f64 / TABLE as f64)
                })
                .collect(),
            dynamics,
            names,
            meshes,
        }
    }

    /// The complex amplitude of every mesh's dynamic force for a force `g·q` on mesh `src`'s
    /// line of action at ω (rad/s) with the excitation `e` (m) in that mesh's spring.
    fn response(
        &self,
        src: usize,
        omega: f64,
        q: Complex<f64>,
        e: Complex<f64>,
    ) -> Vec<Complex<f64>> {
        let i = Complex::new(0.0, 1.0);
        let stretches: Vec<Complex<f64>> = match &self.dynamics {
            Dynamics::Full {
                stiffness,
                damping,
                inertia,
            } => {
                let complex = |m: &DMatrix<f64>| m.map(Complex::from);
                let z = complex(stiffness) + complex(damping) * (i * omega)
                    - DMatrix::from_diagonal(&inertia.map(|j| Complex::from(omega * omega * j)));
                let rhs = self.meshes[src].g.map(|x| q * x);
                let n = rhs.len();
                let phi = z.lu().solve(&rhs).unwrap_or_else(|| DVector::zeros(n));
                self.meshes
                    .iter()
                    .map(|mesh| mesh.g.map(Complex::from).dot(&phi))
                    .collect()
            }
            Dynamics::Modal(ModalBasis {
                omega_rad_s,
                zeta,
                participation,
            }) => {
                // Each mode's receptance 1/(ωr² − ω² + 2iζrωrω) times the two meshes'
                // participations.
                let receptance: Vec<Complex<f64>> = omega_rad_s
                    .iter()
                    .zip(zeta)
                    .zip(&participation[src])
                    .map(|((&w, &z), &p)| {
                        q * p / Complex::new(w * w - omega * omega, 2.0 * z * w * omega)
                    })
                    .collect();
                participation
                    .iter()
                    .map(|pm| pm.iter().zip(&receptance).map(|(&a, &r)| r * a).sum())
                    .collect()
            }
        };
        self.meshes
            .iter()
            .zip(stretches)
            .enumerate()
            .map(|(m, (mesh, stretch))| {
                let own = if m == src { e } else { Complex::from(0.0) };
                (Complex::from(mesh.stiffness) + i * omega * mesh.damping) * (stretch - own)
            })
            .collect()
    }

    /// Mesh `src`'s excitation harmonics with the first mesh's pinion at `w1` (rad/s), n = 1
    /// up to the longer of its TE and stiffness series.
    fn harmonics(&self, src: usize, w1: f64) -> impl Iterator<Item = Harmonic> + '_ {
        let mesh = &self.meshes[src];
        let i = Complex::new(0.0, 1.0);
        let delta0 = mesh.static_force_n / mesh.stiffness;
        let wm = 2.0 * std::f64::consts::PI * mesh.mesh_hz_per_w1 * w1;
        (1..=mesh.te.len().max(mesh.k.len())).map(move |n| {
            let e = mesh.te.get(n - 1).copied().unwrap_or_default();
            let kn = mesh.k.get(n - 1).copied().unwrap_or_default();
            let omega = n as f64 * wm;
            Harmonic {
                n: n as u32,
                omega,
                e,
                q: (Complex::from(mesh.stiffness) + i * omega * mesh.damping) * e - kn * delta0,
                stiffness_force: kn * delta0,
            }
        })
    }

    /// On a structure (modal coordinates): the mode whose resonance adds most to mesh `m`'s
    /// dynamic force (beyond the mode's static share) with the first mesh's pinion at `rpm`,
    /// over every harmonic of every mesh's excitation: (mode index in the structure's modes,
    /// the exciting mesh, its harmonic); None on the linearised train.
    pub fn dominant_mode(&self, m: usize, rpm: f64) -> Option<(usize, usize, u32)> {
        let Dynamics::Modal(ModalBasis {
            omega_rad_s,
            zeta,
            participation,
        }) = &self.dynamics
        else {
            return None;
        };
        let w1 = rpm * std::f64::consts::PI / 30.0;
        let mut best: Option<(bool, f64, usize, usize, u32)> = None;
        for src in 0..self.meshes.len() {
            for Harmonic { n, omega, q, .. } in self.harmonics(src, w1) {
                for r in 0..omega_rad_s.len() {
                    let (w, z) = (omega_rad_s[r], zeta[r]);
                    if w == 0.0 {
                        continue;
                    }
                    // A peak is a resonance: only a harmonic within the mode's band (its
                    // half-power width, at least RESONANCE_BAND) makes one there; among those
                    // the largest contribution, else what a mode adds beyond its static share
                    // (a mode far above the excitation, the mesh's own, carries the
                    // quasi-static deflection and makes no peak).
                    let d = Complex::new(w * w - omega * omega, 2.0 * z * w * omega).norm();
                    let term = (participation[m][r] * participation[src][r] * q).norm();
                    let resonant = (omega / w - 1.0).abs() <= (2.0 * z).max(RESONANCE_BAND);
                    let size = if resonant {
                        term / d
                    } else {
                        term * (1.0 / d - 1.0 / (w * w))
                    };
                    if best.is_none_or(|b| (b.0, b.1) < (resonant, size)) {
                        best = Some((resonant, size, r, src, n));
                    }
                }
            }
        }
        best.map(|(_, _, r, src, n)| (r, src, n))
    }

    /// Kv of every mesh with the first mesh's pinion at `rpm`.
    pub fn kv_at(&self, rpm: f64) -> Vec<FrequencyKv> {
        let w1 = rpm * std::f64::consts::PI / 30.0;
        let count = self.meshes.len();
        // part[m][s][n]: mesh m's force harmonic n + 1 from mesh s's excitation, as a complex
        // amplitude on mesh s's phase ψs.
        let mut part: Vec<Vec<Vec<Complex<f64>>>> = vec![vec![Vec::new(); count]; count];
        for (src, _) in self.meshes.iter().enumerate() {
            for h in self.harmonics(src, w1) {
                let f = self.response(src, h.omega, h.q, h.e);
                for (m, fm) in f.into_iter().enumerate() {
                    // The stiffness variation's own force K_n·δ0 adds to the spring's.
                    let own = if m == src {
                        h.stiffness_force
                    } else {
                        Complex::from(0.0)
                    };
                    part[m][src].push(fm + own);
                }
            }
        }
        self.meshes
            .iter()
            .enumerate()
            .map(|(m, mesh)| {
                let f0 = mesh.static_force_n;
                let tables: Vec<Vec<f64>> =
                    part[m].iter().map(|a| tabulate(a, &self.unit)).collect();
                let (hi, lo) = self.extremes(&tables);
                let (hi, lo) = (f0 + hi, f0 + lo);
                FrequencyKv {
                    mesh: self.names[m].clone(),
                    speed_rpm: rpm,
                    kv: crate::analysis::kv_meter::kv_on_loaded_flank(hi, lo, f0).0,
                    max_force_n: hi,
                    min_force_n: lo,
                }
            })
            .collect()
    }

    /// The largest and smallest of Σs gs(ψs(0) + Ns·τ) over the common period (the
    /// contributions `tables`, one per mesh s), or of each gs's own if the train has no common
    /// period within [`MAX_COMMON_ORDER`], N.
    fn extremes(&self, tables: &[Vec<f64>]) -> (f64, f64) {
        let Some(orders) = &self.orders else {
            return tables.iter().fold((0.0, 0.0), |(hi, lo), g| {
                let (h, l) = g
                    .iter()
                    .fold((f64::NEG_INFINITY, f64::INFINITY), |(h, l), &x| {
                        (h.max(x), l.min(x))
                    });
                (hi + h, lo + l)
            });
        };
        let fastest = orders.iter().copied().max().unwrap_or(1);
        let samples = SAMPLES * fastest as usize;
        // Table points per sample for each mesh, and its start phase in table points.
        let step: Vec<f64> = orders
            .iter()
            .map(|&n| n as f64 * TABLE as f64 / samples as f64)
            .collect();
        let start: Vec<f64> = self
            .meshes
            .iter()
            .map(|x| x.phase_rad / (2.0 * std::f64::consts::PI) * TABLE as f64)
            .collect();
        let mut sum = vec![0.0; samples];
        for (s, g) in tables.iter().enumerate() {
            add_sampled(g, start[s], step[s], &mut sum);
        }
        let (mut hi, mut lo) = (f64::NEG_INFINITY, f64::INFINITY);
        for &f in &sum {
            hi = hi.max(f);
            lo = lo.min(f);
        }
        (hi, lo)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mesh_frequencies_are_multiples_of_the_common_one() {
        // The EV gearbox: 22/65 then a 27-tooth pinion: 22 and 22·27/65 input orders.
        assert_eq!(
            common_orders(&[22.0, 22.0 * 27.0 / 65.0], MAX_COMMON_ORDER),
            Some(vec![65, 27])
        );
        // 30/70 then 50/75: 30 and 30·50/70.
        assert_eq!(
            common_orders(&[30.0, 30.0 * 50.0 / 70.0], MAX_COMMON_ORDER),
            Some(vec![7, 5])
        );
        assert_eq!(common_orders(&[18_200.0], MAX_COMMON_ORDER), Some(vec![1]));
        // Incommensurate within the limit.
        assert_eq!(
            common_orders(&[1.0, std::f64::consts::SQRT_2], MAX_COMMON_ORDER),
            None
        );
        assert_eq!(
            common_orders(&[1.0, 1.0 + 1.0 / 2053.0], MAX_COMMON_ORDER),
            None
        );
    }

    /// The structure's modal path and the train's full solve are one response where the
    /// damping is proportional (C = βK: ζr = βωr/2): a two-mass train on a mesh spring and two
    /// grounding springs, a TE harmonic and a stiffness harmonic, agree to round-off.
    #[test]
    fn modal_and_full_responses_agree_with_proportional_damping() {
        let (m1, m2, k, k1, k2, beta) = (0.8, 2.5, 3e8, 1e7, 4e7, 2e-6);
        let stiffness = DMatrix::from_row_slice(2, 2, &[k + k1, -k, -k, k + k2]);
        let inertia = DVector::from_column_slice(&[m1, m2]);
        let excitation = |g: DVector<f64>| MeshExcitation {
            g,
            stiffness: k,
            damping: beta * k,
            static_force_n: 2000.0,
            mesh_hz_per_w1: 20.0 / (2.0 * std::f64::consts::PI),
            phase_rad: 0.3,
            te: vec![Complex::new(1e-6, -0.4e-6)],
            k: vec![Complex::new(0.05 * k, 0.0), Complex::new(0.0, -0.02 * k)],
        };
        let full = FrequencyDomain::new(
            vec!["mesh".into()],
            Dynamics::Full {
                damping: &stiffness * beta,
                stiffness: stiffness.clone(),
                inertia: inertia.clone(),
            },
            vec![excitation(DVector::from_column_slice(&[1.0, -1.0]))],
        );
        // Modes of M^-1/2 K M^-1/2, shapes M-normalised: φ = M^-1/2 ψ.
        let root = inertia.map(|m| 1.0 / m.sqrt());
        let a = DMatrix::from_diagonal(&root) * &stiffness * DMatrix::from_diagonal(&root);
        let eigen = a.symmetric_eigen();
        let g = DVector::from_column_slice(&[1.0, -1.0]);
        let (mut omega, mut zeta, mut part) = (Vec::new(), Vec::new(), Vec::new());
        for r in 0..2 {
            let w = eigen.eigenvalues[r].sqrt();
            let phi = eigen.eigenvectors.column(r).component_mul(&root);
            omega.push(w);
            zeta.push(beta * w / 2.0);
            part.push(g.dot(&phi));
        }
        let modal = FrequencyDomain::new(
            vec!["mesh".into()],
            Dynamics::Modal(ModalBasis {
                omega_rad_s: omega,
                zeta,
                participation: vec![part],
            }),
            vec![excitation(g)],
        );
        for rpm in [3000.0, 25_000.0, 41_000.0, 90_000.0] {
            let (f, m) = (&full.kv_at(rpm)[0], &modal.kv_at(rpm)[0]);
            assert!(f.kv > 1.0 + 1e-4, "{rpm}: {f:?}");
            for (x, y) in [
                (f.kv, m.kv),
                (f.max_force_n, m.max_force_n),
                (f.min_force_n, m.min_force_n),
            ] {
                assert!(
                    (x - y).abs() <= 1e-9 * x.abs(),
                    "{rpm} r/min: full {x}, modal {y}"
                );
            }
        }
    }

    #[test]
    fn the_tabulated_contribution_is_the_series() {
        let unit: Vec<Complex<f64>> = (0..TABLE)
            .map(|j| Complex::from_polar(1.0, 2.0 * std::f64::consts::PI * j as f64 / TABLE as f64))
            .collect();
        let a = [Complex::new(1.0, -0.5), Complex::new(0.0, 0.25)];
        let g = tabulate(&a, &unit);
        // From ψ = −0.7 rad on in steps of 0.37 rad, three times round the cycle.
        let (psi0, dpsi) = (-0.7, 0.37);
        let per_rad = TABLE as f64 / (2.0 * std::f64::consts::PI);
        let mut sum = vec![0.0; 52];
        add_sampled(&g, psi0 * per_rad, dpsi * per_rad, &mut sum);
        for (j, x) in sum.iter().enumerate() {
            let psi = psi0 + dpsi * j as f64;
            let exact = (a[0] * Complex::from_polar(1.0, psi)).re
                + (a[1] * Complex::from_polar(1.0, 2.0 * psi)).re;
            // Linear interpolation: within (Δψ)²/8 = 4.7e-6 of the largest second derivative,
            // |a1| + 4·|a2| = 2.1.
            assert!((x - exact).abs() < 3e-5, "{psi}: {x} vs {exact}");
        }
    }
}
