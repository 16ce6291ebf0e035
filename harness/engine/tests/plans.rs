//! The engine on in-process components only: plan checks, plans as JSON. (A two-inertia
//! train against its closed form and the coupling check need the linearised train: gearkv's
//! `tests/engine_plans.rs`.)

mod common;

use common::motor_shaft_inertia;
use cosim_engine::{Connection, Error, Plan, System};

#[test]
fn every_bad_connection_is_named() {
    let mut plan = motor_shaft_inertia(1e3, 0.0, 1e-2, 10.0, 0.0, 1e-4);
    plan.connections.retain(|c| c.to != "shaft.w_b"); // missing
    plan.connections
        .push(Connection::new("disc.omega", "shaft.phi_a")); // mistyped, and phi_a fed twice
    plan.connections
        .push(Connection::new("shaft.torque", "nowhere.tau"));
    let err = match System::new(plan, &[]) {
        Err(Error::Plan(errors)) => errors,
        Err(e) => panic!("unexpected error {e}"),
        Ok(_) => panic!("a broken plan was accepted"),
    };
    let text = err.join("\n");
    println!("{text}");
    assert!(
        text.contains("shaft.w_b is an input with no connection"),
        "{text}"
    );
    assert!(
        text.contains("disc.omega: component disc has no variable \"omega\""),
        "{text}"
    );
    assert!(text.contains("no component \"nowhere\""), "{text}");
    assert!(
        text.contains("shaft.phi_a is fed by more than one connection"),
        "{text}"
    );
    assert_eq!(err.len(), 4, "{text}");
}

#[test]
fn plans_round_trip_through_json() {
    let plan = motor_shaft_inertia(1e3, 0.02, 1e-2, 10.0, 1e-3, 1e-4);
    let text = serde_json::to_string(&plan).unwrap();
    let back: Plan = serde_json::from_str(&text).unwrap();
    assert_eq!(plan, back);
}
