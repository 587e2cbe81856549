// The timer of the side-by-side kernel scripts (kernels.mjs, transcendental.mjs).
// Nothing here asserts a time.

const now = () => process.hrtime.bigint();

/** ns per element of `f` over `n` elements: median (or, with `fastest`, the fastest)
 *  of 9 reps of at least 20 ms each, after 3 warm-up reps. */
export function time(f, n, fastest) {
  const rep = () => { const t0 = now(); let k = 0; do { f(); k++; } while (Number(now() - t0) < 20e6); return Number(now() - t0) / k / n; };
  for (let w = 0; w < 3; w++) rep();
  const xs = Array.from({ length: 9 }, rep).sort((a, b) => a - b);
  return fastest ? xs[0] : xs[4];
}
