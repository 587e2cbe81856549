//! Native side of `make bench`.
//!
//! ```text
//! rotations-bench-native accuracy CASES.json OUT_DIR
//!     glam and nalgebra on the accuracy cases: writes OUT_DIR/acc-glam.json and
//!     OUT_DIR/acc-nalgebra.json (format: bench/accuracy/peers.mjs)
//! rotations-bench-native speed OUT.json [--reps-small R] [--reps-large R] [--sizes 10000,1000000]
//!     ns per element of the crate's batch kernels (rotations::batch::*_into,
//!     f64 and f32), glam (f64 and f32) and nalgebra loops, and a memcpy of the
//!     output's size, interleaved, median of R reps after a warm-up
//! ```

use std::collections::BTreeMap;
use std::hint::black_box;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::time::Instant;

use glam::{DMat3, DQuat, DVec3, EulerRot, Mat3, Quat, Vec3};
use nalgebra::{Matrix3, Quaternion, Rotation3, Unit, UnitQuaternion, Vector3};
use rotations::batch::{self, ConvertOptions, Format};
use serde_json::{json, Value};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    match args.get(1).map(String::as_str) {
        Some("accuracy") if args.len() == 4 => accuracy(&args[2], &args[3]),
        Some("speed") if args.len() >= 3 => speed(&args[2], &args[3..]),
        _ => {
            eprintln!("usage: {} accuracy CASES.json OUT_DIR | speed OUT.json [--reps-small R] [--reps-large R] [--sizes N,N]", args[0]);
            std::process::exit(2);
        }
    }
}

// ---------------------------------------------------------------------------
// accuracy

const TAIT_BRYAN: [&str; 6] = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"];

fn glam_euler(seq: &str) -> Option<EulerRot> {
    Some(match seq {
        "XYZ" => EulerRot::XYZ,
        "XZY" => EulerRot::XZY,
        "YXZ" => EulerRot::YXZ,
        "YZX" => EulerRot::YZX,
        "ZXY" => EulerRot::ZXY,
        "ZYX" => EulerRot::ZYX,
        "XYX" => EulerRot::XYX,
        "XZX" => EulerRot::XZX,
        "YXY" => EulerRot::YXY,
        "YZY" => EulerRot::YZY,
        "ZXZ" => EulerRot::ZXZ,
        "ZYZ" => EulerRot::ZYZ,
        _ => return None,
    })
}

/// One result in the adapters' format: `[kind, values]`, `["error", msg]` or `["n/a"]`.
type Output = Option<(String, Vec<f64>)>;

fn result_json(r: std::thread::Result<Output>) -> Value {
    match r {
        Ok(Some((kind, values))) => json!([kind, values.iter().map(|v| if v.is_finite() { json!(v) } else { Value::Null }).collect::<Vec<_>>()]),
        Ok(None) => json!(["n/a"]),
        Err(panic) => {
            let msg = panic
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| panic.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "panic".to_owned());
            json!(["error", format!("panic: {msg}")])
        }
    }
}

struct Case {
    operation: String,
    sequence: Option<String>,
    input: Vec<f64>,
}

