//! Floquet stability of the linearised train with its time-varying mesh stiffness: the
//! parametric resonances a time-marched sweep can step over.
//!
//! About its static state the train is M·q̈ + C·q̇ + K(t)·q = 0 on its free degrees of freedom,
//! K(t) = K0 + Σm km(um(t))·gm·gmᵀ: K0 every spring but the meshes (shafts, bearings, the
//! speed controller as a spring to its reference), gm a mesh's line of action and km(u) its
//! stiffness over the mesh cycle ([`crate::analysis::modal::mesh_stiffness_cycle`]: the loaded pairs'
//! tangent on the pair law, the Fourier series otherwise), um = phase + fm·t. K(t) is periodic
//! with the train's common period T (one mesh period for a pair). The monodromy matrix Φ(T)
//! (the state after T from each unit initial state, by RK4) has the Floquet multipliers μ as
//! eigenvalues: the train is stable where every |μ| < 1, and a multiplier beyond 1 grows as
//! |μ|^(t/T) — a parametric resonance (fm ≈ 2·fe/n for the mesh mode fe, its principal one at
//! n = 1). Excitation (TE, the static deflection's variation) is a forcing and does not enter.
//! A linear analysis: contact loss, which bounds a parametric response in the real mesh, is
//! left out.

use nalgebra::{Complex, DMatrix, DVector, SymmetricEigen};
use serde::Serialize;

use super::modal::{mesh_stiffness_cycle, LinearTrain};
use super::plan_error;
use super::MeteredPlan;
use crate::Error;

/// Fewest RK4 steps per cycle of the fastest mesh: the stiffness table's resolution
/// ([`crate::analysis::modal::CYCLE_SAMPLES`]).
pub const MIN_STEPS_PER_MESH_CYCLE: usize = crate::analysis::modal::CYCLE_SAMPLES;

/// Largest ω·h of an RK4 step for the train's fastest mode (its stability limit is 2.8;
/// 0.5 keeps the multipliers' modulus to about 1e-5 for the fastest mode).
pub const MAX_OMEGA_H: f64 = 0.5;

/// Most RK4 steps over one common period: a train whose period needs more is refused.
pub const MAX_STEPS: usize = 2_000_000;

/// The largest multiple of the common frequency a mesh may be (meshes further apart are not
/// commensurate enough for one period of the whole train).
pub const MAX_COMMON_ORDER: u64 = 256;

/// One mesh of a [`PeriodicTrain`].
#[derive(Debug, Clone)]
pub struct PeriodicMesh {
    pub name: String,
    /// Its line of action on the free degrees of freedom: stretch = g·q, m/rad (m/m for a
    /// translation).
    pub g: DVector<f64>,
    /// Its stiffness at the midpoints of [`crate::analysis::modal::CYCLE_SAMPLES`] roll positions over
    /// one mesh cycle, N/m.
    pub cycle_n_per_m: Vec<f64>,
    /// Its mesh frequency per rad/s of the first mesh's pinion, Hz·s/rad.
    pub mesh_hz_per_w1: f64,
    /// Its roll position at t = 0, mesh cycles.
    pub phase_cycles: f64,
}

impl PeriodicMesh {
    /// The stiffness at roll position `u` (cycles), interpolated linearly and periodically
    /// between the samples, N/m.
    fn at(&self, u: f64) -> f64 {
        let n = self.cycle_n_per_m.len();
        let p = (u.rem_euclid(1.0)) * n as f64 - 0.5;
        let i = p.floor();
        let f = p - i;
        let i = (i as i64).rem_euclid(n as i64) as usize;
        self.cycle_n_per_m[i] * (1.0 - f) + self.cycle_n_per_m[(i + 1) % n] * f
    }
}

