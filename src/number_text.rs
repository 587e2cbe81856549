//! Numbers as text for error messages, printed the way JavaScript prints
//! them (`NaN`, `Infinity`, `1e-7`, `1e+21`).
//!
//! In the wasm build the JS engine's own number formatting is used, so the
//! binary carries no float-printing code (about a sixth of its size);
//! natively, Rust's formatting is adjusted to read the same.

#[cfg(target_arch = "wasm32")]
mod imp {
    use js_sys::Number;
    use wasm_bindgen::prelude::*;
    use wasm_bindgen::JsCast;

    #[wasm_bindgen]
    extern "C" {
        /// `String(x)`: the shortest text that reads back as `x`.
        #[wasm_bindgen(js_name = String)]
        fn js_string(value: f64) -> String;
        /// A JS number primitive, for the method below.
        type NumberPrimitive;
        /// `x.toExponential()`: exponent form with as many digits as needed.
        #[wasm_bindgen(method, js_name = toExponential)]
        fn to_exponential_shortest(this: &NumberPrimitive) -> String;
    }

    pub(crate) fn shortest(value: f64) -> String {
        js_string(value)
    }

    pub(crate) fn fixed(value: f64, digits: u8) -> String {
        Number::from(value)
            .to_fixed(digits)
            .map(String::from)
            .unwrap_or_else(|_| js_string(value))
    }

    pub(crate) fn exponential(value: f64, digits: Option<u8>) -> String {
        if !value.is_finite() {
            return js_string(value);
        }
        match digits {
            Some(d) => Number::from(value)
                .to_exponential(d)
                .map(String::from)
                .unwrap_or_else(|_| js_string(value)),
            None => JsValue::from_f64(value)
                .unchecked_into::<NumberPrimitive>()
                .to_exponential_shortest(),
        }
    }
}

#[cfg(not(target_arch = "wasm32"))]
mod imp {
    fn special(value: f64) -> Option<String> {
        if value.is_nan() {
            Some("NaN".to_owned())
        } else if value.is_infinite() {
            Some(if value > 0.0 { "Infinity" } else { "-Infinity" }.to_owned())
        } else {
            None
        }
    }

    /// Rust writes `1e21` and `1e-7`; JavaScript writes `1e+21` and `1e-7`.
    fn js_exponent(text: String) -> String {
        match text.split_once('e') {
            Some((mantissa, exponent)) if !exponent.starts_with('-') => {
                format!("{mantissa}e+{exponent}")
            }
            _ => text,
        }
    }

    pub(crate) fn shortest(value: f64) -> String {
        if let Some(s) = special(value) {
            return s;
        }
        let magnitude = value.abs();
        if magnitude >= 1e21 || (magnitude < 1e-6 && magnitude != 0.0) {
            js_exponent(format!("{value:e}"))
        } else {
            format!("{}", value + 0.0)
        }
    }

    pub(crate) fn fixed(value: f64, digits: u8) -> String {
        special(value).unwrap_or_else(|| format!("{value:.*}", usize::from(digits)))
    }

    pub(crate) fn exponential(value: f64, digits: Option<u8>) -> String {
        if let Some(s) = special(value) {
            return s;
        }
        js_exponent(match digits {
            Some(d) => format!("{value:.*e}", usize::from(d)),
            None => format!("{value:e}"),
        })
    }
}

pub(crate) use imp::{exponential, fixed, shortest};

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_like_javascript() {
        assert_eq!(shortest(f64::NAN), "NaN");
        assert_eq!(shortest(f64::NEG_INFINITY), "-Infinity");
        assert_eq!(shortest(-0.0), "0");
        assert_eq!(shortest(0.5), "0.5");
        assert_eq!(shortest(1e21), "1e+21");
        assert_eq!(shortest(1e-7), "1e-7");
        assert_eq!(fixed(-1.0, 3), "-1.000");
        assert_eq!(exponential(0.031, Some(1)), "3.1e-2");
        assert_eq!(exponential(1e-6, None), "1e-6");
        assert_eq!(exponential(2.0, None), "2e+0");
    }
}
