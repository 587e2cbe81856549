//! The one error type of the crate.
//!
//! Every fallible function returns [`Result<T, Error>`](Result). The message
//! ([`Display`](std::fmt::Display)) says which argument was wrong, what was
//! wrong with it and what to do instead. It does not name the function: the
//! JavaScript layer prefixes its own function name (`fromMatrix: …`), a Rust
//! caller knows which function it called.

use std::fmt;

/// Which JavaScript error class an [`Error`] becomes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ErrorClass {
    /// Wrong type, wrong length, unknown name (sequence, format, option).
    Type,
    /// A value of the right type but outside what is allowed (non-finite,
    /// zero length, a matrix that is not a rotation, a bad tolerance).
    Range,
}

/// Everything that can go wrong in `rotations`.
///
/// ```
/// use rotations::{Error, Quaternion, Rotation};
/// let err = Rotation::from_quaternion(Quaternion { w: 0.0, x: 0.0, y: 0.0, z: 0.0 }).unwrap_err();
/// assert_eq!(err, Error::ZeroLength { argument: "quaternion" });
/// assert!(err.to_string().contains("zero length"));
/// ```
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// A number that must be finite is NaN or ±infinity.
    NonFinite {
        /// The argument and component, e.g. `"quaternion.w"` or `"angles[1]"`.
        argument: String,
        /// The offending value.
        value: f64,
    },
    /// A quaternion or an axis of length zero, which has no direction.
    ZeroLength {
        /// `"quaternion"`, `"axis"`, …
        argument: &'static str,
    },
    /// A finite input whose result does not fit in an `f64`.
    Overflow {
        /// What overflowed, e.g. `"rotation vector length"`.
        argument: &'static str,
    },
    /// A result beyond the range of `f32` (from `f32` input).
    Float32Overflow {
        /// What overflowed, e.g. `"result"`.
        argument: &'static str,
    },
    /// A matrix whose determinant is not positive: a reflection or singular.
    BadDeterminant {
        /// The determinant of the given matrix.
        determinant: f64,
    },
    /// A matrix that is further from orthogonal than the tolerance allows.
    NotOrthogonal {
        /// `max |R Rᵀ − I|` over the nine entries.
        error: f64,
        /// The tolerance it was checked against.
        tolerance: f64,
    },
    /// A tolerance that is negative or not finite.
    InvalidTolerance {
        /// The tolerance given.
        value: f64,
    },
    /// A string that is not one of the 24 Euler sequences.
    UnknownSequence {
        /// What was given.
        sequence: String,
        /// Why it is not a sequence.
        reason: &'static str,
    },
    /// A batch format name that is not known.
    UnknownFormat {
        /// What was given.
        format: String,
    },
    /// An option whose value is not one of the allowed names.
    UnknownOption {
        /// The option, e.g. `"order"`.
        option: &'static str,
        /// What was given.
        value: String,
        /// The allowed values, written out for the message.
        allowed: &'static str,
    },
    /// An options object with a key that is not an option.
    UnknownOptionName {
        /// The key given.
        name: String,
        /// The known option names, written out for the message.
        known: &'static str,
    },
    /// An option that does not apply to the form of the argument given.
    InapplicableOption {
        /// The option, e.g. `"order"`.
        name: &'static str,
        /// Why, and what to do instead.
        reason: &'static str,
    },
    /// A fixed-size argument with the wrong number of elements.
    WrongLength {
        /// The argument, e.g. `"quaternion"`.
        argument: &'static str,
        /// How many numbers it needs.
        expected: usize,
        /// How many it had.
        actual: usize,
    },
    /// A flat array whose length is not a whole number of elements.
    NotMultiple {
        /// The argument, e.g. `"input"`.
        argument: &'static str,
        /// Numbers per element.
        stride: usize,
        /// The array's length.
        actual: usize,
        /// What one element is, e.g. `"format \"quaternion\""`.
        what: String,
    },
    /// Two batch arguments with different element counts, neither of them 1,
    /// for an operation that uses a single element for every element of the
    /// other side (`composeQuaternions`, `rotateVectors`, `slerpQuaternions`).
    LengthMismatch {
        /// First argument name.
        first: &'static str,
        /// Its element count.
        first_count: usize,
        /// Second argument name.
        second: &'static str,
        /// Its element count.
        second_count: usize,
    },
    /// Two arguments that need the same number of elements, for an operation
    /// that does not use one element for all (keyframe times and rotations,
    /// weights and what they weigh, the two sets of vectors to align).
    UnequalCounts {
        /// First argument name.
        first: &'static str,
        /// Its element count.
        first_count: usize,
        /// Second argument name.
        second: &'static str,
        /// Its element count.
        second_count: usize,
    },
    /// A JavaScript value of the wrong type (raised by the JS layer).
    WrongType {
        /// The argument, e.g. `"quaternion"`.
        argument: String,
        /// What it must be, e.g. `"an object {w, x, y, z} or an array of 4 numbers"`.
        expected: &'static str,
        /// What it was, e.g. `"a string"`.
        actual: String,
    },
    /// Keyframe interpolation with fewer than two keys.
    TooFewKeys {
        /// How many keys were given.
        count: usize,
    },
    /// Key times that are not strictly increasing.
    NotIncreasing {
        /// The argument, e.g. `"times"`.
        argument: &'static str,
        /// The index of the first time not above its predecessor.
        index: usize,
        /// That time.
        value: f64,
        /// The time before it.
        previous: f64,
    },
    /// A value outside the range it must lie in, e.g. a time outside the keys.
    OutOfRange {
        /// The argument, e.g. `"t"` or `"weights[2]"`.
        argument: String,
        /// The value given.
        value: f64,
        /// Smallest allowed value.
        min: f64,
        /// Largest allowed value.
        max: f64,
    },
    /// A list that must not be empty.
    Empty {
        /// The argument, e.g. `"rotations"`.
        argument: &'static str,
        /// What it must hold.
        needs: &'static str,
    },
    /// An operation whose result is not defined for these (valid) inputs.
    Undefined {
        /// What is undefined and what to do instead.
        what: &'static str,
    },
    /// A JavaScript value whose reading threw (a getter, a Proxy trap).
    Unreadable {
        /// What was being read, e.g. `"vector[0]"`.
        argument: String,
        /// The exception's message.
        message: String,
    },
    /// A value that must be a whole number.
    NotWholeNumber {
        /// The argument, e.g. `"count"`.
        argument: &'static str,
        /// The value given.
        value: f64,
    },
    /// More memory than can be had (wasm32 has at most 4 GiB).
    OutOfMemory {
        /// The bytes that could not be allocated (a `u64`: a request beyond
        /// wasm32's address space is still reported with its size).
        bytes: u64,
    },
    // Modified Rodrigues parameters and Rodrigues (Gibbs) vectors (issue 13).
    /// A rotation with no finite Rodrigues (Gibbs) vector `axis · tan(θ/2)`:
    /// a half turn, or one so close to it that the vector overflows `f64`.
    NoRodriguesVector {
        /// How far the rotation is from a half turn, `π − θ` in radians (0
        /// for an exact half turn).
        distance: f64,
    },
    // Davenport angles (issue 13).
    /// Two consecutive Davenport axes (the first and second, or the second
    /// and third) that are not perpendicular within the tolerance.
    AxesNotPerpendicular {
        /// The index of the first of the two axes (0 or 1).
        first: usize,
        /// The index of the second (1 or 2).
        second: usize,
        /// 90° minus the angle between them, in radians (either sign).
        deviation: f64,
        /// The largest |deviation| allowed, in radians.
        tolerance: f64,
    },
    // Issue 13, angular velocities, alignVectors and the fixes (branch `samples`).
    /// A matrix so large that `R Rᵀ` overflows: far from every rotation.
    FarFromRotation {
        /// Its largest absolute entry (a rotation's are at most 1).
        largest: f64,
    },
    /// Two or more infinite weights (only one pair can be aligned exactly).
    TooManyInfiniteWeights {
        /// The first infinite weight's index.
        first: usize,
        /// The second's.
        second: usize,
    },
    /// Fewer than two orientation samples (a velocity needs a step).
    TooFewSamples {
        /// How many samples were given.
        count: usize,
    },
    // 4×4 transforms (issue 13: `fromMatrix4`, batch formats "matrix4…").
    /// A 4×4 matrix whose last row is not exactly `(0, 0, 0, 1)`.
    NotAffine {
        /// The last row given.
        row: [f64; 4],
        /// The layout its 16 numbers were read in (`None`: given as rows).
        layout: Option<crate::MatrixLayout>,
        /// Its last column is exactly `(0, 0, 0, 1)`: the numbers look
        /// transposed (a translation in the last row).
        transposed: bool,
    },
    /// A 4×4 transform with a zero column in its 3×3 part (a zero scale).
    ZeroScale {
        /// The column, from 0.
        column: usize,
    },
    /// A 4×4 transform whose 3×3 part mirrors: its normalised columns have
    /// a determinant ≤ 0 (a negative scale, or coplanar columns).
    ReflectedTransform {
        /// The determinant of the normalised columns.
        determinant: f64,
    },
    /// A 4×4 transform whose normalised columns are not orthogonal: a shear.
    Shear {
        /// `max |cᵢ·cⱼ|` (i ≠ j) of the normalised columns.
        error: f64,
        /// The tolerance it was checked against.
        tolerance: f64,
    },
    // Swing-twist, look-at, rotation groups and reduce (issue 13).
    /// `look_at` with `forward` and `up` along one line (parallel or opposite).
    ParallelDirections {
        /// The angle between them, in radians (0 or π, to within underflow).
        angle: f64,
    },
    /// `look_at` with `forwardAxis` and `upAxis` along the same coordinate axis.
    SameAxis {
        /// The forward axis given, e.g. `"+z"`.
        forward_axis: &'static str,
        /// The up axis given, e.g. `"-z"`.
        up_axis: &'static str,
    },
    /// A rotation group name that is not `"I"`, `"O"`, `"T"`, `"D<n>"` or `"C<n>"`.
    UnknownGroup {
        /// What was given.
        group: String,
    },
    /// A `"D<n>"` or `"C<n>"` group name whose n is not a whole number in `[1, max]`.
    GroupOrder {
        /// What was given.
        group: String,
        /// The largest n allowed.
        max: u32,
    },
    // Rigid transforms (issue 15).
    /// A dual quaternion whose real part (the rotation) is zero, so it has
    /// no rotation (scipy returns the identity for it).
    ZeroRealPart,
    /// A tolerance among several (e.g. `rotationTolerance`) that is negative
    /// or not finite.
    InvalidNamedTolerance {
        /// The tolerance's name as the JS user writes it, e.g. `"rotationTolerance"`.
        argument: &'static str,
        /// The value given.
        value: f64,
    },
    /// An error in one element of a batch.
    AtIndex {
        /// The element (rotation) index, from 0.
        index: usize,
        /// What was wrong with it.
        error: Box<Error>,
    },
}

