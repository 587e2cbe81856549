//! Euler angles: all 24 sequences, to and from rotations, gimbal lock.
//!
//! Sequences follow scipy: upper case is intrinsic (`"ZYX"`: about z, then
//! the new y, then the new x: `R = Rz(a) Ry(b) Rx(c)`), lower case is
//! extrinsic (`"xyz"`: about the fixed x, then fixed y, then fixed z:
//! `R = Rz(c) Ry(b) Rx(a)`).

use std::f64::consts::{FRAC_PI_2, PI};
use std::fmt;
use std::str::FromStr;

use glam::DQuat;

use crate::error::{finite, Error};
use crate::fastmath;
use crate::lanes::{Quat, Real};
use crate::rotation::normalize_lanes;
use crate::rotation::Rotation;

/// A coordinate axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Axis {
    /// The x axis.
    X,
    /// The y axis.
    Y,
    /// The z axis.
    Z,
}

impl Axis {
    /// 0 for x, 1 for y, 2 for z.
    pub fn index(self) -> usize {
        match self {
            Axis::X => 0,
            Axis::Y => 1,
            Axis::Z => 2,
        }
    }

    fn letter(self, upper: bool) -> char {
        let lower = ['x', 'y', 'z'][self.index()];
        if upper {
            lower.to_ascii_uppercase()
        } else {
            lower
        }
    }
}

/// Whether the axes of a sequence move with the body or stay fixed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum EulerKind {
    /// Rotating axes, written in upper case (`"ZYX"`).
    Intrinsic,
    /// Fixed axes, written in lower case (`"xyz"`).
    Extrinsic,
}

/// One of the 24 Euler-angle sequences: three axes, no axis twice in a row,
/// intrinsic or extrinsic.
///
/// ```
/// use rotations::{EulerKind, EulerSequence};
/// let zyx: EulerSequence = "ZYX".parse()?;
/// assert_eq!(zyx.kind(), EulerKind::Intrinsic);
/// assert!(!zyx.is_proper());
/// assert!(EulerSequence::parse("zyz")?.is_proper());
/// assert_eq!(EulerSequence::ALL.len(), 24);
/// # Ok::<(), rotations::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct EulerSequence {
    axes: [Axis; 3],
    kind: EulerKind,
}

/// Middle angles this close (radians) to a singular value count as gimbal
/// lock: a few ε, so that only rounding-level distances are snapped.
pub const GIMBAL_LOCK_TOLERANCE: f64 = 4.0 * f64::EPSILON;

const fn sequence(a: Axis, b: Axis, c: Axis, kind: EulerKind) -> EulerSequence {
    EulerSequence {
        axes: [a, b, c],
        kind,
    }
}

macro_rules! all_sequences {
    ($($a:ident $b:ident $c:ident),*) => {
        [
            $(sequence(Axis::$a, Axis::$b, Axis::$c, EulerKind::Intrinsic),)*
            $(sequence(Axis::$a, Axis::$b, Axis::$c, EulerKind::Extrinsic),)*
        ]
    };
}

impl EulerSequence {
    /// All 24 sequences: the 12 intrinsic ones, then the 12 extrinsic ones.
    pub const ALL: [EulerSequence; 24] = all_sequences!(
        X Y Z, X Z Y, Y X Z, Y Z X, Z X Y, Z Y X, X Y X, X Z X, Y X Y, Y Z Y, Z X Z, Z Y Z
    );

    /// A sequence from its axes; `None` if an axis repeats in a row.
    pub fn new(axes: [Axis; 3], kind: EulerKind) -> Option<EulerSequence> {
        (axes[0] != axes[1] && axes[1] != axes[2]).then_some(EulerSequence { axes, kind })
    }

