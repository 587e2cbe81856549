//! The transform formats of `batch::convert` ("matrix4", "matrix4-column-major",
//! "dual-quaternion", "dual-quaternion-wxyz", "exp-coords",
//! "translation-quaternion"): accuracy of the batch path against the
//! high-precision fixture `tests/fixtures/rigid.json` (the budget of the object
//! API: 2e-15 rad, 4 ulp of the case's scale), every pair equal to the object
//! API (`RigidTransform`) element by element, the translation kept between
//! transform formats, dropped to rotation formats and 0 from them, f32, and
//! every bad element a typed error with its index.

mod reference;
use reference::{geodesic_error, read_fixture};

use rotations::batch::{convert, convert_into, ConvertOptions, Format};
use rotations::{AngleUnit, Error, MatrixLayout, MatrixOptions, QuaternionOrder, RigidTransform, Rotation};
use serde::Deserialize;

const ROTATION_BUDGET: f64 = 2e-15;
const TRANSLATION_BUDGET_ULPS: f64 = 4.0;

const TRANSFORMS: [&str; 6] = [
    "matrix4",
    "matrix4-column-major",
    "dual-quaternion",
    "dual-quaternion-wxyz",
    "exp-coords",
    "translation-quaternion",
];

fn format(name: &str) -> Format {
    Format::parse(name).unwrap()
}

fn options() -> ConvertOptions {
    ConvertOptions::default()
}

#[derive(Deserialize)]
struct Fixture {
    cases: Vec<Case>,
}

#[derive(Deserialize)]
struct Case {
    category: String,
    operation: String,
    input: Vec<f64>,
    rotation_hi: [f64; 4],
    rotation_lo: [f64; 4],
    translation_hi: [f64; 3],
    translation_lo: [f64; 3],
    scale: f64,
    vector_hi: Option<[f64; 3]>,
    vector_lo: Option<[f64; 3]>,
    dual_hi: Option<[f64; 4]>,
    dual_lo: Option<[f64; 4]>,
}

fn ulp(scale: f64) -> f64 {
    let s = scale.abs();
    f64::from_bits(s.to_bits() + 1) - s
}

fn distance<const N: usize>(x: &[f64], hi: &[f64; N], lo: &[f64; N], unit: f64) -> f64 {
    (0..N).fold(0.0_f64, |m, i| m.max(((x[i] - hi[i]) - lo[i]).abs() / unit))
}

fn euclidean(x: &[f64], hi: &[f64; 3], lo: &[f64; 3]) -> f64 {
    (0..3).map(|i| ((x[i] - hi[i]) - lo[i]).powi(2)).sum::<f64>().sqrt()
}

/// The fixture's 7 numbers `qx, qy, qz, qw, tx, ty, tz` as a "translation-quaternion" element.
fn pose(x: &[f64]) -> [f64; 7] {
    [x[4], x[5], x[6], x[0], x[1], x[2], x[3]]
}

/// The rotation of a "translation-quaternion" element.
fn rotation_of(pose: &[f64]) -> Rotation {
    Rotation::from_quaternion_array([pose[3], pose[4], pose[5], pose[6]], QuaternionOrder::Xyzw)
        .unwrap()
}

/// Converts all of `inputs` (each `from.stride()` numbers) in one call through `path`.
fn batch(inputs: &[Vec<f64>], path: &[&str]) -> Vec<Vec<f64>> {
    let mut values: Vec<f64> = inputs.concat();
    for pair in path.windows(2) {
        values = convert(&values, format(pair[0]), format(pair[1]), &options()).unwrap();
    }
    let stride = format(path[path.len() - 1]).stride();
    values.chunks(stride).map(|c| c.to_vec()).collect()
}