impl Error {
    /// The JavaScript error class this error maps to (`TypeError` or `RangeError`).
    ///
    /// ```
    /// use rotations::{Error, ErrorClass};
    /// assert_eq!(Error::InvalidTolerance { value: -1.0 }.class(), ErrorClass::Range);
    /// ```
    pub fn class(&self) -> ErrorClass {
        match self {
            Error::NonFinite { .. }
            | Error::ZeroLength { .. }
            | Error::Overflow { .. }
            | Error::Float32Overflow { .. }
            | Error::BadDeterminant { .. }
            | Error::NotOrthogonal { .. }
            | Error::InvalidTolerance { .. }
            | Error::NotIncreasing { .. }
            | Error::OutOfRange { .. }
            | Error::Undefined { .. }
            | Error::NotWholeNumber { .. }
            | Error::OutOfMemory { .. }
            | Error::NoRodriguesVector { .. }
            | Error::AxesNotPerpendicular { .. }
            | Error::FarFromRotation { .. }
            | Error::TooManyInfiniteWeights { .. }
            | Error::NotAffine { .. }
            | Error::ZeroScale { .. }
            | Error::ReflectedTransform { .. }
            | Error::Shear { .. }
            | Error::ParallelDirections { .. }
            | Error::GroupOrder { .. }
            | Error::ZeroRealPart
            | Error::InvalidNamedTolerance { .. } => ErrorClass::Range,
            Error::UnknownSequence { .. }
            | Error::UnknownFormat { .. }
            | Error::UnknownOption { .. }
            | Error::UnknownOptionName { .. }
            | Error::InapplicableOption { .. }
            | Error::WrongLength { .. }
            | Error::NotMultiple { .. }
            | Error::LengthMismatch { .. }
            | Error::UnequalCounts { .. }
            | Error::WrongType { .. }
            | Error::TooFewKeys { .. }
            | Error::Empty { .. }
            | Error::Unreadable { .. }
            | Error::TooFewSamples { .. }
            | Error::SameAxis { .. }
            | Error::UnknownGroup { .. } => ErrorClass::Type,
            Error::AtIndex { error, .. } => error.class(),
        }
    }

