//! wasm-bindgen tests (headless Node) of the keyframe tracks behind the JS
//! `Slerp` and `RotationSpline` classes (`rotations::ffi::keyframes`):
//! `SlerpTrack` and `SplineTrack`, their results in the scratch area and the
//! result buffer, and the errors they keep.
#![cfg(target_arch = "wasm32")]

mod js_common;

use js_common::*;
use rotations::ffi::keyframes::{SlerpTrack, SplineTrack};
use rotations::{KeyframeSlerp, QuaternionOrder, Rotation, RotationSpline};
use std::f64::consts::{FRAC_1_SQRT_2, FRAC_PI_4};
use wasm_bindgen_test::wasm_bindgen_test;

#[wasm_bindgen_test]
fn slerp_keyframes_interpolate_piecewise() {
    // identity at t=0, 90° about z at t=1, 90° about z then 90° about x at t=3
    let h = FRAC_1_SQRT_2;
    let keys = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, h, h, 0.5, 0.5, 0.5, 0.5];
    let track = SlerpTrack::create(&[0.0, 1.0, 3.0], &keys).expect("a track");
    done(track.at(0.5));
    let angle =
        Rotation::from_quaternion_array(scratch()[..4].try_into().unwrap(), QuaternionOrder::Xyzw)
            .unwrap()
            .to_axis_angle()
            .angle;
    assert!((angle.to_degrees() - 45.0).abs() < 1e-12);
    done(track.at(3.0));
    close(&scratch_n(4), &[0.5, 0.5, 0.5, 0.5], 1e-15);
    done(track.sample(&[0.0, 1.0, 2.0, 3.0]));
    let samples = result();
    assert_eq!(samples.len(), 16);
    close(&samples[0..4], &[0.0, 0.0, 0.0, 1.0], 1e-16);
    close(&samples[12..16], &[0.5, 0.5, 0.5, 0.5], 1e-15);
    done(track.sample(&[0.25, 0.75]));
    assert_eq!(result().len(), 8);
    // The core's track, number for number.
    let rotations: Vec<Rotation> = keys
        .chunks(4)
        .map(|q| {
            Rotation::from_quaternion_array([q[0], q[1], q[2], q[3]], QuaternionOrder::Xyzw)
                .unwrap()
        })
        .collect();
    let core = KeyframeSlerp::new(vec![0.0, 1.0, 3.0], rotations).unwrap();
    done(track.at(1.7));
    assert_eq!(scratch_n(4), xyzw(&core.at(1.7).unwrap()));
}

#[wasm_bindgen_test]
fn bad_slerp_keyframes_and_times_are_refused() {
    let two = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
    let refused = |times: &[f64], q: &[f64]| {
        assert!(SlerpTrack::create(times, q).is_none());
        kept()
    };
    let e = refused(&[0.0], &[0.0, 0.0, 0.0, 1.0]);
    assert_eq!(
        (e.message.as_str(), e.code.as_str(), e.range),
        (
            "1 key is given; interpolation needs at least 2 keys",
            "too-few-keys",
            false
        )
    );
    let e = refused(&[0.0, 0.0], &two);
    assert_eq!(
        (e.message.as_str(), e.code.as_str(), e.range),
        (
            "times[1] = 0 is not after times[0] = 0; times must be strictly increasing",
            "not-increasing",
            true
        )
    );
    let e = refused(&[0.0, f64::NAN], &two);
    assert_eq!(
        (e.message.as_str(), e.range),
        ("times[1] is NaN; every number must be finite", true)
    );
    let e = refused(&[0.0, 1.0], &two[..7]);
    assert_eq!(
        (e.message.as_str(), e.code.as_str()),
        ("quaternions has 7 numbers, not a multiple of 4 (a quaternion (x,y,z,w) uses 4 per element)", "wrong-length")
    );
    // Issue 11, item 8: keyframes do not broadcast, and the message says so.
    let e = refused(&[0.0, 1.0, 2.0], &two);
    assert_eq!(
        (e.message.as_str(), e.code.as_str(), e.range),
        (
            "times has 3 elements but rotations has 2; give both the same number of elements",
            "length-mismatch",
            false
        )
    );
    let e = refused(&[0.0, 1.0], &[0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]);
    assert_eq!(
        e,
        Kept {
            message: "element 0: quaternion has zero length; give a non-zero quaternion (it is normalised)".to_owned(),
            code: "zero-length".to_owned(),
            range: true,
            index: Some(0)
        }
    );
    let track = SlerpTrack::create(&[0.0, 1.0], &[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0]).unwrap();
    range_error(
        track.at(1.5),
        "t = 1.5 is outside [0, 1]; give a value in that range",
        "out-of-range",
    );
    range_error(
        track.at(f64::NAN),
        "t is NaN; every number must be finite",
        "non-finite",
    );
    failed(
        track.sample(&[0.0, 2.0]),
        "element 1: t = 2 is outside [0, 1]; give a value in that range",
        "out-of-range",
        true,
        Some(1),
    );
    // The track still works.
    done(track.at(1.0));
    close(&scratch_n(4), &[0.0, 0.0, 1.0, 0.0], 1e-16);
}

