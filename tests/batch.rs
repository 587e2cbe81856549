//! Batch kernels: every format pair, both element types, broadcasting.

use rotations::batch::{
    compose_quaternions, convert, rotate_vectors, slerp_quaternions, ConvertOptions, Format,
};
use rotations::{AngleUnit, EulerSequence, Rotation};

fn formats() -> Vec<Format> {
    let mut f: Vec<Format> = [
        "quaternion",
        "quaternion-wxyz",
        "matrix",
        "matrix-column-major",
        "rotation-vector",
        "axis-angle",
    ]
    .iter()
    .map(|n| Format::parse(n).unwrap())
    .collect();
    f.extend(EulerSequence::ALL.iter().map(|s| Format::Euler(*s)));
    f
}

fn samples() -> Vec<Rotation> {
    (0..20)
        .map(|i| {
            let t = i as f64;
            Rotation::from_rotation_vector([0.3 * t.sin(), 0.2 * t - 1.5, 0.1 * t.cos() * t])
                .unwrap()
        })
        .collect()
}

fn encode(format: Format, rotations: &[Rotation], options: &ConvertOptions) -> Vec<f64> {
    let mut out = vec![0.0; format.stride() * rotations.len()];
    for (i, r) in rotations.iter().enumerate() {
        format
            .write(
                r,
                options,
                &mut out[i * format.stride()..(i + 1) * format.stride()],
            )
            .expect("the test rotations have an encoding in every format");
    }
    out
}

#[test]
fn every_format_pair_agrees_with_the_scalar_api() {
    let rotations = samples();
    for unit in [AngleUnit::Radians, AngleUnit::Degrees] {
        let options = ConvertOptions {
            unit,
            ..ConvertOptions::default()
        };
        for from in formats() {
            let input = encode(from, &rotations, &options);
            for to in formats() {
                let out = convert(&input, from, to, &options).unwrap();
                assert_eq!(out.len(), to.stride() * rotations.len());
                for (i, r) in rotations.iter().enumerate() {
                    let back = to
                        .read(&out[i * to.stride()..(i + 1) * to.stride()], &options)
                        .unwrap();
                    assert!(
                        back.angle_to(r) < 1e-14,
                        "{} -> {} element {i}",
                        from.name(),
                        to.name()
                    );
                }
                // f32 in, f32 out, about f32 precision.
                let narrow: Vec<f32> = input.iter().map(|v| *v as f32).collect();
                let out32 = convert(&narrow, from, to, &options).unwrap();
                for (i, r) in rotations.iter().enumerate() {
                    let wide: Vec<f64> = out32[i * to.stride()..(i + 1) * to.stride()]
                        .iter()
                        .map(|v| f64::from(*v))
                        .collect();
                    let options = ConvertOptions {
                        matrix: rotations::MatrixOptions {
                            tolerance: 1e-5,
                            ..Default::default()
                        },
                        ..options
                    };
                    let back = to.read(&wide, &options).unwrap();
                    assert!(
                        back.angle_to(r) < 2e-6,
                        "f32 {} -> {} element {i}",
                        from.name(),
                        to.name()
                    );
                }
            }
        }
    }
}

#[test]
fn format_names_round_trip() {
    for f in formats() {
        assert_eq!(Format::parse(&f.name()).unwrap(), f);
    }
    assert_eq!(
        Format::parse("quaternion-xyzw").unwrap(),
        Format::parse("quaternion").unwrap()
    );
}

