//! Modified Rodrigues parameters and Rodrigues (Gibbs) vectors: round trips,
//! the half turn, the shadow set, huge and tiny input, errors, and the batch
//! formats `"modified-rodrigues"` and `"rodrigues"`.

use rotations::batch::{convert, ConvertOptions, Format};
use rotations::{Error, ErrorClass, Quaternion, Rotation};
use std::f64::consts::{FRAC_PI_2, PI};

fn rv(v: [f64; 3]) -> Rotation {
    Rotation::from_rotation_vector(v).unwrap()
}

fn close3(a: [f64; 3], b: [f64; 3], tolerance: f64) {
    for k in 0..3 {
        assert!((a[k] - b[k]).abs() <= tolerance, "{a:?} vs {b:?}");
    }
}

/// A spread of rotations: every angle up to π about several axes.
fn rotations() -> Vec<Rotation> {
    let mut out = vec![];
    for axis in [
        [1.0, 0.0, 0.0],
        [0.0, -1.0, 0.0],
        [0.3, -0.4, 0.5],
        [-2.0, 1.0, 0.7],
    ] {
        for angle in [0.0, 1e-300, 1e-12, 0.1, 1.0, FRAC_PI_2, 2.5, 3.0, PI - 1e-9] {
            out.push(Rotation::from_axis_angle(axis, angle).unwrap());
        }
    }
    out
}

#[test]
fn modified_rodrigues_is_axis_times_tan_quarter_angle() {
    let p = rv([0.0, 0.0, FRAC_PI_2]).to_modified_rodrigues();
    close3(p, [0.0, 0.0, (PI / 8.0).tan()], 1e-16);
    let p = Rotation::from_axis_angle([1.0, 2.0, 2.0], 2.0)
        .unwrap()
        .to_modified_rodrigues();
    let t = 0.5f64.tan();
    close3(p, [t / 3.0, 2.0 * t / 3.0, 2.0 * t / 3.0], 1e-16);
    // The identity is 0.
    assert_eq!(Rotation::identity().to_modified_rodrigues(), [0.0; 3]);
    assert_eq!(
        Rotation::from_modified_rodrigues([0.0; 3])
            .unwrap()
            .to_quaternion(),
        Quaternion {
            w: 1.0,
            x: 0.0,
            y: 0.0,
            z: 0.0
        }
    );
}

#[test]
fn modified_rodrigues_output_has_length_at_most_one() {
    for r in rotations() {
        let p = r.to_modified_rodrigues();
        let n = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
        assert!(n <= 1.0 + 1e-15, "{p:?}");
        let back = Rotation::from_modified_rodrigues(p).unwrap();
        assert!(back.angle_to(&r) <= 2e-15, "{p:?}");
    }
    // A rotation given by −q (w < 0) is the same rotation: the |p| <= 1 set.
    let q = Quaternion {
        w: -0.6,
        x: 0.0,
        y: -0.8,
        z: 0.0,
    };
    let p = Rotation::from_quaternion(q)
        .unwrap()
        .to_modified_rodrigues();
    close3(p, [0.0, 0.5, 0.0], 1e-16);
}

#[test]
fn the_half_turn_has_unit_modified_rodrigues_parameters() {
    let half = Rotation::from_quaternion(Quaternion {
        w: 0.0,
        x: 0.0,
        y: -1.0,
        z: 0.0,
    })
    .unwrap();
    assert_eq!(half.to_modified_rodrigues(), [0.0, 1.0, 0.0]);
    for p in [[0.0, 1.0, 0.0], [0.0, -1.0, 0.0]] {
        let r = Rotation::from_modified_rodrigues(p).unwrap();
        assert_eq!(
            r.to_quaternion(),
            Quaternion {
                w: 0.0,
                x: 0.0,
                y: 1.0,
                z: 0.0
            }
        );
    }
    let d = [0.6, 0.0, -0.8];
    let r = Rotation::from_modified_rodrigues(d).unwrap();
    assert!(r.angle_to(&Rotation::from_axis_angle(d, PI).unwrap()) < 1e-15);
}

