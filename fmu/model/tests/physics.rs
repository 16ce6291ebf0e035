//! Physics checks of the gear pair against closed forms.

mod common;
use common::*;
use std::f64::consts::PI;

const K: f64 = 5.0e7;

/// Balanced constant torques on a free pair (tau2 = tau1·rb2/rb1): the pair accelerates as
/// one body, so with w1 = 0 at the start and no TE it stays at rest in static equilibrium.
#[test]
fn static_equilibrium_under_balanced_torques() {
    let tau1 = 20.0;
    let b = 2.5e-5;
    let mut sim = Sim::new(&[("k_mean", K), ("backlash_half", b)], &[], &[]);
    sim.set("tau1", tau1);
    sim.set("tau2", tau1 * RB2 / RB1);
    for _ in 0..50 {
        sim.step(1e-4);
    }
    let f = sim.get("mesh_force");
    let x = sim.get("dte");
    let f_static = tau1 / RB1;
    assert!(
        (f - f_static).abs() < 1e-9 * f_static,
        "F = {f}, expected {f_static}"
    );
    assert!((x - (b + f_static / K)).abs() < 1e-12, "x = {x}");
    assert!((sim.get("mesh_force_max") - f_static).abs() < 1e-6 * f_static);
    assert_eq!(sim.get_int("contact_state"), 1);
}

/// Amplitude of the steady mesh-force oscillation at the mesh frequency over the last
/// `periods` mesh periods, by projection on cos and sin of the mesh phase.
fn mesh_order_amplitude(sim: &mut Sim, w1: f64, periods: usize, per_period: usize) -> f64 {
    let tm = 2.0 * PI / (20.0 * w1);
    let h = tm / per_period as f64;
    let (mut c, mut s) = (0.0, 0.0);
    let n = periods * per_period;
    for _ in 0..n {
        sim.step(h);
        let f = sim.get("mesh_force");
        let psi = sim.get("mesh_phase");
        c += f * psi.cos();
        s += f * psi.sin();
    }
    2.0 * (c * c + s * s).sqrt() / n as f64
}

/// Constant stiffness, no backlash, sinusoidal TE e = E·cos ψ at constant mean speed: the
/// relative coordinate obeys m_e·ẍ + c·ẋ + k·x = F_m − m_e·ë, so the dynamic force
/// F = k·x + c·ẋ has amplitude E·m_e·Ω²·√(k² + (cΩ)²) / √((k − m_e·Ω²)² + (cΩ)²).
#[test]
fn linear_closed_form_over_speed_ratios() {
    let e_amp = 1.0e-6;
    let zeta = 0.05;
    let wn = (K / equivalent_mass()).sqrt();
    let tau1 = 20.0;
    for ratio in [0.3, 0.6, 0.9, 1.0, 1.2, 2.0, 3.0] {
        let omega = ratio * wn; // mesh angular frequency
        let w1 = omega / 20.0;
        // Large inertias keep the mean speed constant while m_e stays what the closed form uses.
        let (j1, j2) = (J1 * 1e4, J2 * 1e4);
        let me_big = j1 * j2 / (j1 * RB2 * RB2 + j2 * RB1 * RB1);
        let k_big = K * 1e4;
        let c_big = 2.0 * zeta * (k_big * me_big).sqrt();
        let mut sim = Sim::new(
            &[
                ("J1", j1),
                ("J2", j2),
                ("k_mean", k_big),
                ("backlash_half", 0.0),
                ("damping_ratio", zeta),
                ("te_cos[1]", e_amp),
                ("w1_start", w1),
            ],
            &[("te_harmonics", 1)],
            &[],
        );
        sim.set("tau1", tau1);
        sim.set("tau2", tau1 * RB2 / RB1);
        let settle = (8.0 / (zeta * ratio.min(1.0))).ceil() as usize;
        mesh_order_amplitude(&mut sim, w1, settle, 8);
        let measured = mesh_order_amplitude(&mut sim, w1, 40, 16);
        let om2 = me_big * omega * omega;
        let expected = e_amp * om2 * (k_big * k_big + (c_big * omega).powi(2)).sqrt()
            / ((k_big - om2).powi(2) + (c_big * omega).powi(2)).sqrt();
        let err = (measured - expected).abs() / expected;
        assert!(
            err < 5e-5,
            "ratio {ratio}: amplitude {measured:.6e} N vs closed form {expected:.6e} N ({:.4} %)",
            err * 100.0
        );
        println!(
            "ratio {ratio}: {measured:.6e} N vs {expected:.6e} N ({:+.4} %)",
            (measured / expected - 1.0) * 100.0
        );
    }
}

