//! Rotation::rotation_group (scipy's create_group) and Rotation::reduce (scipy's reduce).
#![cfg(not(target_arch = "wasm32"))]

mod reference;
use reference::read_fixture;

use rotations::{
    group_axis, Axis, Error, ErrorClass, QuaternionOrder, RandomRotations, Rotation, RotationGroup,
};
use serde::Deserialize;
use std::f64::consts::FRAC_1_SQRT_2;

#[derive(Deserialize)]
struct Fixture {
    groups: Vec<Group>,
    reduce: Vec<Reduction>,
}

#[derive(Deserialize)]
struct Group {
    group: String,
    axis: String,
    quaternions: Vec<[f64; 4]>,
}

#[derive(Deserialize)]
struct Reduction {
    rotation: [f64; 4],
    left: Option<String>,
    right: Option<String>,
    axis: String,
    reduced: [f64; 4],
}

const AXES: [Axis; 3] = [Axis::X, Axis::Y, Axis::Z];

fn group(name: &str, axis: Axis) -> Vec<Rotation> {
    Rotation::rotation_group(RotationGroup::parse(name).unwrap(), axis).unwrap()
}

fn xyzw(q: [f64; 4]) -> Rotation {
    Rotation::from_quaternion_array(q, QuaternionOrder::Xyzw).unwrap()
}

#[test]
fn sizes() {
    for (name, size) in [
        ("I", 60),
        ("O", 24),
        ("T", 12),
        ("D1", 2),
        ("D7", 14),
        ("C1", 1),
        ("C9", 9),
        ("D100", 200),
    ] {
        for axis in AXES {
            assert_eq!(group(name, axis).len(), size, "{name}");
            assert_eq!(RotationGroup::parse(name).unwrap().len(), size);
        }
    }
}

#[test]
fn groups_are_closed_and_have_no_repeats() {
    for name in [
        "I", "O", "T", "D1", "D2", "D3", "D6", "D7", "C1", "C5", "C12",
    ] {
        for axis in AXES {
            let g = group(name, axis);
            for (i, a) in g.iter().enumerate() {
                for (j, b) in g.iter().enumerate() {
                    if i != j {
                        assert!(
                            a.angle_to(b) > 1e-3,
                            "{name}: elements {i} and {j} are equal"
                        );
                    }
                    let p = a.compose(b);
                    let nearest = g
                        .iter()
                        .map(|c| c.angle_to(&p))
                        .fold(f64::INFINITY, f64::min);
                    assert!(
                        nearest < 2e-15,
                        "{name} {axis:?}: {i}·{j} not in the group ({nearest})"
                    );
                }
                // and inverses
                let inverse = a.inverse();
                assert!(g.iter().any(|c| c.angle_to(&inverse) < 2e-15));
            }
        }
    }
}

#[test]
fn scipy_order() {
    let fixture: Fixture = read_fixture("groups.json");
    for g in &fixture.groups {
        let ours = group(&g.group, group_axis(&g.axis).unwrap());
        assert_eq!(ours.len(), g.quaternions.len(), "{}", g.group);
        for (k, (a, q)) in ours.iter().zip(&g.quaternions).enumerate() {
            let e = a.angle_to(&xyzw(*q));
            assert!(e < 1e-15, "{} {} element {k}: {e}", g.group, g.axis);
        }
    }
}

