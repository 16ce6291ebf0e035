//! The FMI layer's inputs reach the physics: input derivatives ramp the torques within a step.

mod common;
use common::*;

const K: f64 = 5.0e7;

/// A first-order input derivative ramps the torque across a single long step: the reduced
/// angular momentum J1·ω1 + J2·ω2·rb1/rb2 = ∫(τ1 − τ2·rb1/rb2) dt, exactly, whatever the mesh.
#[test]
fn input_derivative_ramps_torque_across_a_step() {
    let mut sim = Sim::new(&[("k_mean", K)], &[], &[]);
    sim.set("tau1", 0.0);
    sim.set("tau2", 0.0);
    let slope = 1000.0; // N·m/s
    sim.inst
        .set_real_input_derivatives(&[vr("tau1")], &[1], &[slope])
        .unwrap();
    let h = 0.01;
    sim.step(h);
    let momentum = J1 * sim.get("w1") + J2 * sim.get("w2") * RB1 / RB2;
    let expected = slope * h * h / 2.0;
    assert!(
        (momentum - expected).abs() < 1e-9 * expected,
        "momentum {momentum}, expected {expected}"
    );
}