    /// A stable machine-readable name of the kind of error, e.g.
    /// `"not-orthogonal"` (JavaScript errors carry it as `error.code`). For an
    /// error in one batch element, the code of the inner error.
    ///
    /// ```
    /// use rotations::Error;
    /// assert_eq!(Error::NotOrthogonal { error: 0.1, tolerance: 1e-6 }.code(), "not-orthogonal");
    /// ```
    pub fn code(&self) -> &'static str {
        match self {
            Error::NonFinite { .. } => "non-finite",
            Error::ZeroLength { .. } => "zero-length",
            Error::Overflow { .. } | Error::Float32Overflow { .. } => "overflow",
            Error::BadDeterminant { .. } => "not-a-rotation",
            Error::NotOrthogonal { .. } => "not-orthogonal",
            Error::InvalidTolerance { .. } => "invalid-tolerance",
            Error::UnknownSequence { .. } => "unknown-sequence",
            Error::UnknownFormat { .. } => "unknown-format",
            Error::UnknownOption { .. } => "unknown-option-value",
            Error::UnknownOptionName { .. } => "unknown-option",
            Error::InapplicableOption { .. } => "inapplicable-option",
            Error::WrongLength { .. } => "wrong-length",
            Error::NotMultiple { .. } => "wrong-length",
            Error::LengthMismatch { .. } | Error::UnequalCounts { .. } => "length-mismatch",
            Error::WrongType { .. } => "wrong-type",
            Error::TooFewKeys { .. } => "too-few-keys",
            Error::NotIncreasing { .. } => "not-increasing",
            Error::OutOfRange { .. } => "out-of-range",
            Error::Empty { .. } => "empty",
            Error::Undefined { .. } => "undefined",
            Error::Unreadable { .. } => "unreadable",
            Error::NotWholeNumber { .. } => "not-whole-number",
            Error::OutOfMemory { .. } => "out-of-memory",
            Error::NoRodriguesVector { .. } => "half-turn",
            Error::AxesNotPerpendicular { .. } => "not-orthogonal",
            Error::FarFromRotation { .. } => "not-orthogonal",
            Error::TooManyInfiniteWeights { .. } => "too-many-infinite-weights",
            Error::TooFewSamples { .. } => "too-few-samples",
            Error::NotAffine { .. } => "not-affine",
            Error::ZeroScale { .. } => "zero-scale",
            Error::ReflectedTransform { .. } => "not-a-rotation",
            Error::Shear { .. } => "not-orthogonal",
            Error::ParallelDirections { .. } => "parallel",
            Error::SameAxis { .. } => "same-axis",
            Error::UnknownGroup { .. } => "unknown-group",
            Error::GroupOrder { .. } => "out-of-range",
            Error::ZeroRealPart => "zero-length",
            Error::InvalidNamedTolerance { .. } => "invalid-tolerance",
            Error::AtIndex { error, .. } => error.code(),
        }
    }

    /// The batch element an error is about, if any.
    pub fn index(&self) -> Option<usize> {
        match self {
            Error::AtIndex { index, .. } => Some(*index),
            _ => None,
        }
    }

    /// Wraps this error as the error of batch element `index`.
    pub fn at_index(self, index: usize) -> Error {
        Error::AtIndex {
            index,
            error: Box::new(self),
        }
    }
}

