// Routes on the map: each robot's route as its legs (the travel to a task, then the task's own
// motion with it), which legs of S′ are new or as in S, and parallel offsets so that routes
// sharing a road stay apart.

// A leg is the same in S and S′ when the same robot goes from the same place to the same task.
export function legsOf(solution, robot) {
  const plan = solution && solution.feasible ? solution.robots[robot] : null;
  if (!plan) return [];
  let from = "start";
  return plan.legs.map((leg) => {
    const task = solution.tasks[leg.to_task];
    const out = { key: `${from}>${leg.to_task}`, task: leg.to_task, path: [...leg.path, ...(task ? task.path : [])] };
    from = leg.to_task;
    return out;
  });
}

// The legs of ``solution`` marked "new" or "same" against ``reference`` (S, on the map of S′),
// and the legs of the reference the solution drops ("ghost"). Without a reference every leg is "plain".
export function compareLegs(solution, reference, robot) {
  const legs = legsOf(solution, robot);
  if (!reference || !reference.feasible) return legs.map((l) => ({ ...l, state: "plain" }));
  const before = legsOf(reference, robot);
  const had = new Set(before.map((l) => l.key));
  const has = new Set(legs.map((l) => l.key));
  return [
    ...before.filter((l) => !has.has(l.key)).map((l) => ({ ...l, state: "ghost" })),
    ...legs.map((l) => ({ ...l, state: had.has(l.key) ? "same" : "new" })),
  ];
}

// A normal of each segment that does not depend on the direction of travel (two robots on one
// road, either way, are offset to the same side by the same amount).
function normal(a, b) {
  const dx = b[0] - a[0];
  const dy = b[1] - a[1];
  const n = Math.hypot(dx, dy);
  if (n < 1e-9) return null;
  let [nx, ny] = [-dy / n, dx / n];
  if (ny < 0 || (ny === 0 && nx < 0)) [nx, ny] = [-nx, -ny];
  return [nx, ny];
}

// The polyline moved ``d`` pixels along its segments' normals, corners joined where the moved
// segments meet (or, past a sharp turn, by a short step).
export function offsetPath(points, d) {
  const pts = points.filter((p, i) => i === 0 || Math.hypot(p[0] - points[i - 1][0], p[1] - points[i - 1][1]) > 1e-6);
  if (pts.length < 2 || d === 0) return pts;
  const normals = [];
  for (let i = 0; i + 1 < pts.length; i++) normals.push(normal(pts[i], pts[i + 1]));
  const out = [[pts[0][0] + normals[0][0] * d, pts[0][1] + normals[0][1] * d]];
  for (let i = 1; i + 1 < pts.length; i++) {
    const [a, b] = [normals[i - 1], normals[i]];
    const dot = a[0] * b[0] + a[1] * b[1];
    if (dot > 0.5) {
      // the miter: along the bisector, as far as keeps both moved segments at distance d
      const m = [a[0] + b[0], a[1] + b[1]];
      const len = (m[0] * a[0] + m[1] * a[1]) || 1;
      out.push([pts[i][0] + (m[0] / len) * d, pts[i][1] + (m[1] / len) * d]);
    } else {
      out.push([pts[i][0] + a[0] * d, pts[i][1] + a[1] * d], [pts[i][0] + b[0] * d, pts[i][1] + b[1] * d]);
    }
  }
  const last = pts.length - 1;
  const n = normals[normals.length - 1];
  out.push([pts[last][0] + n[0] * d, pts[last][1] + n[1] * d]);
  return out;
}
