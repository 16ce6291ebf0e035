//! Modes: the undamped modes with their strain-energy shares, and the gyroscopic whirl modes
//! at given shaft speeds.

use std::f64::consts::PI;

use nalgebra::{Complex, DMatrix, DVector, Schur};
use serde::Serialize;

use crate::{EnergyLabel, Error, Model};

/// An undamped mode of the structure (no gyroscopic terms).
#[derive(Debug, Clone, Serialize)]
pub struct Mode {
    pub frequency_hz: f64,
    /// The mode shape on [`Model::dofs`], scaled so that its largest entry is +1.
    pub shape: Vec<f64>,
    /// Share of the mode's strain energy ½φᵀKφ in each labelled part, summing to 1 (for a
    /// rigid-body mode, 0 Hz, all 0), largest first (equal shares in the order of
    /// [`Model::parts`]' distinct labels).
    pub energy_shares: Vec<(EnergyLabel, f64)>,
}

/// Which way a mode whirls with respect to its shaft's spin.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Whirl {
    Forward,
    Backward,
    /// No whirl orbit (torsional, axial, or a planar mode).
    None,
}

/// A mode of the spinning structure: an eigenvalue pair of the first-order system with the
/// gyroscopic matrices at the given speeds.
#[derive(Debug, Clone, Serialize)]
pub struct WhirlMode {
    /// Damped natural frequency Im λ/2π, Hz.
    pub frequency_hz: f64,
    /// −Re λ/|λ|, 1.
    pub damping_ratio: f64,
    pub whirl: Whirl,
}

/// The lower Cholesky factor L (A = L·Lᵀ) of a symmetric matrix, or the index of the first
/// pivot that is not positive: a pivot ≤ 1e-11 of its diagonal entry is rounding left after a
/// (near) dependence, not stiffness or mass.
pub(crate) fn cholesky(a: &DMatrix<f64>) -> Result<DMatrix<f64>, usize> {
    let n = a.nrows();
    let mut l = DMatrix::zeros(n, n);
    for j in 0..n {
        let row = l.view((j, 0), (1, j));
        let pivot: f64 = a[(j, j)] - row.dot(&row);
        let positive = pivot.is_finite() && pivot > 1e-11 * a[(j, j)].abs();
        if !positive {
            return Err(j);
        }
        let d = pivot.sqrt();
        l[(j, j)] = d;
        for i in j + 1..n {
            let s = a[(i, j)] - l.view((i, 0), (1, j)).dot(&l.view((j, 0), (1, j)));
            l[(i, j)] = s / d;
        }
    }
    Ok(l)
}

/// Eigenvalues ω² below this fraction of the largest are rigid-body modes (0 Hz): the
/// rounding of the reduced eigenproblem is about n·ε times its largest eigenvalue.
const RIGID_FRACTION: f64 = 1e-12;

impl Model {
    /// The undamped modes, ascending in frequency (rigid-body modes at 0 Hz first).
    pub fn modes(&self) -> Result<Vec<Mode>, Error> {
        if self.dofs.is_empty() {
            return Ok(Vec::new());
        }
        let l = cholesky(&self.mass).map_err(|i| Error::SingularMass(self.label(i)))?;
        // A = L⁻¹ K L⁻ᵀ is symmetric with the eigenvalues ω²; φ = L⁻ᵀ y.
        let x = l
            .solve_lower_triangular(&self.stiffness)
            .expect("positive pivots");
        let a = l
            .solve_lower_triangular(&x.transpose())
            .expect("positive pivots");
        let a = (&a + a.transpose()) * 0.5;
        let eig = a.symmetric_eigen();
        let largest = eig.eigenvalues.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        let lt = l.transpose();
        let mut modes: Vec<Mode> = (0..eig.eigenvalues.len())
            .map(|i| {
                let w2 = eig.eigenvalues[i];
                let rigid = w2 <= RIGID_FRACTION * largest;
                let phi = lt
                    .solve_upper_triangular(&eig.eigenvectors.column(i).into_owned())
                    .expect("positive pivots");
                let phi = scaled(phi);
                let energy_shares = match rigid {
                    true => self.share_labels().into_iter().map(|l| (l, 0.0)).collect(),
                    false => self.energy_shares(&phi),
                };
                Mode {
                    frequency_hz: if rigid { 0.0 } else { w2.sqrt() / (2.0 * PI) },
                    shape: phi.iter().copied().collect(),
                    energy_shares,
                }
            })
            .collect();
        modes.sort_by(|a, b| a.frequency_hz.total_cmp(&b.frequency_hz));
        Ok(modes)
    }