fn glam_case(c: &Case) -> Output {
    let i = &c.input;
    // Case inputs: quaternion [w, x, y, z], matrix row-major, Euler [a, b, c] in sequence order.
    let q = |k: usize| DQuat::from_xyzw(i[k + 1], i[k + 2], i[k + 3], i[k]);
    let m = || DMat3::from_cols_array(&[i[0], i[3], i[6], i[1], i[4], i[7], i[2], i[5], i[8]]);
    let quat = |q: DQuat| Some(("q_xyzw".to_owned(), q.to_array().to_vec()));
    let aa = |(axis, angle): (DVec3, f64)| Some(("aa".to_owned(), vec![axis.x, axis.y, axis.z, angle]));
    let seq = c.sequence.as_deref().unwrap_or("");
    match c.operation.as_str() {
        "quaternion_to_matrix" => Some(("m_col".to_owned(), DMat3::from_quat(q(0)).to_cols_array().to_vec())),
        "matrix_to_quaternion" => quat(DQuat::from_mat3(&m())),
        // glam has no matrix -> axis-angle: from_mat3, then to_axis_angle, as a user would.
        "matrix_to_axis_angle" => aa(DQuat::from_mat3(&m()).to_axis_angle()),
        "quaternion_to_axis_angle" => aa(q(0).to_axis_angle()),
        "matrix_to_euler" => {
            let (a, b, cc) = m().to_euler(glam_euler(seq)?);
            Some((format!("eul:{seq}"), vec![a, b, cc]))
        }
        "quaternion_to_euler" => {
            let (a, b, cc) = q(0).to_euler(glam_euler(seq)?);
            Some((format!("eul:{seq}"), vec![a, b, cc]))
        }
        "euler_to_quaternion" => quat(DQuat::from_euler(glam_euler(seq)?, i[0], i[1], i[2])),
        "slerp" => quat(q(0).slerp(q(4), i[8])),
        _ => None,
    }
}

fn axis(letter: char) -> Unit<Vector3<f64>> {
    match letter {
        'X' => Vector3::x_axis(),
        'Y' => Vector3::y_axis(),
        _ => Vector3::z_axis(),
    }
}

/// nalgebra's Euler angles: `euler_angles()` / `from_euler_angles(roll, pitch, yaw)`
/// are intrinsic ZYX with the angles reversed (R = Rz(yaw) Ry(pitch) Rx(roll));
/// `Rotation3::euler_angles_ordered(axes, false)` takes any Tait-Bryan sequence
/// (it asserts that the first axis is orthogonal to the other two, so it panics on
/// the proper sequences like ZYZ: n/a there).
fn nalgebra_euler_out(r: &Rotation3<f64>, seq: &str) -> Output {
    if seq == "ZYX" {
        let (roll, pitch, yaw) = r.euler_angles();
        return Some(("eul:ZYX".to_owned(), vec![yaw, pitch, roll]));
    }
    if !TAIT_BRYAN.contains(&seq) {
        return None;
    }
    let s: Vec<char> = seq.chars().collect();
    let (angles, _observable) = r.euler_angles_ordered([axis(s[0]), axis(s[1]), axis(s[2])], false);
    Some((format!("eul:{seq}"), angles.to_vec()))
}

fn nalgebra_case(c: &Case) -> Output {
    let i = &c.input;
    let q = |k: usize| UnitQuaternion::from_quaternion(Quaternion::new(i[k], i[k + 1], i[k + 2], i[k + 3]));
    let m = || Rotation3::from_matrix_unchecked(Matrix3::new(i[0], i[1], i[2], i[3], i[4], i[5], i[6], i[7], i[8]));
    let quat = |q: UnitQuaternion<f64>| Some(("q_wxyz".to_owned(), vec![q.w, q.i, q.j, q.k]));
    // axis_angle() is None for the identity (angle 0): the identity.
    let aa = |r: Option<(Unit<Vector3<f64>>, f64)>| {
        Some((
            "aa".to_owned(),
            match r {
                Some((a, angle)) => vec![a.x, a.y, a.z, angle],
                None => vec![1.0, 0.0, 0.0, 0.0],
            },
        ))
    };
    let seq = c.sequence.as_deref().unwrap_or("");
    match c.operation.as_str() {
        "quaternion_to_matrix" => {
            Some(("m_col".to_owned(), q(0).to_rotation_matrix().matrix().as_slice().to_vec()))
        }
        "matrix_to_quaternion" => quat(UnitQuaternion::from_rotation_matrix(&m())),
        "matrix_to_axis_angle" => aa(m().axis_angle()),
        "quaternion_to_axis_angle" => aa(q(0).axis_angle()),
        "matrix_to_euler" => nalgebra_euler_out(&m(), seq),
        "quaternion_to_euler" => {
            if seq == "ZYX" {
                let (roll, pitch, yaw) = q(0).euler_angles();
                Some(("eul:ZYX".to_owned(), vec![yaw, pitch, roll]))
            } else {
                nalgebra_euler_out(&q(0).to_rotation_matrix(), seq)
            }
        }
        "euler_to_quaternion" if seq == "ZYX" => quat(UnitQuaternion::from_euler_angles(i[2], i[1], i[0])),
        "euler_to_quaternion" => None, // only roll-pitch-yaw
        "slerp" => quat(q(0).slerp(&q(4), i[8])),
        _ => None,
    }
}