#[test]
fn the_batch_path_is_as_accurate_as_the_object_api_on_the_fixture() {
    let fixture: Fixture = read_fixture("rigid.json");
    let mut failures = Vec::new();
    let mut worst = (0.0_f64, 0.0_f64);
    let mut rows = Vec::new();
    let mut checked = 0;
    for operation in [
        "from_exp_coords",
        "from_dual_quaternion",
        "from_matrix4",
        "to_exp_coords",
        "to_dual_quaternion",
        "round_trip",
    ] {
        let cases: Vec<&Case> = fixture.cases.iter().filter(|c| c.operation == operation).collect();
        assert!(cases.len() >= 100, "{operation}: {} cases", cases.len());
        // Each path of formats, and how its last element is judged.
        let paths: Vec<(Vec<f64>, Vec<&str>)> = match operation {
            "from_exp_coords" => vec![(vec![], vec!["exp-coords", "translation-quaternion"])],
            "from_dual_quaternion" => vec![
                (vec![], vec!["dual-quaternion", "translation-quaternion"]),
                (vec![1.0], vec!["dual-quaternion-wxyz", "translation-quaternion"]),
            ],
            "from_matrix4" => vec![
                (vec![], vec!["matrix4", "translation-quaternion"]),
                (vec![1.0], vec!["matrix4-column-major", "translation-quaternion"]),
            ],
            "to_exp_coords" => vec![(vec![], vec!["translation-quaternion", "exp-coords"])],
            "to_dual_quaternion" => vec![(vec![], vec!["translation-quaternion", "dual-quaternion"])],
            _ => vec![(
                vec![],
                vec![
                    "translation-quaternion",
                    "matrix4-column-major",
                    "dual-quaternion-wxyz",
                    "exp-coords",
                    "translation-quaternion",
                ],
            )],
        };
        for (variant, path) in paths {
            let inputs: Vec<Vec<f64>> = cases
                .iter()
                .map(|c| {
                    let x = &c.input;
                    match (path[0], variant.is_empty()) {
                        ("translation-quaternion", _) => pose(x).to_vec(),
                        ("dual-quaternion-wxyz", _) => {
                            vec![x[3], x[0], x[1], x[2], x[7], x[4], x[5], x[6]]
                        }
                        ("matrix4-column-major", _) => {
                            (0..16).map(|k| x[4 * (k % 4) + k / 4]).collect()
                        }
                        _ => x.clone(),
                    }
                })
                .collect();
            let outputs = batch(&inputs, &path);
            let mut path_worst = (0.0_f64, 0.0_f64);
            for (case, out) in cases.iter().zip(&outputs) {
                let unit = ulp(case.scale);
                let (rh, rl) = (&case.rotation_hi, &case.rotation_lo);
                let (th, tl) = (&case.translation_hi, &case.translation_lo);
                let (rotation, translation) = match *path.last().unwrap() {
                    "translation-quaternion" => (
                        geodesic_error(&rotation_of(out), rh, rl),
                        distance(&out[..3], th, tl, unit),
                    ),
                    "exp-coords" => (
                        euclidean(&out[..3], &case.vector_hi.unwrap(), &case.vector_lo.unwrap()),
                        distance(&out[3..], th, tl, unit),
                    ),
                    _ => {
                        let real = Rotation::from_quaternion_array(
                            [out[0], out[1], out[2], out[3]],
                            QuaternionOrder::Xyzw,
                        )
                        .unwrap();
                        assert!(out[3] >= 0.0, "the real part is canonical");
                        let twice: Vec<f64> = out[4..].iter().map(|v| 2.0 * v).collect();
                        let (dh, dl) = (case.dual_hi.unwrap(), case.dual_lo.unwrap());
                        (
                            geodesic_error(&real, rh, rl),
                            distance(&twice, &dh.map(|v| 2.0 * v), &dl.map(|v| 2.0 * v), unit),
                        )
                    }
                };
                worst = (worst.0.max(rotation), worst.1.max(translation));
                path_worst = (path_worst.0.max(rotation), path_worst.1.max(translation));
                checked += 1;
                if rotation > ROTATION_BUDGET || translation > TRANSLATION_BUDGET_ULPS {
                    failures.push(format!(
                        "{} {operation} via {path:?}: rotation {rotation:e} rad, translation {translation} ulp",
                        case.category
                    ));
                }
            }
            rows.push(format!(
                "{:<55} {:>5} {:>12.2e} {:>8.2}",
                path.join(" → "),
                cases.len(),
                path_worst.0,
                path_worst.1
            ));
        }
    }
    println!("{:<55} {:>5} {:>12} {:>8}", "formats", "cases", "rotation", "ulp");
    for row in &rows {
        println!("{row}");
    }
    println!(
        "batch transform formats: {checked} fixture elements, worst rotation {:e} rad, translation {} ulp",
        worst.0, worst.1
    );
    assert!(checked >= 1440, "{checked}");
    assert!(failures.is_empty(), "{} over budget:\n{}", failures.len(), failures[..failures.len().min(20)].join("\n"));
}