    /// The distinct labels of [`Model::parts`] in order of first appearance.
    fn share_labels(&self) -> Vec<EnergyLabel> {
        let mut labels: Vec<EnergyLabel> = Vec::new();
        for (l, _) in &self.parts {
            if !labels.contains(l) {
                labels.push(l.clone());
            }
        }
        labels
    }

    /// The strain-energy shares of a displacement `shape` by label (see [`Mode::energy_shares`]).
    pub fn energy_shares(&self, shape: &DVector<f64>) -> Vec<(EnergyLabel, f64)> {
        let labels = self.share_labels();
        let mut energy = vec![0.0; labels.len()];
        for (l, k) in &self.parts {
            let i = labels.iter().position(|x| x == l).expect("listed");
            energy[i] += 0.5 * shape.dot(&(k * shape));
        }
        let total: f64 = energy.iter().sum();
        // A rigid-body motion: the strain energy is rounding against Σ ½ Kᵢᵢ φᵢ² (the energy
        // of each degree of freedom on its own).
        let scale: f64 = 0.5
            * (0..shape.len())
                .map(|i| self.stiffness[(i, i)] * shape[i] * shape[i])
                .sum::<f64>();
        let rigid = total.is_nan() || total <= 1e-12 * scale;
        let mut shares: Vec<(EnergyLabel, f64)> = labels
            .into_iter()
            .zip(energy)
            .map(|(l, e)| (l, if rigid { 0.0 } else { e / total }))
            .collect();
        shares.sort_by(|a, b| b.1.total_cmp(&a.1));
        shares
    }

    /// The modes of the structure spinning at `speeds` (shaft name, rad/s; shafts left out do
    /// not spin), with damping, ascending in frequency, positive frequencies only.
    ///
    /// Forward or backward: the orbit sense of the (ux, uy) of the node that moves most
    /// laterally, against the sign of its shaft's speed (+z for a shaft at rest). A mode whose
    /// kinetic energy is mostly not lateral (ux uy θx θy), or whose dominant orbit is a line,
    /// whirls [`Whirl::None`]. Eigenvalues below 1e-6 of the largest |λ| are rigid-body motions
    /// (as in [`Model::modes`]) and left out.
    pub fn whirl(&self, speeds: &[(String, f64)]) -> Result<Vec<WhirlMode>, Error> {
        let damping = &self.damping + spinning(&self.gyroscopic, self.dofs.len(), speeds)?;
        let l = cholesky(&self.mass).map_err(|i| Error::SingularMass(self.label(i)))?;
        let pairs = first_order_modes(&l, &self.stiffness, &damping)?;
        Ok(self.whirl_modes(pairs, speeds, |x| x))
    }