#[test]
fn the_shadow_set_is_the_same_rotation() {
    for r in rotations() {
        let p = r.to_modified_rodrigues();
        let n2 = p[0] * p[0] + p[1] * p[1] + p[2] * p[2];
        if n2 == 0.0 || n2 < 1e-290 {
            continue;
        }
        let shadow = p.map(|c| -c / n2);
        let s = Rotation::from_modified_rodrigues(shadow).unwrap();
        assert!(
            s.angle_to(&r) <= 2e-15,
            "{p:?} / {shadow:?}: {}",
            s.angle_to(&r)
        );
    }
    // Huge shadows (tiny rotations) do not overflow: −axis/tan(θ/4) ≈ −4·axis/θ.
    for theta in [1e-10, 1e-100, 1e-250, 4.0 / 1e308] {
        let shadow = [0.0, 0.0, -4.0 / theta];
        let r = Rotation::from_modified_rodrigues(shadow).unwrap();
        let v = r.to_rotation_vector();
        assert!((v[2] - theta).abs() <= 4e-16 * theta, "{theta}: {v:?}");
        assert_eq!([v[0], v[1]], [0.0, 0.0]);
    }
    // |p| beyond f64::MAX: still 4/|p| about −p̂, not rounded to the identity.
    let r = Rotation::from_modified_rodrigues([f64::MAX, -f64::MAX, f64::MAX]).unwrap();
    let q = r.to_quaternion();
    let x = 2.0 / 3.0 / f64::MAX; // 2p/|p|²
    assert_eq!(q.w, 1.0);
    close3([q.x, q.y, q.z], [-x, x, -x], 1e-323);
    assert!(q.x < 0.0);
}

#[test]
fn modified_rodrigues_keeps_its_digits_near_a_half_turn() {
    // |p| = 1 − δ: π − θ ≈ 2δ; the naive 1 − |p|² would lose it.
    for delta in [1e-8, 1e-12, 1e-15, 2.0 * f64::EPSILON] {
        let p = [0.0, 1.0 - delta, 0.0];
        let delta = 1.0 - p[1]; // exact
        let r = Rotation::from_modified_rodrigues(p).unwrap();
        let q = r.to_quaternion();
        // w = (1 − p²)/(1 + p²) = (2δ − δ²)/(2 − 2δ + δ²).
        let exact = (2.0 * delta - delta * delta) / (2.0 - 2.0 * delta + delta * delta);
        assert!(
            (q.w - exact).abs() <= 4.5e-16 * exact,
            "{delta}: {} vs {exact}",
            q.w
        );
        // and from the other side, the shadow: the same rotation about −y.
        let s = Rotation::from_modified_rodrigues([0.0, -1.0 / (1.0 - delta), 0.0]).unwrap();
        assert!(
            s.angle_to(&r) < 1e-15 + 4.0 * f64::EPSILON * delta,
            "{delta}"
        );
    }
}

#[test]
fn rodrigues_is_axis_times_tan_half_angle() {
    close3(
        rv([0.0, 0.0, FRAC_PI_2]).to_rodrigues().unwrap(),
        [0.0, 0.0, 1.0],
        2.3e-16,
    );
    let g = Rotation::from_axis_angle([1.0, 2.0, 2.0], 2.0)
        .unwrap()
        .to_rodrigues()
        .unwrap();
    let t = 1f64.tan();
    close3(g, [t / 3.0, 2.0 * t / 3.0, 2.0 * t / 3.0], 4e-16);
    assert_eq!(Rotation::identity().to_rodrigues().unwrap(), [0.0; 3]);
    for r in rotations() {
        let g = r.to_rodrigues().unwrap();
        let back = Rotation::from_rodrigues(g).unwrap();
        assert!(back.angle_to(&r) <= 2e-15, "{g:?}");
    }
    // The sign of q does not matter.
    let q = Quaternion {
        w: -0.6,
        x: 0.0,
        y: -0.8,
        z: 0.0,
    };
    let g = Rotation::from_quaternion(q)
        .unwrap()
        .to_rodrigues()
        .unwrap();
    close3(g, [0.0, 4.0 / 3.0, 0.0], 3e-16);
}

#[test]
fn rodrigues_of_huge_and_tiny_vectors_is_exact() {
    // |g| = 1/tan((π − θ)/2): huge g is a rotation close to a half turn.
    for big in [1e8, 1e15, 1e154, 1e155, 1e200, 1e300, f64::MAX] {
        let r = Rotation::from_rodrigues([0.0, big, 0.0]).unwrap();
        let q = r.to_quaternion();
        assert!((q.w - 1.0 / big).abs() <= 2.3e-16 / big, "{big}: {q:?}");
        assert_eq!(q.y, 1.0);
        // and back, where v/w does not overflow
        match r.to_rodrigues() {
            Ok(g) => assert!((g[1] - big).abs() <= 4.5e-16 * big, "{big}: {g:?}"),
            Err(e) => {
                assert_eq!(big, f64::MAX, "{e}");
                assert_eq!(e.code(), "half-turn");
            }
        }
    }
    let r = Rotation::from_rodrigues([f64::MAX, f64::MAX, -f64::MAX]).unwrap();
    let q = r.to_quaternion();
    assert!(q.w > 0.0 && q.w < 1e-308);
    let tiny = f64::from_bits(1);
    let r = Rotation::from_rodrigues([tiny, 0.0, 0.0]).unwrap();
    assert_eq!(r.to_rodrigues().unwrap(), [tiny, 0.0, 0.0]);
    let r = Rotation::from_rodrigues([1e-200, 0.0, -3e-200]).unwrap();
    close3(r.to_rodrigues().unwrap(), [1e-200, 0.0, -3e-200], 1e-215);
}

