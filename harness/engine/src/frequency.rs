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
//! the dynamic mesh force follows from the response. Each mesh's own harmonics are superposed
//! in phase over one of its mesh periods; another mesh's harmonics (at an incommensurate
//! frequency) add their amplitude. Runouts and pitch deviations (not mesh-periodic) are left
//! out.

use nalgebra::{Complex, DMatrix, DVector};
use serde::Serialize;

use crate::modal::LinearTrain;
use crate::plan::{Plan, Value};
use crate::Error;
use model_description::gearmesh as g;

/// One mesh's excitation, from its component's start values.
#[derive(Debug, Clone)]
struct MeshExcitation {
    /// The spring of this mesh in the train.
    spring: usize,
    static_force_n: f64,
    /// Mesh frequency per rad/s of the first mesh's pinion, Hz·s/rad.
    mesh_hz_per_w1: f64,
    /// E_n, m, and K_n, N/m, n = 1….
    te: Vec<Complex<f64>>,
    k: Vec<Complex<f64>>,
}

/// The frequency-domain Kv of every mesh of a plan, at any speed.
pub struct FrequencyDomain {
    train: LinearTrain,
    meshes: Vec<MeshExcitation>,
    names: Vec<String>,
    /// The first mesh's pinion speed of the plan, rad/s.
    w1_plan: f64,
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

fn harmonics(
    start: &std::collections::BTreeMap<String, Value>,
    cos: &str,
    sin: &str,
) -> Vec<Complex<f64>> {
    let get = |name: String| match start.get(&name) {
        Some(Value::Real(x)) => *x,
        _ => 0.0,
    };
    (1..)
        .take_while(|n| {
            start.contains_key(&format!("{cos}[{n}]")) || start.contains_key(&format!("{sin}[{n}]"))
        })
        .map(|n| Complex::new(get(format!("{cos}[{n}]")), -get(format!("{sin}[{n}]"))))
        .collect()
}

impl FrequencyDomain {
    /// The linearised train and the meshes' excitations of `plan`.
    pub fn of(plan: &Plan) -> Result<Self, Error> {
        let train = LinearTrain::of(plan)?;
        let first = plan
            .meshes
            .first()
            .ok_or_else(|| Error::Plan(vec!["the plan meters no mesh".into()]))?;
        let mut meshes = Vec::new();
        for m in &plan.meshes {
            let c = plan
                .component(&m.component)
                .ok_or_else(|| Error::Plan(vec![format!("no component {}", m.component)]))?;
            let spring = train
                .springs
                .iter()
                .position(|s| s.name == format!("{}.mesh", m.component))
                .ok_or_else(|| {
                    Error::Plan(vec![format!("{}: not a mesh of the train", m.component)])
                })?;
            meshes.push(MeshExcitation {
                spring,
                static_force_n: m.static_force_n,
                mesh_hz_per_w1: m.mesh_frequency_hz / first.w1_rad_s,
                te: harmonics(&c.start, g::TE_COS.name, g::TE_SIN.name),
                k: harmonics(&c.start, g::K_COS.name, g::K_SIN.name),
            });
        }
        Ok(Self {
            train,
            names: plan.meshes.iter().map(|m| m.component.clone()).collect(),
            meshes,
            w1_plan: first.w1_rad_s,
        })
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
        let t = &self.train;
        let free: Vec<usize> = (0..t.dofs.len())
            .filter(|&i| t.inertia_kg_m2[i].is_finite())
            .collect();
        let index = |dof: usize| free.iter().position(|&f| f == dof);
        let n = free.len();
        let i = Complex::new(0.0, 1.0);
        let mut z = DMatrix::<Complex<f64>>::zeros(n, n);
        for (r, &p) in free.iter().enumerate() {
            z[(r, r)] -= Complex::from(omega * omega * t.inertia_kg_m2[p]);
        }
        for s in &t.springs {
            let kc = Complex::from(s.stiffness) + i * omega * s.damping;
            for (x, cx) in [(s.a, s.ca), (s.b, -s.cb)] {
                for (y, cy) in [(s.a, s.ca), (s.b, -s.cb)] {
                    if let (Some(rx), Some(ry)) = (index(x), index(y)) {
                        z[(rx, ry)] += kc * cx * cy;
                    }
                }
            }
        }
        let src_spring = &t.springs[self.meshes[src].spring];
        let mut rhs = DVector::<Complex<f64>>::zeros(n);
        for (d, c) in [
            (src_spring.a, src_spring.ca),
            (src_spring.b, -src_spring.cb),
        ] {
            if let Some(r) = index(d) {
                rhs[r] += q * c;
            }
        }
        let phi = z.lu().solve(&rhs).unwrap_or_else(|| DVector::zeros(n));
        let angle = |d: usize| index(d).map_or(Complex::from(0.0), |r| phi[r]);
        self.meshes
            .iter()
            .enumerate()
            .map(|(m, mesh)| {
                let s = &t.springs[mesh.spring];
                let stretch = angle(s.a) * s.ca - angle(s.b) * s.cb;
                let own = if m == src { e } else { Complex::from(0.0) };
                (Complex::from(s.stiffness) + i * omega * s.damping) * (stretch - own)
            })
            .collect()
    }