    /// The model on the span of `modes` (undamped modes of this model, e.g. those below a
    /// frequency): its mass, damping, stiffness and each shaft's gyroscopic matrix projected on
    /// their shapes Φ once, for [`ModalSpan::whirl`] and [`ModalSpan::harmonic_response`] at
    /// any number of speeds. The damping is the elements' dampers, or with
    /// `modal_damping_ratio` ζ (1, ≥ 0) each mode's 2ζωᵢmᵢ in their place (as a modal model is
    /// damped). Exact where the motion lies in that span; a model's modes far above the kept
    /// ones change those below little (the modal truncation of rotordynamics). With every mode
    /// kept and the elements' dampers it is the full model.
    pub fn modal_span<'a>(
        &'a self,
        modes: &'a [Mode],
        modal_damping_ratio: Option<f64>,
    ) -> Result<ModalSpan<'a>, Error> {
        let n = self.dofs.len();
        let shapes = DMatrix::from_fn(n, modes.len(), |i, j| modes[j].shape[i]);
        let project = |a: &DMatrix<f64>| shapes.transpose() * a * &shapes;
        let mass = project(&self.mass);
        let damping = match modal_damping_ratio {
            None => project(&self.damping),
            Some(zeta) => {
                crate::check::non_negative("modal span", "modal_damping_ratio", zeta)?;
                DMatrix::from_fn(modes.len(), modes.len(), |r, c| match r == c {
                    true => 2.0 * zeta * 2.0 * PI * modes[r].frequency_hz * mass[(r, r)],
                    false => 0.0,
                })
            }
        };
        // The shapes are M-orthogonal: a singular projected mass is a repeated or zero one.
        let mass_factor = cholesky(&mass).map_err(|j| {
            Error::SingularMass(format!(
                "the projection on mode {} ({} Hz)",
                j + 1,
                modes[j].frequency_hz
            ))
        })?;
        Ok(ModalSpan {
            model: self,
            stiffness: project(&self.stiffness),
            gyroscopic: self
                .gyroscopic
                .iter()
                .map(|(s, g)| (s.clone(), project(g)))
                .collect(),
            mass,
            mass_factor,
            damping,
            shapes,
        })
    }

    /// [`Model::whirl`] on the span of `modes` ([`Model::modal_span`]).
    pub fn whirl_in(
        &self,
        modes: &[Mode],
        speeds: &[(String, f64)],
        modal_damping_ratio: Option<f64>,
    ) -> Result<Vec<WhirlMode>, Error> {
        self.modal_span(modes, modal_damping_ratio)?.whirl(speeds)
    }

    /// [`ModalSpan::harmonic_response`] on the span of `modes` ([`Model::modal_span`]).
    pub fn harmonic_response_in(
        &self,
        modes: &[Mode],
        speeds: &[(String, f64)],
        modal_damping_ratio: Option<f64>,
        omega_rad_s: f64,
        force: &DVector<Complex<f64>>,
    ) -> Result<DVector<Complex<f64>>, Error> {
        self.modal_span(modes, modal_damping_ratio)?
            .harmonic_response(speeds, omega_rad_s, force)
    }

    /// The whirl modes of eigenpairs (λ, Re y, Im y), their shapes mapped to this model's
    /// degrees of freedom by `to_dofs`, ascending in frequency.
    fn whirl_modes(
        &self,
        pairs: Vec<EigenPair>,
        speeds: &[(String, f64)],
        to_dofs: impl Fn(DVector<f64>) -> DVector<f64>,
    ) -> Vec<WhirlMode> {
        let mut out: Vec<WhirlMode> = pairs
            .into_iter()
            .map(|(lambda, re, im)| WhirlMode {
                frequency_hz: lambda.im / (2.0 * PI),
                damping_ratio: -lambda.re / lambda.norm(),
                whirl: self.whirl_sense(&to_dofs(re), &to_dofs(im), speeds),
            })
            .collect();
        out.sort_by(|a, b| a.frequency_hz.total_cmp(&b.frequency_hz));
        out
    }

    /// The whirl of the complex shape re + i·im (see [`Model::whirl`]).
    fn whirl_sense(&self, re: &DVector<f64>, im: &DVector<f64>, speeds: &[(String, f64)]) -> Whirl {
        use crate::Dof::{Rx, Ry, Ux, Uy};
        let lateral = |i: usize| matches!(self.dofs[i].dof, Ux | Uy | Rx | Ry);
        let (mut side, mut all) = (0.0, 0.0);
        for v in [re, im] {
            let mv = &self.mass * v;
            all += v.dot(&mv);
            side += (0..v.len())
                .filter(|&i| lateral(i))
                .map(|i| v[i] * mv[i])
                .sum::<f64>();
        }
        let ux: Vec<usize> = (0..self.dofs.len())
            .filter(|&i| self.dofs[i].dof == Ux)
            .collect();
        let amp = |i: usize| {
            re[i] * re[i] + im[i] * im[i] + re[i + 1] * re[i + 1] + im[i + 1] * im[i + 1]
        };
        let Some(&dom) = ux
            .iter()
            .filter(|&&i| i + 1 < re.len() && self.dofs[i + 1].dof == Uy)
            .max_by(|&&a, &&b| amp(a).total_cmp(&amp(b)))
        else {
            return Whirl::None;
        };
        // ux = Re(a e^{iωt}), uy = Re(b e^{iωt}): ux·u̇y − uy·u̇x = −ω·Im(ā b).
        let im_ab = re[dom] * im[dom + 1] - im[dom] * re[dom + 1];
        let sense = -im_ab;
        if side.is_nan() || side <= 0.5 * all || sense.abs() <= 1e-6 * amp(dom) {
            return Whirl::None;
        }
        let spin = speeds
            .iter()
            .find(|s| s.0 == self.dofs[dom].shaft)
            .map_or(0.0, |s| s.1);
        match sense * if spin < 0.0 { -1.0 } else { 1.0 } > 0.0 {
            true => Whirl::Forward,
            false => Whirl::Backward,
        }
    }
}