#[test]
fn a_half_turn_has_no_rodrigues_vector() {
    // (A rotation vector of length π is not exactly a half turn: cos(π/2) ≈ 6e-17.)
    assert!(rv([PI, 0.0, 0.0]).to_rodrigues().unwrap()[0] > 1e16);
    let half = Rotation::from_quaternion(Quaternion {
        w: 0.0,
        x: -1.0,
        y: 0.0,
        z: 0.0,
    })
    .unwrap();
    let e = half.to_rodrigues().unwrap_err();
    assert_eq!(e, Error::NoRodriguesVector { distance: 0.0 });
    assert_eq!(e.class(), ErrorClass::Range);
    assert_eq!(e.code(), "half-turn");
    assert_eq!(
        e.to_string(),
        "a half turn (180°) has no finite Rodrigues vector (axis·tan(θ/2) is infinite); \
         use a rotation vector or modified Rodrigues parameters"
    );
    // So close to a half turn that v/w overflows: refused, never infinite.
    let near = Rotation::from_quaternion(Quaternion {
        w: 1e-310,
        x: 0.0,
        y: 0.0,
        z: 1.0,
    })
    .unwrap();
    let e = near.to_rodrigues().unwrap_err();
    match e {
        Error::NoRodriguesVector { distance } => assert!((distance - 2e-310).abs() < 1e-320),
        other => panic!("{other:?}"),
    }
    assert!(
        e.to_string()
            .starts_with("a rotation 2.0e-310 rad from a half turn has a Rodrigues vector"),
        "{e}"
    );
    // Just inside: w = 1/f64::MAX rounds, v/w is finite.
    let q = Quaternion {
        w: 1.0 / 1.7e308,
        x: 0.0,
        y: 1.0,
        z: 0.0,
    };
    let g = Rotation::from_quaternion(q)
        .unwrap()
        .to_rodrigues()
        .unwrap();
    assert!(g[1].is_finite() && g[1] > 1.6e308);
}

#[test]
fn non_finite_input_names_the_component() {
    for (i, bad) in [(0, f64::NAN), (1, f64::INFINITY), (2, f64::NEG_INFINITY)] {
        let mut p = [0.1, 0.2, 0.3];
        p[i] = bad;
        let e = Rotation::from_modified_rodrigues(p).unwrap_err();
        assert_eq!(e.code(), "non-finite");
        assert!(
            e.to_string()
                .starts_with(&format!("modified Rodrigues parameters[{i}] is ")),
            "{e}"
        );
        let e = Rotation::from_rodrigues(p).unwrap_err();
        assert_eq!(e.class(), ErrorClass::Range);
        assert!(
            e.to_string()
                .starts_with(&format!("Rodrigues vector[{i}] is ")),
            "{e}"
        );
    }
}

#[test]
fn batch_formats_parse_and_convert() {
    let mrp = Format::parse("modified-rodrigues").unwrap();
    let gibbs = Format::parse("rodrigues").unwrap();
    assert_eq!((mrp.stride(), gibbs.stride()), (3, 3));
    assert_eq!(
        (mrp.name(), gibbs.name()),
        ("modified-rodrigues".to_owned(), "rodrigues".to_owned())
    );
    let options = ConvertOptions::default();
    let rs = rotations();
    let quaternions: Vec<f64> = rs
        .iter()
        .flat_map(|r| r.to_quaternion_array(Default::default()))
        .collect();
    let q = Format::parse("quaternion").unwrap();
    let p = convert(&quaternions, q, mrp, &options).unwrap();
    let g = convert(&quaternions, q, gibbs, &options).unwrap();
    for (i, q) in quaternions.chunks(4).enumerate() {
        let r = Rotation::from_quaternion_array(q.try_into().unwrap(), Default::default()).unwrap();
        assert_eq!(p[3 * i..3 * i + 3], r.to_modified_rodrigues());
        assert_eq!(g[3 * i..3 * i + 3], r.to_rodrigues().unwrap());
    }
    // mrp → rodrigues → quaternion round trip, f32 too
    let g2 = convert(&p, mrp, gibbs, &options).unwrap();
    let back = convert(&g2, gibbs, q, &options).unwrap();
    for (i, r) in rs.iter().enumerate() {
        let b = Rotation::from_quaternion_array(
            back[4 * i..4 * i + 4].try_into().unwrap(),
            Default::default(),
        )
        .unwrap();
        assert!(b.angle_to(r) < 4e-15);
    }
    let p32: Vec<f32> = p.iter().map(|v| *v as f32).collect();
    let q32 = convert(&p32, mrp, q, &options).unwrap();
    assert_eq!(q32.len(), 4 * rs.len());
}

