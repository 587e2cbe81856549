//! Keyframes and fitting: `KeyframeSlerp`, `RotationSpline`, `Rotation::mean`,
//! `Rotation::align_vectors` (infinite weights included) and
//! `angular_velocities`, with oracles for which inputs are valid, exactness
//! at the keys, optimality of the mean and of the fit, and steps that
//! reproduce the samples.

use rotations::{
    angular_velocities, KeyframeSlerp, QuaternionOrder, Rotation, RotationSpline, VelocityFrame,
};

use crate::check::*;
use crate::Input;

fn rotation(input: &mut Input) -> Rotation {
    let q: [f64; 4] = input.numbers();
    Rotation::from_quaternion_array(q, QuaternionOrder::Xyzw)
        .unwrap_or_else(|_| Rotation::random(q[0].to_bits() ^ q[1].to_bits()))
}

/// Times: fuzzed numbers, or increasing by fuzzed positive steps.
fn times(input: &mut Input, n: usize) -> Vec<f64> {
    if input.bool() {
        (0..n).map(|_| input.number()).collect()
    } else {
        let mut t = input.number();
        (0..n)
            .map(|_| {
                let now = t;
                t += f64::from(input.byte()) / 16.0 + 2f64.powi(-i32::from(input.byte() % 64));
                now
            })
            .collect()
    }
}

fn valid_keys(times: &[f64], count: usize) -> bool {
    times.len() == count
        && times.len() >= 2
        && all_finite(times)
        && times.windows(2).all(|w| w[1] > w[0])
}

/// Keys evenly spread on a moderate scale, neighbours less than 1 rad apart:
/// the spline must succeed. (With a fast turn between close keys the C²
/// equations can have no solution, which the spline reports as an error.)
fn tame_keys(times: &[f64], keys: &[Rotation]) -> bool {
    let span = times[times.len() - 1] - times[0];
    let gaps: Vec<f64> = times.windows(2).map(|w| w[1] - w[0]).collect();
    let (smallest, largest) = (
        gaps.iter().copied().fold(f64::INFINITY, f64::min),
        max_abs(&gaps),
    );
    span.is_finite()
        && (1e-6..=1e6).contains(&span)
        && times.iter().all(|t| t.abs() <= 1e6)
        && largest <= 4.0 * smallest
        && keys.windows(2).all(|k| angle_between(&k[0], &k[1]) < 1.0)
}

pub fn run(data: &[u8]) {
    let mut input = Input::new(data);
    let op = input.byte();
    let n = (input.byte() % 9) as usize;
    let count = match input.byte() % 8 {
        0 => n.saturating_sub(1),
        1 => n + 1,
        _ => n,
    };
    let times = times(&mut input, n);
    let keys: Vec<Rotation> = (0..count).map(|_| rotation(&mut input)).collect();
    let t = input.number();
    // (op % 8 == 7 was `align` before issue 13; the other ops keep their meaning.)
    match op % 8 {
        0 | 4 => keyframe_slerp(times, keys, t),
        1 | 5 => spline(times, keys, t),
        2 | 6 => mean(&keys, &mut input),
        3 => align(&mut input, n),
        _ => velocities(&mut input, times, count),
    }
}

fn keyframe_slerp(times: Vec<f64>, keys: Vec<Rotation>, t: f64) {
    let valid = valid_keys(&times, keys.len());
    match KeyframeSlerp::new(times.clone(), keys.clone()) {
        Ok(s) => {
            assert!(
                valid,
                "KeyframeSlerp::new accepted times {times:?} for {} keys",
                keys.len()
            );
            assert_eq!(s.times(), &times[..]);
            assert_eq!(s.rotations().len(), keys.len());
            for (time, key) in times.iter().zip(&keys) {
                let r = s
                    .at(*time)
                    .unwrap_or_else(|e| panic!("KeyframeSlerp::at({time}) at a key: {e}"));
                assert!(
                    angle_between(&r, key) <= 1e-15,
                    "KeyframeSlerp::at({time}) is not the key"
                );
            }
            let inside = t.is_finite() && times[0] <= t && t <= times[times.len() - 1];
            match s.at(t) {
                Ok(r) => {
                    assert!(inside, "KeyframeSlerp::at({t}) outside {times:?} succeeded");
                    check_unit(&r, "KeyframeSlerp::at");
                    let i = times.partition_point(|k| *k <= t).clamp(1, times.len() - 1) - 1;
                    let span = angle_between(&keys[i], &keys[i + 1]);
                    assert!(
                        angle_between(&keys[i], &r) <= span + 1e-14,
                        "KeyframeSlerp::at({t}) left its segment"
                    );
                }
                Err(e) => {
                    check_error(&e);
                    assert!(
                        !inside,
                        "KeyframeSlerp::at({t}) inside {times:?} failed: {e}"
                    );
                }
            }
        }
        Err(e) => {
            check_error(&e);
            assert!(
                !valid,
                "KeyframeSlerp::new refused valid keys {times:?}: {e}"
            );
        }
    }
}