    /// Kv of every mesh with the first mesh's pinion at `rpm`.
    pub fn kv_at(&self, rpm: f64) -> Vec<FrequencyKv> {
        let w1 = rpm * std::f64::consts::PI / 30.0;
        let i = Complex::new(0.0, 1.0);
        let count = self.meshes.len();
        // own[m][n]: mesh m's force harmonic n from its own excitation; other[m]: the amplitude
        // from the other meshes' excitations.
        let mut own: Vec<Vec<Complex<f64>>> = vec![Vec::new(); count];
        let mut other = vec![0.0; count];
        for (src, mesh) in self.meshes.iter().enumerate() {
            let spring = &self.train.springs[mesh.spring];
            let delta0 = mesh.static_force_n / spring.stiffness;
            let wm = 2.0 * std::f64::consts::PI * mesh.mesh_hz_per_w1 * w1;
            let orders = mesh.te.len().max(mesh.k.len());
            for n in 1..=orders {
                let e = mesh.te.get(n - 1).copied().unwrap_or_default();
                let kn = mesh.k.get(n - 1).copied().unwrap_or_default();
                let omega = n as f64 * wm;
                let q = (Complex::from(spring.stiffness) + i * omega * spring.damping) * e
                    - kn * delta0;
                let f = self.response(src, omega, q, e);
                for (m, fm) in f.into_iter().enumerate() {
                    if m == src {
                        // The stiffness variation's own force K_n·δ0 adds to the spring's.
                        own[m].push(fm + kn * delta0);
                    } else {
                        other[m] += fm.norm();
                    }
                }
            }
        }
        const SAMPLES: usize = 512;
        self.meshes
            .iter()
            .enumerate()
            .map(|(m, mesh)| {
                let f0 = mesh.static_force_n;
                let (mut hi, mut lo) = (f64::NEG_INFINITY, f64::INFINITY);
                for j in 0..SAMPLES {
                    let psi = 2.0 * std::f64::consts::PI * j as f64 / SAMPLES as f64;
                    let f = f0
                        + own[m]
                            .iter()
                            .enumerate()
                            .map(|(n, a)| (a * Complex::from_polar(1.0, (n + 1) as f64 * psi)).re)
                            .sum::<f64>();
                    hi = hi.max(f);
                    lo = lo.min(f);
                }
                let (hi, lo) = (hi + other[m], lo - other[m]);
                FrequencyKv {
                    mesh: self.names[m].clone(),
                    speed_rpm: rpm,
                    kv: if f0 < 0.0 { lo / f0 } else { hi / f0 },
                    max_force_n: hi,
                    min_force_n: lo,
                }
            })
            .collect()
    }

    /// The plan's own speed, r/min.
    pub fn plan_speed_rpm(&self) -> f64 {
        self.w1_plan * 30.0 / std::f64::consts::PI
    }
}
