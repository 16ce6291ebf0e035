//! Assembly: nodes along each shaft, the beam elements between them, discs, bearings and mesh
//! links into one [`Model`].

use nalgebra::{DMatrix, DVector, Vector3};

use crate::beam::timoshenko;
use crate::check::{self, Z_TOL_M};
use crate::{
    BearingEnd, Dof, DofLabel, EnergyLabel, Error, MeshLink, Model, Shaft, Structure, DOF_PER_NODE,
};

/// Each shaft's node positions (m) and the index of its first degree of freedom.
struct Layout<'a> {
    shafts: Vec<(&'a Shaft, usize, Vec<f64>)>,
    dofs: usize,
}

impl Layout<'_> {
    /// The first degree of freedom of the node of `shaft` at `z_m` (placed there by
    /// [`node_positions`], so it is found).
    fn node(&self, shaft: &str, z_m: f64) -> usize {
        let (_, first, z) = self
            .shafts
            .iter()
            .find(|s| s.0.name == shaft)
            .expect("checked shaft");
        let node = z
            .iter()
            .position(|p| (p - z_m).abs() <= Z_TOL_M)
            .expect("placed node");
        first + node * DOF_PER_NODE
    }

    /// (shaft x, shaft y, z): where the node of `shaft` at `z_m` sits, m.
    fn position(&self, shaft: &str, z_m: f64) -> Vector3<f64> {
        let s = self
            .shafts
            .iter()
            .find(|s| s.0.name == shaft)
            .expect("checked shaft")
            .0;
        Vector3::new(s.x_m, s.y_m, z_m)
    }
}

/// The sorted node positions of `shaft`: its ends, section boundaries and `seats`, merged
/// within [`Z_TOL_M`], then each interval split evenly to at most `max_element_length_m`.
fn node_positions(shaft: &Shaft, mut seats: Vec<f64>) -> Vec<f64> {
    let mut z = shaft.z_start_m;
    seats.push(z);
    for s in &shaft.sections {
        z += s.length_m;
        seats.push(z);
    }
    seats.sort_by(f64::total_cmp);
    seats.dedup_by(|b, a| (*b - *a).abs() <= Z_TOL_M);
    let mut nodes = vec![seats[0]];
    for w in seats.windows(2) {
        let n = ((w[1] - w[0]) / shaft.max_element_length_m * (1.0 - 1e-12))
            .ceil()
            .max(1.0) as usize;
        nodes.extend((1..=n).map(|i| w[0] + (w[1] - w[0]) * i as f64 / n as f64));
    }
    nodes
}

/// Every axial position on `shaft` that an item refers to.
fn seats(s: &Structure, shaft: &str) -> Vec<f64> {
    let mut z: Vec<f64> = s
        .discs
        .iter()
        .filter(|d| d.shaft == shaft)
        .map(|d| d.z_m)
        .collect();
    for b in &s.bearings {
        if b.shaft == shaft {
            z.push(b.z_m);
        }
        if let BearingEnd::Shaft { shaft: other, z_m } = &b.to {
            if other == shaft {
                z.push(*z_m);
            }
        }
    }
    for m in &s.meshes {
        z.extend(
            [(&m.shaft_a, m.z_a_m), (&m.shaft_b, m.z_b_m)]
                .into_iter()
                .filter(|p| p.0 == shaft)
                .map(|p| p.1),
        );
    }
    z
}

fn layout(s: &Structure) -> Layout<'_> {
    let mut dofs = 0;
    let mut shafts = Vec::new();
    for shaft in &s.shafts {
        let z = node_positions(shaft, seats(s, &shaft.name));
        shafts.push((shaft, dofs, z));
        dofs += shafts.last().expect("pushed").2.len() * DOF_PER_NODE;
    }
    Layout { shafts, dofs }
}

fn add_block(to: &mut DMatrix<f64>, at: usize, block: &nalgebra::SMatrix<f64, 12, 12>) {
    let mut view = to.view_mut((at, at), (12, 12));
    view += block;
}

/// The beam elements of one shaft: the mass into `mass`, and its bending, torsion, axial and
/// gyroscopic matrices.
fn shaft_matrices(
    shaft: &Shaft,
    first: usize,
    z: &[f64],
    mass: &mut DMatrix<f64>,
) -> [DMatrix<f64>; 4] {
    let n = mass.nrows();
    let mut out = [(); 4].map(|_| DMatrix::zeros(n, n));
    for (e, w) in z.windows(2).enumerate() {
        let mid = 0.5 * (w[0] + w[1]);
        let mut start = shaft.z_start_m;
        let section = shaft.sections.iter().find(|s| {
            start += s.length_m;
            mid < start
        });
        let section = section.unwrap_or(shaft.sections.last().expect("checked non-empty"));
        let el = timoshenko(section, w[1] - w[0]);
        let at = first + e * DOF_PER_NODE;
        add_block(mass, at, &el.mass);
        for (m, b) in out
            .iter_mut()
            .zip([&el.bending, &el.torsion, &el.axial, &el.gyroscopic])
        {
            add_block(m, at, b);
        }
    }
    out
}