#[wasm_bindgen_test]
fn spline_track_results() {
    let keys: Vec<Rotation> = [[0.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.5, 0.0, 1.0]]
        .iter()
        .map(|v| Rotation::from_rotation_vector(*v).unwrap())
        .collect();
    let flat: Vec<f64> = keys.iter().flat_map(xyzw).collect();
    let times = [0.0, 1.0, 3.0];
    let track = SplineTrack::create(&times, &flat).expect("a spline");
    let core = RotationSpline::new(times.to_vec(), keys).unwrap();
    done(track.at(1.0));
    close(&rotation_vector_of(&scratch_n(4)), &[0.0, 0.0, 1.0], 1e-15);
    done(track.at(2.2));
    assert_eq!(scratch_n(4), xyzw(&core.at(2.2).unwrap()));
    done(track.angular_velocity(0.5));
    let w = scratch_n(3);
    assert!(w[2] > 0.5);
    assert_eq!(w, core.angular_velocity(0.5).unwrap());
    done(track.angular_acceleration(0.0));
    close(&scratch_n(3), &[0.0, 0.0, 0.0], 1e-12);
    assert_eq!(scratch_n(3), core.angular_acceleration(0.0).unwrap());
    done(track.sample(&[0.0, 1.5, 3.0]));
    let samples = result();
    assert_eq!(samples.len(), 12);
    assert_eq!(samples[4..8], xyzw(&core.at(1.5).unwrap()));
    done(track.angular_velocities(&[0.0, 1.5, 3.0]));
    let velocities = result();
    assert_eq!(velocities.len(), 9);
    assert_eq!(velocities[3..6], core.angular_velocity(1.5).unwrap());

    let h = FRAC_1_SQRT_2;
    let flat = SplineTrack::create(&[0.0, 1.0], &[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, h, h]).unwrap();
    done(flat.at(0.5));
    close(
        &rotation_vector_of(&scratch_n(4)),
        &[0.0, 0.0, FRAC_PI_4],
        1e-15,
    );
    range_error(
        flat.at(2.0),
        "t = 2 is outside [0, 1]; give a value in that range",
        "out-of-range",
    );
    range_error(
        flat.angular_velocity(-1.0),
        "t = -1 is outside [0, 1]; give a value in that range",
        "out-of-range",
    );
    range_error(
        flat.angular_acceleration(f64::INFINITY),
        "t is Infinity; every number must be finite",
        "non-finite",
    );
    failed(
        flat.angular_velocities(&[0.5, 3.0]),
        "element 1: t = 3 is outside [0, 1]; give a value in that range",
        "out-of-range",
        true,
        Some(1),
    );
    assert!(SplineTrack::create(&[0.0], &[0.0, 0.0, 0.0, 1.0]).is_none());
    assert_eq!(
        kept().message,
        "1 key is given; interpolation needs at least 2 keys"
    );
    assert!(
        SplineTrack::create(&[0.0, 1.0, 2.0], &[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]).is_none()
    );
    assert_eq!(
        kept().message,
        "times has 3 elements but rotations has 2; give both the same number of elements"
    );
    assert!(SplineTrack::create(&[0.0, 1.0], &[1.0, 2.0]).is_none());
    assert_eq!(
        kept().message,
        "rotations has 2 numbers, not a multiple of 4 (a quaternion (x,y,z,w) uses 4 per element)"
    );
}