/// Writes a number the way JavaScript prints it (`NaN`, `Infinity`).
pub(crate) fn js_number(value: f64) -> String {
    crate::number_text::shortest(value)
}

/// A count and its noun, the noun singular for exactly 1: "1 element",
/// "0 elements", "2 elements". Every count in a message is written with it.
pub(crate) struct Count(pub usize, pub &'static str);

impl fmt::Display for Count {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let Count(n, noun) = *self;
        write!(f, "{n} {noun}{}", if n == 1 { "" } else { "s" })
    }
}

/// A number written as JavaScript prints it ([`js_number`]), as a
/// `Display` argument: the text is made and dropped in one place, not at
/// every message that writes a number.
struct Js(f64);

impl fmt::Display for Js {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&js_number(self.0))
    }
}

/// [`crate::number_text::fixed`] as a `Display` argument.
struct Fixed(f64, u8);

impl fmt::Display for Fixed {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&crate::number_text::fixed(self.0, self.1))
    }
}

/// [`crate::number_text::exponential`] as a `Display` argument.
struct Exponential(f64, Option<u8>);

impl fmt::Display for Exponential {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&crate::number_text::exponential(self.0, self.1))
    }
}

/// Writes a string in double quotes (what `{:?}` does, without its escaping
/// tables), cut to 60 characters so that a huge argument cannot make a huge message.
struct Quoted<'a>(&'a str);

