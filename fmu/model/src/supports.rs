//! The gears' lateral degrees of freedom on their bearings, and mesh friction: the
//! translational–rotational model of the straight-spur-gear seed (seed 002, its six degrees
//! of freedom x, y, θ per gear).
//!
//! - **Supports** ([`Supports`]): each gear's centre translates in the transverse plane, along
//!   the line of action (y) and across it (x), on a bearing of stiffness and damping per
//!   direction to a support point (an input: a housing or shaft FMU's displacement, 0 for a
//!   fixed bearing). The mesh deflection along the line of action then includes the
//!   translations, δ = rb1·φ1 − rb2·φ2 + y1 − y2 (the state's `q`), and the mesh force pushes
//!   the pinion to −y and the gear to +y.
//! - **Friction** ([`Friction`]): the sliding friction of the flanks, F_f = λ·μ·F per pair
//!   across the line of action, with its moments about the gears' axes (arms ρ1, ρ2: the
//!   contact point's distances from the base circles' tangency points along the line of
//!   action), the sliding direction λ changing sign at the pitch point (seed 002 eqs. for
//!   m·ẍ and I·θ̈, with its λ and H). The load shares equally between the pairs on the path
//!   of contact (a stated approximation: the lumped law has no per-pair forces), the drive
//!   flank only (F > 0), the sliding direction from the nominal kinematics. The jumps at the
//!   pitch point and where pairs enter or leave are not located by the integrator (the
//!   friction force is μ times smaller than the mesh force's own jumps, which are).

use serde::{Deserialize, Serialize};

use crate::parameters as p;
use crate::params::{err, non_negative, positive, ParamError};
use crate::state::Lateral;
use crate::{limits, SupportMotion};

/// A bearing: linear stiffness and viscous damping across (x) and along (y) the line of action.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Bearing {
    /// N/m
    pub stiffness_x_n_per_m: f64,
    /// N/m
    pub stiffness_y_n_per_m: f64,
    /// N·s/m
    pub damping_x_n_s_per_m: f64,
    /// N·s/m
    pub damping_y_n_s_per_m: f64,
}

/// The lateral degrees of freedom as given (unchecked).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SupportsInput {
    /// Pinion mass (gear body with its share of shaft and bearing), kg.
    pub mass1_kg: f64,
    /// Gear mass, kg.
    pub mass2_kg: f64,
    pub bearing1: Bearing,
    pub bearing2: Bearing,
}

/// The mesh friction as given (unchecked).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FrictionInput {
    /// Friction coefficient μ of the flanks, 1 (0: no friction).
    pub coefficient: f64,
    /// Transverse contact ratio εα, 1: a pair is on the path for that many mesh cycles.
    pub contact_ratio: f64,
    /// Roll position of the pitch point on the path, in mesh cycles after a pair enters at
    /// A (the start of the path, where ψ = z1·φ1 = 0), 1: in (0, εα).
    pub pitch_point_cycles: f64,
    /// Operating transverse pressure angle αw, rad: the arms at the pitch point are
    /// rb·tan αw.
    pub pressure_angle_rad: f64,
}

/// The lateral degrees of freedom, checked.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Supports {
    /// kg
    pub mass_kg: [f64; 2],
    /// 1/kg
    pub inv_mass: [f64; 2],
    /// Pinion's and gear's bearing.
    pub bearing: [Bearing; 2],
}

/// The mesh friction, checked.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Friction {
    /// μ, 1.
    pub coefficient: f64,
    /// εα, 1.
    pub contact_ratio: f64,
    /// σ of the pitch point, mesh cycles.
    pub pitch_point_cycles: f64,
    /// Base pitch pb = 2π·rb1/z1, m.
    pub base_pitch_m: f64,
    /// The arms at the pitch point, rb1·tan αw and rb2·tan αw, m.
    pub arm_pitch_m: [f64; 2],
    /// Pinion teeth (ψ = z1·φ1).
    pub z1: f64,
}

/// The friction's geometry at one mesh phase, per unit of μ·F: the net force coefficient
/// across the line of action Λ = mean λj (1) and the net arms M1 = mean λj·ρ1j, M2 = mean
/// λj·ρ2j (m), the mean over the pairs on the path.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FrictionArms {
    pub force: f64,
    pub arm1_m: f64,
    pub arm2_m: f64,
}

/// The forces the friction and the bearings add to the equations of motion at one state, N
/// and N·m.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LateralLoads {
    /// Friction moment on the pinion (positive accelerates it), N·m.
    pub friction_moment1_nm: f64,
    /// Friction moment on the gear in the driven sense (positive accelerates it), N·m.
    pub friction_moment2_nm: f64,
    /// Friction force on the gear across the line of action (+x), N; the pinion carries its
    /// reaction.
    pub friction_force_n: f64,
}