    /// Parses `"ZYX"` (intrinsic, upper case) or `"zyx"` (extrinsic, lower case).
    pub fn parse(text: &str) -> Result<EulerSequence, Error> {
        let fail = |reason| {
            Err(Error::UnknownSequence {
                sequence: text.to_owned(),
                reason,
            })
        };
        let chars: Vec<char> = text.chars().collect();
        if chars.len() != 3 {
            return fail("it needs exactly three letters");
        }
        let mut axes = [Axis::X; 3];
        for (slot, c) in axes.iter_mut().zip(&chars) {
            *slot = match c.to_ascii_lowercase() {
                'x' => Axis::X,
                'y' => Axis::Y,
                'z' => Axis::Z,
                _ => return fail("only x, y and z are axes"),
            };
        }
        let kind = if chars.iter().all(|c| c.is_ascii_uppercase()) {
            EulerKind::Intrinsic
        } else if chars.iter().all(|c| c.is_ascii_lowercase()) {
            EulerKind::Extrinsic
        } else {
            return fail("it mixes upper case (intrinsic) and lower case (extrinsic)");
        };
        match EulerSequence::new(axes, kind) {
            Some(s) => Ok(s),
            None => fail("an axis repeats in a row"),
        }
    }

    /// The three axes in the order the sequence names them.
    pub fn axes(&self) -> [Axis; 3] {
        self.axes
    }

    /// Intrinsic or extrinsic.
    pub fn kind(&self) -> EulerKind {
        self.kind
    }

    /// Proper Euler (first axis = third, e.g. ZYZ; lock at middle 0 or π) or
    /// Tait-Bryan (three different axes, e.g. ZYX; lock at middle ±π/2).
    pub fn is_proper(&self) -> bool {
        self.axes[0] == self.axes[2]
    }

    /// The other triple of angles of the same rotation: away from gimbal
    /// lock, every rotation has two triples with the first and third angles
    /// in [−π, π], and [`Rotation::to_euler`] gives one. From its `angles`, in
    /// any unit (`half_turn`: π for radians, 180 for degrees): the first and
    /// third moved by a half turn back into [−half, half], the middle `±h − b`
    /// (Tait-Bryan, the sign of `b`) or `−b` (proper). At gimbal lock
    /// infinitely many triples give the rotation, and this one is just one of them.
    ///
    /// ```
    /// use rotations::EulerSequence;
    /// let zyx = EulerSequence::parse("ZYX")?;
    /// assert_eq!(zyx.other_angles([30.0, 20.0, 10.0], 180.0), [-150.0, 160.0, -170.0]);
    /// let zyz = EulerSequence::parse("ZYZ")?;
    /// assert_eq!(zyz.other_angles([30.0, 20.0, -10.0], 180.0), [-150.0, -20.0, 170.0]);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn other_angles(&self, angles: [f64; 3], half_turn: f64) -> [f64; 3] {
        let flip = |a: f64| {
            if a > 0.0 {
                a - half_turn
            } else {
                a + half_turn
            }
        };
        let b = angles[1];
        let middle = if self.is_proper() {
            -b
        } else {
            half_turn.copysign(b) - b
        };
        [flip(angles[0]), middle, flip(angles[2])]
    }

    /// The middle angles at which this sequence is in gimbal lock.
    pub fn singular_middle_angles(&self) -> [f64; 2] {
        if self.is_proper() {
            [0.0, PI]
        } else {
            [-FRAC_PI_2, FRAC_PI_2]
        }
    }
}

impl fmt::Display for EulerSequence {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let upper = self.kind == EulerKind::Intrinsic;
        for axis in self.axes {
            write!(f, "{}", axis.letter(upper))?;
        }
        Ok(())
    }
}

impl FromStr for EulerSequence {
    type Err = Error;
    fn from_str(text: &str) -> Result<Self, Error> {
        EulerSequence::parse(text)
    }
}

