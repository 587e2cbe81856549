//! wasm-bindgen tests (headless Node) of the JS `Rotation` class: every
//! static constructor and method, as JS values see them.
#![cfg(target_arch = "wasm32")]

mod js_common;

use js_common::*;
use rotations::js::JsRotation as Rotation;
use wasm_bindgen::JsValue;
use wasm_bindgen_test::wasm_bindgen_test;

fn quaternion_of(r: &Rotation) -> Vec<f64> {
    let q = r.to_quaternion().unwrap();
    ["w", "x", "y", "z"]
        .iter()
        .map(|k| get(&q, k).as_f64().unwrap())
        .collect()
}

#[wasm_bindgen_test]
fn identity_is_w_1() {
    close(
        &quaternion_of(&Rotation::identity()),
        &[1.0, 0.0, 0.0, 0.0],
        0.0,
    );
}

#[wasm_bindgen_test]
fn from_quaternion_takes_objects_arrays_and_typed_arrays() {
    let h = std::f64::consts::FRAC_1_SQRT_2;
    let expected = [h, 0.0, 0.0, h];
    for (value, options) in [
        ("{ w: Math.SQRT1_2, x: 0, y: 0, z: Math.SQRT1_2 }", None),
        ("[0, 0, Math.SQRT1_2, Math.SQRT1_2]", None),
        ("[0, 0, 1, 1]", opt("{ order: 'xyzw' }")),
        ("[1, 0, 0, 1]", opt("{ order: 'wxyz' }")),
        ("new Float64Array([0, 0, 2, 2])", None),
        ("new Float32Array([0, 0, 1, 1])", None),
        ("[0, 0, -1, -1]", None),
    ] {
        let r = Rotation::from_quaternion(js(value), options).unwrap();
        close(&quaternion_of(&r), &expected, 2.3e-16);
    }
}