/// The exact version of a dependency, from the `name = "=x.y.z"` pin in Cargo.toml.
fn pinned(name: &str) -> String {
    include_str!("../Cargo.toml")
        .lines()
        .find_map(|l| l.strip_prefix(&format!("{name} = \"=")).map(|v| v.trim_end_matches('"').to_owned()))
        .unwrap_or_else(|| "unknown".to_owned())
}

fn accuracy(cases_path: &str, out_dir: &str) {
    let doc: Value = serde_json::from_str(&std::fs::read_to_string(cases_path).expect("read cases"))
        .expect("cases JSON");
    let cases: Vec<Case> = doc["cases"]
        .as_array()
        .expect("cases")
        .iter()
        .map(|c| Case {
            operation: c["operation"].as_str().unwrap().to_owned(),
            sequence: c["sequence"].as_str().map(str::to_owned),
            input: c["input"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect(),
        })
        .collect();
    std::panic::set_hook(Box::new(|_| {})); // panics are results here, not noise
    let libraries: [(&str, String, fn(&Case) -> Output); 2] = [
        ("glam", pinned("glam"), glam_case),
        ("nalgebra", pinned("nalgebra"), nalgebra_case),
    ];
    for (name, version, f) in libraries {
        let start = Instant::now();
        let results: Vec<Value> = cases
            .iter()
            .map(|c| result_json(catch_unwind(AssertUnwindSafe(|| f(c)))))
            .collect();
        let path = format!("{out_dir}/acc-{name}.json");
        let out = json!({"library": name, "version": version, "results": results});
        std::fs::write(&path, serde_json::to_string(&out).unwrap() + "\n").expect("write results");
        println!(
            "accuracy adapter {name} {version}: {} cases in {:.0} ms -> {path}",
            cases.len(),
            start.elapsed().as_secs_f64() * 1e3
        );
    }
    let _ = std::panic::take_hook();
}

// ---------------------------------------------------------------------------
// speed

/// A small deterministic generator (splitmix64).
struct Rng(u64);
impl Rng {
    fn next_f64(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }
    /// A uniformly distributed unit quaternion (Shoemake), x, y, z, w.
    fn quaternion(&mut self) -> [f64; 4] {
        let (u1, u2, u3) = (self.next_f64(), self.next_f64(), self.next_f64());
        let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
        let tau = std::f64::consts::TAU;
        [a * (tau * u2).sin(), a * (tau * u2).cos(), b * (tau * u3).sin(), b * (tau * u3).cos()]
    }
}

/// Inputs for N elements (f64 and f32 copies).
struct Data {
    q: Vec<f64>,       // x, y, z, w
    q2: Vec<f64>,      // a second set, for products and slerp
    m: Vec<f64>,       // row-major (the crate's default)
    mc: Vec<f64>,      // column-major (glam, nalgebra)
    v: Vec<f64>,       // vectors
    e: Vec<f64>,       // ZYX angles a, b, c: R = Rz(a) Ry(b) Rx(c)
    q32: Vec<f32>,
    q2_32: Vec<f32>,
    m32: Vec<f32>,
    mc32: Vec<f32>,
    v32: Vec<f32>,
    e32: Vec<f32>,
}

fn make_data(n: usize) -> Data {
    let mut rng = Rng(0x5EED_0006);
    let (mut q, mut q2, mut m, mut mc, mut v, mut e) = (vec![], vec![], vec![], vec![], vec![], vec![]);
    for _ in 0..n {
        let a = rng.quaternion();
        let b = rng.quaternion();
        q.extend_from_slice(&a);
        q2.extend_from_slice(&b);
        let mat = DMat3::from_quat(DQuat::from_array(a));
        mc.extend_from_slice(&mat.to_cols_array());
        m.extend_from_slice(&mat.transpose().to_cols_array());
        v.extend_from_slice(&[rng.next_f64() * 2.0 - 1.0, rng.next_f64() * 2.0 - 1.0, rng.next_f64() * 2.0 - 1.0]);
        let pi = std::f64::consts::PI;
        e.extend_from_slice(&[(rng.next_f64() * 2.0 - 1.0) * pi, (rng.next_f64() - 0.5) * pi, (rng.next_f64() * 2.0 - 1.0) * pi]);
    }
    let f32s = |x: &Vec<f64>| x.iter().map(|&v| v as f32).collect::<Vec<f32>>();
    Data { q32: f32s(&q), q2_32: f32s(&q2), m32: f32s(&m), mc32: f32s(&mc), v32: f32s(&v), e32: f32s(&e), q, q2, m, mc, v, e }
}

const OPS: [(&str, &str, usize); 7] = [
    ("q2m", "quaternion → matrix", 9),
    ("m2q", "matrix → quaternion", 4),
    ("qmul", "quaternion · quaternion", 4),
    ("rotate", "rotate a vector", 3),
    ("slerp", "slerp", 4),
    ("e2q", "Euler ZYX → quaternion", 4),
    ("q2e", "quaternion → Euler ZYX", 3),
];
const T: f64 = 0.3;

type Kernel<'a> = Box<dyn FnMut() + 'a>;

fn fmt(name: &str) -> Format {
    Format::parse(name).expect("format")
}

/// The crate's batch kernels, into a preallocated output.
fn rotations_f64<'a>(op: &str, d: &'a Data, out: &'a mut Vec<f64>) -> Kernel<'a> {
    let o = ConvertOptions::default();
    match op {
        "q2m" => Box::new(move || batch::convert_into(&d.q, fmt("quaternion"), fmt("matrix"), &o, out).unwrap()),
        "m2q" => Box::new(move || batch::convert_into(&d.m, fmt("matrix"), fmt("quaternion"), &o, out).unwrap()),
        "qmul" => Box::new(move || batch::compose_quaternions_into(&d.q, &d.q2, out).unwrap()),
        "rotate" => Box::new(move || batch::rotate_vectors_into(&d.q, &d.v, out).unwrap()),
        "slerp" => Box::new(move || batch::slerp_quaternions_into(&d.q, &d.q2, T, out).unwrap()),
        "e2q" => Box::new(move || batch::convert_into(&d.e, fmt("euler-ZYX"), fmt("quaternion"), &o, out).unwrap()),
        "q2e" => Box::new(move || batch::convert_into(&d.q, fmt("quaternion"), fmt("euler-ZYX"), &o, out).unwrap()),
        _ => unreachable!(),
    }
}

fn rotations_f32<'a>(op: &str, d: &'a Data, out: &'a mut Vec<f32>) -> Kernel<'a> {
    let o = ConvertOptions::default();
    match op {
        "q2m" => Box::new(move || batch::convert_into(&d.q32, fmt("quaternion"), fmt("matrix"), &o, out).unwrap()),
        "m2q" => Box::new(move || batch::convert_into(&d.m32, fmt("matrix"), fmt("quaternion"), &o, out).unwrap()),
        "qmul" => Box::new(move || batch::compose_quaternions_into(&d.q32, &d.q2_32, out).unwrap()),
        "rotate" => Box::new(move || batch::rotate_vectors_into(&d.q32, &d.v32, out).unwrap()),
        "slerp" => Box::new(move || batch::slerp_quaternions_into(&d.q32, &d.q2_32, T, out).unwrap()),
        "e2q" => Box::new(move || batch::convert_into(&d.e32, fmt("euler-ZYX"), fmt("quaternion"), &o, out).unwrap()),
        "q2e" => Box::new(move || batch::convert_into(&d.q32, fmt("quaternion"), fmt("euler-ZYX"), &o, out).unwrap()),
        _ => unreachable!(),
    }
}

fn glam_f64<'a>(op: &str, d: &'a Data, out: &'a mut Vec<f64>) -> Kernel<'a> {
    let n = d.q.len() / 4;
    match op {
        "q2m" => Box::new(move || {
            for i in 0..n {
                DMat3::from_quat(DQuat::from_slice(&d.q[4 * i..])).write_cols_to_slice(&mut out[9 * i..9 * i + 9]);
            }
        }),
        "m2q" => Box::new(move || {
            for i in 0..n {
                DQuat::from_mat3(&DMat3::from_cols_slice(&d.mc[9 * i..])).write_to_slice(&mut out[4 * i..4 * i + 4]);
            }
        }),
        "qmul" => Box::new(move || {
            for i in 0..n {
                (DQuat::from_slice(&d.q[4 * i..]) * DQuat::from_slice(&d.q2[4 * i..])).write_to_slice(&mut out[4 * i..4 * i + 4]);
            }
        }),
        "rotate" => Box::new(move || {
            for i in 0..n {
                (DQuat::from_slice(&d.q[4 * i..]) * DVec3::from_slice(&d.v[3 * i..])).write_to_slice(&mut out[3 * i..3 * i + 3]);
            }
        }),
        "slerp" => Box::new(move || {
            for i in 0..n {
                DQuat::from_slice(&d.q[4 * i..]).slerp(DQuat::from_slice(&d.q2[4 * i..]), T).write_to_slice(&mut out[4 * i..4 * i + 4]);
            }
        }),
        "e2q" => Box::new(move || {
            for i in 0..n {
                let e = &d.e[3 * i..3 * i + 3];
                DQuat::from_euler(EulerRot::ZYX, e[0], e[1], e[2]).write_to_slice(&mut out[4 * i..4 * i + 4]);
            }
        }),
        "q2e" => Box::new(move || {
            for i in 0..n {
                let (a, b, c) = DQuat::from_slice(&d.q[4 * i..]).to_euler(EulerRot::ZYX);
                out[3 * i..3 * i + 3].copy_from_slice(&[a, b, c]);
            }
        }),
        _ => unreachable!(),
    }
}

fn glam_f32<'a>(op: &str, d: &'a Data, out: &'a mut Vec<f32>) -> Kernel<'a> {
    let n = d.q32.len() / 4;
    match op {
        "q2m" => Box::new(move || {
            for i in 0..n {
                Mat3::from_quat(Quat::from_slice(&d.q32[4 * i..])).write_cols_to_slice(&mut out[9 * i..9 * i + 9]);
            }
        }),
        "m2q" => Box::new(move || {
            for i in 0..n {
                Quat::from_mat3(&Mat3::from_cols_slice(&d.mc32[9 * i..])).write_to_slice(&mut out[4 * i..4 * i + 4]);
            }
        }),
        "qmul" => Box::new(move || {
            for i in 0..n {
                (Quat::from_slice(&d.q32[4 * i..]) * Quat::from_slice(&d.q2_32[4 * i..])).write_to_slice(&mut out[4 * i..4 * i + 4]);
            }
        }),
        "rotate" => Box::new(move || {
            for i in 0..n {
                (Quat::from_slice(&d.q32[4 * i..]) * Vec3::from_slice(&d.v32[3 * i..])).write_to_slice(&mut out[3 * i..3 * i + 3]);
            }
        }),
        "slerp" => Box::new(move || {
            for i in 0..n {
                Quat::from_slice(&d.q32[4 * i..]).slerp(Quat::from_slice(&d.q2_32[4 * i..]), T as f32).write_to_slice(&mut out[4 * i..4 * i + 4]);
            }
        }),
        "e2q" => Box::new(move || {
            for i in 0..n {
                let e = &d.e32[3 * i..3 * i + 3];
                Quat::from_euler(EulerRot::ZYX, e[0], e[1], e[2]).write_to_slice(&mut out[4 * i..4 * i + 4]);
            }
        }),
        "q2e" => Box::new(move || {
            for i in 0..n {
                let (a, b, c) = Quat::from_slice(&d.q32[4 * i..]).to_euler(EulerRot::ZYX);
                out[3 * i..3 * i + 3].copy_from_slice(&[a, b, c]);
            }
        }),
        _ => unreachable!(),
    }
}

fn nalgebra_f64<'a>(op: &str, d: &'a Data, out: &'a mut Vec<f64>) -> Kernel<'a> {
    let n = d.q.len() / 4;
    // Inputs are unit quaternions: new_unchecked, as a speed-minded user would.
    let uq = |s: &[f64]| UnitQuaternion::new_unchecked(Quaternion::new(s[3], s[0], s[1], s[2]));
    match op {
        "q2m" => Box::new(move || {
            for i in 0..n {
                out[9 * i..9 * i + 9].copy_from_slice(uq(&d.q[4 * i..]).to_rotation_matrix().matrix().as_slice());
            }
        }),
        "m2q" => Box::new(move || {
            for i in 0..n {
                let r = Rotation3::from_matrix_unchecked(Matrix3::from_column_slice(&d.mc[9 * i..9 * i + 9]));
                out[4 * i..4 * i + 4].copy_from_slice(UnitQuaternion::from_rotation_matrix(&r).coords.as_slice());
            }
        }),
        "qmul" => Box::new(move || {
            for i in 0..n {
                out[4 * i..4 * i + 4].copy_from_slice((uq(&d.q[4 * i..]) * uq(&d.q2[4 * i..])).coords.as_slice());
            }
        }),
        "rotate" => Box::new(move || {
            for i in 0..n {
                let v = Vector3::from_column_slice(&d.v[3 * i..3 * i + 3]);
                out[3 * i..3 * i + 3].copy_from_slice((uq(&d.q[4 * i..]) * v).as_slice());
            }
        }),
        "slerp" => Box::new(move || {
            for i in 0..n {
                out[4 * i..4 * i + 4].copy_from_slice(uq(&d.q[4 * i..]).slerp(&uq(&d.q2[4 * i..]), T).coords.as_slice());
            }
        }),
        "e2q" => Box::new(move || {
            for i in 0..n {
                let e = &d.e[3 * i..3 * i + 3];
                out[4 * i..4 * i + 4].copy_from_slice(UnitQuaternion::from_euler_angles(e[2], e[1], e[0]).coords.as_slice());
            }
        }),
        "q2e" => Box::new(move || {
            for i in 0..n {
                let (roll, pitch, yaw) = uq(&d.q[4 * i..]).euler_angles();
                out[3 * i..3 * i + 3].copy_from_slice(&[yaw, pitch, roll]);
            }
        }),
        _ => unreachable!(),
    }
}

/// The memory floor: copying as many bytes as the f64 output has.
fn memcpy_f64<'a>(_op: &str, src: &'a Vec<f64>, out: &'a mut Vec<f64>) -> Kernel<'a> {
    Box::new(move || out.copy_from_slice(src))
}

/// The 1, 5 and 15 minute load averages (other work on the machine), if known.
fn loadavg() -> Vec<f64> {
    std::fs::read_to_string("/proc/loadavg")
        .map(|t| t.split_whitespace().take(3).filter_map(|x| x.parse().ok()).collect())
        .unwrap_or_default()
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.partial_cmp(b).unwrap());
    let k = v.len();
    if k % 2 == 1 { v[k / 2] } else { (v[k / 2 - 1] + v[k / 2]) / 2.0 }
}