fn bearing(raw: &Bearing, names: [&str; 4]) -> Result<Bearing, ParamError> {
    Ok(Bearing {
        stiffness_x_n_per_m: positive(names[0], raw.stiffness_x_n_per_m, "N/m")?,
        stiffness_y_n_per_m: positive(names[1], raw.stiffness_y_n_per_m, "N/m")?,
        damping_x_n_s_per_m: non_negative(names[2], raw.damping_x_n_s_per_m, "N.s/m")?,
        damping_y_n_s_per_m: non_negative(names[3], raw.damping_y_n_s_per_m, "N.s/m")?,
    })
}

impl Supports {
    /// Checks masses (> 0) and bearings (stiffness > 0: a free translation would drift under
    /// the mesh force; damping ≥ 0).
    pub fn new(raw: &SupportsInput) -> Result<Self, ParamError> {
        let m1 = positive(p::M1.name, raw.mass1_kg, "kg")?;
        let m2 = positive(p::M2.name, raw.mass2_kg, "kg")?;
        Ok(Self {
            mass_kg: [m1, m2],
            inv_mass: [1.0 / m1, 1.0 / m2],
            bearing: [
                bearing(
                    &raw.bearing1,
                    [
                        p::BEARING1_KX.name,
                        p::BEARING1_KY.name,
                        p::BEARING1_CX.name,
                        p::BEARING1_CY.name,
                    ],
                )?,
                bearing(
                    &raw.bearing2,
                    [
                        p::BEARING2_KX.name,
                        p::BEARING2_KY.name,
                        p::BEARING2_CX.name,
                        p::BEARING2_CY.name,
                    ],
                )?,
            ],
        })
    }

    /// The force each gear exerts on its bearing, [gear][x, y], N: k·(u − u_support) +
    /// c·(u̇ − u̇_support).
    #[inline]
    pub fn bearing_forces(&self, l: &Lateral, b: &SupportMotion) -> [[f64; 2]; 2] {
        let pos = [[l.x1_m, l.y1_m], [l.x2_m, l.y2_m]];
        let vel = [[l.vx1_m_s, l.vy1_m_s], [l.vx2_m_s, l.vy2_m_s]];
        std::array::from_fn(|g| {
            let br = &self.bearing[g];
            let k = [br.stiffness_x_n_per_m, br.stiffness_y_n_per_m];
            let c = [br.damping_x_n_s_per_m, br.damping_y_n_s_per_m];
            std::array::from_fn(|d| {
                k[d] * (pos[g][d] - b.support_m[g][d])
                    + c[d] * (vel[g][d] - b.support_rate_m_s[g][d])
            })
        })
    }

    /// The fastest bearing rates alone: √(k/m) (rad/s) and c/m (1/s).
    pub fn rates(&self) -> (f64, f64) {
        let mut natural: f64 = 0.0;
        let mut damping: f64 = 0.0;
        for (br, inv_m) in self.bearing.iter().zip(self.inv_mass) {
            natural = natural.max(br.stiffness_x_n_per_m.max(br.stiffness_y_n_per_m) * inv_m);
            damping = damping.max(br.damping_x_n_s_per_m.max(br.damping_y_n_s_per_m) * inv_m);
        }
        (natural.sqrt(), damping)
    }

    /// The lateral state's rates under the mesh force `force` (N, +y on the gear), the
    /// friction force `friction_force` (N, +x on the gear) and the bearings at boundary `b`:
    /// (the rates, ÿ1 − ÿ2 in m/s²).
    #[inline]
    pub fn rhs(
        &self,
        l: &Lateral,
        b: &SupportMotion,
        force: f64,
        friction_force: f64,
    ) -> (Lateral, f64) {
        let [[bx1, by1], [bx2, by2]] = self.bearing_forces(l, b);
        let [inv1, inv2] = self.inv_mass;
        let ay1 = (-force - by1) * inv1;
        let ay2 = (force - by2) * inv2;
        let rates = Lateral {
            x1_m: l.vx1_m_s,
            vx1_m_s: (-friction_force - bx1) * inv1,
            y1_m: l.vy1_m_s,
            vy1_m_s: ay1,
            x2_m: l.vx2_m_s,
            vx2_m_s: (friction_force - bx2) * inv2,
            y2_m: l.vy2_m_s,
            vy2_m_s: ay2,
        };
        (rates, ay1 - ay2)
    }

