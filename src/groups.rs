//! The finite rotation groups (scipy's `Rotation.create_group`) and the
//! reduction of a rotation by them (scipy's `Rotation.reduce`).

use glam::DQuat;
use std::f64::consts::{FRAC_1_SQRT_2, PI};

use crate::allocation::reserved;
use crate::error::Error;
use crate::euler::Axis;
use crate::rotation::Rotation;

/// The largest n of `"D<n>"` and `"C<n>"` (2²⁴; `"D<n>"` has 2n elements).
pub const MAX_GROUP_ORDER: u32 = 16_777_216;

/// A finite subgroup of SO(3), by scipy's names.
///
/// ```
/// use rotations::RotationGroup;
/// assert_eq!(RotationGroup::parse("D6")?, RotationGroup::Dihedral(6));
/// assert_eq!(RotationGroup::parse("I")?.len(), 60);
/// # Ok::<(), rotations::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum RotationGroup {
    /// `"I"`: the 60 rotations of the icosahedron (and dodecahedron).
    Icosahedral,
    /// `"O"`: the 24 rotations of the cube (and octahedron).
    Octahedral,
    /// `"T"`: the 12 rotations of the tetrahedron.
    Tetrahedral,
    /// `"D<n>"`: the 2n rotations of a regular n-gon prism: `C<n>` and n half
    /// turns about axes perpendicular to its axis.
    Dihedral(u32),
    /// `"C<n>"`: the n rotations by multiples of 2π/n about one axis.
    Cyclic(u32),
}

/// (√5 − 1)/4 = sin 18°, rounded once.
const A: f64 = 0.30901699437494745;
/// (√5 + 1)/4 = cos 36°, rounded once.
const B: f64 = 0.8090169943749475;
const H: f64 = 0.5;
const S: f64 = FRAC_1_SQRT_2;

/// The elements past the tetrahedral 12 of the octahedral group, x y z w in
/// scipy's order: `S` = √½, lower case negative.
const OCTAHEDRAL: [&[u8; 4]; 12] = [
    b"S00S", b"0S0S", b"00SS", b"00sS", b"0s0S", b"s00S", b"0SS0", b"0sS0", b"S0S0", b"s0S0",
    b"SS00", b"sS00",
];

/// The elements past the tetrahedral 12 of the icosahedral group, x y z w in
/// scipy's order: the even permutations of (½, (√5−1)/4, (√5+1)/4, 0) with
/// signs; `H` = ½, `A` = (√5−1)/4, `B` = (√5+1)/4, lower case negative.
const ICOSAHEDRAL: [&[u8; 4]; 48] = [
    b"HAB0", b"HAb0", b"HB0A", b"HB0a", b"HaB0", b"Hab0", b"Hb0A", b"Hb0a", b"H0AB", b"H0Ab",
    b"H0aB", b"H0ab", b"AH0B", b"AH0b", b"ABH0", b"ABh0", b"Ah0B", b"Ah0b", b"AbH0", b"Abh0",
    b"A0BH", b"A0Bh", b"A0bH", b"A0bh", b"BHA0", b"BHa0", b"BA0H", b"BA0h", b"BhA0", b"Bha0",
    b"Ba0H", b"Ba0h", b"B0HA", b"B0Ha", b"B0hA", b"B0ha", b"0HBA", b"0HBa", b"0HbA", b"0Hba",
    b"0AHB", b"0AHb", b"0AhB", b"0Ahb", b"0BAH", b"0BAh", b"0BaH", b"0Bah",
];

fn symbol(c: u8) -> f64 {
    match c {
        b'H' => H,
        b'h' => -H,
        b'A' => A,
        b'a' => -A,
        b'B' => B,
        b'b' => -B,
        b'S' => S,
        b's' => -S,
        _ => 0.0,
    }
}

fn from_symbols(s: &[u8; 4]) -> Rotation {
    let [x, y, z, w] = s.map(symbol);
    Rotation::from_unit(DQuat::from_xyzw(x, y, z, w))
}

/// The tetrahedral group in scipy's order: the half turns about x, y, z,
/// the identity, then (½, ±½, ±½, ±½) (x y z w) with w's sign slowest.
fn tetrahedral(index: usize) -> Rotation {
    if index < 4 {
        let mut q = [0.0; 4];
        q[index] = 1.0;
        return Rotation::from_unit(DQuat::from_array(q));
    }
    let k = index - 4;
    let sign = |bit: usize| if k & bit != 0 { H } else { -H };
    let w = if k & 4 != 0 { -H } else { H };
    Rotation::from_unit(DQuat::from_xyzw(H, sign(2), sign(1), w))
}