const COLUMNS: [&str; 6] = ["rotations f64", "rotations f32", "glam f64", "glam f32", "nalgebra f64", "memcpy (output size)"];
const MIN_REP_SECONDS: f64 = 0.02;

fn speed(out_path: &str, args: &[String]) {
    let mut reps_small = 11usize;
    let mut reps_large = 7usize;
    let mut sizes = vec![10_000usize, 1_000_000];
    let mut k = 0;
    while k < args.len() {
        let value = args.get(k + 1).expect("option value");
        match args[k].as_str() {
            "--reps-small" => reps_small = value.parse().expect("number"),
            "--reps-large" => reps_large = value.parse().expect("number"),
            "--sizes" => sizes = value.split(',').map(|s| s.parse().expect("number")).collect(),
            other => panic!("unknown option {other}"),
        }
        k += 2;
    }
    let load_before = loadavg();
    let mut results = vec![];
    for &n in &sizes {
        let data = make_data(n);
        let reps = if n <= 100_000 { reps_small } else { reps_large };
        let mut table = BTreeMap::new();
        for (op, label, stride) in OPS {
            let len = n * stride;
            let (mut o1, mut o3, mut o5, mut o6) = (vec![0f64; len], vec![0f64; len], vec![0f64; len], vec![0f64; len]);
            let (mut o2, mut o4) = (vec![0f32; len], vec![0f32; len]);
            let src = vec![0.5f64; len];
            let mut kernels: Vec<Kernel> = vec![
                rotations_f64(op, &data, &mut o1),
                rotations_f32(op, &data, &mut o2),
                glam_f64(op, &data, &mut o3),
                glam_f32(op, &data, &mut o4),
                nalgebra_f64(op, &data, &mut o5),
                memcpy_f64(op, &src, &mut o6),
            ];
            // Warm-up, and the number of calls per rep that makes a rep >= MIN_REP_SECONDS.
            let mut calls = vec![1usize; kernels.len()];
            for (c, kernel) in kernels.iter_mut().enumerate() {
                let start = Instant::now();
                kernel();
                let t = start.elapsed().as_secs_f64();
                calls[c] = ((MIN_REP_SECONDS / t.max(1e-9)).ceil() as usize).clamp(1, 10_000);
            }
            let mut times = vec![vec![]; kernels.len()];
            for rep in 0..reps {
                for j in 0..kernels.len() {
                    let c = (j + rep) % kernels.len(); // rotate the order: no column always first
                    let start = Instant::now();
                    for _ in 0..calls[c] {
                        kernels[c]();
                        black_box(());
                    }
                    times[c].push(start.elapsed().as_secs_f64() * 1e9 / (calls[c] * n) as f64);
                }
            }
            drop(kernels);
            black_box((&o1, &o2, &o3, &o4, &o5, &o6));
            let samples: BTreeMap<&str, Vec<f64>> = COLUMNS.iter().zip(times.iter()).map(|(&c, t)| (c, t.clone())).collect();
            let row: BTreeMap<&str, f64> = COLUMNS.iter().zip(times).map(|(&c, t)| (c, median(t))).collect();
            eprintln!("native N={n} {label}: {}", COLUMNS.iter().map(|c| format!("{c} {:.1}", row[c])).collect::<Vec<_>>().join(", "));
            table.insert(op, json!({"label": label, "ns": row, "samples": samples}));
        }
        results.push(json!({"n": n, "reps": reps, "ops": table}));
    }
    let doc = json!({"loadavg": {"before": load_before, "after": loadavg()}, "columns": COLUMNS, "ops": OPS.iter().map(|o| o.0).collect::<Vec<_>>(), "sizes": results,
                     "glam": pinned("glam"), "nalgebra": pinned("nalgebra")});
    std::fs::write(out_path, serde_json::to_string_pretty(&doc).unwrap() + "\n").expect("write speed results");
}
