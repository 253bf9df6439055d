// Cross-check outside the product: npm install rabbit-ear, then
//   node tests/bench/rabbit_ear_refold.mjs OUT.fold ...
// for FOLD files written by paperfold fold -o OUT.fold.
// Rabbit Ear refolds a paperfold FOLD export from its flat frame and edges_foldAngle alone; if the
// export is a consistent rigid state, every pairwise distance matches paperfold's folded frame.
import ear from "rabbit-ear";
import fs from "fs";
for (const file of process.argv.slice(2)) {
  const fold = JSON.parse(fs.readFileSync(file, "utf8"));
  const g = ear.graph(JSON.parse(JSON.stringify(fold)));
  delete g.file_frames;
  ear.graph.populate(g);
  const refolded = ear.graph.makeVerticesCoordsFolded(g, 0);
  const ours = fold.file_frames[0].vertices_coords;
  const flat = fold.vertices_coords;
  let diag = 0, worst = 0;
  const n = flat.length;
  for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) diag = Math.max(diag, Math.hypot(flat[i][0] - flat[j][0], flat[i][1] - flat[j][1]));
  const d = (P, i, j) => Math.hypot(P[i][0] - P[j][0], P[i][1] - P[j][1], (P[i][2] || 0) - (P[j][2] || 0));
  for (let i = 0; i < n; i++) for (let j = i + 1; j < n; j++) worst = Math.max(worst, Math.abs(d(refolded, i, j) - d(ours, i, j)));
  console.log(file, "vertices", n, "faces", g.faces_vertices.length, "largest pairwise distance difference / diagonal", (worst / diag).toExponential(2));
}