/// Euler angles of a rotation in a sequence, with the gimbal-lock flag.
///
/// ```
/// use rotations::{EulerSequence, Rotation};
/// let zyx = EulerSequence::parse("ZYX")?;
/// let e = Rotation::from_euler(zyx, [0.0, std::f64::consts::FRAC_PI_2, 0.3])?.to_euler(zyx);
/// assert!(e.gimbal_lock);
/// assert_eq!(e.angles[2], 0.0); // at lock the third angle is 0 ...
/// assert!((e.angles[0] + 0.3).abs() < 1e-15); // ... and the first carries the rotation
/// # Ok::<(), rotations::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EulerAngles {
    /// The sequence the angles are for.
    pub sequence: EulerSequence,
    /// The three angles in radians, in the sequence's order.
    pub angles: [f64; 3],
    /// True when the middle angle is within [`GIMBAL_LOCK_TOLERANCE`] of a
    /// singular value; the third angle is then exactly 0.
    pub gimbal_lock: bool,
    /// How far the middle angle is from the nearest singular value, in
    /// radians (0 to π/2), computed from the quaternion, so it keeps full
    /// relative accuracy close to lock: a measure of "near gimbal lock".
    pub lock_distance: f64,
}

/// The quaternion of Euler angles given by the sines and cosines of their
/// halves: the product of the three elementary quaternions, normalised.
#[inline(always)]
pub(crate) fn euler_quaternion_lanes<R: Real>(
    sequence: EulerSequence,
    half_sin_cos: [(R, R); 3],
) -> Quat<R> {
    let [a, b, c] = sequence.axes;
    let [first, second, third] = half_sin_cos;
    let q = match sequence.kind {
        EulerKind::Intrinsic => {
            times_elementary(times_elementary(elementary(a, first), b, second), c, third)
        }
        EulerKind::Extrinsic => {
            times_elementary(times_elementary(elementary(c, third), b, second), a, first)
        }
    };
    normalize_lanes(q).0
}

/// `cos + sin·e_axis`: the rotation by twice the angle about `axis`.
#[inline(always)]
fn elementary<R: Real>(axis: Axis, (s, c): (R, R)) -> Quat<R> {
    let zero = R::splat(0.0);
    let (x, y, z) = match axis {
        Axis::X => (s, zero, zero),
        Axis::Y => (zero, s, zero),
        Axis::Z => (zero, zero, s),
    };
    Quat { w: c, x, y, z }
}

/// `p · (cos + sin·e_axis)` with only the products that are not zero: the
/// Hamilton product's other terms vanish, and every component keeps at most
/// two, so the result has the general product's bits at half its work.
#[inline(always)]
fn times_elementary<R: Real>(p: Quat<R>, axis: Axis, (s, c): (R, R)) -> Quat<R> {
    // With (i, j, k) the axis and the two after it, cyclically:
    // w' = w c − v_i s, v_i' = w s + v_i c, v_j' = v_j c + v_k s, v_k' = v_k c − v_j s.
    let turn = |w: R, vi: R, vj: R, vk: R| {
        (
            w * c - vi * s,
            w * s + vi * c,
            vj * c + vk * s,
            vk * c - vj * s,
        )
    };
    match axis {
        Axis::X => {
            let (w, x, y, z) = turn(p.w, p.x, p.y, p.z);
            Quat { w, x, y, z }
        }
        Axis::Y => {
            let (w, y, z, x) = turn(p.w, p.y, p.z, p.x);
            Quat { w, x, y, z }
        }
        Axis::Z => {
            let (w, z, x, y) = turn(p.w, p.z, p.x, p.y);
            Quat { w, x, y, z }
        }
    }
}

/// Which of the outer angles is set to zero at gimbal lock, in the order of
/// the intrinsic sequence being solved.
#[derive(Clone, Copy, PartialEq)]
enum ZeroAtLock {
    First,
    Third,
}

#[inline(always)]
fn wrap_lanes<R: Real>(angle: R) -> R {
    let (pi, tau) = (
        R::splat(std::f64::consts::PI),
        R::splat(std::f64::consts::TAU),
    );
    R::select(
        angle.gt(pi),
        angle - tau,
        R::select(angle.lt(-pi), angle + tau, angle),
    )
}

/// How the angles of a sequence are solved: as the intrinsic sequence
/// `axes`, with the outer angle `zero` set to 0 at lock, and the angles
/// reversed afterwards for an extrinsic sequence (extrinsic "abc" with
/// angles (α, β, γ) is intrinsic "CBA" with (γ, β, α)).
#[derive(Clone, Copy)]
pub(crate) struct EulerSolver {
    axes: [Axis; 3],
    zero: ZeroAtLock,
    reversed: bool,
}