#[wasm_bindgen_test]
fn to_quaternion_is_canonical_and_to_quaternion_array_orders() {
    let r = Rotation::from_quaternion(js("{ w: -0.5, x: 0.5, y: -0.5, z: 0.5 }"), None).unwrap();
    close(&quaternion_of(&r), &[0.5, -0.5, 0.5, -0.5], 0.0);
    close(
        &numbers(&r.to_quaternion_array(None).unwrap()),
        &[-0.5, 0.5, -0.5, 0.5],
        0.0,
    );
    close(
        &numbers(&r.to_quaternion_array(opt("'wxyz'")).unwrap()),
        &[0.5, -0.5, 0.5, -0.5],
        0.0,
    );
    assert!(js_sys::Array::is_array(
        &r.to_quaternion_array(None).unwrap()
    ));
    let json = js_sys::JSON::stringify(&r.to_json().unwrap()).unwrap();
    assert_eq!(String::from(json), r#"{"w":0.5,"x":-0.5,"y":0.5,"z":-0.5}"#);
    assert_eq!(r.to_string_js(), "Rotation(w=0.5, x=-0.5, y=0.5, z=-0.5)");
}

#[wasm_bindgen_test]
fn matrices_nested_flat_row_and_column_major() {
    let rz90 = [0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0];
    for (value, options) in [
        ("[[0, -1, 0], [1, 0, 0], [0, 0, 1]]", None),
        ("[0, -1, 0, 1, 0, 0, 0, 0, 1]", None),
        (
            "new Float64Array([0, -1, 0, 1, 0, 0, 0, 0, 1])",
            opt("{ layout: 'row-major' }"),
        ),
        (
            "[0, 1, 0, -1, 0, 0, 0, 0, 1]",
            opt("{ layout: 'column-major' }"),
        ),
        (
            "[[0, -1.001, 0], [1, 0, 0], [0, 0, 1]]",
            opt("{ orthonormalize: true }"),
        ),
        (
            "[[0, -1.0000001, 0], [1, 0, 0], [0, 0, 1]]",
            opt("{ tolerance: 1e-6 }"),
        ),
    ] {
        let r = Rotation::from_matrix(js(value), options).unwrap();
        let m = r.to_matrix().unwrap();
        let rows: Vec<f64> = js_sys::Array::from(&m)
            .iter()
            .flat_map(|row| numbers(&row))
            .collect();
        close(&rows, &rz90, 1e-6);
        close(
            &numbers(&r.to_matrix_array(None).unwrap().into()),
            &rz90,
            1e-6,
        );
        let columns = numbers(&r.to_matrix_array(opt("'column-major'")).unwrap().into());
        close(
            &columns,
            &[0.0, 1.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 1.0],
            1e-6,
        );
    }
}

#[wasm_bindgen_test]
fn axis_angle_and_rotation_vectors_in_radians_and_degrees() {
    let r = Rotation::from_axis_angle(js("[0, 0, 2]"), js("90"), opt("{ degrees: true }")).unwrap();
    let a = r.to_axis_angle(opt("{ degrees: true }")).unwrap();
    close(&numbers(&get(&a, "axis")), &[0.0, 0.0, 1.0], 1e-16);
    assert!((get(&a, "angle").as_f64().unwrap() - 90.0).abs() < 1e-12);
    let a = r.to_axis_angle(None).unwrap();
    assert!((get(&a, "angle").as_f64().unwrap() - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    let v = Rotation::from_rotation_vector(js("[0, 180, 0]"), opt("{ degrees: true }")).unwrap();
    close(
        &numbers(&v.to_rotation_vector(None).unwrap()),
        &[0.0, std::f64::consts::PI, 0.0],
        1e-15,
    );
    close(
        &numbers(&v.to_rotation_vector(opt("{ degrees: true }")).unwrap()),
        &[0.0, 180.0, 0.0],
        1e-12,
    );
}

#[wasm_bindgen_test]
fn euler_angles_in_all_24_sequences() {
    for sequence in rotations::EulerSequence::ALL {
        let name = sequence.to_string();
        let middle = if sequence.is_proper() { 50.0 } else { -20.0 };
        let angles = js(&format!("[30, {middle}, -70]"));
        let r = Rotation::from_euler(JsValue::from_str(&name), angles, opt("{ degrees: true }"))
            .unwrap();
        let e = r
            .to_euler(JsValue::from_str(&name), opt("{ degrees: true }"))
            .unwrap();
        assert_eq!(get(&e, "sequence").as_string().unwrap(), name);
        assert_eq!(get(&e, "gimbalLock").as_bool(), Some(false));
        close(&numbers(&get(&e, "angles")), &[30.0, middle, -70.0], 1e-12);
    }
    let locked =
        Rotation::from_euler(js("'ZYX'"), js("[0, 90, 0]"), opt("{ degrees: true }")).unwrap();
    assert_eq!(
        get(&locked.to_euler(js("'ZYX'"), None).unwrap(), "gimbalLock").as_bool(),
        Some(true)
    );
}

#[wasm_bindgen_test]
fn the_lecture_examples_through_the_js_api() {
    let r1 = Rotation::from_rotation_vector(js("[Math.PI / 2, 0, 0]"), None).unwrap();
    let r2 = Rotation::from_rotation_vector(js("[0, Math.PI / 2, 0]"), None).unwrap();
    let d = r1.difference(&r2);
    let m: Vec<f64> = js_sys::Array::from(&d.to_matrix().unwrap())
        .iter()
        .flat_map(|row| numbers(&row))
        .collect();
    close(&m, &[0.0, 0.0, 1.0, -1.0, 0.0, 0.0, 0.0, -1.0, 0.0], 1e-15);
    assert!((r1.angle_to(&r2, opt("{ degrees: true }")).unwrap() - 120.0).abs() < 1e-12);

    let q = Rotation::from_quaternion(js("{ w: Math.SQRT1_2, x: 0, y: Math.SQRT1_2, z: 0 }"), None)
        .unwrap();
    close(
        &numbers(&q.apply(js("[1, 0, 0]")).unwrap()),
        &[0.0, 0.0, -1.0],
        1e-15,
    );

    let a = Rotation::from_rotation_vector(js("[0, 0, 179]"), opt("{ degrees: true }")).unwrap();
    let b = Rotation::from_rotation_vector(js("[0, 0, -179]"), opt("{ degrees: true }")).unwrap();
    assert!((a.angle_to(&b, opt("{ degrees: true }")).unwrap() - 2.0).abs() < 1e-12);

    let g1 = Rotation::from_euler(js("'ZYX'"), js("[0, 90, 0]"), opt("{ degrees: true }")).unwrap();
    let g2 =
        Rotation::from_euler(js("'ZYX'"), js("[90, 89, 90]"), opt("{ degrees: true }")).unwrap();
    assert!((g1.angle_to(&g2, opt("{ degrees: true }")).unwrap() - 1.0).abs() < 1e-12);

    let p = Rotation::from_quaternion(js("[0.5, 0.5, 0.5, 0.5]"), None).unwrap();
    let n = Rotation::from_quaternion(js("[-0.5, -0.5, -0.5, -0.5]"), None).unwrap();
    assert!(p.equals(&n, None).unwrap());
    assert!(p.equals(&n, opt("0")).unwrap());
}

#[wasm_bindgen_test]
fn compose_inverse_slerp_equals() {
    let a = Rotation::from_rotation_vector(js("[0.3, 0, 0]"), None).unwrap();
    let b = Rotation::from_rotation_vector(js("[0.4, 0, 0]"), None).unwrap();
    let ab = a.compose(&b);
    close(
        &numbers(&ab.to_rotation_vector(None).unwrap()),
        &[0.7, 0.0, 0.0],
        1e-15,
    );
    assert!(ab
        .compose(&ab.inverse())
        .equals(&Rotation::identity(), opt("1e-15"))
        .unwrap());
    let half = a.slerp(&b, js("0.5")).unwrap();
    close(
        &numbers(&half.to_rotation_vector(None).unwrap()),
        &[0.35, 0.0, 0.0],
        1e-15,
    );
    let beyond = a.slerp(&b, js("2")).unwrap();
    close(
        &numbers(&beyond.to_rotation_vector(None).unwrap()),
        &[0.5, 0.0, 0.0],
        1e-15,
    );
    assert!(!a.equals(&b, None).unwrap());
    assert!(a.equals(&b, opt("0.11")).unwrap());
    assert!((a.angle_to(&b, None).unwrap() - 0.1).abs() < 1e-15);
}
