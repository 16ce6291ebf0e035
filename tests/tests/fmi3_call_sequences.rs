//! Fuzzing GearMesh3.fmu's FMI 3.0 C API with call sequences, as `fmi_call_sequences.rs` does
//! for FMI 2.0: each input of the committed corpus `tests/fuzz/corpus/fmi3_calls/` and its
//! mutations is a program of FMI 3.0 calls, read byte by byte, with good and bad arguments
//! (unknown value references, counts that do not match the arrays' sizes, structural
//! parameters changed in every state, non-finite values, wrong times, non-0/1 booleans, calls
//! out of order, edited serialized states). Every call must return an FMI status, no call may
//! crash the host, and every value read with fmi3OK must be finite.

use std::ptr::null_mut;

use fmi_import::raw::fmi3::{Fmi3FmuState, Fmi3Instance, Functions3};
use gearmesh_fuzz::{corpus, fuzz, mutate_bytes, Program};
use model_description::fmi3::{self as v3, Type3};
use model_description::gearmesh::TABLE;

const OK: i32 = 0;
const FATAL: i32 = 4;

const REALS: [f64; 12] = [
    0.0,
    1.0,
    -1.0,
    2e-5,
    0.5,
    5723.0,
    1e308,
    f64::NAN,
    f64::INFINITY,
    -1e-300,
    1e9,
    1e-3,
];
const UINTS: [u64; 10] = [0, 1, 2, 24, 32, 33, 128, 129, 1 << 40, u64::MAX];
const COUNTS: [usize; 9] = [0, 1, 2, 3, 20, 24, 32, 64, 128];

/// How many values go with `n` value references: one per variable (right for scalars), or a
/// count that fits an array now and then, or not.
fn count(p: &mut Program, n: usize) -> usize {
    match p.byte() % 3 {
        0 => n,
        _ => p.pick(&COUNTS),
    }
}

/// The FMI 3.0 value references of each type, from the table the XML is written from.
fn vrs_of(ty: Type3) -> Vec<u32> {
    let mut vrs: Vec<u32> = TABLE
        .vars
        .iter()
        .enumerate()
        .filter(|(_, d)| v3::type3(&TABLE, d) == ty)
        .map(|(i, _)| v3::vr3(i))
        .collect();
    if ty == Type3::Float64 {
        vrs.push(v3::TIME_VR);
        vrs.extend(v3::derivative_inputs(&TABLE).map(|(_, d)| d));
    }
    vrs
}

fn check(call: &str, status: i32) -> i32 {
    assert!((OK..=FATAL).contains(&status), "{call} returned {status}");
    status
}

struct Target {
    f: Functions3,
    token: std::ffi::CString,
    float64: Vec<u32>,
    int32: Vec<u32>,
    uint64: Vec<u32>,
    boolean: Vec<u32>,
    /// Scalar Float64 outputs: all finite after every successful step.
    outputs: Vec<u32>,
}