impl Quoted<'_> {
    /// The text without quotes (for messages that are not names).
    fn clipped(&self) -> String {
        // The byte offset of the 61st character, if there is one.
        match self.0.char_indices().nth(60) {
            Some((end, _)) => {
                let mut text = self.0.get(..end).unwrap_or_default().to_owned();
                text.push('…');
                text
            }
            None => self.0.to_owned(),
        }
    }
}

impl fmt::Display for Quoted<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "\"{}\"", self.clipped())
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::NonFinite { argument, value } => write!(
                f,
                "{argument} is {}; every number must be finite",
                Js(*value)
            ),
            Error::ZeroLength { argument } => write!(
                f,
                "{argument} has zero length; give a non-zero {argument} (it is normalised)"
            ),
            Error::Overflow { argument } => write!(
                f,
                "{argument} overflows a 64-bit float (above 1.8e308); give smaller numbers"
            ),
            Error::Float32Overflow { argument } => write!(
                f,
                "{argument} is beyond the range of a 32-bit float (above 3.4e38); use a Float64Array"
            ),
            Error::BadDeterminant { determinant } => {
                let kind = if *determinant < 0.0 {
                    "a reflection"
                } else if *determinant == 0.0 {
                    "singular"
                } else {
                    "nearly singular: its rows are almost dependent"
                };
                write!(
                    f,
                    "not a rotation: det = {} ({kind}); rotations have det = +1",
                    Fixed(*determinant, 3)
                )
            }
            Error::NotOrthogonal { error, tolerance } => write!(
                f,
                "not orthogonal (max |RRᵀ - I| = {} > tolerance {}); \
                 pass {{ orthonormalize: true }} for the nearest rotation",
                Exponential(*error, Some(1)),
                Exponential(*tolerance, None)
            ),
            Error::InvalidTolerance { value } => write!(
                f,
                "tolerance is {}; give a finite number >= 0",
                Js(*value)
            ),
            Error::UnknownSequence { sequence, reason } => write!(
                f,
                "unknown sequence {} ({reason}); use three axes like \"ZYX\" (intrinsic) \
                 or \"zyx\" (extrinsic), no axis twice in a row",
                Quoted(sequence)
            ),
            Error::UnknownFormat { format } => write!(
                f,
                "unknown format {}; use \"quaternion\" (x,y,z,w), \"quaternion-wxyz\", \
                 \"matrix\", \"matrix-column-major\", \"rotation-vector\", \"axis-angle\", \
                 \"modified-rodrigues\", \"rodrigues\", \"euler-<SEQ>\" such as \"euler-ZYX\", \
                 \"matrix4\" (4×4, row-major), \"matrix4-column-major\", \"dual-quaternion\" (or -wxyz), \
                 \"exp-coords\" or \"translation-quaternion\"",
                Quoted(format)
            ),
            Error::UnknownOption { option, value, allowed } => {
                write!(f, "{option} {} is not known; use {allowed}", Quoted(value))
            }
            Error::UnknownOptionName { name, known } => {
                write!(f, "unknown option {}; the options here are {known}", Quoted(name))
            }
            Error::InapplicableOption { name, reason } => {
                write!(f, "option {} does not apply here: {reason}", Quoted(name))
            }
            Error::WrongLength { argument, expected, actual } => write!(
                f,
                "{argument} needs {}, got {actual}",
                Count(*expected, "number")
            ),
            Error::NotMultiple { argument, stride, actual, what } => write!(
                f,
                "{argument} has {}, not a multiple of {stride} ({what} uses {stride} per element)",
                Count(*actual, "number")
            ),
            Error::LengthMismatch { first, first_count, second, second_count } => write!(
                f,
                "{first} has {} but {second} has {second_count}; \
                 give the same number, or exactly one to use for all",
                Count(*first_count, "element")
            ),
            Error::UnequalCounts { first, first_count, second, second_count } => write!(
                f,
                "{first} has {} but {second} has {second_count}; \
                 give both the same number of elements",
                Count(*first_count, "element")
            ),
            Error::WrongType { argument, expected, actual } => {
                write!(f, "{argument} must be {expected}, got {actual}")
            }
            Error::TooFewKeys { count } => write!(
                f,
                "{} {} given; interpolation needs at least 2 keys",
                Count(*count, "key"),
                if *count == 1 { "is" } else { "are" }
            ),
            Error::NotIncreasing { argument, index, value, previous } => write!(
                f,
                "{argument}[{index}] = {} is not after {argument}[{}] = {}; times must be strictly increasing",
                Js(*value),
                index - 1,
                Js(*previous)
            ),
            Error::OutOfRange { argument, value, min, max } => write!(
                f,
                "{argument} = {} is outside [{}, {}]; give a value in that range",
                Js(*value),
                Js(*min),
                Js(*max)
            ),
            Error::Empty { argument, needs } => write!(f, "{argument} is empty; give {needs}"),
            Error::Undefined { what } => write!(f, "{what}"),
            Error::Unreadable { argument, message } => {
                write!(f, "{argument} could not be read (it threw: {}); pass plain numbers", Quoted(message).clipped())
            }
            Error::NotWholeNumber { argument, value } => {
                write!(f, "{argument} is {}; give a whole number", Js(*value))
            }
            Error::OutOfMemory { bytes } => write!(
                f,
                "{} MB could not be allocated; convert fewer rotations at a time",
                Fixed(*bytes as f64 / 1e6, 1)
            ),
            Error::NoRodriguesVector { distance } => {
                if *distance == 0.0 {
                    write!(f, "a half turn (180°) has no finite Rodrigues vector (axis·tan(θ/2) is infinite); ")?;
                } else {
                    write!(
                        f,
                        "a rotation {} rad from a half turn has a Rodrigues vector (axis·tan(θ/2)) beyond 1.8e308; ",
                        Exponential(*distance, Some(1))
                    )?;
                }
                write!(f, "use a rotation vector or modified Rodrigues parameters")
            }
            Error::AxesNotPerpendicular { first, second, deviation, tolerance } => write!(
                f,
                "axes[{first}] and axes[{second}] are not perpendicular: the angle between them is \
                 90° {} {} rad (more than the tolerance {} rad); give a second axis \
                 perpendicular to the first and to the third (the first and third may make any angle)",
                if *deviation < 0.0 { "+" } else { "−" },
                Exponential(deviation.abs(), Some(1)),
                Exponential(*tolerance, None)
            ),
            Error::FarFromRotation { largest } => write!(
                f,
                "not orthogonal: an entry is {} (a rotation's entries lie in [-1, 1]), so RRᵀ overflows \
                 and the matrix is far from every rotation; pass {{ orthonormalize: true }} for the nearest rotation",
                Js(*largest)
            ),
            Error::TooManyInfiniteWeights { first, second } => write!(
                f,
                "weights[{first}] and weights[{second}] are both Infinity; only one pair can be aligned \
                 exactly, give the other pairs finite weights"
            ),
            Error::TooFewSamples { count } => write!(
                f,
                "{} {} given; angular velocities need at least 2 samples (one step)",
                Count(*count, "sample"),
                if *count == 1 { "is" } else { "are" }
            ),
            Error::NotAffine {
                row,
                layout,
                transposed,
            } => {
                write!(
                    f,
                    "the last row of the 4×4 matrix is ({}, {}, {}, {}), not (0, 0, 0, 1)",
                    Js(row[0]),
                    Js(row[1]),
                    Js(row[2]),
                    Js(row[3])
                )?;
                match (transposed, layout) {
                    (false, _) => f.write_str(
                        ": it is not an affine transform (a projection has no rotation with scale); \
                         give a matrix whose last row is exactly 0, 0, 0, 1",
                    ),
                    (true, Some(crate::MatrixLayout::RowMajor)) => f.write_str(
                        ", but its last column is: the numbers look column-major (as three.js \
                         Matrix4.elements and gl-matrix mat4 are); read them as column-major \
                         (the layout \"column-major\", the format \"matrix4-column-major\")",
                    ),
                    (true, Some(crate::MatrixLayout::ColumnMajor)) => f.write_str(
                        ", but its last column is: the numbers look row-major; read them as row-major \
                         (the layout \"row-major\", the format \"matrix4\")",
                    ),
                    (true, None) => f.write_str(
                        ", but its last column is: the rows look transposed (the translation in the \
                         last row); give the translation as the last column",
                    ),
                }
            }
            Error::ZeroScale { column } => write!(
                f,
                "column {column} of the 3×3 part is zero (a zero scale), so the matrix has no rotation; \
                 give a transform whose scales are all non-zero"
            ),
            Error::ReflectedTransform { determinant } => {
                let kind = if *determinant < 0.0 {
                    "a reflection: a negative scale mirrors, which no rotation does"
                } else {
                    "singular: its columns are coplanar"
                };
                write!(
                    f,
                    "not a rotation with scale: the normalised columns of the 3×3 part have det = {} \
                     ({kind}); a rotation times positive scales has det > 0",
                    Fixed(*determinant, 3)
                )
            }
            Error::Shear { error, tolerance } => write!(
                f,
                "the 3×3 part has a shear: its normalised columns are not orthogonal \
                 (max |cᵢ·cⱼ| = {} > tolerance {}); pass {{ orthonormalize: true }} for the nearest rotation",
                Exponential(*error, Some(1)),
                Exponential(*tolerance, None)
            ),
            Error::ParallelDirections { angle } => write!(
                f,
                "forward and up are {} (the angle between them is {} rad); \
                 give an up direction that is not along forward",
                if *angle > std::f64::consts::FRAC_PI_2 { "opposite" } else { "parallel" },
                Js(*angle)
            ),
            Error::SameAxis { forward_axis, up_axis } => write!(
                f,
                "forwardAxis {} and upAxis {} lie along the same axis; \
                 give two different axes, such as \"-z\" and \"+y\"",
                Quoted(forward_axis),
                Quoted(up_axis)
            ),
            Error::UnknownGroup { group } => write!(
                f,
                "unknown group {}; use \"I\", \"O\", \"T\", \"D<n>\" or \"C<n>\" \
                 with a whole n >= 1, such as \"D6\"",
                Quoted(group)
            ),
            Error::GroupOrder { group, max } => write!(
                f,
                "group {}: n must be a whole number from 1 to {max}, such as \"D6\"",
                Quoted(group)
            ),
            Error::ZeroRealPart => f.write_str(
                "the real part of the dual quaternion (its first 4 numbers, the rotation) is zero, \
                 so it holds no rotation; give a non-zero real part (it is normalised), \
                 such as 0, 0, 0, 1 (x, y, z, w) for no rotation",
            ),
            Error::InvalidNamedTolerance { argument, value } => write!(
                f,
                "{argument} is {}; give a finite number >= 0",
                Js(*value)
            ),
            Error::AtIndex { index, error } => write!(f, "element {index}: {error}"),
        }
    }
}

impl std::error::Error for Error {}

/// Checks that `value` is finite, naming it `argument` in the error.
pub(crate) fn finite(argument: impl FnOnce() -> String, value: f64) -> Result<f64, Error> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(Error::NonFinite {
            argument: argument(),
            value,
        })
    }
}

/// Checks a named tolerance (one of several): finite and `>= 0`.
pub(crate) fn check_named_tolerance(argument: &'static str, value: f64) -> Result<f64, Error> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(Error::InvalidNamedTolerance { argument, value })
    }
}

/// Checks a tolerance: finite and `>= 0`.
pub(crate) fn check_tolerance(value: f64) -> Result<f64, Error> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(Error::InvalidTolerance { value })
    }
}
