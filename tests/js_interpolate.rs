//! wasm-bindgen tests (headless Node) of the interpolation and fitting API:
//! slerpLong, nlerp, pow, RotationSpline, Rotation.mean/random/between,
//! alignVectors, randomQuaternions, continuousQuaternions, unwrapEulerAngles.
#![cfg(target_arch = "wasm32")]

mod js_common;

use js_common::*;
use rotations::js::{
    align_vectors, continuous_quaternions, random_quaternions, unwrap_euler_angles_js,
    JsRotation as Rotation, JsRotationSpline as RotationSpline,
};
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::wasm_bindgen_test;

fn rv(code: &str) -> Rotation {
    Rotation::from_rotation_vector(js(code), None).unwrap()
}

fn vector_of(r: &Rotation) -> Vec<f64> {
    numbers(&r.to_rotation_vector(None).unwrap())
}

#[wasm_bindgen_test]
fn slerp_variants_and_pow() {
    let a = Rotation::identity();
    let b = rv("[0, 0, 0.5]");
    close(
        &vector_of(&a.slerp_long(&b, js("0.5")).unwrap()),
        &[0.0, 0.0, -(std::f64::consts::PI - 0.25)],
        1e-14,
    );
    close(
        &vector_of(&a.nlerp(&b, js("0.5")).unwrap()),
        &[0.0, 0.0, 0.25],
        1e-15,
    );
    close(
        &vector_of(&rv("[0, 0.6, 0]").pow(js("0.5")).unwrap()),
        &[0.0, 0.3, 0.0],
        1e-16,
    );
    range_error(a.slerp_long(&a, js("0.5")), "slerpLong: the long path between two equal rotations has no direction; use slerp for the short one");
    type_error(
        a.nlerp(&b, js("'half'")),
        "nlerp: t must be a number, got a string",
    );
    range_error(
        b.pow(js("Infinity")),
        "pow: exponent is Infinity; every number must be finite",
    );
}

#[wasm_bindgen_test]
fn rotation_spline_through_rotation_objects_and_flat_quaternions() {
    let keys = js_sys::Array::new();
    for code in ["[0, 0, 0]", "[0, 0, 1]", "[0.5, 0, 1]"] {
        keys.push(&JsValue::from(rv(code)));
    }
    let spline = RotationSpline::new(js("[0, 1, 3]"), keys.into()).unwrap();
    close(
        &vector_of(&spline.at(js("1")).unwrap()),
        &[0.0, 0.0, 1.0],
        1e-15,
    );
    let w = numbers(&spline.angular_velocity(js("0.5")).unwrap());
    assert_eq!(w.len(), 3);
    assert!(w[2] > 0.5);
    close(
        &numbers(&spline.angular_acceleration(js("0")).unwrap()),
        &[0.0, 0.0, 0.0],
        1e-12,
    );
    assert_eq!(
        numbers(
            &spline
                .sample(js("new Float64Array([0, 1.5, 3])"))
                .unwrap()
                .into()
        )
        .len(),
        12
    );
    assert_eq!(
        numbers(&spline.angular_velocities(js("[0, 1.5, 3]")).unwrap().into()).len(),
        9
    );
    let flat = RotationSpline::new(
        js("[0, 1]"),
        js("new Float64Array([0, 0, 0, 1, 0, 0, Math.SQRT1_2, Math.SQRT1_2])"),
    )
    .unwrap();
    close(
        &vector_of(&flat.at(js("0.5")).unwrap()),
        &[0.0, 0.0, std::f64::consts::FRAC_PI_4],
        1e-15,
    );
    range_error(
        flat.at(js("2")),
        "RotationSpline.at: t = 2 is outside [0, 1]; give a value in that range",
    );
    type_error(
        RotationSpline::new(js("[0]"), js("[0, 0, 0, 1]")),
        "RotationSpline: 1 key is given; interpolation needs at least 2 keys",
    );
    type_error(
        RotationSpline::new(js("[0, 1]"), js("[{}, {}]")),
        "RotationSpline: rotations[0] must be a Rotation, got an object",
    );
}