/// `(sin, cos)` of `π p/q` for `0 <= p < q`, exact at multiples of π/4 and
/// π/6 (0, ½, √½, √3/2, 1 rounded once) and within an ulp or so elsewhere:
/// the angle is first reduced by symmetry to [0, π/4] in whole numbers.
fn sin_cos_pi_fraction(p: u64, q: u64) -> (f64, f64) {
    // θ > π/2: sin θ = sin(π − θ), cos θ = −cos(π − θ).
    let (p, cos_sign) = if 2 * p > q { (q - p, -1.0) } else { (p, 1.0) };
    // θ > π/4: swap with π/2 − θ = π (q − 2p)/(2q).
    let (p, q, swap) = if 4 * p > q {
        (q - 2 * p, 2 * q, true)
    } else {
        (p, q, false)
    };
    let (s, c) = if p == 0 {
        (0.0, 1.0)
    } else if 4 * p == q {
        (S, S)
    } else if 6 * p == q {
        (0.5, 3f64.sqrt() / 2.0)
    } else {
        (PI * p as f64 / q as f64).sin_cos()
    };
    let (s, c) = if swap { (c, s) } else { (s, c) };
    (s, cos_sign * c)
}

/// Places a vector given in the frame where the group axis is z onto the
/// group axis `axis` (scipy's cyclic relabelling: for x, (a, b, c) → (c, a, b)).
fn on_axis(v: [f64; 3], axis: Axis) -> [f64; 3] {
    let k = axis.index();
    let mut out = [0.0; 3];
    out[k] = v[2];
    out[(k + 1) % 3] = v[0];
    out[(k + 2) % 3] = v[1];
    out
}

fn cyclic(n: u32, index: usize, axis: Axis) -> Rotation {
    let (s, c) = sin_cos_pi_fraction(index as u64, u64::from(n));
    let [x, y, z] = on_axis([0.0, 0.0, s], axis);
    Rotation::from_unit(DQuat::from_xyzw(x, y, z, c))
}

fn dihedral(n: u32, index: usize, axis: Axis) -> Rotation {
    let n_usize = n as usize;
    if index < n_usize {
        return cyclic(n, index, axis);
    }
    let (s, c) = sin_cos_pi_fraction((index - n_usize) as u64, u64::from(n));
    let [x, y, z] = on_axis([c, s, 0.0], axis);
    Rotation::from_unit(DQuat::from_xyzw(x, y, z, 0.0))
}

/// Parses the axis of a group: `"X"`, `"Y"` or `"Z"` (lower case too, as scipy).
///
/// ```
/// use rotations::{group_axis, Axis};
/// assert_eq!(group_axis("y")?, Axis::Y);
/// # Ok::<(), rotations::Error>(())
/// ```
pub fn group_axis(name: &str) -> Result<Axis, Error> {
    match name {
        "X" | "x" => Ok(Axis::X),
        "Y" | "y" => Ok(Axis::Y),
        "Z" | "z" => Ok(Axis::Z),
        _ => Err(Error::UnknownOption {
            option: "axis",
            value: name.to_owned(),
            allowed: "\"X\", \"Y\" or \"Z\" (the default; lower case too)",
        }),
    }
}

impl RotationGroup {
    /// Parses `"I"`, `"O"`, `"T"`, `"D<n>"` or `"C<n>"` (n written in digits,
    /// 1 ≤ n ≤ [`MAX_GROUP_ORDER`]). A `D` or `C` followed by a number that is
    /// not such an n is an [`Error::GroupOrder`] (a `RangeError`), anything
    /// else an [`Error::UnknownGroup`].
    pub fn parse(name: &str) -> Result<RotationGroup, Error> {
        match name {
            "I" => return Ok(RotationGroup::Icosahedral),
            "O" => return Ok(RotationGroup::Octahedral),
            "T" => return Ok(RotationGroup::Tetrahedral),
            _ => {}
        }
        let unknown = || Error::UnknownGroup {
            group: name.to_owned(),
        };
        let (kind, rest) = match (name.strip_prefix('C'), name.strip_prefix('D')) {
            (Some(rest), _) => ('C', rest),
            (_, Some(rest)) => ('D', rest),
            _ => return Err(unknown()),
        };
        let bad_order = || Error::GroupOrder {
            group: name.to_owned(),
            max: MAX_GROUP_ORDER,
        };
        if !rest.is_empty() && rest.bytes().all(|b| b.is_ascii_digit()) {
            let n = rest
                .parse::<u64>()
                .ok()
                .filter(|n| (1..=u64::from(MAX_GROUP_ORDER)).contains(n))
                .ok_or_else(bad_order)?;
            return Ok(if kind == 'C' {
                RotationGroup::Cyclic(n as u32)
            } else {
                RotationGroup::Dihedral(n as u32)
            });
        }
        // A number of another form ("D0.5", "C-3", "D1e3"): the shape is right, n is not.
        let numeric = !rest.is_empty()
            && rest.bytes().any(|b| b.is_ascii_digit())
            && rest
                .bytes()
                .all(|b| b.is_ascii_digit() || matches!(b, b'+' | b'-' | b'.' | b'e' | b'E'));
        Err(if numeric { bad_order() } else { unknown() })
    }