/// Runs `periods` mesh periods at pinion speed `w1` and returns the totals of the per-step
/// contact statistics.
fn contact_stats(sim: &mut Sim, w1: f64, periods: usize) -> (i32, i32, f64) {
    let tm = 2.0 * PI / (20.0 * w1);
    let (mut losses, mut impacts, mut separated) = (0, 0, 0.0);
    for _ in 0..periods {
        sim.step(tm);
        losses += sim.get_int("contact_losses");
        impacts += sim.get_int("back_impacts");
        separated += sim.get("time_separated");
    }
    (losses, impacts, separated)
}

/// Near resonance the linear DTE amplitude is E·Ω²/(2ζ); contact is lost once it exceeds the
/// static deflection F/k, and with a small backlash the back flanks are hit.
#[test]
fn contact_loss_and_back_flank_impacts_once_excitation_exceeds_static_deflection() {
    let tau1 = 20.0;
    let zeta = 0.05;
    let static_deflection = tau1 / RB1 / K; // ≈ 2.9e-5 m
    let wn = (K / equivalent_mass()).sqrt();
    let w1 = wn / 20.0;
    let run = |e_amp: f64| {
        let mut sim = Sim::new(
            &[
                ("k_mean", K),
                ("backlash_half", 1.0e-5),
                ("damping_ratio", zeta),
                ("te_cos[1]", e_amp),
                ("w1_start", w1),
            ],
            &[("te_harmonics", 1)],
            &[],
        );
        sim.set("tau1", tau1);
        sim.set("tau2", tau1 * RB2 / RB1);
        contact_stats(&mut sim, w1, 200);
        contact_stats(&mut sim, w1, 200)
    };
    // Linear amplitude 10·E: 1e-6 m is far below the static deflection, 1e-5 m far above.
    let (losses, impacts, separated) = run(0.1 * static_deflection / 10.0);
    assert_eq!(
        (losses, impacts),
        (0, 0),
        "no contact loss expected below the static deflection"
    );
    assert_eq!(separated, 0.0);
    let (losses, impacts, separated) = run(3.0 * static_deflection / 10.0);
    println!("3x static: {losses} losses, {impacts} back impacts, {separated:.3e} s separated");
    assert!(losses > 10, "contact losses: {losses}");
    assert!(separated > 0.0);
    let (losses, impacts, _) = run(10.0 * static_deflection / 10.0);
    println!("10x static: {losses} losses, {impacts} back impacts");
    assert!(impacts > 10, "back-flank impacts: {impacts}");
}

/// During a run-up the stiffness follows the mesh phase ψ = z1·φ1, not time.
#[test]
fn stiffness_follows_mesh_phase_during_run_up() {
    let a1 = 0.2 * K;
    let b3 = -0.05 * K;
    let mut sim = Sim::new(
        &[("k_mean", K), ("k_cos[1]", a1), ("k_sin[3]", b3)],
        &[("k_harmonics", 3)],
        &[],
    );
    sim.set("tau1", 0.5);
    sim.set("tau2", 0.0);
    let mut last_w = 0.0;
    for _ in 0..400 {
        sim.step(2.5e-4);
        let psi = sim.get("mesh_phase");
        assert!((psi - 20.0 * sim.get("phi1")).abs() < 1e-9 * psi.abs().max(1.0));
        let k = sim.get("mesh_stiffness");
        let expected = K + a1 * psi.cos() + b3 * (3.0 * psi).sin();
        assert!(
            (k - expected).abs() < 1e-6 * K,
            "k = {k}, expected {expected} at psi = {psi}"
        );
        last_w = sim.get("w1");
    }
    assert!(last_w > 50.0, "the pinion ran up to {last_w} rad/s");
}

/// Amplitude of `signal` at `order` (cycles per pinion revolution), sampled at uniform pinion
/// angles over whole revolutions.
fn order_amplitude(signal: &[f64], samples_per_rev: usize, order: f64) -> f64 {
    let (mut c, mut s) = (0.0, 0.0);
    for (i, f) in signal.iter().enumerate() {
        let a = 2.0 * PI * order * i as f64 / samples_per_rev as f64;
        c += f * a.cos();
        s += f * a.sin();
    }
    2.0 * (c * c + s * s).sqrt() / signal.len() as f64
}

