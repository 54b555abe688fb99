// How fast the local evaluator is (issue 32: at least 10^7 evaluations a
// second in Node for a cubic piece), with no server: a benchmark, not a test.
//
//   npm run build && node bench-pieces.mjs
//
// Curves from literal /v1/coefficients answers: the course's Hermite (one
// cubic piece, 1-D) and a 3-D cubic spline of 1000 pieces swept in time
// order (the cursor's case: a page playing an animation). Each figure is
// the best of 5 runs of 10^7 evaluations into one reused array.

import { Pieces } from "./dist/index.js";

const hermite = new Pieces({
  method: "hermite", dimension: 1, variable: "local", order: "descending",
  segments: [{ interval: [0, 1], degree: 3, coefficients: [[1, -1, 0, 1]], digits_lost: 0.5 }],
});

const pieces = 1000;
const spline = new Pieces({
  method: "cubic_spline", dimension: 3, variable: "local", order: "descending",
  segments: Array.from({ length: pieces }, (_, i) => ({
    interval: [i, i + 1], degree: 3, digits_lost: 0,
    coefficients: [[0.1, -0.2, 1, i], [0.3, 0.1, -1, 2], [-0.05, 0.2, 0.5, -i]],
  })),
});

function rate(curve, span, order) {
  const out = new Float64Array(curve.dimension);
  const n = 10_000_000;
  let best = Infinity;
  let sink = 0;
  for (let run = 0; run < 5; run++) {
    const start = process.hrtime.bigint();
    for (let i = 0; i < n; i++) {
      const t = (i / n) * span;
      sink += (order === 0 ? curve.value(t, out) : curve.derivative(t, order, out))[0];
    }
    best = Math.min(best, Number(process.hrtime.bigint() - start) / 1e9);
  }
  if (!Number.isFinite(sink)) throw new Error("not finite");
  return n / best;
}

const line = (name, r) => console.log(`${name}: ${(r / 1e6).toFixed(1)} million evaluations/s`);
line("hermite value (1 cubic piece, 1-D)", rate(hermite, 1, 0));
line("hermite first derivative", rate(hermite, 1, 1));
line("cubic spline value (1000 pieces, 3-D, in time order)", rate(spline, pieces, 0));
console.log(`node ${process.version}`);