fn spline(times: Vec<f64>, keys: Vec<Rotation>, t: f64) {
    let valid = valid_keys(&times, keys.len());
    match RotationSpline::new(times.clone(), keys.clone()) {
        Ok(s) => {
            assert!(
                valid,
                "RotationSpline::new accepted times {times:?} for {} keys",
                keys.len()
            );
            assert_eq!(s.times(), &times[..]);
            for (time, key) in times.iter().zip(&keys) {
                let r = s
                    .at(*time)
                    .unwrap_or_else(|e| panic!("RotationSpline::at({time}) at a key: {e}"));
                let error = angle_between(&r, key);
                assert!(
                    error <= 1e-13,
                    "RotationSpline::at({time}) is {error:e} rad from the key; times {times:?}"
                );
            }
            let inside = t.is_finite() && times[0] <= t && t <= times[times.len() - 1];
            match s.at(t) {
                Ok(r) => {
                    assert!(inside, "RotationSpline::at({t}) outside the keys succeeded");
                    check_unit(&r, "RotationSpline::at");
                }
                Err(e) => {
                    check_error(&e);
                    assert!(
                        !inside || !tame_keys(&times, &keys),
                        "RotationSpline::at({t}) failed for tame keys {times:?}: {e}"
                    );
                }
            }
            for (name, value) in [
                ("angular_velocity", s.angular_velocity(t)),
                ("angular_acceleration", s.angular_acceleration(t)),
            ] {
                match value {
                    Ok(w) => {
                        assert!(
                            inside,
                            "RotationSpline::{name}({t}) outside the keys succeeded"
                        );
                        assert!(all_finite(&w), "RotationSpline::{name}({t}) = {w:?}");
                    }
                    Err(e) => {
                        check_error(&e);
                        assert!(
                            !inside || !tame_keys(&times, &keys),
                            "RotationSpline::{name}({t}) failed for tame keys {times:?}: {e}"
                        );
                    }
                }
            }
        }
        Err(e) => {
            check_error(&e);
            let q: Vec<Q> = keys.iter().map(wxyz).collect();
            assert!(
                !valid || !tame_keys(&times, &keys),
                "RotationSpline::new refused tame keys {times:?} {q:?}: {e}"
            );
        }
    }
}

/// `Σ wᵢ (q·qᵢ)²`, which the mean maximises.
fn mean_score(q: Q, keys: &[Rotation], weights: &[f64]) -> f64 {
    keys.iter()
        .zip(weights)
        .map(|(k, w)| w * dot(q, wxyz(k)).powi(2))
        .sum()
}

fn mean(keys: &[Rotation], input: &mut Input) {
    let weights: Option<Vec<f64>> = match input.byte() % 3 {
        0 => None,
        1 => Some((0..keys.len()).map(|_| input.number()).collect()),
        _ => Some(
            (0..(input.byte() % 9))
                .map(|_| f64::from(input.byte()))
                .collect(),
        ),
    };
    let valid = !keys.is_empty()
        && match &weights {
            None => true,
            Some(w) => {
                w.len() == keys.len()
                    && all_finite(w)
                    && w.iter().all(|x| *x >= 0.0)
                    && w.iter().any(|x| *x > 0.0)
            }
        };
    match Rotation::mean(keys, weights.as_deref()) {
        Ok(m) => {
            assert!(
                valid,
                "mean accepted {} keys with weights {weights:?}",
                keys.len()
            );
            check_unit(&m, "mean");
            let w: Vec<f64> = match &weights {
                None => vec![1.0; keys.len()],
                Some(w) => {
                    let largest = max_abs(w);
                    w.iter().map(|x| x / largest).collect()
                }
            };
            let total: f64 = w.iter().sum();
            let score = mean_score(wxyz(&m), keys, &w);
            for k in keys {
                let other = mean_score(wxyz(k), keys, &w);
                assert!(
                    score >= other - 1e-12 * total,
                    "mean is not optimal: {score} < {other} at a key"
                );
            }
            if keys.len() == 1 {
                let error = angle_between(&m, &keys[0]);
                assert!(error <= 4e-15, "the mean of one rotation is {error:e} rad from it: {:?} vs {:?}, weights {weights:?}", wxyz(&m), wxyz(&keys[0]));
            }
        }
        Err(e) => {
            check_error(&e);
            assert!(
                !valid,
                "mean refused {} keys with weights {weights:?}: {e}",
                keys.len()
            );
        }
    }
}