/// Transforms with every kind of rotation (identity, small, half turn) and translation.
fn samples() -> Vec<RigidTransform> {
    let mut out = vec![RigidTransform::identity()];
    for i in 0..12 {
        let t = i as f64;
        let r = if i == 5 {
            Rotation::from_rotation_vector([0.0, std::f64::consts::PI, 0.0]).unwrap()
        } else {
            Rotation::from_rotation_vector([0.3 * t.sin(), 0.2 * t - 1.1, 1e-9 * t]).unwrap()
        };
        out.push(RigidTransform::from_components([t * 1.5 - 4.0, 1e3 * t.cos(), -0.25 * t], r).unwrap());
    }
    out
}

/// The object API's numbers of `transforms` in a format.
fn encode(name: &str, transforms: &[RigidTransform]) -> Vec<f64> {
    let f = format(name);
    let mut out = vec![0.0; f.stride() * transforms.len()];
    for (tf, chunk) in transforms.iter().zip(out.chunks_mut(f.stride())) {
        f.write_transform(tf, &options(), chunk).unwrap();
    }
    out
}

#[test]
fn every_transform_pair_is_the_object_api_element_by_element() {
    let transforms = samples();
    for from in TRANSFORMS {
        let input = encode(from, &transforms);
        for to in TRANSFORMS {
            let got = convert(&input, format(from), format(to), &options()).unwrap();
            let mut expected = Vec::new();
            for chunk in input.chunks(format(from).stride()) {
                let tf = format(from).read_transform(chunk, &options()).unwrap();
                let mut out = vec![0.0; format(to).stride()];
                format(to).write_transform(&tf, &options(), &mut out).unwrap();
                expected.extend(out);
            }
            assert_eq!(got, expected, "{from} → {to}");
            // f32: the same, widened in and rounded once out.
            let single: Vec<f32> = input.iter().map(|v| *v as f32).collect();
            let wide: Vec<f64> = single.iter().map(|v| f64::from(*v)).collect();
            let want: Vec<f32> = convert(&wide, format(from), format(to), &options())
                .unwrap()
                .iter()
                .map(|v| *v as f32)
                .collect();
            assert_eq!(convert(&single, format(from), format(to), &options()).unwrap(), want, "f32 {from} → {to}");
        }
    }
}

#[test]
fn between_transform_formats_the_translation_is_kept() {
    let transforms = samples();
    let tolerance = |t: &[f64; 3]| 8.0 * f64::EPSILON * t.iter().fold(1.0_f64, |m, v| m.max(v.abs()));
    for from in TRANSFORMS {
        for to in TRANSFORMS {
            let out = convert(&encode(from, &transforms), format(from), format(to), &options()).unwrap();
            for (tf, chunk) in transforms.iter().zip(out.chunks(format(to).stride())) {
                let back = format(to).read_transform(chunk, &options()).unwrap();
                assert!(back.rotation().angle_to(&tf.rotation()) <= 4e-15, "{from} → {to}");
                let (a, b) = (back.translation(), tf.translation());
                for k in 0..3 {
                    assert!((a[k] - b[k]).abs() <= tolerance(&b), "{from} → {to}: {a:?} vs {b:?}");
                }
            }
        }
    }
    // "matrix4" → "matrix4": the translation stays, the scale goes.
    let m = [2.0, 0.0, 0.0, 5.0, 0.0, 3.0, 0.0, 6.0, 0.0, 0.0, 4.0, 7.0, 0.0, 0.0, 0.0, 1.0];
    let out = convert(&m, format("matrix4"), format("matrix4"), &options()).unwrap();
    assert_eq!(out, [1.0, 0.0, 0.0, 5.0, 0.0, 1.0, 0.0, 6.0, 0.0, 0.0, 1.0, 7.0, 0.0, 0.0, 0.0, 1.0]);
    let out = convert(&m, format("matrix4"), format("translation-quaternion"), &options()).unwrap();
    assert_eq!(out, [5.0, 6.0, 7.0, 0.0, 0.0, 0.0, 1.0]);
    // gl-matrix quat2.fromRotationTranslation(q, [0, 0, 0, 1], [2, 4, 6]) is [0, 0, 0, 1, 1, 2, 3, 0].
    let dq = convert(&[2.0, 4.0, 6.0, 0.0, 0.0, 0.0, 1.0], format("translation-quaternion"), format("dual-quaternion"), &options())
        .unwrap();
    assert_eq!(dq, [0.0, 0.0, 0.0, 1.0, 1.0, 2.0, 3.0, 0.0]);
}

