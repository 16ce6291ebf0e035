//! Fuzzing the FMUs' C API with call sequences (deterministic, stable Rust): each input of
//! the committed corpus `tests/fuzz/corpus/fmi_calls/` and its mutations is a program, read
//! byte by byte, of FMI 2.0 calls with good and bad arguments (unknown value references,
//! non-finite and extreme values, wrong times, calls out of order, edited serialized states)
//! made straight to GearMesh.fmu's and Element.fmu's binaries as gearkv loads them. Every call
//! must return an FMI status, no call may crash the host, and every value read with fmi2OK
//! must be finite.

use std::ffi::CString;
use std::ptr::null_mut;

use fmi_import::raw::{CallbackFunctions, Component, FmuStatePtr, Functions};
use fmi_import::{Fmu, VariableKind};
use gearmesh_fuzz::{corpus, fuzz, mutate_bytes, Program};

const OK: i32 = 0;
const FATAL: i32 = 4;

/// Values a program picks from: ordinary, edge and hostile.
const REALS: [f64; 16] = [
    0.0,
    1.0,
    -1.0,
    2e-5,
    1e-5,
    0.5,
    5723.0,
    1e-3,
    1e308,
    -1e308,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    1e-300,
    1e9,
    -2e-5,
];
const INTEGERS: [i32; 10] = [0, 1, -1, 2, 24, 32, 33, 1000, i32::MAX, i32::MIN];

/// One FMU's binary and what a program needs of its model description.
struct Target {
    fmu: Fmu,
    guid: CString,
    resources: CString,
    reals: Vec<u32>,
    integers: Vec<u32>,
    booleans: Vec<u32>,
}

impl Target {
    fn of(fmu: Fmu) -> Self {
        let md = fmu.model_description();
        let of_kind = |f: fn(&VariableKind) -> bool| {
            md.variables
                .iter()
                .filter(|v| f(&v.kind))
                .map(|v| v.value_reference)
                .collect::<Vec<_>>()
        };
        Target {
            guid: CString::new(md.guid.clone()).unwrap(),
            resources: CString::new(fmu.resource_location()).unwrap(),
            reals: of_kind(|k| matches!(k, VariableKind::Real(_))),
            integers: of_kind(|k| matches!(k, VariableKind::Integer(_))),
            booleans: of_kind(|k| matches!(k, VariableKind::Boolean(_))),
            fmu,
        }
    }
}

fn check(call: &str, status: i32) -> i32 {
    assert!((OK..=FATAL).contains(&status), "{call} returned {status}");
    status
}