fn loss(r: &Rotation, a: &[[f64; 3]], b: &[[f64; 3]], w: &[f64]) -> f64 {
    let m = matrix_of(wxyz(r));
    a.iter()
        .zip(b)
        .zip(w)
        .map(|((va, vb), w)| {
            let ra = matvec(&m, *va);
            w * ((vb[0] - ra[0]).powi(2) + (vb[1] - ra[1]).powi(2) + (vb[2] - ra[2]).powi(2))
        })
        .sum()
}

/// |v| / 2, without overflow for components up to f64::MAX.
fn half_norm(v: [f64; 3]) -> f64 {
    let h = v.map(|x| x / 2.0);
    h[0].hypot(h[1]).hypot(h[2])
}

fn align(input: &mut Input, n: usize) {
    let truth = rotation(input);
    let exact = input.bool();
    let nb = if input.byte() % 8 == 0 { n + 1 } else { n };
    let a: Vec<[f64; 3]> = (0..n).map(|_| input.numbers()).collect();
    let b: Vec<[f64; 3]> = (0..nb)
        .map(|i| match a.get(i) {
            Some(v) if exact => truth.apply(*v).unwrap_or(*v),
            _ => input.numbers(),
        })
        .collect();
    let weights: Option<Vec<f64>> = if input.bool() {
        // Byte 255 is an infinite weight (issue 13: that pair aligned exactly).
        Some(
            (0..n)
                .map(|_| match input.byte() {
                    255 => f64::INFINITY,
                    w => f64::from(w),
                })
                .collect(),
        )
    } else {
        None
    };
    let finite = a.iter().chain(&b).all(|v| all_finite(v));
    let result = Rotation::align_vectors(&a, &b, weights.as_deref());
    if let Some(w) = weights.as_ref().filter(|w| w.contains(&f64::INFINITY)) {
        return align_primary(&a, &b, w, result);
    }
    let must_fail = a.len() != b.len() || a.is_empty() || !finite;
    match result {
        Ok(fit) => {
            assert!(!must_fail, "align_vectors accepted {a:?} → {b:?}");
            check_unit(&fit.rotation, "align_vectors");
            assert!(
                fit.rms.is_finite() && fit.rms >= 0.0,
                "align_vectors rms {}",
                fit.rms
            );
            let sizes = a
                .iter()
                .chain(&b)
                .map(|v| max_abs(v))
                .fold(0.0_f64, f64::max);
            let smallest = a
                .iter()
                .chain(&b)
                .map(|v| max_abs(v))
                .fold(f64::INFINITY, f64::min);
            if sizes < 1e100 && smallest > 1e-100 {
                let w = weights.clone().unwrap_or_else(|| vec![1.0; n]);
                let total: f64 = w.iter().sum();
                let scale = sizes * sizes * total;
                let found = loss(&fit.rotation, &a, &b, &w);
                for candidate in [Rotation::identity(), truth] {
                    let other = loss(&candidate, &a, &b, &w);
                    assert!(found <= other + 1e-12 * scale, "align_vectors is not optimal: loss {found:e} > {other:e}; a {a:?}, b {b:?}, w {w:?}");
                }
                let rms = (found / total).sqrt();
                assert!(
                    (rms - fit.rms).abs() <= 1e-6 * sizes,
                    "align_vectors rms {} vs {rms}",
                    fit.rms
                );
            }
        }
        Err(e) => {
            check_error(&e);
            // One valid pair always aligns; its RMS residual is ||b| − |a||,
            // an Overflow error only when that exceeds f64::MAX.
            let residual_overflows = a.len() == 1
                && b.len() == 1
                && e.code() == "overflow"
                && (half_norm(b[0]) - half_norm(a[0])).abs() >= f64::MAX / 2.0 * (1.0 - 1e-12);
            if !must_fail
                && !residual_overflows
                && a.len() == 1
                && unit(a[0]).is_some()
                && unit(b[0]).is_some()
                && weights.as_ref().is_none_or(|w| w[0] > 0.0)
            {
                panic!("align_vectors refused one valid pair {a:?} → {b:?}: {e}");
            }
        }
    }
}

