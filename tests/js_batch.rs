//! wasm-bindgen tests (headless Node) of the batch functions: every format
//! pair of `convert`, Float64Array and Float32Array, and the quaternion ops.
#![cfg(target_arch = "wasm32")]

mod js_common;

use js_common::*;
use js_sys::{Float32Array, Float64Array};
use rotations::batch::{ConvertOptions, Format};
use rotations::js::{compose_quaternions, convert, rotate_vectors, slerp_quaternions};
use rotations::{AngleUnit, EulerSequence, Rotation};
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::wasm_bindgen_test;

fn format_names() -> Vec<String> {
    let mut names: Vec<String> = [
        "quaternion",
        "quaternion-wxyz",
        "matrix",
        "matrix-column-major",
        "rotation-vector",
        "axis-angle",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    names.extend(EulerSequence::ALL.iter().map(|s| format!("euler-{s}")));
    names
}

fn samples() -> Vec<Rotation> {
    (0..5)
        .map(|i| {
            Rotation::from_rotation_vector([0.4 * i as f64 - 0.9, 0.3, -0.2 * i as f64]).unwrap()
        })
        .collect()
}

fn encode(format: Format, rotations: &[Rotation], unit: AngleUnit) -> Vec<f64> {
    let options = ConvertOptions {
        unit,
        ..ConvertOptions::default()
    };
    let mut out = vec![0.0; format.stride() * rotations.len()];
    for (i, r) in rotations.iter().enumerate() {
        format.write(
            r,
            &options,
            &mut out[i * format.stride()..(i + 1) * format.stride()],
        );
    }
    out
}

fn decode(format: Format, values: &[f64], unit: AngleUnit) -> Vec<Rotation> {
    let options = ConvertOptions {
        unit,
        matrix: rotations::MatrixOptions {
            tolerance: 1e-5,
            ..Default::default()
        },
    };
    values
        .chunks(format.stride())
        .map(|c| format.read(c, &options).unwrap())
        .collect()
}

#[wasm_bindgen_test]
fn every_format_pair_with_both_element_types() {
    let rotations = samples();
    for (unit, options) in [
        (AngleUnit::Radians, None),
        (AngleUnit::Degrees, opt("{ degrees: true }")),
    ] {
        for from_name in format_names() {
            let from = Format::parse(&from_name).unwrap();
            let input = encode(from, &rotations, unit);
            for to_name in format_names() {
                let to = Format::parse(&to_name).unwrap();
                let wide = convert(
                    Float64Array::from(&input[..]).into(),
                    JsValue::from_str(&from_name),
                    JsValue::from_str(&to_name),
                    options.clone(),
                )
                .unwrap();
                assert!(
                    wide.is_instance_of::<Float64Array>(),
                    "{from_name} -> {to_name}"
                );
                for (got, want) in decode(to, &numbers(&wide), unit).iter().zip(&rotations) {
                    assert!(got.angle_to(want) < 1e-14, "{from_name} -> {to_name}");
                }
                let narrow_input: Vec<f32> = input.iter().map(|v| *v as f32).collect();
                let narrow = convert(
                    Float32Array::from(&narrow_input[..]).into(),
                    JsValue::from_str(&from_name),
                    JsValue::from_str(&to_name),
                    options.clone(),
                )
                .unwrap();
                assert!(
                    narrow.is_instance_of::<Float32Array>(),
                    "{from_name} -> {to_name} f32"
                );
                let values = Float32Array::from(narrow)
                    .to_vec()
                    .iter()
                    .map(|v| f64::from(*v))
                    .collect::<Vec<_>>();
                for (got, want) in decode(to, &values, unit).iter().zip(&rotations) {
                    assert!(got.angle_to(want) < 2e-6, "{from_name} -> {to_name} f32");
                }
            }
        }
    }
}

#[wasm_bindgen_test]
fn convert_matrix_options() {
    let drifted = js("new Float64Array([1, 0.01, 0, 0, 1, 0, 0, 0, 1])");
    range_error(
        convert(drifted.clone(), js("'matrix'"), js("'quaternion'"), None),
        "convert: element 0: not orthogonal (max |RRᵀ - I| = 1.0e-2 > tolerance 1e-6); pass { orthonormalize: true } for the nearest rotation",
    );
    let q = convert(
        drifted.clone(),
        js("'matrix'"),
        js("'quaternion'"),
        opt("{ orthonormalize: true }"),
    )
    .unwrap();
    assert_eq!(numbers(&q).len(), 4);
    assert!(convert(
        drifted,
        js("'matrix'"),
        js("'quaternion'"),
        opt("{ tolerance: 0.1 }")
    )
    .is_ok());
}

#[wasm_bindgen_test]
fn quaternion_operations_match_the_core_for_both_types() {
    let rotations = samples();
    let q: Vec<f64> = rotations
        .iter()
        .flat_map(|r| r.to_quaternion_array(rotations::QuaternionOrder::Xyzw))
        .collect();
    let vectors: Vec<f64> = (0..15).map(|i| (i as f64 * 0.7).cos()).collect();
    let a = Float64Array::from(&q[..]);
    let first = Float64Array::from(&q[..4]);
    let composed = numbers(&compose_quaternions(a.clone().into(), first.clone().into()).unwrap());
    let rotated = numbers(
        &rotate_vectors(a.clone().into(), Float64Array::from(&vectors[..]).into()).unwrap(),
    );
    let slerped =
        numbers(&slerp_quaternions(first.clone().into(), a.clone().into(), js("0.25")).unwrap());
    for (i, r) in rotations.iter().enumerate() {
        close(
            &composed[4 * i..4 * i + 4],
            &r.compose(&rotations[0])
                .to_quaternion_array(rotations::QuaternionOrder::Xyzw),
            0.0,
        );
        close(
            &rotated[3 * i..3 * i + 3],
            &r.apply([vectors[3 * i], vectors[3 * i + 1], vectors[3 * i + 2]])
                .unwrap(),
            0.0,
        );
        close(
            &slerped[4 * i..4 * i + 4],
            &rotations[0]
                .slerp(r, 0.25)
                .unwrap()
                .to_quaternion_array(rotations::QuaternionOrder::Xyzw),
            0.0,
        );
    }
    let q32: Vec<f32> = q.iter().map(|v| *v as f32).collect();
    let a32 = Float32Array::from(&q32[..]);
    for result in [
        compose_quaternions(a32.clone().into(), a32.clone().into()),
        rotate_vectors(a32.clone().into(), js("new Float32Array([1, 0, 0])")),
        slerp_quaternions(a32.clone().into(), a32.clone().into(), js("0.5")),
    ] {
        assert!(result.unwrap().is_instance_of::<Float32Array>());
    }
    let one_vector = numbers(&rotate_vectors(a.into(), js("new Float64Array([1, 0, 0])")).unwrap());
    assert_eq!(one_vector.len(), 15);
}
