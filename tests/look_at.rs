//! Rotation::look_at and look_at_with: the body's forward axis onto forward, its up axis towards up.
#![cfg(not(target_arch = "wasm32"))]

use proptest::prelude::*;
use rotations::{BodyAxis, Error, LookAtAxes, RandomRotations, Rotation};

fn unit(v: [f64; 3]) -> [f64; 3] {
    let m = v.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    let v = v.map(|x| x / m);
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    v.map(|x| x / n)
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn close(a: [f64; 3], b: [f64; 3], tolerance: f64) -> bool {
    (0..3).all(|i| (a[i] - b[i]).abs() <= tolerance)
}

/// The frame properties: R a_f = F, R a_u = the part of up ⟂ F, normalised.
fn check(forward: [f64; 3], up: [f64; 3], axes: LookAtAxes) {
    let r = Rotation::look_at_with(forward, up, axes).unwrap();
    let f = unit(forward);
    let mapped = r.apply(axes.forward.vector()).unwrap();
    assert!(
        close(mapped, f, 1e-15),
        "{forward:?} {up:?} {axes:?}: {mapped:?} vs {f:?}"
    );
    let side = unit(cross(f, up));
    let u = cross(side, f);
    let mapped_up = r.apply(axes.up.vector()).unwrap();
    assert!(
        close(mapped_up, u, 1e-14),
        "{forward:?} {up:?} {axes:?}: up {mapped_up:?} vs {u:?}"
    );
    // the up axis leans towards up, never away
    assert!(dot(mapped_up, up) > 0.0);
}

fn all_axis_pairs() -> Vec<LookAtAxes> {
    let mut pairs = Vec::new();
    for forward in BodyAxis::ALL {
        for up in BodyAxis::ALL {
            if forward.index() != up.index() {
                pairs.push(LookAtAxes { forward, up });
            }
        }
    }
    pairs
}

#[test]
fn default_is_the_three_js_camera() {
    // Looking along +x with +y up: -z → +x, +y → +y, +x → +z.
    let r = Rotation::look_at([2.0, 0.0, 0.0], [0.0, 5.0, 0.0]).unwrap();
    assert_eq!(r.apply([0.0, 0.0, -1.0]).unwrap(), [1.0, 0.0, 0.0]);
    assert_eq!(r.apply([0.0, 1.0, 0.0]).unwrap(), [0.0, 1.0, 0.0]);
    assert_eq!(r.apply([1.0, 0.0, 0.0]).unwrap(), [0.0, 0.0, 1.0]);
    // Looking along -z with +y up is the identity, exactly.
    let q = Rotation::look_at([0.0, 0.0, -1.0], [0.0, 1.0, 0.0])
        .unwrap()
        .to_quaternion();
    assert_eq!((q.w, q.x, q.y, q.z), (1.0, 0.0, 0.0, 0.0));
}

#[test]
fn axis_aligned_input_gives_exact_signed_permutations() {
    let directions: Vec<[f64; 3]> = BodyAxis::ALL.iter().map(|a| a.vector()).collect();
    for axes in all_axis_pairs() {
        for f in &directions {
            for u in &directions {
                if dot(*f, *u) != 0.0 {
                    continue;
                }
                let m = Rotation::look_at_with(f.map(|x| 3.0 * x), *u, axes)
                    .unwrap()
                    .to_matrix();
                for row in m {
                    for x in row {
                        assert!(
                            x == 0.0 || x.abs() == 1.0 || (x.abs() - 1.0).abs() < 3e-16,
                            "{m:?}"
                        );
                    }
                }
                check(*f, *u, axes);
            }
        }
    }
}

#[test]
fn random_directions_for_every_axis_pair() {
    let mut rng = RandomRotations::new(4);
    for axes in all_axis_pairs() {
        for _ in 0..20 {
            let f = rng.next().unwrap().apply([1.0, 0.0, 0.0]).unwrap();
            let u = rng.next().unwrap().apply([0.0, 3.0, 0.0]).unwrap();
            check(f, u, axes);
        }
    }
    // up at a small angle to forward: still a proper frame.
    check([0.0, 0.0, 1.0], [1e-12, 0.0, 1.0], LookAtAxes::default());
    check(
        [1e-300, 0.0, 0.0],
        [0.0, 1e300, 1e300],
        LookAtAxes::default(),
    );
    check(
        [1e-300, 0.0, 0.0],
        [1e-300, 1e-300, 0.0],
        LookAtAxes::default(),
    );
}

#[test]
fn errors() {
    let e = Rotation::look_at([0.0, 0.0, 2.0], [0.0, 0.0, 5.0]).unwrap_err();
    assert_eq!(e, Error::ParallelDirections { angle: 0.0 });
    assert_eq!(e.code(), "parallel");
    assert!(
        e.to_string()
            .starts_with("forward and up are parallel (the angle between them is 0 rad)"),
        "{e}"
    );
    let e = Rotation::look_at([1.0, 1.0, 0.0], [-2.0, -2.0, 0.0]).unwrap_err();
    assert!(
        e.to_string()
            .starts_with("forward and up are opposite (the angle between them is 3.14159"),
        "{e}"
    );
    assert_eq!(
        Rotation::look_at([0.0; 3], [0.0, 1.0, 0.0]).unwrap_err(),
        Error::ZeroLength {
            argument: "forward"
        }
    );
    assert_eq!(
        Rotation::look_at([1.0, 0.0, 0.0], [0.0; 3]).unwrap_err(),
        Error::ZeroLength { argument: "up" }
    );
    assert_eq!(
        Rotation::look_at([f64::NAN, 0.0, 0.0], [0.0, 1.0, 0.0])
            .unwrap_err()
            .code(),
        "non-finite"
    );
    let same = LookAtAxes {
        forward: BodyAxis::PlusZ,
        up: BodyAxis::MinusZ,
    };
    let e = Rotation::look_at_with([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], same).unwrap_err();
    assert_eq!(e.code(), "same-axis");
    assert_eq!(e.class(), rotations::ErrorClass::Type);
    assert!(
        e.to_string()
            .starts_with("forwardAxis \"+z\" and upAxis \"-z\" lie along the same axis"),
        "{e}"
    );
    let e = BodyAxis::parse("upAxis", "y").unwrap_err();
    assert_eq!(e.code(), "unknown-option-value");
    assert!(
        e.to_string()
            .starts_with("upAxis \"y\" is not known; use \"+x\""),
        "{e}"
    );
}

proptest! {
    #[test]
    fn frames_hold(fx in -1.0f64..1.0, fy in -1.0f64..1.0, fz in -1.0f64..1.0,
                   ux in -1.0f64..1.0, uy in -1.0f64..1.0, uz in -1.0f64..1.0, pair in 0usize..24) {
        let (f, u) = ([fx, fy, fz], [ux, uy, uz]);
        prop_assume!(dot(f, f) > 1e-6 && dot(u, u) > 1e-6);
        let s = cross(unit(f), unit(u));
        prop_assume!(dot(s, s) > 1e-6);
        check(f, u, all_axis_pairs()[pair]);
    }
}
