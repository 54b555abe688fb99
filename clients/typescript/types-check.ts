// What the types accept and refuse (issue 39): type-checked by `npm run
// check` (CI), never run. Each `@ts-expect-error` line is a request the
// server refuses; tsc fails when one of them compiles, or when a valid
// request does not.

import { Inbetween, decodeRows } from "inbetween-client";
import type { GltfDocument, MethodsResponse, Rows } from "inbetween-client";

export async function accepted(api: Inbetween, catalogue: MethodsResponse): Promise<void> {
  // Read-only literals (`as const`) are requests like any other.
  const keys = [{ t: 0, value: [0, 0] }, { t: 1, value: [1, 2] }] as const;
  await api.sample({ method: "linear", keyframes: keys, samples: { count: 5 }, derivatives: 2 } as const);
  await api.sample({ method: "cubic_spline", keyframes: keys, samples: { fps: 24, duration: 2 } });
  // The twins of the refused ones below: each compiles.
  await api.sample({ method: "linear", keyframes: [{ t: 0, value: [1, 2, 3, 4] }] });
  await api.sample({ method: "linear", keyframes: [{ t: 0, value: 0 }], samples: { count: 5 } });
  const svg: string = await api.sampleAs({ method: "linear", keyframes: keys }, "svg");
  await api.sample({ method: "hermite", keyframes: [{ t: 0, value: 0, out_tangent: 1 }, { t: 1, value: 1, tangent: 0 }, { t: 2, value: 0, in_tangent: 2 }] });
  await api.cameraPath({
    keyframes: [{ t: 0, position: [0, 0, 5], orientation: [0, 0, 0, 1] }, { t: 1, position: [1, 0, 5], look_at: [0, 0, 0] }],
    orientation: "target",
    target_method: "linear",
  });
  // Each representation is typed by its format.
  const csv: string = await api.sampleAs({ method: "linear", keyframes: keys }, "csv");
  const rows: Rows = await api.sampleAs({ method: "linear", keyframes: keys }, "f32");
  const gltf: GltfDocument = await api.cameraPathAs({ keyframes: [{ t: 0, position: [0, 0, 5] }, { t: 1, position: [1, 0, 5] }] }, "gltf");
  const glb: Uint8Array = await api.sampleAs({ method: "linear", keyframes: [{ t: 0, value: [0, 0, 0] }, { t: 1, value: [1, 1, 1] }] }, "glb");
  const decoded: Rows = decodeRows(new ArrayBuffer(12), "t,value");
  // The catalogue's params are JSON Schemas with properties.
  const degree = catalogue.methods[0]!.params.properties.degree;
  console.log(csv, svg, rows, gltf.asset.version, glb, decoded, degree?.description);
}

export async function refused(api: Inbetween): Promise<void> {
  // @ts-expect-error: a value has 1 to 4 numbers
  await api.sample({ method: "linear", keyframes: [{ t: 0, value: [1, 2, 3, 4, 5] }] });
  // @ts-expect-error: derivatives are 0, 1 or 2
  await api.sample({ method: "linear", keyframes: [{ t: 0, value: 0 }], derivatives: 3 });
  // @ts-expect-error: one samples form at a time
  await api.sample({ method: "linear", keyframes: [{ t: 0, value: 0 }], samples: { count: 5, fps: 24 } });
  // @ts-expect-error: a hermite key needs its tangent
  await api.sample({ method: "hermite", keyframes: [{ t: 0, value: 0 }, { t: 1, value: 1 }] });
  // @ts-expect-error: tangent and in_tangent together
  await api.sample({ method: "hermite", keyframes: [{ t: 0, value: 0, tangent: 1, in_tangent: 0 }] });
  // @ts-expect-error: not a method
  await api.cameraPath({ keyframes: [{ t: 0, position: [0, 0, 5] }], orientation: "target", target_method: "lineer" });
  // @ts-expect-error: a quaternion has 4 numbers
  await api.cameraPath({ keyframes: [{ t: 0, position: [0, 0, 5], orientation: [0, 0, 1] }] });
  // @ts-expect-error: a camera position has 3 numbers
  await api.cameraPath({ keyframes: [{ t: 0, position: [0, 5] }] });
  // @ts-expect-error: a camera path has no SVG
  await api.cameraPathAs({ keyframes: [{ t: 0, position: [0, 0, 5] }] }, "svg");
  // @ts-expect-error: not a format
  await api.sampleAs({ method: "linear", keyframes: [{ t: 0, value: 0 }] }, "xml");
}