#[test]
fn elements_are_exact() {
    let allowed_t = [0.0, 0.5, 1.0];
    for r in group("T", Axis::Z) {
        let q = r.to_quaternion();
        for c in [q.w, q.x, q.y, q.z] {
            assert!(allowed_t.contains(&c.abs()), "{q:?}");
        }
    }
    let allowed_o = [0.0, 0.5, 1.0, FRAC_1_SQRT_2];
    for r in group("O", Axis::Z)
        .iter()
        .chain(&group("D4", Axis::Y))
        .chain([0, 2, 4].map(|k| group("C8", Axis::X)[k]).iter())
    {
        let q = r.to_quaternion();
        let components = [q.w, q.x, q.y, q.z];
        let exact = components
            .iter()
            .filter(|c| allowed_o.contains(&c.abs()))
            .count();
        assert!(exact >= 3, "{q:?}");
    }
    // C8 k=1: (cos π/8, sin π/8) each within an ulp
    let q = group("C8", Axis::Z)[1].to_quaternion();
    assert!(
        (q.w - 0.9238795325112867).abs() <= 1.2e-16 && (q.z - 0.3826834323650898).abs() <= 6e-17
    );
    // D6 and C6: ½ and √3/2 rounded once
    let half3 = 3f64.sqrt() / 2.0;
    let c6 = group("C6", Axis::Z);
    let q = c6[1].to_quaternion();
    assert_eq!((q.w, q.z), (half3, 0.5));
    let q = c6[2].to_quaternion();
    assert_eq!((q.w, q.z), (0.5, half3));
    let q = c6[3].to_quaternion();
    assert_eq!((q.w, q.z), (0.0, 1.0));
    let d6 = group("D6", Axis::X);
    let q = d6[7].to_quaternion();
    assert_eq!([q.w, q.x, q.y, q.z], [0.0, 0.0, half3, 0.5]);
    // the icosahedral components: (√5 ∓ 1)/4 rounded once
    for r in group("I", Axis::Z) {
        let q = r.to_quaternion();
        for c in [q.w, q.x, q.y, q.z].map(f64::abs) {
            assert!(
                [0.0, 0.5, 1.0, 0.30901699437494745, 0.8090169943749475].contains(&c),
                "{q:?}"
            );
        }
    }
}

/// The brute-force reduction: the first of the smallest angle, i slowest.
fn brute_force(r: &Rotation, left: &[Rotation], right: &[Rotation]) -> (f64, usize, usize) {
    let mut best = (f64::INFINITY, 0, 0);
    for (i, l) in left.iter().enumerate() {
        for (j, q) in right.iter().enumerate() {
            let angle = l.compose(r).compose(q).angle_to(&Rotation::identity());
            if angle < best.0 - 1e-12 {
                best = (angle, i, j);
            }
        }
    }
    best
}

#[test]
fn reduce_matches_brute_force() {
    let sides = [
        ("O", "C1"),
        ("C1", "D6"),
        ("T", "I"),
        ("C4", "C3"),
        ("D5", "O"),
    ];
    for (n, r) in RandomRotations::new(11).take(40).enumerate() {
        let (ln, rn) = sides[n % sides.len()];
        let (left, right) = (group(ln, Axis::Z), group(rn, Axis::Y));
        let reduced = r.reduce(Some(&left), Some(&right)).unwrap();
        let (angle, i, j) = brute_force(&r, &left, &right);
        let expected = left[i].compose(&r).compose(&right[j]);
        assert!(reduced.angle_to(&expected) < 1e-15, "{ln} {rn}");
        assert!((reduced.angle_to(&Rotation::identity()) - angle).abs() < 1e-15);
        // reduced is smaller than every candidate, and is one of them
        assert!(
            reduced.angle_to(&Rotation::identity()) <= r.angle_to(&Rotation::identity()) + 1e-15
                || ln != "C1"
        );
    }
}

#[test]
fn reduce_matches_scipy() {
    let fixture: Fixture = read_fixture("groups.json");
    for c in &fixture.reduce {
        let axis = group_axis(&c.axis).unwrap();
        let left = c.left.as_deref().map(|n| group(n, axis));
        let right = c.right.as_deref().map(|n| group(n, axis));
        let r = xyzw(c.rotation);
        let ours = r.reduce(left.as_deref(), right.as_deref()).unwrap();
        let theirs = xyzw(c.reduced);
        let size = |r: &Rotation| r.angle_to(&Rotation::identity());
        assert!(
            (size(&ours) - size(&theirs)).abs() < 1e-14,
            "{:?} {:?}",
            c.left,
            c.right
        );
        // The same rotation, unless several candidates tie (T ⊂ I: many do), where
        // scipy's pick depends on the rounding of its |w|.
        let (l, q) = (
            left.unwrap_or(vec![Rotation::identity()]),
            right.unwrap_or(vec![Rotation::identity()]),
        );
        let ties = l
            .iter()
            .flat_map(|a| q.iter().map(move |b| a.compose(&r).compose(b)))
            .filter(|x| (size(x) - size(&theirs)).abs() < 1e-12)
            .count();
        if ties == 1 {
            let e = ours.angle_to(&theirs);
            assert!(e < 1e-15, "{:?} {:?}: {e}", c.left, c.right);
        }
    }
}