#[test]
fn to_rotation_formats_the_translation_is_dropped_and_from_them_it_is_0() {
    let transforms = samples();
    let rotations: Vec<Rotation> = transforms.iter().map(|t| t.rotation()).collect();
    for from in TRANSFORMS {
        let input = encode(from, &transforms);
        for to in ["quaternion", "rotation-vector", "matrix", "euler-ZYX", "axis-angle"] {
            let got = convert(&input, format(from), format(to), &options()).unwrap();
            for (r, chunk) in rotations.iter().zip(got.chunks(format(to).stride())) {
                let back = format(to).read(chunk, &options()).unwrap();
                assert!(back.angle_to(r) <= 4e-15, "{from} → {to}");
            }
        }
    }
    let quaternions: Vec<f64> = rotations.iter().flat_map(|r| r.to_quaternion_array(QuaternionOrder::Xyzw)).collect();
    for to in TRANSFORMS {
        let got = convert(&quaternions, format("quaternion"), format(to), &options()).unwrap();
        // (The quaternions as read back, normalised again: what the batch reads.)
        let read: Vec<RigidTransform> = quaternions
            .chunks(4)
            .map(|q| RigidTransform::from_rotation(rotation_of(&[0.0, 0.0, 0.0, q[0], q[1], q[2], q[3]])))
            .collect();
        let expected = encode(to, &read);
        assert_eq!(got, expected, "quaternion → {to}");
    }
    let got = convert(&quaternions[4..8], format("quaternion"), format("translation-quaternion"), &options()).unwrap();
    assert_eq!(got[..3], [0.0; 3]);
    assert_eq!(got[3..], quaternions[4..8]);
    let got = convert(&quaternions[4..8], format("quaternion"), format("exp-coords"), &options()).unwrap();
    assert_eq!(got[..3], rotations[1].to_rotation_vector());
    assert_eq!(got[3..], [0.0; 3]);
    // exp-coords are radians whatever `degrees` says; the rotation format's angles follow it.
    let degrees = ConvertOptions { unit: AngleUnit::Degrees, ..options() };
    let v = [0.0, 0.0, std::f64::consts::FRAC_PI_2, 1.0, 2.0, 3.0];
    let out = convert(&v, format("exp-coords"), format("rotation-vector"), &degrees).unwrap();
    assert!((out[2] - 90.0).abs() < 1e-13, "{out:?}");
    let back = convert(&out, format("rotation-vector"), format("exp-coords"), &degrees).unwrap();
    assert!((back[2] - std::f64::consts::FRAC_PI_2).abs() < 1e-15, "{back:?}");
}

#[test]
fn names_strides_and_kinds() {
    for (name, stride, canonical) in [
        ("dual-quaternion", 8, "dual-quaternion"),
        ("dual-quaternion-xyzw", 8, "dual-quaternion"),
        ("dual-quaternion-wxyz", 8, "dual-quaternion-wxyz"),
        ("exp-coords", 6, "exp-coords"),
        ("translation-quaternion", 7, "translation-quaternion"),
        ("matrix4", 16, "matrix4"),
        ("matrix4-column-major", 16, "matrix4-column-major"),
    ] {
        let f = format(name);
        assert_eq!(f.stride(), stride, "{name}");
        assert_eq!(f.name(), canonical);
        assert!(f.is_transform());
    }
    for name in ["quaternion", "matrix", "rotation-vector", "axis-angle", "euler-ZYX", "rodrigues", "modified-rodrigues"] {
        assert!(!format(name).is_transform(), "{name}");
    }
    for bad in ["dual-quat", "exp_coords", "translation-quaternion-wxyz", "pose"] {
        let e = Format::parse(bad).unwrap_err();
        assert_eq!(e.code(), "unknown-format");
        assert!(e.to_string().contains("\"translation-quaternion\""), "{e}");
    }
}

fn element_error(input: &[f64], from: &str, to: &str) -> (usize, Error, String) {
    let e = convert(input, format(from), format(to), &options()).unwrap_err();
    match &e {
        Error::AtIndex { index, error } => (*index, (**error).clone(), e.to_string()),
        other => panic!("not an element's error: {other:?}"),
    }
}