/// Runs `program`; true if some doStep succeeded.
fn run(t: &Target, program: &[u8]) -> bool {
    let f = &t.f;
    let mut p = Program::new(program);
    let mut c: Fmi3Instance = null_mut();
    let mut states: [Fmi3FmuState; 3] = [null_mut(); 3];
    let mut serialized: Vec<u8> = Vec::new();
    let (mut time, mut stepped, mut ops) = (0.0, false, 0);
    let bad = c"{00000000-0000-0000-0000-000000000000}";
    // SAFETY: every pointer passed points to live memory of the stated length (value buffers
    // are as long as the count given); instances and states are freed exactly once.
    unsafe {
        while !p.done() && ops < 300 {
            ops += 1;
            let op = p.byte() % 15;
            if c.is_null() && op != 0 {
                check("a call on a null instance", (f.terminate)(null_mut()));
                continue;
            }
            match op {
                0 => {
                    if !c.is_null() {
                        for s in states.iter_mut().filter(|s| !s.is_null()) {
                            check("fmi3FreeFMUState", (f.free_fmu_state)(c, s));
                        }
                        (f.free_instance)(c);
                    }
                    let b = p.byte();
                    let token = if b % 4 == 3 {
                        bad.as_ptr()
                    } else {
                        t.token.as_ptr()
                    };
                    c = (f.instantiate_co_simulation)(
                        c"fuzz3".as_ptr(),
                        token,
                        c"/tmp/".as_ptr(),
                        false,
                        b % 7 == 6,
                        b % 5 == 4,
                        b % 3 == 2,
                        null_mut(),
                        0,
                        null_mut(),
                        None,
                        None,
                    );
                    time = 0.0;
                }
                1 => {
                    let flags = p.byte();
                    let (tol, start, stop) = (p.pick(&REALS), p.pick(&REALS), p.pick(&REALS));
                    let s = (f.enter_initialization_mode)(
                        c,
                        flags & 1 != 0,
                        tol,
                        start,
                        flags & 2 != 0,
                        stop,
                    );
                    if check("fmi3EnterInitializationMode", s) == OK {
                        time = start;
                    }
                }
                2 => {
                    check(
                        "fmi3ExitInitializationMode",
                        (f.exit_initialization_mode)(c),
                    );
                }
                3 => {
                    let b = p.byte();
                    let h = if b.is_multiple_of(2) {
                        2e-5
                    } else {
                        p.pick(&REALS)
                    };
                    let at = if b % 8 == 7 { p.pick(&REALS) } else { time };
                    let (mut e, mut term, mut early, mut last) = (2u8, 2u8, 2u8, f64::NAN);
                    let s = (f.do_step)(
                        c,
                        at,
                        h,
                        b & 16 != 0,
                        &mut e,
                        &mut term,
                        &mut early,
                        &mut last,
                    );
                    if check("fmi3DoStep", s) == OK {
                        assert_eq!((e, term, early), (0, 0, 0), "doStep's flags");
                        assert!(last.is_finite(), "lastSuccessfulTime {last}");
                        stepped = true;
                        time = at + h;
                        let mut out = vec![0.0; t.outputs.len()];
                        let r = (f.get_float64)(
                            c,
                            t.outputs.as_ptr(),
                            t.outputs.len(),
                            out.as_mut_ptr(),
                            out.len(),
                        );
                        if check("fmi3GetFloat64 after a step", r) == OK {
                            for (vr, x) in t.outputs.iter().zip(&out) {
                                assert!(x.is_finite(), "after fmi3DoStep OK, vr {vr} = {x}");
                            }
                        }
                    }
                }
                4 | 5 => {
                    let n = usize::from(p.byte() % 3) + 1;
                    let vrs: Vec<u32> = (0..n).map(|_| p.vr(&t.float64)).collect();
                    let m = count(&mut p, n);
                    if op == 4 {
                        let xs: Vec<f64> = (0..m).map(|_| p.pick(&REALS)).collect();
                        let s = (f.set_float64)(c, vrs.as_ptr(), n, xs.as_ptr(), m);
                        check("fmi3SetFloat64", s);
                    } else {
                        let mut xs = vec![0.0; m];
                        let s = (f.get_float64)(c, vrs.as_ptr(), n, xs.as_mut_ptr(), m);
                        if check("fmi3GetFloat64", s) == OK {
                            assert!(xs.iter().all(|x| x.is_finite()), "{vrs:?}: {xs:?}");
                        }
                    }
                }
                6 => {
                    let vr = p.vr(&t.int32);
                    let v = [0, 1, -1, 20, 130, i32::MAX, i32::MIN][usize::from(p.byte() % 7)];
                    check("fmi3SetInt32", (f.set_int32)(c, &vr, 1, &v, 1));
                }
                7 => {
                    let vr = p.vr(&t.uint64);
                    let v = p.pick(&UINTS);
                    check("fmi3SetUInt64", (f.set_uint64)(c, &vr, 1, &v, 1));
                    let mut back = 0u64;
                    check("fmi3GetUInt64", (f.get_uint64)(c, &vr, 1, &mut back, 1));
                }
                8 => {
                    let vr = p.vr(&t.boolean);
                    let v = [0u8, 1, 2, 255][usize::from(p.byte() % 4)];
                    check("fmi3SetBoolean", (f.set_boolean)(c, &vr, 1, &v, 1));
                }
                9 => {
                    if p.byte().is_multiple_of(2) {
                        check(
                            "fmi3EnterConfigurationMode",
                            (f.enter_configuration_mode)(c),
                        );
                    } else {
                        check("fmi3ExitConfigurationMode", (f.exit_configuration_mode)(c));
                    }
                }
                10 => {
                    let slot = usize::from(p.byte() % 3);
                    check("fmi3GetFMUState", (f.get_fmu_state)(c, &mut states[slot]));
                }
                11 => {
                    let slot = usize::from(p.byte() % 3);
                    if !states[slot].is_null() {
                        check("fmi3SetFMUState", (f.set_fmu_state)(c, states[slot]));
                    }
                }
                12 => {
                    let slot = usize::from(p.byte() % 3);
                    let edit = p.byte();
                    let mut size = 0usize;
                    if !states[slot].is_null()
                        && check(
                            "fmi3SerializedFMUStateSize",
                            (f.serialized_fmu_state_size)(c, states[slot], &mut size),
                        ) == OK
                        && size < 1 << 24
                    {
                        serialized = vec![0; size];
                        let s =
                            (f.serialize_fmu_state)(c, states[slot], serialized.as_mut_ptr(), size);
                        check("fmi3SerializeFMUState", s);
                    }
                    let mut bytes = serialized.clone();
                    if edit % 2 == 1 && !bytes.is_empty() {
                        let at = usize::from(edit) * 37 % bytes.len();
                        bytes[at] ^= 1 << (edit % 8);
                    }
                    if !states[slot].is_null() {
                        check("fmi3FreeFMUState", (f.free_fmu_state)(c, &mut states[slot]));
                        states[slot] = null_mut();
                    }
                    let s = (f.deserialize_fmu_state)(
                        c,
                        bytes.as_ptr(),
                        bytes.len(),
                        &mut states[slot],
                    );
                    check("fmi3DeserializeFMUState", s);
                }
                13 => {
                    if p.byte().is_multiple_of(2) {
                        check("fmi3Reset", (f.reset)(c));
                        time = 0.0;
                    } else {
                        check("fmi3Terminate", (f.terminate)(c));
                    }
                }
                _ => {
                    // Types the FMU has no variables of: every reference is unknown.
                    let vr = p.vr(&t.float64);
                    let mut x = 0f32;
                    check("fmi3GetFloat32", (f.get_float32)(c, &vr, 1, &mut x, 1));
                    let mut i = 0i64;
                    check("fmi3GetInt64", (f.get_int64)(c, &vr, 1, &mut i, 1));
                }
            }
        }
        if !c.is_null() {
            for s in states.iter_mut().filter(|s| !s.is_null()) {
                check("fmi3FreeFMUState", (f.free_fmu_state)(c, s));
            }
            (f.free_instance)(c);
        }
    }
    stepped
}

#[test]
fn gearmesh3_survives_any_call_sequence() {
    let fmu = gearkv::package::open_embedded(&gearkv::package::GEARMESH3).unwrap();
    let outputs = TABLE
        .vars
        .iter()
        .enumerate()
        .filter(|(_, d)| {
            d.causality == model_description::Causality::Output
                && v3::type3(&TABLE, d) == Type3::Float64
        })
        .map(|(i, _)| v3::vr3(i))
        .collect();
    let target = Target {
        f: *fmu.raw_functions3().expect("an FMI 3.0 FMU"),
        token: std::ffi::CString::new(fmu.model_description().guid.clone()).unwrap(),
        float64: vrs_of(Type3::Float64),
        int32: vrs_of(Type3::Int32),
        uint64: vrs_of(Type3::UInt64),
        boolean: vrs_of(Type3::Boolean),
        outputs,
    };
    let tally = fuzz(
        "fmi3_calls",
        corpus("fmi3_calls"),
        0x5eed_0007,
        gearmesh_fuzz::cases(150),
        mutate_bytes,
        |program| run(&target, program),
    );
    assert!(tally.accepted * 10 >= tally.runs, "{tally:?}");
    drop(fmu);
}