/// Runs `program` on `t`'s binary; true if some doStep succeeded.
fn run(t: &Target, program: &[u8]) -> bool {
    let f: &Functions = t.fmu.raw_functions().expect("an FMI 2.0 FMU");
    let cb = CallbackFunctions {
        logger: None,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: null_mut(),
    };
    let mut p = Program::new(program);
    let mut c: Component = null_mut();
    let mut states: [FmuStatePtr; 4] = [null_mut(); 4];
    let mut serialized: Vec<u8> = Vec::new();
    let mut time = 0.0;
    let mut stepped = false;
    let mut ops = 0;
    let bad_guid = c"{00000000-0000-0000-0000-000000000000}";
    // SAFETY: every pointer passed is null (where a program asks for it) or points to live
    // memory of the stated length; instances and states are freed exactly once.
    unsafe {
        while !p.done() && ops < 300 {
            ops += 1;
            let op = p.byte() % 18;
            if c.is_null() && op != 0 {
                // Everything but instantiate needs an instance; a null one must be refused.
                check(
                    "a call on a null instance",
                    (f.do_step)(null_mut(), 0.0, 1e-5, 1),
                );
                continue;
            }
            match op {
                0 => {
                    if !c.is_null() {
                        for s in states.iter_mut().filter(|s| !s.is_null()) {
                            check("fmi2FreeFMUstate", (f.free_fmu_state)(c, s));
                        }
                        (f.free_instance)(c);
                    }
                    let b = p.byte();
                    let guid = if b % 4 == 3 {
                        bad_guid.as_ptr()
                    } else {
                        t.guid.as_ptr()
                    };
                    let ty = if b % 3 == 2 { 0 } else { 1 };
                    c = (f.instantiate)(
                        c"fuzz".as_ptr(),
                        ty,
                        guid,
                        t.resources.as_ptr(),
                        &cb,
                        0,
                        0,
                    );
                    time = 0.0;
                }
                1 => {
                    let flags = p.byte();
                    let (tol, start, stop) = (p.pick(&REALS), p.pick(&REALS), p.pick(&REALS));
                    let s = (f.setup_experiment)(
                        c,
                        i32::from(flags & 1),
                        tol,
                        start,
                        i32::from(flags & 2 != 0),
                        stop,
                    );
                    if check("fmi2SetupExperiment", s) == OK && start.is_finite() {
                        time = start;
                    }
                }
                2 => {
                    check(
                        "fmi2EnterInitializationMode",
                        (f.enter_initialization_mode)(c),
                    );
                }
                3 => {
                    check(
                        "fmi2ExitInitializationMode",
                        (f.exit_initialization_mode)(c),
                    );
                }
                4 => {
                    let b = p.byte();
                    let h = if b.is_multiple_of(2) {
                        2e-5
                    } else {
                        p.pick(&REALS)
                    };
                    let at = if b % 8 == 7 { p.pick(&REALS) } else { time };
                    let s = check("fmi2DoStep", (f.do_step)(c, at, h, i32::from(b & 16 != 0)));
                    if s == OK {
                        stepped = true;
                        time = at + h;
                        let mut out = vec![0.0; t.reals.len()];
                        let r = (f.get_real)(c, t.reals.as_ptr(), t.reals.len(), out.as_mut_ptr());
                        if check("fmi2GetReal after a step", r) == OK {
                            for (vr, x) in t.reals.iter().zip(&out) {
                                assert!(x.is_finite(), "after fmi2DoStep OK, vr {vr} = {x}");
                            }
                        }
                    }
                }
                5 => {
                    let n = usize::from(p.byte() % 3) + 1;
                    let vrs: Vec<u32> = (0..n).map(|_| p.vr(&t.reals)).collect();
                    let xs: Vec<f64> = (0..n).map(|_| p.pick(&REALS)).collect();
                    check("fmi2SetReal", (f.set_real)(c, vrs.as_ptr(), n, xs.as_ptr()));
                }
                6 => {
                    let n = usize::from(p.byte() % 4) + 1;
                    let vrs: Vec<u32> = (0..n).map(|_| p.vr(&t.reals)).collect();
                    let mut xs = vec![0.0; n];
                    if check(
                        "fmi2GetReal",
                        (f.get_real)(c, vrs.as_ptr(), n, xs.as_mut_ptr()),
                    ) == OK
                    {
                        for (vr, x) in vrs.iter().zip(&xs) {
                            assert!(x.is_finite(), "fmi2GetReal OK with vr {vr} = {x}");
                        }
                    }
                }
                7 => {
                    let vr = p.vr(&t.integers);
                    let v = p.pick(&INTEGERS);
                    check("fmi2SetInteger", (f.set_integer)(c, &vr, 1, &v));
                }
                8 => {
                    let vr = p.vr(&t.booleans);
                    let v = [0, 1, 2, -1][usize::from(p.byte() % 4)];
                    check("fmi2SetBoolean", (f.set_boolean)(c, &vr, 1, &v));
                }
                9 => {
                    let slot = usize::from(p.byte() % 4);
                    check("fmi2GetFMUstate", (f.get_fmu_state)(c, &mut states[slot]));
                }
                10 => {
                    let slot = usize::from(p.byte() % 4);
                    if !states[slot].is_null() {
                        check("fmi2SetFMUstate", (f.set_fmu_state)(c, states[slot]));
                    }
                }
                11 => {
                    let slot = usize::from(p.byte() % 4);
                    if !states[slot].is_null() {
                        check("fmi2FreeFMUstate", (f.free_fmu_state)(c, &mut states[slot]));
                        states[slot] = null_mut();
                    }
                }
                12 => {
                    let slot = usize::from(p.byte() % 4);
                    let mut size = 0usize;
                    if !states[slot].is_null()
                        && check(
                            "fmi2SerializedFMUstateSize",
                            (f.serialized_fmu_state_size)(c, states[slot], &mut size),
                        ) == OK
                        && size < 1 << 24
                    {
                        serialized = vec![0; size];
                        let s = (f.serialize_fmu_state)(
                            c,
                            states[slot],
                            serialized.as_mut_ptr().cast(),
                            size,
                        );
                        check("fmi2SerializeFMUstate", s);
                    }
                }
                13 => {
                    let slot = usize::from(p.byte() % 4);
                    let edit = p.byte();
                    let mut bytes = serialized.clone();
                    if edit % 2 == 1 && !bytes.is_empty() {
                        let at = usize::from(edit) * 37 % bytes.len();
                        bytes[at] ^= 1 << (edit % 8);
                    }
                    if !states[slot].is_null() {
                        check("fmi2FreeFMUstate", (f.free_fmu_state)(c, &mut states[slot]));
                        states[slot] = null_mut();
                    }
                    let s = (f.de_serialize_fmu_state)(
                        c,
                        bytes.as_ptr().cast(),
                        bytes.len(),
                        &mut states[slot],
                    );
                    check("fmi2DeSerializeFMUstate", s);
                }
                14 => {
                    check("fmi2Reset", (f.reset)(c));
                    time = 0.0;
                }
                15 => {
                    check("fmi2Terminate", (f.terminate)(c));
                }
                16 => {
                    let vr = p.vr(&t.reals);
                    let order = i32::from(p.byte() % 4);
                    let v = p.pick(&REALS);
                    check(
                        "fmi2SetRealInputDerivatives",
                        (f.set_real_input_derivatives)(c, &vr, 1, &order, &v),
                    );
                }
                _ => {
                    let vr = p.vr(&t.reals);
                    let order = i32::from(p.byte() % 3);
                    let mut v = 0.0;
                    check(
                        "fmi2GetRealOutputDerivatives",
                        (f.get_real_output_derivatives)(c, &vr, 1, &order, &mut v),
                    );
                    let mut s = 0;
                    let kind = i32::from(p.byte() % 5);
                    check("fmi2GetStatus", (f.get_status)(c, kind, &mut s));
                    let mut x = 0.0;
                    let r = (f.get_real_status)(c, kind, &mut x);
                    if check("fmi2GetRealStatus", r) == OK {
                        assert!(x.is_finite(), "fmi2GetRealStatus OK with {x}");
                    }
                }
            }
        }
        if !c.is_null() {
            for s in states.iter_mut().filter(|s| !s.is_null()) {
                check("fmi2FreeFMUstate", (f.free_fmu_state)(c, s));
            }
            (f.free_instance)(c);
        }
    }
    stepped
}

fn fuzz_fmu(fmu: Fmu, seed: u64) {
    let target = Target::of(fmu);
    let tally = fuzz(
        "fmi_calls",
        corpus("fmi_calls"),
        seed,
        gearmesh_fuzz::cases(150),
        mutate_bytes,
        |program| run(&target, program),
    );
    // The corpus's lifecycles reach stepping, and so do many of their mutations.
    assert!(tally.accepted * 10 >= tally.runs, "{tally:?}");
}

#[test]
fn gearmesh_survives_any_call_sequence() {
    fuzz_fmu(
        gearkv::package::open_embedded(&gearkv::package::GEARMESH).unwrap(),
        0x5eed_0005,
    );
}

#[test]
fn element_survives_any_call_sequence() {
    fuzz_fmu(
        gearkv::package::open_embedded(&gearkv::package::ELEMENT).unwrap(),
        0x5eed_0006,
    );
}