#[test]
fn batch_rodrigues_of_a_half_turn_names_the_element() {
    let options = ConvertOptions::default();
    let q = Format::parse("quaternion").unwrap();
    let gibbs = Format::parse("rodrigues").unwrap();
    let input = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.6, 0.8, 0.0, 1.0, 0.0, 0.0];
    let e = convert(&input, q, gibbs, &options).unwrap_err();
    assert_eq!(e.index(), Some(2));
    assert_eq!(e.code(), "half-turn");
    assert_eq!(e.class(), ErrorClass::Range);
    assert!(
        e.to_string()
            .starts_with("element 2: a half turn (180°) has no finite Rodrigues vector"),
        "{e}"
    );
    // f32, past the first chunk: the index is the element's.
    let mut big = vec![0.0f32; 4 * 600];
    for k in 0..600 {
        big[4 * k + 3] = 1.0;
    }
    big[4 * 517 + 3] = 0.0;
    big[4 * 517] = 1.0;
    let e = convert(&big, q, gibbs, &options).unwrap_err();
    assert_eq!(e.index(), Some(517));
    // Into an output, the elements before it are written.
    let mut out = vec![f64::NAN; 9];
    let e = rotations::batch::convert_into(&input[..12], q, gibbs, &options, &mut out).unwrap_err();
    assert_eq!(e.index(), Some(2));
    close3(out[..3].try_into().unwrap(), [0.0; 3], 0.0);
    close3(out[3..6].try_into().unwrap(), [0.0, 0.0, 0.75], 2.3e-16);
    assert!(
        out[6..].iter().all(|v| v.is_nan()),
        "nothing written from the bad element on"
    );
    // Bad batch input names the element too.
    let mrp = Format::parse("modified-rodrigues").unwrap();
    let e = convert(&[0.0, 0.0, 0.0, 0.0, f64::NAN, 0.0], mrp, q, &options).unwrap_err();
    assert_eq!(e.index(), Some(1));
    assert!(
        e.to_string()
            .starts_with("element 1: modified Rodrigues parameters[1] is NaN"),
        "{e}"
    );
    // A half turn is fine in modified Rodrigues parameters.
    let p = convert(&input, q, mrp, &options).unwrap();
    assert_eq!(p[6..9], [0.0, 1.0, 0.0]);
}

#[test]
fn rodrigues_of_a_format_write_fails_only_at_a_half_turn() {
    let options = ConvertOptions::default();
    let gibbs = Format::parse("rodrigues").unwrap();
    let mut out = [0.0; 3];
    gibbs
        .write(&rv([0.0, 0.0, FRAC_PI_2]), &options, &mut out)
        .unwrap();
    close3(out, [0.0, 0.0, 1.0], 2.3e-16);
    let half = Rotation::from_quaternion(Quaternion {
        w: 0.0,
        x: 0.0,
        y: 0.0,
        z: 1.0,
    })
    .unwrap();
    assert!(gibbs.write(&half, &options, &mut out).is_err());
    Format::parse("modified-rodrigues")
        .unwrap()
        .write(&half, &options, &mut out)
        .unwrap();
    assert_eq!(out, [0.0, 0.0, 1.0]);
}

/// Every batch format: the 8 named ones and the 24 Euler sequences.
fn every_format() -> Vec<Format> {
    let mut all: Vec<Format> = [
        "quaternion",
        "quaternion-wxyz",
        "matrix",
        "matrix-column-major",
        "rotation-vector",
        "axis-angle",
        "modified-rodrigues",
        "rodrigues",
    ]
    .iter()
    .map(|n| Format::parse(n).unwrap())
    .collect();
    all.extend(rotations::EulerSequence::ALL.map(Format::Euler));
    all
}