/// Runout of the pinion appears at order 1, runout of the gear at order z1/z2, a pitch
/// deviation pattern with 3 cycles per revolution at order 3 (orders of the pinion rotation).
#[test]
fn runout_and_pitch_errors_excite_their_orders() {
    // J1 = J2 = 1e-3 kg·m² put the mesh resonance at ω_n ≈ 5000 rad/s; the shaft orders of
    // w1 = 1500 rad/s lie below it and the mesh order (30000 rad/s) far above.
    const J: f64 = 1e-3;
    let w1 = 1500.0;
    let revs = 26; // whole revolutions of both gears (lcm of 20 and 26 teeth / 20)
    let per_rev = 520;
    let spectrum = |reals: &[(&str, f64)]| -> Vec<f64> {
        let mut params = vec![("k_mean", K), ("w1_start", w1), ("J1", J), ("J2", J)];
        params.extend_from_slice(reals);
        let mut sim = Sim::new(&params, &[], &[]);
        sim.set("tau1", 20.0);
        sim.set("tau2", 20.0 * RB2 / RB1);
        let h = 2.0 * PI / w1 / per_rev as f64;
        // Settle: the start transient decays as exp(−ζ·ω_n·t), ω_n ≈ 5000 rad/s.
        for _ in 0..10 * per_rev {
            sim.step(h);
        }
        (0..revs * per_rev)
            .map(|_| {
                sim.step(h);
                sim.get("mesh_force")
            })
            .collect()
    };
    let orders =
        |sig: &[f64]| [1.0, 20.0 / 26.0, 2.0, 3.0, 4.0].map(|o| order_amplitude(sig, per_rev, o));

    let pinion = orders(&spectrum(&[("runout1_amplitude", 5e-6)]));
    let gear = orders(&spectrum(&[("runout2_amplitude", 5e-6)]));
    let pitch_values: Vec<(String, f64)> = (0..20)
        .map(|j| {
            (
                format!("pitch_dev[{}]", j + 1),
                3e-6 * (2.0 * PI * 3.0 * j as f64 / 20.0).cos(),
            )
        })
        .collect();
    let pitch_params: Vec<(&str, f64)> =
        pitch_values.iter().map(|(n, v)| (n.as_str(), *v)).collect();
    let pitch = orders(&spectrum(&pitch_params));

    // Each line has the amplitude of the linear transfer function at its frequency.
    let me = J * J / (J * RB2 * RB2 + J * RB1 * RB1);
    let c = 2.0 * 0.07 * (K * me).sqrt();
    let linear = |e: f64, w: f64| {
        let om2 = me * w * w;
        e * om2 * (K * K + (c * w).powi(2)).sqrt() / ((K - om2).powi(2) + (c * w).powi(2)).sqrt()
    };
    let expected_pinion = linear(5e-6, w1);
    let expected_gear = linear(5e-6, w1 * 20.0 / 26.0);
    println!("pinion runout {pinion:?} (order 1 expected {expected_pinion:.3} N)\ngear runout {gear:?} (order z1/z2 expected {expected_gear:.3} N)\npitch {pitch:?}");
    assert!(
        (pinion[0] - expected_pinion).abs() < 0.01 * expected_pinion,
        "pinion runout at order 1: {pinion:?}"
    );
    assert!(
        pinion[1] < 0.01 * pinion[0] && pinion[2] < 0.01 * pinion[0],
        "pinion runout elsewhere: {pinion:?}"
    );
    assert!(
        (gear[1] - expected_gear).abs() < 0.01 * expected_gear,
        "gear runout at order z1/z2: {gear:?}"
    );
    assert!(gear[0] < 0.01 * gear[1], "gear runout at order 1: {gear:?}");
    assert!(
        pitch[3] > 10.0 * pitch[2].max(pitch[4]).max(pitch[0]),
        "pitch pattern of 3 cycles/rev: {pitch:?}"
    );
}