#[test]
fn compose_rotate_and_slerp_match_the_scalar_api_and_broadcast() {
    let rotations = samples();
    let q = encode(
        Format::parse("quaternion").unwrap(),
        &rotations,
        &ConvertOptions::default(),
    );
    let first = &q[..4];
    let composed = compose_quaternions(&q, first).unwrap();
    let vectors: Vec<f64> = (0..rotations.len() * 3).map(|i| (i as f64).sin()).collect();
    let rotated = rotate_vectors(&q, &vectors).unwrap();
    let slerped = slerp_quaternions(first, &q, 0.3).unwrap();
    // The scalar API on the same inputs the batch reads.
    let read = |i: usize| {
        Rotation::from_quaternion_array(
            [q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]],
            rotations::QuaternionOrder::Xyzw,
        )
        .unwrap()
    };
    let rotations: Vec<Rotation> = (0..rotations.len()).map(read).collect();
    for (i, r) in rotations.iter().enumerate() {
        let expected = r
            .compose(&rotations[0])
            .to_quaternion_array(rotations::QuaternionOrder::Xyzw);
        // The batch multiplies the quaternions as given and normalises once;
        // the scalar API normalises each first: the same rotation to an ulp.
        let c = &composed[4 * i..4 * i + 4];
        let batch_rotation = Rotation::from_quaternion_array(
            [c[0], c[1], c[2], c[3]],
            rotations::QuaternionOrder::Xyzw,
        )
        .unwrap();
        let scalar_rotation =
            Rotation::from_quaternion_array(expected, rotations::QuaternionOrder::Xyzw).unwrap();
        assert!(
            batch_rotation.angle_to(&scalar_rotation) <= 4.0 * f64::EPSILON,
            "compose element {i}"
        );
        assert!(
            c.iter()
                .zip(&expected)
                .all(|(a, b)| (a - b).abs() <= 2.0 * f64::EPSILON),
            "canonical sign, element {i}"
        );
        let v = r
            .apply([vectors[3 * i], vectors[3 * i + 1], vectors[3 * i + 2]])
            .unwrap();
        // The batch rotates by the quaternion as given (dividing by |q|²).
        for (a, b) in rotated[3 * i..3 * i + 3].iter().zip(v) {
            assert!(
                (a - b).abs() <= 4.0 * f64::EPSILON,
                "rotate element {i}: {a} vs {b}"
            );
        }
        let s = rotations[0]
            .slerp(r, 0.3)
            .unwrap()
            .to_quaternion_array(rotations::QuaternionOrder::Xyzw);
        assert_eq!(&slerped[4 * i..4 * i + 4], &s);
    }
    // One vector rotated by many quaternions.
    assert_eq!(
        rotate_vectors(&q, &[1.0, 0.0, 0.0]).unwrap().len(),
        3 * rotations.len()
    );
    // Empty in, empty out.
    assert!(convert::<f64>(
        &[],
        Format::RotationVector,
        Format::AxisAngle,
        &ConvertOptions::default()
    )
    .unwrap()
    .is_empty());
}

#[test]
fn degrees_apply_to_angles_on_both_sides() {
    let degrees = ConvertOptions {
        unit: AngleUnit::Degrees,
        ..ConvertOptions::default()
    };
    let out = convert(
        &[0.0f64, 0.0, 1.0, 90.0],
        Format::AxisAngle,
        Format::parse("euler-ZYX").unwrap(),
        &degrees,
    )
    .unwrap();
    assert!(
        (out[0] - 90.0).abs() < 1e-12 && out[1].abs() < 1e-12 && out[2].abs() < 1e-12,
        "{out:?}"
    );
    let out = convert(
        &[0.0, 0.0, 180.0],
        Format::RotationVector,
        Format::AxisAngle,
        &degrees,
    )
    .unwrap();
    assert_eq!(out, vec![0.0, 0.0, 1.0, 180.0]);
}