#[test]
fn every_pair_with_a_new_format_is_the_scalar_api_in_f64_and_f32() {
    let new = [
        Format::parse("modified-rodrigues").unwrap(),
        Format::parse("rodrigues").unwrap(),
    ];
    // Not near a half turn: every rotation has a Gibbs vector, in f32 too.
    let rs: Vec<Rotation> = rotations()
        .into_iter()
        .filter(|r| {
            r.to_rodrigues()
                .is_ok_and(|g| g.iter().all(|c| c.abs() < 1e6))
        })
        .collect();
    assert!(rs.len() > 30);
    for unit in [rotations::AngleUnit::Radians, rotations::AngleUnit::Degrees] {
        let options = ConvertOptions {
            unit,
            ..ConvertOptions::default()
        };
        for from in every_format() {
            for to in every_format() {
                if !new.contains(&from) && !new.contains(&to) {
                    continue;
                }
                let (si, so) = (from.stride(), to.stride());
                let mut input = vec![0.0; si * rs.len()];
                for (r, chunk) in rs.iter().zip(input.chunks_mut(si)) {
                    from.write(r, &options, chunk).unwrap();
                }
                // f64: the bits of reading each element and writing it.
                let out = convert(&input, from, to, &options).unwrap();
                assert_eq!(out.len(), so * rs.len());
                for (i, (source, got)) in input.chunks(si).zip(out.chunks(so)).enumerate() {
                    let mut want = [0.0; 9];
                    to.write(
                        &from.read(source, &options).unwrap(),
                        &options,
                        &mut want[..so],
                    )
                    .unwrap();
                    assert_eq!(
                        got.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
                        want[..so].iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
                        "{} -> {} element {i} ({unit:?})",
                        from.name(),
                        to.name()
                    );
                }
                // f32: the f64 conversion of the same (rounded) numbers,
                // rounded (a matrix is read knowing it was f32: within f32
                // precision of that instead).
                let narrow: Vec<f32> = input.iter().map(|v| *v as f32).collect();
                let wide: Vec<f64> = narrow.iter().map(|v| f64::from(*v)).collect();
                let out32 = convert(&narrow, from, to, &options).unwrap();
                let want32: Vec<f32> = convert(&wide, from, to, &options)
                    .unwrap()
                    .iter()
                    .map(|v| *v as f32)
                    .collect();
                if matches!(from, Format::Matrix(_)) {
                    for (got, want) in out32.chunks(so).zip(want32.chunks(so)) {
                        let read = |c: &[f32]| {
                            let c: Vec<f64> = c.iter().map(|v| f64::from(*v)).collect();
                            to.read(&c, &options).unwrap()
                        };
                        let error = read(got).angle_to(&read(want));
                        assert!(
                            error < 1e-6,
                            "f32 {} -> {}: {error:e}",
                            from.name(),
                            to.name()
                        );
                    }
                } else {
                    assert_eq!(
                        out32,
                        want32,
                        "f32 {} -> {} ({unit:?})",
                        from.name(),
                        to.name()
                    );
                }
            }
        }
    }
}

#[test]
fn a_gibbs_vector_beyond_f32_range_is_an_overflow_of_its_element() {
    let options = ConvertOptions::default();
    let q = Format::parse("quaternion").unwrap();
    let gibbs = Format::parse("rodrigues").unwrap();
    // 2·atan2(1e-39, 1) from a half turn: |g| = 1e39 > 3.4e38.
    let input = [
        0.0f32, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1e-39, 0.0, 1.0, 0.0, 0.0,
    ];
    let e = convert(&input, q, gibbs, &options).unwrap_err();
    assert_eq!(e.index(), Some(1));
    assert_eq!(e.code(), "overflow");
    assert!(
        e.to_string()
            .starts_with("element 1: result is beyond the range of a 32-bit float"),
        "{e}"
    );
    // In f64 the same element has its vector, and the half turn after it is refused.
    let wide: Vec<f64> = input.iter().map(|v| f64::from(*v)).collect();
    let e = convert(&wide, q, gibbs, &options).unwrap_err();
    assert_eq!((e.index(), e.code()), (Some(2), "half-turn"));
    let g = convert(&wide[..8], q, gibbs, &options).unwrap();
    assert_eq!(g[3], 1.0 / f64::from(1e-39f32));
    // Modified Rodrigues parameters never leave [−1, 1]: no overflow in f32.
    let mrp = Format::parse("modified-rodrigues").unwrap();
    let p = convert(&input, q, mrp, &options).unwrap();
    assert_eq!(p[6..9], [0.0, 1.0, 0.0]);
}