/// `align_vectors` with an infinite weight: exactly one may be infinite, and
/// that pair is then aligned exactly in direction (the others fitted about it).
fn align_primary(
    a: &[[f64; 3]],
    b: &[[f64; 3]],
    w: &[f64],
    result: Result<rotations::Alignment, rotations::Error>,
) {
    let infinite: Vec<usize> = (0..w.len()).filter(|i| w[*i] == f64::INFINITY).collect();
    let valid = a.len() == b.len()
        && !a.is_empty()
        && a.iter().chain(b).all(|v| all_finite(v))
        && infinite.len() == 1
        && unit(a[infinite[0]]).is_some()
        && unit(b[infinite[0]]).is_some();
    match result {
        Ok(fit) => {
            assert!(valid, "align_vectors accepted weights {w:?}: {a:?} → {b:?}");
            check_unit(&fit.rotation, "align_vectors (infinite weight)");
            assert!(
                fit.rms.is_finite() && fit.rms >= 0.0,
                "align_vectors rms {}",
                fit.rms
            );
            let p = infinite[0];
            // (The direction: a huge vector itself may rotate to an overflow.)
            let turned = unit(fit.rotation.apply(unit(a[p]).unwrap()).unwrap()).unwrap();
            let target = unit(b[p]).unwrap();
            let miss = (0..3)
                .map(|k| (turned[k] - target[k]).abs())
                .fold(0.0, f64::max);
            assert!(
                miss < 1e-14,
                "the primary pair {p} is missed by {miss:e}: {a:?} → {b:?}, {w:?}"
            );
        }
        Err(e) => {
            check_error(&e);
            if valid {
                // Only an RMS too large for a float may fail a valid call.
                assert_eq!(
                    e.code(),
                    "overflow",
                    "align_vectors refused {a:?} → {b:?}, {w:?}: {e}"
                );
            }
            if infinite.len() > 1 && a.len() == b.len() && a.iter().chain(b).all(|v| all_finite(v))
            {
                assert!(
                    e.code() == "too-many-infinite-weights" || e.code() == "length-mismatch",
                    "{e}"
                );
            }
        }
    }
}

/// `angular_velocities` over fuzzed samples and times, both frames: which
/// inputs are refused, and each velocity times its duration is a step of at
/// most half a turn that carries its sample onto the next.
fn velocities(input: &mut Input, times: Vec<f64>, count: usize) {
    let quaternions: Vec<[f64; 4]> = (0..count)
        .map(|_| {
            let q: [f64; 4] = input.numbers();
            if input.bool() {
                q
            } else {
                // A proper sample, maybe negated.
                let r = rotation(input).to_quaternion_array(QuaternionOrder::Xyzw);
                if input.bool() {
                    r.map(|c| -c)
                } else {
                    r
                }
            }
        })
        .collect();
    let frame = if input.bool() {
        VelocityFrame::Body
    } else {
        VelocityFrame::World
    };
    let valid = valid_keys(&times, quaternions.len())
        && quaternions
            .iter()
            .all(|q| all_finite(q) && unit(*q).is_some());
    match angular_velocities(&quaternions, &times, frame) {
        Ok(v) => {
            assert!(
                valid,
                "angular_velocities accepted {quaternions:?} at {times:?}"
            );
            assert_eq!(v.len(), times.len() - 1);
            for (i, w) in v.iter().enumerate() {
                assert!(all_finite(w), "angular velocity {w:?}");
                let dt = times[i + 1] - times[i];
                let step = w.map(|c| c * dt);
                if !all_finite(&step) || !(1e-3..=1e3).contains(&dt) {
                    continue;
                }
                let angle = norm(&step);
                assert!(
                    angle <= std::f64::consts::PI * (1.0 + 1e-15),
                    "step of {angle} rad"
                );
                let (Some(p), Some(q)) = (unit(quaternions[i]), unit(quaternions[i + 1])) else {
                    unreachable!()
                };
                let as_rotation = |q: [f64; 4]| {
                    Rotation::from_quaternion_array(q, QuaternionOrder::Xyzw).unwrap()
                };
                let (p, q) = (as_rotation(p), as_rotation(q));
                let d = Rotation::from_rotation_vector(step).unwrap();
                let next = match frame {
                    VelocityFrame::World => d.compose(&p),
                    VelocityFrame::Body => p.compose(&d),
                };
                let miss = angle_between(&next, &q);
                assert!(miss < 1e-12, "step {i} misses the next sample by {miss:e}");
            }
        }
        Err(e) => {
            check_error(&e);
            if valid {
                // Only a duration or a velocity too large for a float may fail.
                assert_eq!(
                    e.code(),
                    "overflow",
                    "angular_velocities refused {quaternions:?} at {times:?}: {e}"
                );
            }
        }
    }
}