/// A model projected on a span of its mode shapes (the columns of `shapes`):
/// [`Model::modal_span`].
pub struct ModalSpan<'a> {
    model: &'a Model,
    shapes: DMatrix<f64>,
    mass: DMatrix<f64>,
    /// The lower Cholesky factor of `mass`.
    mass_factor: DMatrix<f64>,
    damping: DMatrix<f64>,
    stiffness: DMatrix<f64>,
    gyroscopic: Vec<(String, DMatrix<f64>)>,
}

impl ModalSpan<'_> {
    /// The damping plus Σ Ωs·Gs in the span.
    fn spinning_damping(&self, speeds: &[(String, f64)]) -> Result<DMatrix<f64>, Error> {
        Ok(&self.damping + spinning(&self.gyroscopic, self.damping.nrows(), speeds)?)
    }

    /// [`Model::whirl`] in the span: the small first-order problem solved and its shapes
    /// mapped back (q = Φy) to tell the whirl.
    pub fn whirl(&self, speeds: &[(String, f64)]) -> Result<Vec<WhirlMode>, Error> {
        let damping = self.spinning_damping(speeds)?;
        let pairs = first_order_modes(&self.mass_factor, &self.stiffness, &damping)?;
        Ok(self.model.whirl_modes(pairs, speeds, |y| &self.shapes * y))
    }

    /// The steady response q·e^{iωt} (m, rad on [`Model::dofs`], complex amplitudes) to the
    /// force f·e^{iωt} (N, N·m), ω = `omega_rad_s`, with the shafts at `speeds` (gyroscopic
    /// terms): (Kᵣ − ω²Mᵣ + iω(Cᵣ + ΣΩ·Gᵣ)) y = Φᵀf, q = Φy.
    pub fn harmonic_response(
        &self,
        speeds: &[(String, f64)],
        omega_rad_s: f64,
        force: &DVector<Complex<f64>>,
    ) -> Result<DVector<Complex<f64>>, Error> {
        crate::check::finite("harmonic response", "omega_rad_s", omega_rad_s)?;
        let damping = self.spinning_damping(speeds)?;
        let w = omega_rad_s;
        let k = self.stiffness.nrows();
        let dynamic = DMatrix::from_fn(k, k, |r, c| {
            Complex::new(
                self.stiffness[(r, c)] - w * w * self.mass[(r, c)],
                w * damping[(r, c)],
            )
        });
        let shapes = self.shapes.map(|v| Complex::new(v, 0.0));
        let y = dynamic
            .lu()
            .solve(&(shapes.transpose() * force))
            .ok_or_else(|| {
                Error::NoConvergence(format!(
                    "harmonic response at {w} rad/s (an undamped mode right at it)"
                ))
            })?;
        Ok(shapes * y)
    }
}

/// Σ Ωs·Gs (n × n) of the shafts' gyroscopic matrices `gyroscopic` (shaft name, Gs) at
/// `speeds`, the speeds checked (finite, known shafts).
fn spinning(
    gyroscopic: &[(String, DMatrix<f64>)],
    n: usize,
    speeds: &[(String, f64)],
) -> Result<DMatrix<f64>, Error> {
    let mut sum = DMatrix::zeros(n, n);
    for (shaft, speed) in speeds {
        crate::check::finite(&format!("whirl speed of \"{shaft}\""), "rad/s", *speed)?;
        let g = gyroscopic
            .iter()
            .find(|g| &g.0 == shaft)
            .ok_or_else(|| Error::UnknownShaft {
                item: "whirl speeds".into(),
                shaft: shaft.clone(),
                known: gyroscopic
                    .iter()
                    .map(|g| format!("\"{}\"", g.0))
                    .collect::<Vec<_>>()
                    .join(", "),
            })?;
        sum += &g.1 * *speed;
    }
    Ok(sum)
}

