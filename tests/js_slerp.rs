//! wasm-bindgen tests (headless Node) of the JS `Slerp` class.
#![cfg(target_arch = "wasm32")]

mod js_common;

use js_common::*;
use rotations::js::JsSlerp as Slerp;
use wasm_bindgen_test::wasm_bindgen_test;

#[wasm_bindgen_test]
fn keyframes_interpolate_piecewise() {
    // identity at t=0, 90° about z at t=1, 90° about z then 90° about x at t=3
    let slerp = Slerp::new(
        js("[0, 1, 3]"),
        js("[0, 0, 0, 1,  0, 0, Math.SQRT1_2, Math.SQRT1_2,  0.5, 0.5, 0.5, 0.5]"),
    )
    .unwrap();
    let mid = slerp.at(js("0.5")).unwrap();
    let a = mid.to_axis_angle(opt("{ degrees: true }")).unwrap();
    assert!((get(&a, "angle").as_f64().unwrap() - 45.0).abs() < 1e-12);
    close(
        &numbers(
            &slerp
                .at(js("3"))
                .unwrap()
                .to_quaternion_array(None)
                .unwrap(),
        ),
        &[0.5, 0.5, 0.5, 0.5],
        1e-15,
    );
    let samples = numbers(
        &slerp
            .sample(js("new Float64Array([0, 1, 2, 3])"))
            .unwrap()
            .into(),
    );
    assert_eq!(samples.len(), 16);
    close(&samples[0..4], &[0.0, 0.0, 0.0, 1.0], 1e-16);
    close(&samples[12..16], &[0.5, 0.5, 0.5, 0.5], 1e-15);
    assert_eq!(
        numbers(&slerp.sample(js("[0.25, 0.75]")).unwrap().into()).len(),
        8
    );
}

#[wasm_bindgen_test]
fn bad_keyframes_and_times_are_refused() {
    type_error(
        Slerp::new(js("[0]"), js("[0, 0, 0, 1]")),
        "Slerp: 1 key is given; interpolation needs at least 2 keys",
    );
    range_error(
        Slerp::new(js("[0, 0]"), js("[0, 0, 0, 1, 0, 0, 0, 1]")),
        "Slerp: times[1] = 0 is not after times[0] = 0; times must be strictly increasing",
    );
    range_error(
        Slerp::new(js("[0, NaN]"), js("[0, 0, 0, 1, 0, 0, 0, 1]")),
        "Slerp: times[1] is NaN; every number must be finite",
    );
    type_error(
        Slerp::new(js("[0, 1]"), js("[0, 0, 0, 1, 0, 0, 0]")),
        "Slerp: quaternions has 7 numbers, not a multiple of 4 (a quaternion (x,y,z,w) uses 4 per element)",
    );
    type_error(
        Slerp::new(js("[0, 1, 2]"), js("[0, 0, 0, 1, 0, 0, 0, 1]")),
        "Slerp: times has 3 elements but rotations has 2; give the same number, or exactly one to use for all",
    );
    range_error(Slerp::new(js("[0, 1]"), js("[0, 0, 0, 0, 0, 0, 0, 1]")), "Slerp: element 0: quaternion has zero length; give a non-zero quaternion (it is normalised)");
    type_error(
        Slerp::new(js("'0, 1'"), js("[0, 0, 0, 1, 0, 0, 0, 1]")),
        "Slerp: times must be an array of numbers, got a string",
    );
    let slerp = Slerp::new(js("[0, 1]"), js("[0, 0, 0, 1, 0, 0, 1, 0]")).unwrap();
    range_error(
        slerp.at(js("1.5")),
        "Slerp.at: t = 1.5 is outside [0, 1]; give a value in that range",
    );
    type_error(
        slerp.at(js("'0.5'")),
        "Slerp.at: t must be a number, got a string",
    );
    range_error(
        slerp.sample(js("[0, 2]")),
        "Slerp.sample: element 1: t = 2 is outside [0, 1]; give a value in that range",
    );
}