/// Representative rated-speed case with stiffness variation, TE and backlash: halving the
/// internal step changes the peak mesh force by less than 0.1 %.
#[test]
fn halving_the_internal_step_changes_peak_force_by_less_than_a_tenth_percent() {
    let w1 = 54_600.0 * 2.0 * PI / 60.0;
    let peak = |fraction: f64| {
        let mut sim = Sim::new(
            &[
                ("k_mean", K),
                ("k_cos[1]", 0.15 * K),
                ("k_cos[2]", 0.03 * K),
                ("te_cos[1]", 3e-6),
                ("te_sin[2]", 1e-6),
                ("backlash_half", 2.5e-5),
                ("w1_start", w1),
                ("J1", 1e-4),
                ("J2", 2e-4),
                ("step_fraction_mesh", fraction),
                ("step_fraction_natural", fraction),
            ],
            &[("k_harmonics", 2), ("te_harmonics", 2)],
            &[],
        );
        sim.set("tau1", 20.0);
        sim.set("tau2", 20.0 * RB2 / RB1);
        for _ in 0..100 {
            sim.step(1e-4);
        }
        let mut f_max: f64 = 0.0;
        for _ in 0..50 {
            sim.step(1e-4);
            f_max = f_max.max(sim.get("mesh_force_max"));
        }
        f_max
    };
    let (coarse, fine) = (peak(0.02), peak(0.01));
    let change = (coarse - fine).abs() / fine;
    println!(
        "F_max {coarse:.4} N at 1/50, {fine:.4} N at 1/100: {:.5} %",
        change * 100.0
    );
    assert!(change < 1e-3, "F_max changed by {:.4} %", change * 100.0);
}

/// Variable communication step sizes give the same trajectory as uniform ones.
#[test]
fn variable_communication_steps_agree_with_uniform_ones() {
    let make = || {
        let mut sim = Sim::new(
            &[
                ("k_mean", K),
                ("k_cos[1]", 0.1 * K),
                ("te_cos[1]", 2e-6),
                ("w1_start", 2000.0),
            ],
            &[("k_harmonics", 1), ("te_harmonics", 1)],
            &[],
        );
        sim.set("tau1", 20.0);
        sim.set("tau2", 20.0 * RB2 / RB1);
        sim
    };
    let mut uniform = make();
    for _ in 0..100 {
        uniform.step(1e-4);
    }
    let mut varied = make();
    let sizes: [f64; 4] = [0.37e-4, 1.63e-4, 0.5e-4, 1.5e-4];
    let mut t = 0.0;
    let mut i = 0;
    while t < 1e-2 - 1e-12 {
        let h = sizes[i % 4].min(1e-2 - t);
        varied.step(h);
        t += h;
        i += 1;
    }
    for name in ["phi1", "w1", "phi2", "w2", "dte"] {
        let (a, b) = (uniform.get(name), varied.get(name));
        assert!(
            (a - b).abs() <= 1e-7 * a.abs().max(1e-9),
            "{name}: {a} vs {b}"
        );
    }
}

/// Without backlash there is no gap: a start exactly at x = 0 is in contact (it used to be
/// classified "separated", so the first internal step ran without the spring), and with no
/// damping the mesh's energy ½·m_e·ẋ² + ½·k·x² is kept through the first steps.
#[test]
fn a_start_on_the_contact_boundary_is_in_contact() {
    let rb1 = 0.0135946;
    let rb2 = 0.0176730;
    let w1 = 100.0;
    // x = q = rb1·φ1 − rb2·φ2 = 0 at the start, relative speed ẋ = rb1·ω1 − rb2·ω2 = 0.01 m/s.
    let w2 = (rb1 * w1 - 0.01) / rb2;
    let mut sim = Sim::new(
        &[
            ("backlash_half", 0.0),
            ("damping_ratio", 0.0),
            ("w1_start", w1),
            ("w2_start", w2),
        ],
        &[],
        &[("start_in_equilibrium", false)],
    );
    assert_eq!(
        sim.get_int("contact_state"),
        1,
        "drive-flank contact at x = 0"
    );
    let (j1, j2, k) = (2.5e-6, 5.35e-6, 5.0e7);
    let me = j1 * j2 / (j1 * rb2 * rb2 + j2 * rb1 * rb1);
    let energy = |x: f64, v: f64| 0.5 * me * v * v + 0.5 * k * x * x;
    let e0 = energy(sim.get("dte"), sim.get("dte_rate"));
    for _ in 0..20 {
        sim.step(1e-6);
    }
    let e1 = energy(sim.get("dte"), sim.get("dte_rate"));
    assert!(sim.get("mesh_force").abs() > 0.0, "the spring acts");
    assert!((e1 - e0).abs() < 1e-6 * e0, "energy {e0:e} -> {e1:e}");
}