#[wasm_bindgen_test]
fn mean_random_between() {
    let rotations = js_sys::Array::new();
    rotations.push(&JsValue::from(rv("[0, 0, 0.1]")));
    rotations.push(&JsValue::from(rv("[0, 0, 0.3]")));
    close(
        &vector_of(&Rotation::mean(rotations.clone().into(), None).unwrap()),
        &[0.0, 0.0, 0.2],
        1e-15,
    );
    close(
        &vector_of(&Rotation::mean(rotations.clone().into(), opt("[1, 0]")).unwrap()),
        &[0.0, 0.0, 0.1],
        1e-15,
    );
    // the caller's Rotation objects stay usable
    assert!(rotations.get(0).is_object());
    close(
        &vector_of(&Rotation::mean(js("[0, 0, 0, 1, 0, 0, 0, -1]"), None).unwrap()),
        &[0.0, 0.0, 0.0],
        0.0,
    );
    type_error(
        Rotation::mean(js("[]"), None),
        "mean: rotations is empty; give at least one rotation",
    );
    range_error(
        Rotation::mean(rotations.clone().into(), opt("[1, -1]")),
        "mean: weights[1] = -1 is outside [0, Infinity]; give a value in that range",
    );
    type_error(Rotation::mean(js("[1, 2]"), None), "mean: rotations has 2 numbers, not a multiple of 4 (a quaternion (x,y,z,w) uses 4 per element)");

    let r1 = Rotation::random(opt("42")).unwrap();
    let r2 = Rotation::random(opt("42")).unwrap();
    assert_eq!(r1.angle_to(&r2, None).unwrap(), 0.0);
    assert!(Rotation::random(None).unwrap().angle_to(&r1, None).unwrap() > 0.0);
    range_error(
        Rotation::random(opt("1.5")),
        "random: seed is 1.5; give a whole number",
    );
    range_error(
        Rotation::random(opt("-1")),
        "random: seed = -1 is outside [0, 9007199254740991]; give a value in that range",
    );
    let many = numbers(&random_quaternions(js("3"), opt("42")).unwrap().into());
    assert_eq!(many.len(), 12);
    close(
        &many[..4],
        &numbers(&r1.to_quaternion_array(None).unwrap()),
        0.0,
    );

    let b = Rotation::between(js("[1, 0, 0]"), js("[0, 1, 0]")).unwrap();
    close(
        &numbers(&b.apply(js("[1, 0, 0]")).unwrap()),
        &[0.0, 1.0, 0.0],
        3e-16,
    );
    range_error(
        Rotation::between(js("[0, 0, 0]"), js("[0, 1, 0]")),
        "between: from has zero length; give a non-zero from (it is normalised)",
    );
}

#[wasm_bindgen_test]
fn align_vectors_returns_the_rotation_and_the_residual() {
    let fit = align_vectors(
        js("[[1, 0, 0], [0, 1, 0]]"),
        js("[[0, 1, 0], [-1, 0, 0]]"),
        None,
    )
    .unwrap();
    let rms = get(&fit, "rms").as_f64().unwrap();
    assert!(rms < 1e-15);
    let rotation = get(&fit, "rotation");
    let apply = js("(r) => r.apply([1, 0, 0])");
    let mapped = js_sys::Function::from(apply)
        .call1(&JsValue::NULL, &rotation)
        .unwrap();
    close(&numbers(&mapped), &[0.0, 1.0, 0.0], 1e-15);
    let flat = align_vectors(
        js("new Float64Array([1, 0, 0, 0, 1, 0])"),
        js("[0, 1, 0, -1, 0, 0]"),
        opt("[1, 2]"),
    )
    .unwrap();
    assert!(get(&flat, "rms").as_f64().unwrap() < 1e-15);
    type_error(
        align_vectors(js("[[1, 0, 0]]"), js("[[0, 1]]"), None),
        "alignVectors: b needs 3 numbers, got 2",
    );
    type_error(align_vectors(js("[1, 0, 0]"), js("[0, 1, 0, 0, 0, 1]"), None), "alignVectors: a has 1 elements but b has 2; give the same number, or exactly one to use for all");
}

#[wasm_bindgen_test]
fn sequence_helpers_keep_the_element_type() {
    let q =
        continuous_quaternions(js("new Float64Array([0, 0, 0, 1, 0, 0, -0.1, -0.99])")).unwrap();
    assert!(q.is_instance_of::<js_sys::Float64Array>());
    close(
        &numbers(&q),
        &[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.1, 0.99],
        0.0,
    );
    let q32 = continuous_quaternions(js("new Float32Array([0, 0, 0, 1, 0, 0, 0, -1])")).unwrap();
    assert!(q32.is_instance_of::<js_sys::Float32Array>());
    let u = unwrap_euler_angles_js(
        js("new Float64Array([179, 0, 0, -179, 0, 0])"),
        opt("{ degrees: true }"),
    )
    .unwrap();
    close(&numbers(&u), &[179.0, 0.0, 0.0, 181.0, 0.0, 0.0], 0.0);
    type_error(
        unwrap_euler_angles_js(js("[1, 2, 3]"), None),
        "unwrapEulerAngles: angles must be a Float64Array or a Float32Array, got an array of 3",
    );
    range_error(
        continuous_quaternions(js("new Float64Array([NaN, 0, 0, 1])")),
        "continuousQuaternions: quaternions[0] is NaN; every number must be finite",
    );
}