#[test]
fn bad_elements_are_typed_errors_with_their_index() {
    let transforms = samples();
    for from in TRANSFORMS {
        let mut input = encode(from, &transforms);
        let stride = format(from).stride();
        input[3 * stride + 1] = f64::NAN;
        for to in ["translation-quaternion", "quaternion", "dual-quaternion", "matrix4"] {
            let (index, error, message) = element_error(&input, from, to);
            assert_eq!(index, 3, "{from} → {to}");
            assert_eq!(error.code(), "non-finite", "{from} → {to}: {message}");
            assert!(message.starts_with("element 3: "), "{message}");
        }
        // The results before the bad element are written.
        let mut out = vec![-7.0; 7 * transforms.len()];
        assert!(convert_into(&input, format(from), format("translation-quaternion"), &options(), &mut out).is_err());
        let good = convert(&input[..3 * stride], format(from), format("translation-quaternion"), &options()).unwrap();
        assert_eq!(out[..21], good[..]);
    }
    // A zero real part (scipy gives the identity): RangeError "zero-length".
    let mut dq = encode("dual-quaternion", &transforms);
    dq[16..20].copy_from_slice(&[0.0; 4]);
    let (index, error, message) = element_error(&dq, "dual-quaternion", "matrix4");
    assert_eq!((index, error.clone()), (2, Error::ZeroRealPart));
    assert_eq!(error.class(), rotations::ErrorClass::Range);
    assert!(message.starts_with("element 2: the real part of the dual quaternion"), "{message}");
    assert_eq!(element_error(&dq, "dual-quaternion", "quaternion").1, Error::ZeroRealPart);
    // A zero quaternion in a pose.
    let mut poses = encode("translation-quaternion", &transforms);
    poses[7 * 4 + 3..7 * 4 + 7].copy_from_slice(&[0.0; 4]);
    let (index, error, _) = element_error(&poses, "translation-quaternion", "exp-coords");
    assert_eq!((index, error.code()), (4, "zero-length"));
    // A translation that is not finite, in a pose, to a rotation format too (every number is checked).
    let mut poses = encode("translation-quaternion", &transforms);
    poses[7] = f64::INFINITY;
    let (index, error, _) = element_error(&poses, "translation-quaternion", "rotation-vector");
    assert_eq!((index, error.code()), (1, "non-finite"));
    // A 4×4 whose last row is not (0, 0, 0, 1), to a transform format.
    let mut m = encode("matrix4", &transforms);
    m[16 * 6 + 12] = 0.5;
    let (index, error, _) = element_error(&m, "matrix4", "dual-quaternion-wxyz");
    assert_eq!((index, error.code()), (6, "not-affine"));
    // exp coords whose translation overflows when written.
    let huge = RigidTransform::from_components(
        [f64::MAX, f64::MAX, f64::MAX],
        Rotation::from_rotation_vector([0.0, 0.0, 3.0]).unwrap(),
    )
    .unwrap();
    let poses = encode("translation-quaternion", &[RigidTransform::identity(), huge]);
    let (index, error, _) = element_error(&poses, "translation-quaternion", "exp-coords");
    assert_eq!((index, error.code()), (1, "overflow"));
    // f32: a result beyond its range.
    let far: Vec<f32> = vec![3e38, 3e38, 0.0, 0.0, 0.0, 0.0, 1.0];
    let e = convert(&far, format("translation-quaternion"), format("exp-coords"), &options());
    assert!(e.is_ok(), "u = t for no rotation: {e:?}");
    let e = convert(&[3e38f32, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0], format("translation-quaternion"), format("exp-coords"), &options())
        .unwrap_err();
    assert_eq!((e.index(), e.code()), (Some(0), "overflow"), "{e}");
    // Shapes name the format.
    let e = convert(&[0.0; 9], format("dual-quaternion"), format("matrix4"), &options()).unwrap_err();
    assert_eq!(e.to_string(), "input has 9 numbers, not a multiple of 8 (format \"dual-quaternion\" uses 8 per element)");
    let e = convert(&[0.0; 8], format("translation-quaternion"), format("matrix4"), &options()).unwrap_err();
    assert_eq!(e.code(), "wrong-length");
    let mut out = [0.0; 5];
    let e = convert_into(&[0.0; 6], format("exp-coords"), format("exp-coords"), &options(), &mut out).unwrap_err();
    assert_eq!(e, Error::WrongLength { argument: "output", expected: 6, actual: 5 });
    // Options reach the 4×4 reader: a shear refused, or orthonormalized.
    let mut sheared = encode("matrix4", &transforms[..1]);
    sheared[1] = 0.01;
    assert_eq!(element_error(&sheared, "matrix4", "exp-coords").1.code(), "not-orthogonal");
    let nearest = ConvertOptions { matrix: MatrixOptions { orthonormalize: true, ..MatrixOptions::default() }, ..options() };
    assert!(convert(&sheared, format("matrix4"), format("exp-coords"), &nearest).is_ok());
    let _ = MatrixLayout::RowMajor;
}