impl EulerSolver {
    #[inline(always)]
    pub(crate) fn new(sequence: EulerSequence) -> EulerSolver {
        let [a, b, c] = sequence.axes;
        match sequence.kind {
            EulerKind::Intrinsic => EulerSolver {
                axes: [a, b, c],
                zero: ZeroAtLock::Third,
                reversed: false,
            },
            EulerKind::Extrinsic => EulerSolver {
                axes: [c, b, a],
                zero: ZeroAtLock::First,
                reversed: true,
            },
        }
    }

    /// `e_i × e_j = sign · e_other`: the sign, and the axis not in {i, j}.
    #[inline(always)]
    fn handedness(self) -> (f64, usize) {
        let (i, j) = (self.axes[0].index(), self.axes[1].index());
        (if j == (i + 1) % 3 { 1.0 } else { -1.0 }, 3 - i - j)
    }

    fn proper(self) -> bool {
        self.axes[0] == self.axes[2]
    }
}

/// The first step of the angles of a unit quaternion (by Bernardes &
/// Viollet, 2022: permute the quaternion so that the sequence reads as a
/// proper one, then atan2 only): `[a, b, c, d, outer, inner]`.
#[inline(always)]
pub(crate) fn euler_terms_lanes<R: Real>(q: Quat<R>, solver: EulerSolver) -> [R; 6] {
    let (i, j, k) = (
        solver.axes[0].index(),
        solver.axes[1].index(),
        solver.axes[2].index(),
    );
    let (sign, other) = solver.handedness();
    let sign = R::splat(sign);
    let v = [q.x, q.y, q.z];
    // For a proper sequence (a, b) = cos(β/2)(cos σ, sin σ) and
    // (c, d) = sin(β/2)(cos δ, sin δ) with σ = (α+γ)/2, δ = (α−γ)/2.
    // For Tait-Bryan the same holds with β + π/2 for β, g = sign·γ for γ
    // and the roles of σ and δ swapped.
    let (a, b, c, d) = if solver.proper() {
        (q.w, v[i], v[j], sign * v[other])
    } else {
        (
            q.w - v[j],
            v[i] - sign * v[k],
            q.w + v[j],
            v[i] + sign * v[k],
        )
    };
    // a, b, c, d are at most √2: no overflow, and an underflow would only
    // lose angles below 1e-154.
    let outer = (a * a + b * b).sqrt();
    let inner = (c * c + d * d).sqrt();
    [a, b, c, d, outer, inner]
}

/// The second step: the three atan2s, `[half middle, half distance, p, m,
/// outer, inner]` (the middle angle in [0, π] and its distance from the
/// nearer lock, halved; p = atan2(b, a), m = atan2(d, c)).
#[inline(always)]
pub(crate) fn euler_atans_lanes<R: Real>([a, b, c, d, outer, inner]: [R; 6]) -> [R; 6] {
    let (half_middle, half_distance) = fastmath::first_quadrant_atan2_lanes(inner, outer);
    let p = fastmath::atan2_lanes(b, a);
    let m = fastmath::atan2_lanes(d, c);
    [half_middle, half_distance, p, m, outer, inner]
}