/// The linearised train with periodic mesh stiffnesses.
#[derive(Debug, Clone)]
pub struct PeriodicTrain {
    /// kg·m² or kg per free degree of freedom.
    inertia: DVector<f64>,
    /// N·m·s/rad (all dampers: meshes, shafts, bearings, the controller).
    damping: DMatrix<f64>,
    /// N·m/rad: every spring but the meshes.
    fixed_stiffness: DMatrix<f64>,
    meshes: Vec<PeriodicMesh>,
    /// Each mesh's frequency as a multiple of the common frequency.
    orders: Vec<u64>,
    /// The fastest rate of the train with every mesh at its stiffest, rad/s: bounds the step.
    fastest_rad_s: f64,
}

/// The Floquet multipliers at one speed.
#[derive(Debug, Clone, Serialize)]
pub struct Floquet {
    /// First mesh's pinion speed, r/min.
    pub speed_rpm: f64,
    /// The common period, s.
    pub period_s: f64,
    /// |μ| of every multiplier, largest first.
    pub moduli: Vec<f64>,
    /// The largest |μ|: the train is stable below 1.
    pub max_modulus: f64,
    /// ln(max |μ|)/T: the growth (> 0) or decay (< 0) rate of the least stable solution, 1/s.
    pub growth_rate_per_s: f64,
    /// RK4 steps taken over the period.
    pub steps: usize,
}

/// |μ| of every eigenvalue of the monodromy matrix `monodromy` (its Floquet multipliers),
/// largest first.
pub(crate) fn moduli(monodromy: DMatrix<f64>) -> Result<Vec<f64>, Error> {
    let eigenvalues: Vec<Complex<f64>> =
        nalgebra::linalg::Schur::try_new(monodromy, 1e-14, 100_000)
            .ok_or_else(|| {
                plan_error(vec![
                    "the Floquet multipliers: the eigenvalue iteration did not converge".into(),
                ])
            })?
            .complex_eigenvalues()
            .iter()
            .copied()
            .collect();
    let mut moduli: Vec<f64> = eigenvalues.iter().map(|l| l.norm()).collect();
    moduli.sort_by(|a, b| b.total_cmp(a));
    Ok(moduli)
}

impl Floquet {
    pub fn stable(&self) -> bool {
        self.max_modulus < 1.0
    }
}

impl PeriodicTrain {
    /// A train from its matrices on the free degrees of freedom and its meshes.
    pub fn new(
        inertia: DVector<f64>,
        damping: DMatrix<f64>,
        fixed_stiffness: DMatrix<f64>,
        meshes: Vec<PeriodicMesh>,
    ) -> Result<Self, Error> {
        let n = inertia.len();
        if n == 0 || meshes.is_empty() {
            return Err(plan_error(vec![
                "the Floquet analysis needs a free degree of freedom and a mesh".into(),
            ]));
        }
        if let Some(m) = meshes.iter().find(|m| {
            m.cycle_n_per_m.len() < 2
                || m.cycle_n_per_m.iter().any(|k| !k.is_finite())
                || !(m.mesh_hz_per_w1.is_finite() && m.mesh_hz_per_w1 != 0.0)
        }) {
            return Err(plan_error(vec![format!(
                "{}: its stiffness over the mesh cycle or its mesh frequency is not usable for the Floquet analysis",
                m.name
            )]));
        }
        let hz: Vec<f64> = meshes.iter().map(|m| m.mesh_hz_per_w1.abs()).collect();
        let orders = crate::analysis::frequency::common_orders(&hz, MAX_COMMON_ORDER).ok_or_else(|| {
            plan_error(vec![format!(
                "the meshes' frequencies are not whole multiples (up to {MAX_COMMON_ORDER}) of one common frequency: the train's stiffness has no common period to analyse"
            )])
        })?;
        let mut stiffest = fixed_stiffness.clone();
        for m in &meshes {
            let k = m.cycle_n_per_m.iter().cloned().fold(0.0, f64::max);
            stiffest += &m.g * m.g.transpose() * k;
        }
        let scaled = |x: &DMatrix<f64>| {
            DMatrix::from_fn(n, n, |i, j| x[(i, j)] / (inertia[i] * inertia[j]).sqrt())
        };
        let fastest_stiffness = SymmetricEigen::new(scaled(&stiffest))
            .eigenvalues
            .iter()
            .cloned()
            .fold(0.0, f64::max)
            .sqrt();
        let fastest_damping = (0..n)
            .map(|i| damping[(i, i)].abs() / inertia[i])
            .fold(0.0, f64::max);
        Ok(Self {
            fastest_rad_s: fastest_stiffness.max(fastest_damping),
            inertia,
            damping,
            fixed_stiffness,
            meshes,
            orders,
        })
    }

