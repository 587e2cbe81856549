// How many significant digits the page shows (a setting, 1…17; 9 by default).
// Only the display follows it: every value is kept, linked and copied at full
// precision whatever it is set to.

export const DEFAULT_DIGITS = 9;
export const MAX_DIGITS = 17;
let digits = DEFAULT_DIGITS;

/** The significant digits outputs are shown with. */
export function displayDigits() {
  return digits;
}

/** Set the digits shown (an integer in [1, 17]; anything else is refused). */
export function setDisplayDigits(n) {
  if (!Number.isInteger(n) || n < 1 || n > MAX_DIGITS) {
    throw new RangeError(`setDisplayDigits: digits must be an integer from 1 to ${MAX_DIGITS}; got ${n}`);
  }
  digits = n;
}

/** Below this a value is shown as 0 (rounding noise such as cos(π/2) = 6e-17): 13 orders
 *  of magnitude under 1 at 9 digits, as before; at 17 digits nothing above 5e-21 is hidden. */
export function zeroBelow() {
  return 5 * 10 ** -(digits + 4);
}
