// The 24 Euler sequences (scipy's names) and their field labels.

const AXES = ["X", "Y", "Z"];

function build(upper) {
  const out = [];
  for (const a of AXES) for (const b of AXES) for (const c of AXES) {
    if (a !== b && b !== c) out.push(upper ? a + b + c : (a + b + c).toLowerCase());
  }
  return out;
}

/** Intrinsic (upper case, about the moving axes) sequences. */
export const INTRINSIC = build(true);
/** Extrinsic (lower case, about the fixed axes) sequences. */
export const EXTRINSIC = build(false);
/** All 24, intrinsic first. */
export const SEQUENCES = [...INTRINSIC, ...EXTRINSIC];

export function isSequence(s) {
  return typeof s === "string" && SEQUENCES.includes(s);
}

/** Proper Euler (first axis = third, e.g. ZYZ) rather than Tait-Bryan (e.g. ZYX). */
export function isProper(seq) {
  return seq[0].toLowerCase() === seq[2].toLowerCase();
}

export function isIntrinsic(seq) {
  return seq === seq.toUpperCase();
}

/** Labels of the three angle fields, e.g. "1st: about Z", "2nd: about Y′". */
export function angleLabels(seq) {
  const primes = ["", "′", "″"];
  return [0, 1, 2].map((i) => {
    const axis = seq[i];
    const ord = ["1st", "2nd", "3rd"][i];
    return isIntrinsic(seq)
      ? `${ord}: about ${axis}${primes[i]}`
      : `${ord}: about fixed ${axis}`;
  });
}

/** Unit vector of an axis letter. */
export function axisVector(letter) {
  const i = AXES.indexOf(letter.toUpperCase());
  return [0, 1, 2].map((k) => (k === i ? 1 : 0));
}