/// A 6×6 `k` on the relative motion q_i − q_j (j = None: the housing) into an n×n matrix.
fn relative(n: usize, i: usize, j: Option<usize>, k: &[[f64; 6]; 6]) -> DMatrix<f64> {
    let mut m = DMatrix::zeros(n, n);
    for (r, row) in k.iter().enumerate() {
        for (c, v) in row.iter().enumerate() {
            m[(i + r, i + c)] += v;
            if let Some(j) = j {
                m[(j + r, j + c)] += v;
                m[(i + r, j + c)] -= v;
                m[(j + r, i + c)] -= v;
            }
        }
    }
    m
}

/// The mesh's stretch per unit q: n·[(u_a + θ_a × r_a) − (u_b + θ_b × r_b)], r = P − N, and
/// n·(θ × r) = θ·(r × n).
fn mesh_direction(l: &Layout, m: &MeshLink) -> DVector<f64> {
    let (p, normal) = (Vector3::from(m.point_m), Vector3::from(m.normal));
    let mut v = DVector::zeros(l.dofs);
    for (shaft, z, sign) in [(&m.shaft_a, m.z_a_m, 1.0), (&m.shaft_b, m.z_b_m, -1.0)] {
        let at = l.node(shaft, z);
        let arm = (p - l.position(shaft, z)).cross(&normal);
        for i in 0..3 {
            v[at + i] += sign * normal[i];
            v[at + 3 + i] += sign * arm[i];
        }
    }
    v
}

impl Structure {
    /// The assembled model. Nodes of a shaft: its ends, its section boundaries, every disc,
    /// bearing and mesh seat on it, and as many more as keep each element within the shaft's
    /// `max_element_length_m`. Every value is checked first (a clear [`Error`] naming it).
    pub fn assemble(&self) -> Result<Model, Error> {
        check::structure(self)?;
        let l = layout(self);
        let n = l.dofs;
        let mut model = Model {
            dofs: dof_labels(&l),
            mass: DMatrix::zeros(n, n),
            stiffness: DMatrix::zeros(n, n),
            damping: DMatrix::zeros(n, n),
            gyroscopic: Vec::new(),
            parts: Vec::new(),
            mesh_directions: Vec::new(),
        };
        for (shaft, first, z) in &l.shafts {
            let [bending, torsion, axial, gyro] = shaft_matrices(shaft, *first, z, &mut model.mass);
            let name = &shaft.name;
            model
                .parts
                .push((EnergyLabel::ShaftBending(name.clone()), bending));
            model
                .parts
                .push((EnergyLabel::ShaftTorsion(name.clone()), torsion));
            model
                .parts
                .push((EnergyLabel::ShaftAxial(name.clone()), axial));
            model.gyroscopic.push((name.clone(), gyro));
        }
        self.add_discs(&l, &mut model);
        for b in &self.bearings {
            let i = l.node(&b.shaft, b.z_m);
            let j = match &b.to {
                BearingEnd::Ground => None,
                BearingEnd::Shaft { shaft, z_m } => Some(l.node(shaft, *z_m)),
            };
            model.damping += relative(n, i, j, &b.damping);
            model.parts.push((
                EnergyLabel::Bearing(b.name.clone()),
                relative(n, i, j, &b.stiffness),
            ));
        }
        for m in &self.meshes {
            let v = mesh_direction(&l, m);
            let vvt = &v * v.transpose();
            model.damping += &vvt * m.damping_n_s_per_m;
            model
                .parts
                .push((EnergyLabel::Mesh(m.name.clone()), vvt * m.stiffness_n_per_m));
            model.mesh_directions.push((m.name.clone(), v));
        }
        model.stiffness = model
            .parts
            .iter()
            .fold(DMatrix::zeros(n, n), |k, p| k + &p.1);
        Ok(model)
    }