    /// The name `parse` accepts, e.g. `"D6"`.
    pub fn name(&self) -> String {
        match self {
            RotationGroup::Icosahedral => "I".to_owned(),
            RotationGroup::Octahedral => "O".to_owned(),
            RotationGroup::Tetrahedral => "T".to_owned(),
            RotationGroup::Dihedral(n) => format!("D{n}"),
            RotationGroup::Cyclic(n) => format!("C{n}"),
        }
    }

    /// The number of elements: 60, 24, 12, 2n, n.
    #[allow(clippy::len_without_is_empty)]
    pub fn len(&self) -> usize {
        match self {
            RotationGroup::Icosahedral => 60,
            RotationGroup::Octahedral => 24,
            RotationGroup::Tetrahedral => 12,
            RotationGroup::Dihedral(n) => 2 * *n as usize,
            RotationGroup::Cyclic(n) => *n as usize,
        }
    }

    /// Element `index` (`< len()`, else the identity) in scipy's order, the
    /// cyclic axis of `D<n>` and `C<n>` along `axis` (ignored by I, O, T).
    ///
    /// Scipy's order: T is the half turns about x, y, z, the identity, then
    /// the eight thirds of a turn (½, ±½, ±½, ±½); O and I are T followed by
    /// their other elements; `C<n>` is the turns by 2πk/n, k = 0 … n−1; `D<n>`
    /// is `C<n>` followed by the half turns about the axes at angles πk/n in
    /// the perpendicular plane (for z, (cos πk/n, sin πk/n, 0)). Components
    /// are exact where they are 0, ±½, ±1 and rounded once where irrational.
    pub fn element(&self, index: usize, axis: Axis) -> Rotation {
        if index >= self.len() {
            return Rotation::IDENTITY;
        }
        match *self {
            RotationGroup::Tetrahedral => tetrahedral(index),
            RotationGroup::Octahedral if index >= 12 => from_symbols(OCTAHEDRAL[index - 12]),
            RotationGroup::Icosahedral if index >= 12 => from_symbols(ICOSAHEDRAL[index - 12]),
            RotationGroup::Octahedral | RotationGroup::Icosahedral => tetrahedral(index),
            RotationGroup::Dihedral(n) => dihedral(n, index, axis),
            RotationGroup::Cyclic(n) => cyclic(n, index, axis),
        }
    }
}

/// Reductions closer than this (radians, 4ε) to the smallest angle are a
/// tie, won by the first in order (left index slowest).
pub const REDUCE_TIE_TOLERANCE: f64 = 4.0 * f64::EPSILON;

impl Rotation {
    /// The elements of a rotation group in scipy's order (see
    /// [`RotationGroup::element`]), the cyclic axis along `axis`.
    ///
    /// ```
    /// use rotations::{Axis, Rotation, RotationGroup};
    /// let cube = Rotation::rotation_group(RotationGroup::Octahedral, Axis::Z)?;
    /// assert_eq!(cube.len(), 24);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn rotation_group(group: RotationGroup, axis: Axis) -> Result<Vec<Rotation>, Error> {
        let mut out = reserved(group.len())?;
        out.extend((0..group.len()).map(|i| group.element(i, axis)));
        Ok(out)
    }

    /// Scipy's `reduce`: among `left[i] · self · right[j]` the rotation of
    /// smallest angle (largest |w|). A missing side is the identity alone;
    /// an empty side is an error. Ties (angles within
    /// [`REDUCE_TIE_TOLERANCE`] of the smallest) go to the first in order,
    /// `i` slowest then `j`, as scipy's `argmax` picks the first; the
    /// tolerance makes the choice independent of the last bit of rounding.
    ///
    /// ```
    /// use rotations::{Axis, Rotation, RotationGroup};
    /// let cube = Rotation::rotation_group(RotationGroup::Octahedral, Axis::Z)?;
    /// let r = Rotation::from_axis_angle([0.0, 0.0, 1.0], 1.7)?;
    /// let reduced = r.reduce(Some(&cube), None)?;
    /// assert!((reduced.to_axis_angle().angle - (1.7 - std::f64::consts::FRAC_PI_2)).abs() < 1e-15);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn reduce(
        &self,
        left: Option<&[Rotation]>,
        right: Option<&[Rotation]>,
    ) -> Result<Rotation, Error> {
        let needs = "at least one rotation, or leave it out for the identity";
        let identity = [Rotation::IDENTITY];
        let left = left.unwrap_or(&identity);
        let right = right.unwrap_or(&identity);
        if left.is_empty() {
            return Err(Error::Empty {
                argument: "left",
                needs,
            });
        }
        if right.is_empty() {
            return Err(Error::Empty {
                argument: "right",
                needs,
            });
        }
        let angle = |r: &Rotation| r.angle_to(&Rotation::IDENTITY);
        let mut smallest = f64::INFINITY;
        for l in left {
            let lp = l.compose(self);
            for r in right {
                smallest = smallest.min(angle(&lp.compose(r)));
            }
        }
        for l in left {
            let lp = l.compose(self);
            for r in right {
                let q = lp.compose(r);
                if angle(&q) <= smallest + REDUCE_TIE_TOLERANCE {
                    return Ok(q);
                }
            }
        }
        Ok(*self)
    }
}