    /// The train of `plan` linearised about its static state, with the speed controller and
    /// a speed-proportional load (as [`LinearTrain::decays`] takes them).
    pub fn of(plan: &MeteredPlan) -> Result<Self, Error> {
        let (train, first, free) = LinearTrain::metered(plan)?;
        let n = free.len();
        let direction = |s: &crate::analysis::modal::Spring| LinearTrain::direction(s, &free);
        let mesh_springs: Vec<Option<&str>> = train
            .springs
            .iter()
            .map(|s| {
                plan.meshes
                    .iter()
                    .find(|m| train.mesh_spring(&m.component) == Some(s))
                    .map(|m| m.component.as_str())
            })
            .collect();
        let (mut fixed, mut damping) = (DMatrix::zeros(n, n), DMatrix::zeros(n, n));
        for (s, mesh) in train.springs.iter().zip(&mesh_springs) {
            let g = direction(s);
            damping += &g * g.transpose() * s.damping;
            if mesh.is_none() {
                fixed += &g * g.transpose() * s.stiffness;
            }
        }
        for s in &train.grounds {
            let g = direction(s);
            damping += &g * g.transpose() * s.damping;
            fixed += &g * g.transpose() * s.stiffness;
        }
        let mut meshes = Vec::new();
        for m in &plan.meshes {
            let spring = train.mesh_spring(&m.component).ok_or_else(|| {
                plan_error(vec![format!("{}: not a mesh of the train", m.component)])
            })?;
            let c = plan
                .component(&m.component)
                .ok_or_else(|| plan_error(vec![format!("no component {}", m.component)]))?;
            let phi1_start = crate::analysis::modal::pinion_start_angle(c);
            meshes.push(PeriodicMesh {
                name: m.component.clone(),
                g: direction(spring),
                cycle_n_per_m: mesh_stiffness_cycle(plan, &m.component)?,
                mesh_hz_per_w1: m.mesh_frequency_hz / first.w1_rad_s,
                phase_cycles: f64::from(m.z1) * phi1_start / (2.0 * std::f64::consts::PI),
            });
        }
        let inertia = DVector::from_iterator(n, free.iter().map(|&d| train.inertia_kg_m2[d]));
        Self::new(inertia, damping, fixed, meshes)
    }

    /// The meshes, in plan order.
    pub fn meshes(&self) -> &[PeriodicMesh] {
        &self.meshes
    }