/// An eigenvalue λ of the first-order system and its shape's real and imaginary parts.
type EigenPair = (Complex<f64>, DVector<f64>, DVector<f64>);

/// The eigenpairs with Im λ > 0 of M q̈ + D q̇ + K q = 0, M = L·Lᵀ, as (λ, Re q, Im q);
/// eigenvalues below 1e-6 of the largest |λ| are rigid-body motions and left out.
fn first_order_modes(
    l: &DMatrix<f64>,
    stiffness: &DMatrix<f64>,
    damping: &DMatrix<f64>,
) -> Result<Vec<EigenPair>, Error> {
    let n = l.nrows();
    if n == 0 {
        return Ok(Vec::new());
    }
    // In y = Lᵀq the mass is the identity; the state [y; ẏ/ω₀] with ω₀ the scale of
    // √(L⁻¹KL⁻ᵀ) balances the two block rows of the first-order matrix.
    let reduce = |m: &DMatrix<f64>| {
        let x = l.solve_lower_triangular(m).expect("positive pivots");
        l.solve_lower_triangular(&x.transpose())
            .expect("positive pivots")
            .transpose()
    };
    let (k, d) = (reduce(stiffness), reduce(damping));
    let w0 = k.norm().sqrt().max(f64::MIN_POSITIVE);
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    a.view_mut((0, n), (n, n)).fill_with_identity();
    a.view_mut((0, n), (n, n)).scale_mut(w0);
    a.view_mut((n, 0), (n, n)).copy_from(&(k / -w0));
    a.view_mut((n, n), (n, n)).copy_from(&(-d));
    let (q, t) = Schur::try_new(
        a.map(|v| Complex::new(v, 0.0)),
        f64::EPSILON,
        1000 * n.max(1),
    )
    .ok_or_else(|| Error::NoConvergence("whirl (the Schur form of the first-order system)".into()))?
    .unpack();
    let largest = (0..2 * n).fold(0.0_f64, |m, i| m.max(t[(i, i)].norm()));
    let lt = l.transpose();
    Ok((0..2 * n)
        .filter(|&i| t[(i, i)].im > 1e-6 * largest)
        .map(|i| {
            let x = &q * triangular_eigenvector(&t, i);
            let y = x.rows(0, n).into_owned();
            // q = L⁻ᵀ y, split into real and imaginary parts (L is real).
            let re = lt
                .solve_upper_triangular(&y.map(|c| c.re))
                .expect("positive pivots");
            let im = lt
                .solve_upper_triangular(&y.map(|c| c.im))
                .expect("positive pivots");
            (t[(i, i)], re, im)
        })
        .collect())
}

/// The eigenvector of the upper-triangular `t` for its diagonal entry `k`: back-substitution,
/// a pivot closer to zero than ε·|T| (a repeated eigenvalue) replaced by that.
fn triangular_eigenvector(t: &DMatrix<Complex<f64>>, k: usize) -> DVector<Complex<f64>> {
    let lambda = t[(k, k)];
    let small = f64::EPSILON
        * t.iter()
            .fold(0.0_f64, |m, c| m.max(c.norm()))
            .max(f64::MIN_POSITIVE);
    let mut y = DVector::from_element(t.nrows(), Complex::new(0.0, 0.0));
    y[k] = Complex::new(1.0, 0.0);
    for j in (0..k).rev() {
        let s: Complex<f64> = (j + 1..=k).map(|m| t[(j, m)] * y[m]).sum();
        let mut pivot = t[(j, j)] - lambda;
        if pivot.norm() < small {
            pivot = Complex::new(small, 0.0);
        }
        y[j] = -s / pivot;
    }
    let norm = y.iter().map(|c| c.norm_sqr()).sum::<f64>().sqrt();
    y / Complex::new(norm, 0.0)
}

/// `phi` scaled so that its entry of largest magnitude is +1.
fn scaled(phi: DVector<f64>) -> DVector<f64> {
    let big = phi
        .iter()
        .fold(0.0_f64, |m, v| if v.abs() > m.abs() { *v } else { m });
    if big == 0.0 {
        phi
    } else {
        phi / big
    }
}