    /// The static translations under a drive-flank force `force` (N) and a friction force
    /// `friction_force` (N, on the gear), at rest on supports at `b`.
    pub fn statics(&self, b: &SupportMotion, force: f64, friction_force: f64) -> Lateral {
        let [br1, br2] = &self.bearing;
        let s = &b.support_m;
        Lateral {
            x1_m: s[0][0] - friction_force / br1.stiffness_x_n_per_m,
            y1_m: s[0][1] - force / br1.stiffness_y_n_per_m,
            x2_m: s[1][0] + friction_force / br2.stiffness_x_n_per_m,
            y2_m: s[1][1] + force / br2.stiffness_y_n_per_m,
            ..Lateral::default()
        }
    }
}

impl Friction {
    /// Checks μ (≥ 0, at most [`limits::FRICTION_COEFFICIENT_MAX`]), εα, the pitch point
    /// (inside the path) and αw (in (0, π/2)); `None` for μ = 0.
    pub fn new(raw: &FrictionInput, rb_m: [f64; 2], z1: u32) -> Result<Option<Self>, ParamError> {
        let mu = non_negative(p::FRICTION_COEFFICIENT.name, raw.coefficient, "1")?;
        if mu > limits::FRICTION_COEFFICIENT_MAX {
            return Err(err(
                p::FRICTION_COEFFICIENT.name,
                mu,
                "1",
                format!(
                    "must be in [0, {}] (lubricated steel flanks: 0.03-0.1)",
                    limits::FRICTION_COEFFICIENT_MAX
                ),
            ));
        }
        if mu == 0.0 {
            return Ok(None);
        }
        let eps = raw.contact_ratio;
        if !(eps > limits::CONTACT_RATIO_MIN && eps < limits::CONTACT_RATIO_MAX) {
            return Err(err(
                p::PAIR_CONTACT_RATIO.name,
                eps,
                "1",
                limits::contact_ratio_allowed(),
            ));
        }
        let sp = raw.pitch_point_cycles;
        if !(sp > 0.0 && sp < eps) {
            return Err(err(
                p::PITCH_POINT_CYCLES.name,
                sp,
                "1",
                format!("must be in (0, contact_ratio = {eps}): the pitch point lies inside the path of contact"),
            ));
        }
        let aw = raw.pressure_angle_rad;
        if !(aw > 0.0 && aw < std::f64::consts::FRAC_PI_2) {
            return Err(err(
                p::PRESSURE_ANGLE_OPERATING.name,
                aw,
                "rad",
                "must be in (0, pi/2)",
            ));
        }
        Ok(Some(Self {
            coefficient: mu,
            contact_ratio: eps,
            pitch_point_cycles: sp,
            base_pitch_m: 2.0 * std::f64::consts::PI * rb_m[0] / f64::from(z1),
            arm_pitch_m: [rb_m[0] * aw.tan(), rb_m[1] * aw.tan()],
            z1: f64::from(z1),
        }))
    }

    /// The friction's geometry at pinion angle `phi1` (rad) turning at `w1` (rad/s): the
    /// pairs on the path at σj = frac(z1·φ1/2π) + j ≤ εα, each at s = (σj − σP)·pb from the
    /// pitch point (positive towards the pinion's tip), arms ρ1 = rb1·tan αw + s and
    /// ρ2 = rb2·tan αw − s, sliding direction λ = sign(s)·sign(ω1) (the pinion's flank is
    /// the faster one in the recess, s > 0).
    #[inline]
    pub fn arms(&self, phi1: f64, w1: f64) -> FrictionArms {
        let turning = if w1 > 0.0 {
            1.0
        } else if w1 < 0.0 {
            -1.0
        } else {
            return FrictionArms::default();
        };
        let u = self.z1 * phi1 / (2.0 * std::f64::consts::PI);
        let sigma0 = u - u.floor();
        let mut sum = FrictionArms::default();
        let mut n = 0u32;
        for j in 0..limits::MAX_PAIRS_IN_CONTACT {
            let sigma = sigma0 + j as f64;
            if sigma > self.contact_ratio {
                break;
            }
            n += 1;
            let s = (sigma - self.pitch_point_cycles) * self.base_pitch_m;
            let lambda = if s > 0.0 {
                1.0
            } else if s < 0.0 {
                -1.0
            } else {
                0.0
            };
            sum.force += lambda;
            sum.arm1_m += lambda * (self.arm_pitch_m[0] + s);
            sum.arm2_m += lambda * (self.arm_pitch_m[1] - s);
        }
        let share = turning / f64::from(n.max(1));
        FrictionArms {
            force: sum.force * share,
            arm1_m: sum.arm1_m * share,
            arm2_m: sum.arm2_m * share,
        }
    }