    /// The Floquet multipliers with the first mesh's pinion at `w1_rad_s` (≠ 0).
    pub fn at(&self, w1_rad_s: f64) -> Result<Floquet, Error> {
        if !(w1_rad_s.is_finite() && w1_rad_s != 0.0) {
            return Err(plan_error(vec![format!(
                "the Floquet analysis needs a pinion speed ≠ 0, not {w1_rad_s} rad/s"
            )]));
        }
        let n = self.inertia.len();
        let f1 = (self.meshes[0].mesh_hz_per_w1 * w1_rad_s).abs();
        let period = self.orders[0] as f64 / f1;
        let f_max = self
            .meshes
            .iter()
            .map(|m| (m.mesh_hz_per_w1 * w1_rad_s).abs())
            .fold(0.0, f64::max);
        let h_max = (1.0 / (f_max * MIN_STEPS_PER_MESH_CYCLE as f64))
            .min(MAX_OMEGA_H / self.fastest_rad_s.max(f64::MIN_POSITIVE));
        let steps_f = (period / h_max).ceil();
        if steps_f > MAX_STEPS as f64 {
            return Err(plan_error(vec![format!(
                "the common period {period:.3e} s needs {steps_f:.3e} RK4 steps, more than {MAX_STEPS}"
            )]));
        }
        let steps = steps_f as usize;
        let h = period / steps as f64;
        // The state (q, v) of the 2n unit initial states, as two n × 2n blocks.
        let mut q = DMatrix::<f64>::zeros(n, 2 * n);
        let mut v = DMatrix::<f64>::zeros(n, 2 * n);
        for i in 0..n {
            q[(i, i)] = 1.0;
            v[(i, n + i)] = 1.0;
        }
        let inv_m = self.inertia.map(|m| 1.0 / m);
        let accel = |t: f64, q: &DMatrix<f64>, v: &DMatrix<f64>| -> DMatrix<f64> {
            let mut f = &self.fixed_stiffness * q + &self.damping * v;
            for m in &self.meshes {
                let k = m.at(m.phase_cycles + m.mesh_hz_per_w1 * w1_rad_s * t);
                let stretch = m.g.transpose() * q;
                f += &m.g * stretch * k;
            }
            for (i, s) in inv_m.iter().enumerate() {
                f.row_mut(i).scale_mut(-s);
            }
            f
        };
        for step in 0..steps {
            let t = step as f64 * h;
            let a1 = accel(t, &q, &v);
            let (q2, v2) = (&q + &v * (0.5 * h), &v + &a1 * (0.5 * h));
            let a2 = accel(t + 0.5 * h, &q2, &v2);
            let (q3, v3) = (&q + &v2 * (0.5 * h), &v + &a2 * (0.5 * h));
            let a3 = accel(t + 0.5 * h, &q3, &v3);
            let (q4, v4) = (&q + &v3 * h, &v + &a3 * h);
            let a4 = accel(t + h, &q4, &v4);
            q += (&v + &v2 * 2.0 + &v3 * 2.0 + &v4) * (h / 6.0);
            v += (&a1 + &a2 * 2.0 + &a3 * 2.0 + &a4) * (h / 6.0);
        }
        let mut monodromy = DMatrix::<f64>::zeros(2 * n, 2 * n);
        monodromy.view_mut((0, 0), (n, 2 * n)).copy_from(&q);
        monodromy.view_mut((n, 0), (n, 2 * n)).copy_from(&v);
        let moduli = moduli(monodromy)?;
        let max_modulus = moduli[0];
        Ok(Floquet {
            speed_rpm: w1_rad_s * 30.0 / std::f64::consts::PI,
            period_s: period,
            moduli,
            max_modulus,
            growth_rate_per_s: max_modulus.ln() / period,
            steps,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// x'' + 2ζ·x' + (δ + ε·cos t)·x = 0 (Mathieu's equation, damped) as a one-mesh train:
    /// unit mass, the mesh's stiffness ε·cos(2πu) with one mesh cycle per 2π s at w1 = 1.
    fn mathieu(delta: f64, eps: f64, zeta: f64) -> Floquet {
        let samples = crate::analysis::modal::CYCLE_SAMPLES;
        let cycle = (0..samples)
            .map(|i| eps * (2.0 * PI * (i as f64 + 0.5) / samples as f64).cos())
            .collect();
        let train = PeriodicTrain::new(
            DVector::from_element(1, 1.0),
            DMatrix::from_element(1, 1, 2.0 * zeta),
            DMatrix::from_element(1, 1, delta),
            vec![PeriodicMesh {
                name: "mathieu".into(),
                g: DVector::from_element(1, 1.0),
                cycle_n_per_m: cycle,
                mesh_hz_per_w1: 1.0 / (2.0 * PI),
                phase_cycles: 0.0,
            }],
        )
        .unwrap();
        train.at(1.0).unwrap()
    }

    /// The δ at which stability changes between `stable` and `unstable` (bisection).
    fn boundary(mut stable: f64, mut unstable: f64, eps: f64) -> f64 {
        assert!(mathieu(stable, eps, 0.0).max_modulus < 1.0 + 1e-9);
        assert!(mathieu(unstable, eps, 0.0).max_modulus > 1.0 + 1e-6);
        for _ in 0..30 {
            let mid = 0.5 * (stable + unstable);
            if mathieu(mid, eps, 0.0).max_modulus > 1.0 + 1e-7 {
                unstable = mid;
            } else {
                stable = mid;
            }
        }
        0.5 * (stable + unstable)
    }

    #[test]
    fn the_first_two_mathieu_tongues_have_their_known_transition_curves() {
        // δ = 1/4 ± ε/2 − ε²/8 ∓ ε³/32 and δ = 1 − ε²/12 + 5ε⁴/3456, 1 + 5ε²/12 − 763ε⁴/3456
        // (the transition curves b1, a1, b2, a2 of y'' + (a − 2q·cos 2s)·y = 0 with a = 4δ,
        // q = −2ε; Abramowitz & Stegun 20.2.25).
        let eps: f64 = 0.1;
        let first_lower = 0.25 - eps / 2.0 - eps * eps / 8.0 + eps.powi(3) / 32.0;
        let first_upper = 0.25 + eps / 2.0 - eps * eps / 8.0 - eps.powi(3) / 32.0;
        assert!((boundary(0.15, 0.25, eps) - first_lower).abs() < 1e-5);
        assert!((boundary(0.35, 0.25, eps) - first_upper).abs() < 1e-5);
        let second_lower = 1.0 - eps * eps / 12.0 + 5.0 * eps.powi(4) / 3456.0;
        let second_upper = 1.0 + 5.0 * eps * eps / 12.0 - 763.0 * eps.powi(4) / 3456.0;
        assert!((boundary(0.99, 1.0015, eps) - second_lower).abs() < 1e-5);
        assert!((boundary(1.01, 1.0015, eps) - second_upper).abs() < 1e-5);
    }

    #[test]
    fn a_damped_oscillator_decays_by_its_closed_form_multipliers() {
        // Constant stiffness: μ = exp(λT) for the roots λ of λ² + 2ζλ + δ = 0.
        for (delta, zeta) in [(0.25, 0.02), (1.0, 0.1), (3.0, 0.05)] {
            // A damper 2ζ on a unit mass: λ = −ζ ± i·√(δ − ζ²), T = 2π.
            let f = mathieu(delta, 0.0, zeta);
            let expected = (-zeta * 2.0 * PI).exp();
            for m in &f.moduli {
                assert!(
                    (m - expected).abs() < 1e-7,
                    "{delta} {zeta}: {m} vs {expected}"
                );
            }
            assert!(f.stable());
            assert!((f.growth_rate_per_s + zeta).abs() < 1e-7);
        }
    }

    #[test]
    fn damping_closes_the_principal_tongue() {
        // At the centre of the undamped tongue (δ = 1/4, ε = 0.1) the solution grows as
        // e^(σt), σ = ε/2 to first order; a damper 2ζ takes ζ off it, so ζ > σ closes it.
        let undamped = mathieu(0.25, 0.1, 0.0);
        assert!(!undamped.stable());
        assert!((undamped.growth_rate_per_s - 0.1 / 2.0).abs() < 1e-3);
        // Exactly: x = e^(−ζt)·y turns the damped equation into the undamped one at δ − ζ².
        let damped = mathieu(0.25, 0.1, 0.03);
        let shifted = mathieu(0.25 - 0.03 * 0.03, 0.1, 0.0);
        assert!((damped.growth_rate_per_s - (shifted.growth_rate_per_s - 0.03)).abs() < 1e-6);
        assert!(!mathieu(0.25, 0.1, 0.045).stable());
        assert!(mathieu(0.25, 0.1, 0.055).stable());
    }
}