#[test]
fn two_at_a_time_gives_the_same_bits_as_one_at_a_time() {
    // The kernels run element pairs in SIMD lanes and single elements (and
    // pairs with an unusual lane) in scalar code: the same operations, so the
    // same bits, whichever way an element goes.
    let mut q: Vec<f64> = (0..44).map(|i| ((i as f64) * 0.77).sin() * 3.0).collect();
    q[20..24].copy_from_slice(&[0.0, 0.0, 0.0, 1e-200]); // an unusual element inside a pair
    let v: Vec<f64> = (0..33).map(|i| ((i as f64) * 1.3).cos()).collect();
    let options = ConvertOptions::default();
    let pairs = |from: &str, to: &str, data: &[f64], stride: usize| {
        let (f, t) = (Format::parse(from).unwrap(), Format::parse(to).unwrap());
        let all = convert(data, f, t, &options).unwrap();
        let out = t.stride();
        for i in 0..data.len() / stride {
            let one = convert(&data[stride * i..stride * (i + 1)], f, t, &options).unwrap();
            assert_eq!(
                &all[out * i..out * (i + 1)],
                &one[..],
                "{from} -> {to}, element {i}"
            );
        }
    };
    pairs("quaternion", "matrix", &q, 4);
    pairs("quaternion", "matrix-column-major", &q, 4);
    pairs("quaternion-wxyz", "matrix", &q, 4);
    pairs("quaternion", "euler-ZYX", &q, 4);
    pairs("quaternion", "euler-xzx", &q, 4);
    pairs("euler-ZYX", "quaternion", &v, 3);
    pairs("euler-yxy", "quaternion-wxyz", &v, 3);
    let m = convert(
        &q,
        Format::parse("quaternion").unwrap(),
        Format::parse("matrix").unwrap(),
        &options,
    )
    .unwrap();
    pairs("matrix", "quaternion", &m, 9);
    let q2: Vec<f64> = q.iter().rev().copied().collect();
    let composed = compose_quaternions(&q, &q2).unwrap();
    let rotated = rotate_vectors(&q[..44], &v).unwrap();
    let slerped = slerp_quaternions(&q, &q2, 0.3).unwrap();
    for i in 0..11 {
        let (a, b) = (&q[4 * i..4 * i + 4], &q2[4 * i..4 * i + 4]);
        assert_eq!(
            &composed[4 * i..4 * i + 4],
            &compose_quaternions(a, b).unwrap()[..],
            "compose {i}"
        );
        assert_eq!(
            &rotated[3 * i..3 * i + 3],
            &rotate_vectors(a, &v[3 * i..3 * i + 3]).unwrap()[..],
            "rotate {i}"
        );
        assert_eq!(
            &slerped[4 * i..4 * i + 4],
            &slerp_quaternions(a, b, 0.3).unwrap()[..],
            "slerp {i}"
        );
    }
}

#[test]
fn f32_data_runs_in_chunks_and_errors_keep_their_element_number() {
    let n = 700;
    let mut q: Vec<f32> = (0..4 * n).map(|i| ((i as f32) * 0.37).sin()).collect();
    let wide: Vec<f64> = q.iter().map(|v| f64::from(*v)).collect();
    let options = ConvertOptions::default();
    let (quaternion, matrix) = (
        Format::parse("quaternion").unwrap(),
        Format::parse("matrix").unwrap(),
    );
    let narrow = convert(&q, quaternion, matrix, &options).unwrap();
    let reference = convert(&wide, quaternion, matrix, &options).unwrap();
    assert!(narrow.iter().zip(&reference).all(|(a, b)| *a == *b as f32));
    // f32 rotation matrices are rotations to f32 rounding: accepted as such.
    let back = convert(&narrow, matrix, quaternion, &options).unwrap();
    assert_eq!(back.len(), 4 * n);
    q[4 * 613..4 * 614].copy_from_slice(&[0.0; 4]);
    let e = convert(&q, quaternion, matrix, &options).unwrap_err();
    assert_eq!(e.index(), Some(613));
    let e = compose_quaternions(&q, &q[..4]).unwrap_err();
    assert_eq!(e.index(), Some(613));
    let e = rotate_vectors(&q, &[1.0f32, 0.0, 0.0]).unwrap_err();
    assert_eq!(e.index(), Some(613));
}