    /// The friction's loads under mesh force `force` (N; only a drive-flank force rubs) at
    /// pinion angle `phi1` (rad) and speed `w1` (rad/s): on the pinion's flank −λμF across
    /// the line of action with moment −λμF·ρ1, on the gear's +λμF with +λμF·ρ2.
    #[inline]
    pub fn loads(&self, force: f64, phi1: f64, w1: f64) -> LateralLoads {
        let f = self.coefficient * force.max(0.0);
        if f == 0.0 {
            return LateralLoads::default();
        }
        let a = self.arms(phi1, w1);
        LateralLoads {
            friction_moment1_nm: -f * a.arm1_m,
            friction_moment2_nm: f * a.arm2_m,
            friction_force_n: f * a.force,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn friction() -> Friction {
        Friction::new(
            &FrictionInput {
                coefficient: 0.1,
                contact_ratio: 1.6,
                pitch_point_cycles: 0.8,
                pressure_angle_rad: 20f64.to_radians(),
            },
            [0.05, 0.07],
            20,
        )
        .unwrap()
        .unwrap()
    }

    #[test]
    fn sliding_changes_sign_at_the_pitch_point_and_dissipates() {
        let f = friction();
        let cycle = 2.0 * std::f64::consts::PI / 20.0;
        // σ0 = 0.7: pairs at 0.7 (approach) and 1.7 > 1.6 (gone): one pair, λ = −1.
        let a = f.arms(0.7 * cycle, 100.0);
        assert_eq!(a.force, -1.0);
        // σ0 = 0.9: one pair in the recess, λ = +1; the arms add to the line of action's
        // length between the tangency points, ρ1 + ρ2 = (rb1 + rb2)·tan αw.
        let a = f.arms(0.9 * cycle, 100.0);
        assert_eq!(a.force, 1.0);
        let s = 0.1 * f.base_pitch_m;
        assert!((a.arm1_m - (f.arm_pitch_m[0] + s)).abs() < 1e-15);
        assert!((a.arm2_m - (f.arm_pitch_m[1] - s)).abs() < 1e-15);
        // σ0 = 0.2: pairs at 0.2 (approach) and 1.2 (recess) share the load: Λ = 0.
        let a = f.arms(0.2 * cycle, 100.0);
        assert!(a.force.abs() < 1e-15);
        // Reversed rotation reverses the sliding; at rest nothing rubs.
        assert_eq!(f.arms(0.9 * cycle, -100.0).force, -1.0);
        assert_eq!(f.arms(0.9 * cycle, 0.0), FrictionArms::default());
        // The power of the friction moments at the nominal speeds is never positive.
        let (rb1, rb2) = (0.05, 0.07);
        for i in 0..200 {
            let phi1 = cycle * i as f64 / 200.0;
            let w1 = 100.0;
            let l = f.loads(1000.0, phi1, w1);
            let power = l.friction_moment1_nm * w1 + l.friction_moment2_nm * w1 * rb1 / rb2;
            assert!(power <= 1e-9, "σ = {}: {power} W", i as f64 / 200.0);
        }
        // A back-flank force does not rub.
        assert_eq!(
            f.loads(-1000.0, 0.9 * cycle, 100.0),
            LateralLoads::default()
        );
    }

    #[test]
    fn bad_friction_and_supports_are_named() {
        let mut raw = FrictionInput {
            coefficient: 0.1,
            contact_ratio: 1.6,
            pitch_point_cycles: 1.7,
            pressure_angle_rad: 0.35,
        };
        let e = Friction::new(&raw, [0.05, 0.07], 20)
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("pitch_point_cycles = 1.7"), "{e}");
        raw.coefficient = 0.9;
        let e = Friction::new(&raw, [0.05, 0.07], 20)
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("friction_coefficient = 0.9"), "{e}");
        raw.coefficient = 0.0;
        assert!(Friction::new(&raw, [0.05, 0.07], 20).unwrap().is_none());
        let b = Bearing {
            stiffness_x_n_per_m: 1e8,
            stiffness_y_n_per_m: 0.0,
            ..Bearing::default()
        };
        let e = Supports::new(&SupportsInput {
            mass1_kg: 1.0,
            mass2_kg: 2.0,
            bearing1: b,
            bearing2: b,
        })
        .unwrap_err()
        .to_string();
        assert!(e.starts_with("bearing1_ky = 0 N/m"), "{e}");
    }
}