#[test]
fn reduce_ties_go_to_the_first() {
    // π/4 about z reduced by C4: π/4 (k = 0, p itself) and −π/4 (k = 3) tie; the first wins.
    let r = Rotation::from_axis_angle([0.0, 0.0, 1.0], std::f64::consts::FRAC_PI_4).unwrap();
    let reduced = r.reduce(Some(&group("C4", Axis::Z)), None).unwrap();
    assert_eq!(reduced.to_quaternion(), r.to_quaternion());
    // and with the group reversed, the other one
    let mut reversed = group("C4", Axis::Z);
    reversed.reverse();
    let other = r.reduce(Some(&reversed), None).unwrap();
    assert!(other.angle_to(&r.inverse()) < 1e-15);
}

#[test]
fn reduce_without_sides_and_errors() {
    let r = Rotation::from_rotation_vector([0.1, 2.0, -0.3]).unwrap();
    assert_eq!(
        r.reduce(None, None).unwrap().to_quaternion(),
        r.to_quaternion()
    );
    let e = r.reduce(Some(&[]), None).unwrap_err();
    assert_eq!(e.code(), "empty");
    assert!(e.to_string().starts_with("left is empty"), "{e}");
    assert!(r
        .reduce(None, Some(&[]))
        .unwrap_err()
        .to_string()
        .starts_with("right is empty"));
    // the identity of the group's own elements reduces to the identity
    for g in group("O", Axis::Z) {
        let reduced = g.reduce(Some(&group("O", Axis::Z)), None).unwrap();
        assert!(reduced.angle_to(&Rotation::identity()) < 1e-15);
    }
}

#[test]
fn bad_names() {
    for name in ["Q", "", "D", "d6", "c3", "DD", "D 3", "IO", "Dx"] {
        let e = RotationGroup::parse(name).unwrap_err();
        assert_eq!(
            e,
            Error::UnknownGroup {
                group: name.to_owned()
            },
            "{name}"
        );
        assert_eq!(e.class(), ErrorClass::Type);
        assert!(
            e.to_string()
                .starts_with(&format!("unknown group \"{name}\"; use \"I\"")),
            "{e}"
        );
    }
    for name in [
        "D0",
        "C0",
        "C-1",
        "D1.5",
        "D99999999999999999999",
        "C16777217",
        "D1e3",
    ] {
        let e = RotationGroup::parse(name).unwrap_err();
        assert_eq!(e.class(), ErrorClass::Range, "{name}");
        assert_eq!(e.code(), "out-of-range");
        assert!(
            e.to_string().starts_with(&format!(
                "group \"{name}\": n must be a whole number from 1 to 16777216"
            )),
            "{e}"
        );
    }
    assert_eq!(
        RotationGroup::parse("D012").unwrap(),
        RotationGroup::Dihedral(12)
    );
    assert_eq!(RotationGroup::parse("C16777216").unwrap().len(), 16777216);
    assert_eq!(RotationGroup::parse("D6").unwrap().name(), "D6");
    let e = group_axis("W").unwrap_err();
    assert_eq!(e.code(), "unknown-option-value");
    assert!(
        e.to_string()
            .starts_with("axis \"W\" is not known; use \"X\", \"Y\" or \"Z\""),
        "{e}"
    );
    // an element index past the end is the identity (never a panic)
    assert_eq!(
        RotationGroup::Cyclic(3)
            .element(7, Axis::Z)
            .to_quaternion()
            .w,
        1.0
    );
}