    /// Rigid discs: mass on ux uy uz, polar inertia on θz, diametral on θx θy, and, for a disc
    /// that spins, its gyroscopic Ip per rad/s on the tilts (Id θ̈x + IpΩθ̇y = Mx, Id θ̈y − IpΩθ̇x = My) into
    /// their shaft's G.
    fn add_discs(&self, l: &Layout, model: &mut Model) {
        for d in &self.discs {
            let at = l.node(&d.shaft, d.z_m);
            for i in 0..3 {
                model.mass[(at + i, at + i)] += d.mass_kg;
            }
            model.mass[(at + 3, at + 3)] += d.diametral_inertia_kg_m2;
            model.mass[(at + 4, at + 4)] += d.diametral_inertia_kg_m2;
            model.mass[(at + 5, at + 5)] += d.polar_inertia_kg_m2;
            if !d.spins {
                continue;
            }
            let g = &mut model
                .gyroscopic
                .iter_mut()
                .find(|g| g.0 == d.shaft)
                .expect("checked shaft")
                .1;
            g[(at + 3, at + 4)] += d.polar_inertia_kg_m2;
            g[(at + 4, at + 3)] -= d.polar_inertia_kg_m2;
        }
    }
}

fn dof_labels(l: &Layout) -> Vec<DofLabel> {
    let mut dofs = Vec::with_capacity(l.dofs);
    for (shaft, _, z) in &l.shafts {
        for (node, z_m) in z.iter().enumerate() {
            dofs.extend(Dof::ALL.iter().map(|&dof| DofLabel {
                shaft: shaft.name.clone(),
                node,
                z_m: *z_m,
                dof,
            }));
        }
    }
    dofs
}

impl Model {
    /// The index of degree of freedom `dof` of the node of `shaft` at `z_m` (within 1e-9 m).
    pub fn dof_index(&self, shaft: &str, z_m: f64, dof: Dof) -> Option<usize> {
        self.dofs
            .iter()
            .position(|d| d.shaft == shaft && d.dof == dof && (d.z_m - z_m).abs() <= Z_TOL_M)
    }

    /// The same structure on the degrees of freedom `keep` accepts, every other one held at 0
    /// (rows and columns removed from every matrix and part, entries from the mesh
    /// directions).
    pub fn restricted(&self, keep: impl Fn(&DofLabel) -> bool) -> Model {
        let idx: Vec<usize> = (0..self.dofs.len())
            .filter(|&i| keep(&self.dofs[i]))
            .collect();
        let sub =
            |m: &DMatrix<f64>| DMatrix::from_fn(idx.len(), idx.len(), |r, c| m[(idx[r], idx[c])]);
        Model {
            dofs: idx.iter().map(|&i| self.dofs[i].clone()).collect(),
            mass: sub(&self.mass),
            stiffness: sub(&self.stiffness),
            damping: sub(&self.damping),
            gyroscopic: self
                .gyroscopic
                .iter()
                .map(|(s, g)| (s.clone(), sub(g)))
                .collect(),
            parts: self
                .parts
                .iter()
                .map(|(l, k)| (l.clone(), sub(k)))
                .collect(),
            mesh_directions: self
                .mesh_directions
                .iter()
                .map(|(s, v)| (s.clone(), DVector::from_fn(idx.len(), |r, _| v[idx[r]])))
                .collect(),
        }
    }

    /// The torsional-only model: every degree of freedom but the twist θz held.
    pub fn torsional_only(&self) -> Model {
        self.restricted(|d| d.dof == Dof::Rz)
    }

    /// The static displacement under the load vector `force` (N, N·m on [`Model::dofs`]);
    /// an error if the stiffness is singular (a rigid-body motion left free).
    pub fn static_displacement(&self, force: &DVector<f64>) -> Result<DVector<f64>, Error> {
        if force.len() != self.dofs.len() {
            let allowed = format!("{} entries, one per degree of freedom", self.dofs.len());
            return Err(Error::Value {
                item: "static load".into(),
                field: "force (its length)",
                value: force.len() as f64,
                allowed,
            });
        }
        let l = crate::modes::cholesky(&self.stiffness)
            .map_err(|i| Error::SingularStiffness(self.label(i)))?;
        let y = l.solve_lower_triangular(force).expect("non-zero pivots");
        Ok(l.transpose()
            .solve_upper_triangular(&y)
            .expect("non-zero pivots"))
    }

    /// "shaft \"s\" node 3 (z = 0.1 m) Ux": degree of freedom `i` for a message.
    pub(crate) fn label(&self, i: usize) -> String {
        let d = &self.dofs[i];
        format!(
            "shaft \"{}\" node {} (z = {} m) {:?}",
            d.shaft, d.node, d.z_m, d.dof
        )
    }
}
