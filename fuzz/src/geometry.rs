//! Swing-twist, look-at, rotation groups and reduce (issue 13), called from
//! the `rotation` target (on a valid rotation, with fuzzed numbers) and the
//! `parse` target (the group, group axis and body axis names), each against
//! an oracle: when it must succeed, and the properties its answer must have.

use rotations::{group_axis, Axis, BodyAxis, Error, LookAtAxes, Rotation, RotationGroup};
use std::f64::consts::PI;

use crate::check::*;
use crate::Input;

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn vector(r: &Rotation) -> [f64; 3] {
    let q = wxyz(r);
    [q[1], q[2], q[3]]
}

/// `r.swing_twist(axis)`: fails exactly for a zero or non-finite axis; else
/// r = swing · twist, the twist about the axis with its angle, the swing
/// perpendicular to it.
fn swing_twist(r: &Rotation, axis: [f64; 3]) {
    let result = r.swing_twist(axis);
    let Some(n) = unit(axis) else {
        let e = result.expect_err("swing_twist accepted a zero or non-finite axis");
        check_error(&e);
        return;
    };
    let st = result.unwrap_or_else(|e| panic!("swing_twist refused axis {axis:?}: {e}"));
    let ctx = format!("r = {:?}, axis = {axis:?}", wxyz(r));
    check_unit(&st.swing, &format!("swing ({ctx})"));
    check_unit(&st.twist, &format!("twist ({ctx})"));
    let product = st.swing.compose(&st.twist);
    let miss = angle_between(&product, r);
    assert!(
        miss <= 2e-15,
        "swing · twist is {miss:e} rad from r ({ctx})"
    );
    let tv = vector(&st.twist);
    let along = dot(tv, n);
    for i in 0..3 {
        assert!(
            (tv[i] - along * n[i]).abs() <= 2e-15,
            "the twist {tv:?} is not about the axis ({ctx})"
        );
    }
    let off = dot(vector(&st.swing), n).abs();
    assert!(
        off <= 2e-15,
        "the swing is {off:e} off the plane ⟂ axis ({ctx})"
    );
    let a = st.twist_angle;
    // (−π, π] in the reals: −f64(π) is inside (f64(π) is below π), the nearest
    // double to an angle just short of a half twist; an exact half twist
    // (w = 0) is +π.
    assert!(
        (-PI..=PI).contains(&a),
        "twist angle {a} outside (−π, π] ({ctx})"
    );
    if wxyz(r)[0] == 0.0 && a != 0.0 {
        assert_eq!(a, PI, "an exact half twist is +π ({ctx})");
    }
    assert!(
        !(a == 0.0 && a.is_sign_negative()),
        "twist angle −0 ({ctx})"
    );
    let about = Rotation::from_axis_angle(axis, a).expect("from_axis_angle of a checked axis");
    let e = angle_between(&about, &st.twist);
    assert!(
        e <= 2e-15,
        "twist angle {a}: {e:e} rad from the twist ({ctx})"
    );
    if a == 0.0 {
        assert_eq!(
            wxyz(&st.twist),
            [1.0, 0.0, 0.0, 0.0],
            "twist angle 0, twist not the identity ({ctx})"
        );
    }
    // Along a coordinate axis (of any length) v·n is ±v[k] exactly: the twist
    // angle is 2·atan2(±v[k], w) (both scaled by a power of two), to an ulp or so.
    let nonzero: Vec<usize> = (0..3).filter(|&k| axis[k] != 0.0).collect();
    if let [k] = nonzero[..] {
        let q = wxyz(r);
        let t = q[k + 1] * axis[k].signum();
        let j = exponent_scale(&[q[0], t]);
        let expected = 2.0 * ldexp(t, j).atan2(ldexp(q[0], j));
        let gap = (a - expected)
            .abs()
            .min((a.abs() - PI).abs() + (expected.abs() - PI).abs());
        assert!(
            gap <= 1e-15,
            "twist angle {a} vs 2·atan2(±v[{k}], w) = {expected} ({ctx})"
        );
    }
    // The exact case: a rotation vector with no component along a coordinate axis.
    let v = vector(r);
    for (k, coordinate) in [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
        .into_iter()
        .enumerate()
    {
        if v[k] == 0.0 {
            let st = r
                .swing_twist(coordinate)
                .expect("swing_twist about a coordinate axis");
            assert_eq!(
                wxyz(&st.twist),
                [1.0, 0.0, 0.0, 0.0],
                "perpendicular: twist ({ctx}, axis {k})"
            );
            assert_eq!(
                wxyz(&st.swing),
                wxyz(r),
                "perpendicular: swing ({ctx}, axis {k})"
            );
        }
    }
}

/// `look_at_with(forward, up, axes)`: refused for body axes on one letter, a
/// zero or non-finite direction, and directions exactly along one line;
/// accepted when they are clearly apart, with the frame it promises.
fn look_at(forward: [f64; 3], up: [f64; 3], axes: LookAtAxes) {
    let result = Rotation::look_at_with(forward, up, axes);
    let ctx = format!("forward = {forward:?}, up = {up:?}, {axes:?}");
    if let Err(e) = &result {
        check_error(e);
        assert_eq!(e.index(), None);
    }
    if axes.forward.index() == axes.up.index() {
        assert!(
            matches!(result, Err(Error::SameAxis { .. })),
            "look_at accepted two body axes on one letter ({ctx})"
        );
        return;
    }
    let (Some(f), Some(u)) = (unit(forward), unit(up)) else {
        assert!(
            result.is_err(),
            "look_at accepted a zero or non-finite direction ({ctx})"
        );
        return;
    };
    let neg = up.map(|x| -x);
    if forward == up || forward == neg {
        assert!(
            matches!(result, Err(Error::ParallelDirections { .. })),
            "look_at accepted forward and up along one line ({ctx})"
        );
        return;
    }
    let c = cross(f, u);
    let sine = norm(&c);
    if sine < 1e-9 {
        return; // near the line: rounding decides; the core's own tests cover it
    }
    let r = result.unwrap_or_else(|e| panic!("look_at refused {ctx}: {e}"));
    check_unit(&r, &format!("look_at ({ctx})"));
    let mapped = r
        .apply(axes.forward.vector())
        .expect("apply of a unit vector");
    for i in 0..3 {
        assert!(
            (mapped[i] - f[i]).abs() <= 2e-15,
            "the forward axis goes to {mapped:?}, not {f:?} ({ctx})"
        );
    }
    // The up axis onto the part of up perpendicular to forward, normalised:
    // its direction is known to about ε / sin(angle between forward and up).
    let s = unit(c).expect("a non-zero cross product");
    let expected = cross(s, f);
    let got = r.apply(axes.up.vector()).expect("apply of a unit vector");
    let allowed = 2e-15 + 8.0 * f64::EPSILON / sine;
    for i in 0..3 {
        assert!(
            (got[i] - expected[i]).abs() <= allowed,
            "the up axis goes to {got:?}, not {expected:?} ({ctx})"
        );
    }
    assert!(dot(got, u) > 0.0, "the up axis leans away from up ({ctx})");
}

/// A small group from a byte (up to 60 elements).
fn small_group(byte: u8) -> RotationGroup {
    match byte % 5 {
        0 => RotationGroup::Icosahedral,
        1 => RotationGroup::Octahedral,
        2 => RotationGroup::Tetrahedral,
        3 => RotationGroup::Dihedral(1 + u32::from(byte / 5) % 12),
        _ => RotationGroup::Cyclic(1 + u32::from(byte / 5) % 24),
    }
}

/// `reduce`: the candidate of smallest angle (to the tie tolerance), one of
/// `left[i] · r · right[j]`, never larger than r itself when both sides hold
/// the identity (every group does).
fn reduce(r: &Rotation, r2: &Rotation, input: &mut Input) {
    let axis = [Axis::X, Axis::Y, Axis::Z][input.byte() as usize % 3];
    let choice = input.byte();
    let group = small_group(input.byte());
    let elements = Rotation::rotation_group(group, axis).expect("a small group");
    assert_eq!(elements.len(), group.len());
    for (i, g) in elements.iter().enumerate() {
        check_unit(g, &format!("{} element {i}", group.name()));
    }
    let with_r2: Vec<Rotation> = elements.iter().map(|g| g.compose(r2)).collect();
    let side = |code: u8| -> Option<&[Rotation]> {
        match code % 3 {
            0 => None,
            1 => Some(&elements),
            _ => Some(&with_r2),
        }
    };
    let (left, right) = (side(choice), side(choice / 3));
    let reduced = r.reduce(left, right).expect("reduce by non-empty sides");
    check_unit(&reduced, "reduce");
    let identity = [Rotation::identity()];
    let (l, q) = (left.unwrap_or(&identity), right.unwrap_or(&identity));
    let size = |x: &Rotation| angle_between(x, &Rotation::identity());
    let mut smallest = f64::INFINITY;
    let mut found = false;
    for a in l {
        for b in q {
            let candidate = a.compose(r).compose(b);
            smallest = smallest.min(size(&candidate));
            found |= wxyz(&candidate) == wxyz(&reduced);
        }
    }
    assert!(
        found,
        "reduce gave {:?}, not one of the candidates",
        wxyz(&reduced)
    );
    let got = size(&reduced);
    assert!(
        got <= smallest + 4e-15,
        "reduce by {}: angle {got} > the smallest {smallest}",
        group.name()
    );
    if choice % 3 != 2 && (choice / 3) % 3 != 2 {
        assert!(
            got <= size(r) + 4e-15,
            "reduce made r larger: {got} > {}",
            size(r)
        );
    }
}

/// The operations of issue 13 on a valid rotation `r` (and a second one),
/// with fuzzed numbers.
pub fn operations(r: &Rotation, r2: &Rotation, vector: [f64; 3], input: &mut Input) {
    swing_twist(r, vector);
    let up: [f64; 3] = input.numbers();
    let code = input.byte() as usize;
    let axes = LookAtAxes {
        forward: BodyAxis::ALL[code % 6],
        up: BodyAxis::ALL[code / 6 % 6],
    };
    look_at(vector, up, axes);
    // forward and up exactly along one line.
    let scale = input.number();
    look_at(vector, vector.map(|x| x * scale), axes);
    reduce(r, r2, input);
}

/// The names: group (`"I"`, `"O"`, `"T"`, `"D<n>"`, `"C<n>"`), group axis and
/// body axis, each against the oracle of accepted names.
pub fn names(text: &str, check_message: impl Fn(&Error, &str)) {
    let order = text
        .strip_prefix('C')
        .or_else(|| text.strip_prefix('D'))
        .filter(|rest| !rest.is_empty() && rest.bytes().all(|b| b.is_ascii_digit()))
        .map(|rest| {
            rest.trim_start_matches('0').parse::<u64>().unwrap_or(
                if rest.trim_start_matches('0').is_empty() {
                    0
                } else {
                    u64::MAX
                },
            )
        });
    let valid_group = matches!(text, "I" | "O" | "T")
        || order.is_some_and(|n| (1..=u64::from(rotations::MAX_GROUP_ORDER)).contains(&n));
    match RotationGroup::parse(text) {
        Ok(g) => {
            assert!(valid_group, "RotationGroup::parse accepted {text:?}");
            assert_eq!(
                RotationGroup::parse(&g.name()).ok(),
                Some(g),
                "parse(name()) of {text:?}"
            );
            let n = order.unwrap_or(1) as usize;
            let expected = match text.as_bytes()[0] {
                b'I' => 60,
                b'O' => 24,
                b'T' => 12,
                b'D' => 2 * n,
                _ => n,
            };
            assert_eq!(g.len(), expected, "{text:?} has {} elements", g.len());
            // Elements by index, in range or not, never panic.
            for i in [0, 1, g.len() - 1, g.len(), usize::MAX] {
                check_unit(&g.element(i, Axis::Z), &format!("{text} element {i}"));
            }
        }
        Err(e) => {
            assert!(!valid_group, "RotationGroup::parse refused {text:?}: {e}");
            check_message(&e, text);
        }
    }
    match group_axis(text) {
        Ok(a) => assert_eq!(
            Some(a.index()),
            ["x", "y", "z"]
                .iter()
                .position(|l| l.eq_ignore_ascii_case(text)),
            "group_axis({text:?})"
        ),
        Err(e) => {
            assert!(
                !["X", "x", "Y", "y", "Z", "z"].contains(&text),
                "group_axis refused {text:?}"
            );
            check_message(&e, text);
        }
    }
    match BodyAxis::parse("forwardAxis", text) {
        Ok(a) => assert_eq!(a.name(), text, "BodyAxis::parse accepted {text:?}"),
        Err(e) => {
            assert!(
                !["+x", "-x", "+y", "-y", "+z", "-z"].contains(&text),
                "BodyAxis::parse refused {text:?}"
            );
            check_message(&e, text);
        }
    }
}