/// The last step: the angles in the sequence's order and the distance of
/// the middle one from lock. Branch-free in the data (the lock case is a
/// select).
#[inline(always)]
pub(crate) fn euler_combined_lanes<R: Real>(
    [half_middle, half_distance, p, m, outer, inner]: [R; 6],
    solver: EulerSolver,
) -> ([R; 3], R) {
    let proper = solver.proper();
    let sign = R::splat(solver.handedness().0);
    let two = R::splat(2.0);
    let (middle, distance) = (two * half_middle, two * half_distance);
    let near_zero_middle = inner.le(outer); // β near 0 (proper) or −π/2 (Tait-Bryan)
    let lock = distance.le(R::splat(GIMBAL_LOCK_TOLERANCE));
    // In σ/δ terms: first + third = 2σ, first − third = 2δ (proper);
    // first − g = 2p, first + g = 2m (Tait-Bryan).
    let (first, third) = if proper {
        (p + m, p - m)
    } else {
        (p + m, sign * (m - p))
    };
    // At lock the known half sum (or difference) goes to one outer angle.
    let zero_lane = R::splat(0.0);
    let (lock_first, lock_third) = match solver.zero {
        ZeroAtLock::Third => (R::select(near_zero_middle, two * p, two * m), zero_lane),
        ZeroAtLock::First => {
            let third = if proper {
                R::select(near_zero_middle, two * p, -two * m)
            } else {
                R::select(near_zero_middle, -two * sign * p, two * sign * m)
            };
            (zero_lane, third)
        }
    };
    let first = R::select(lock, lock_first, first);
    let third = R::select(lock, lock_third, third);
    let middle = if proper {
        middle
    } else {
        middle - R::splat(FRAC_PI_2)
    };
    let (first, middle, third) = (
        wrap_lanes(first).positive_zero(),
        middle.positive_zero(),
        wrap_lanes(third).positive_zero(),
    );
    if solver.reversed {
        ([third, middle, first], distance)
    } else {
        ([first, middle, third], distance)
    }
}

/// Euler angles and lock distance of a unit quaternion, per lane: the
/// three steps above (which the batch kernel runs a block of elements apart).
#[inline(always)]
pub(crate) fn euler_angles_lanes<R: Real>(q: Quat<R>, sequence: EulerSequence) -> ([R; 3], R) {
    let solver = EulerSolver::new(sequence);
    euler_combined_lanes(euler_atans_lanes(euler_terms_lanes(q, solver)), solver)
}

impl Rotation {
    /// The rotation of Euler angles (radians) in a sequence: intrinsic
    /// `"ZYX"` is `Rz(a) Ry(b) Rx(c)`, extrinsic `"xyz"` is `Rz(c) Ry(b) Rx(a)`.
    /// Any finite angles are accepted.
    ///
    /// ```
    /// use rotations::{EulerSequence, Rotation};
    /// use std::f64::consts::FRAC_PI_2;
    /// let a = Rotation::from_euler(EulerSequence::parse("ZYX")?, [0.1, 0.2, 0.3])?;
    /// let b = Rotation::from_euler(EulerSequence::parse("xyz")?, [0.3, 0.2, 0.1])?;
    /// assert!(a.equals(&b, 1e-15)?);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn from_euler(sequence: EulerSequence, angles: [f64; 3]) -> Result<Rotation, Error> {
        if !angles.iter().all(|a| a.is_finite()) {
            for (i, value) in angles.iter().enumerate() {
                finite(|| format!("angles[{i}]"), *value)?;
            }
        }
        let q = euler_quaternion_lanes(sequence, angles.map(|a| fastmath::sin_cos(0.5 * a)));
        Ok(Rotation::from_unit(DQuat::from_xyzw(q.x, q.y, q.z, q.w)))
    }

    /// Euler angles in a sequence: first and third in [−π, π], the middle in
    /// [−π/2, π/2] (Tait-Bryan) or [0, π] (proper). At gimbal lock the third
    /// angle is exactly 0 and the first carries the combined rotation.
    ///
    /// ```
    /// use rotations::{EulerSequence, Rotation};
    /// let zyz = EulerSequence::parse("ZYZ")?;
    /// let e = Rotation::from_euler(zyz, [0.5, 1.0, -0.25])?.to_euler(zyz);
    /// assert!((e.angles[1] - 1.0).abs() < 1e-15 && !e.gimbal_lock);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn to_euler(&self, sequence: EulerSequence) -> EulerAngles {
        let q = self.unit();
        let (angles, lock_distance) = euler_angles_lanes(
            Quat {
                w: q.w,
                x: q.x,
                y: q.y,
                z: q.z,
            },
            sequence,
        );
        EulerAngles {
            sequence,
            angles,
            gimbal_lock: lock_distance <= GIMBAL_LOCK_TOLERANCE,
            lock_distance,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parse_and_display_round_trip_for_all_24() {
        for s in EulerSequence::ALL {
            assert_eq!(EulerSequence::parse(&s.to_string()).unwrap(), s);
        }
    }
}
