// The panels' shared rows, for a window wide enough to set S beside S'.

// S and S' side by side: the row of the map and its side column is as tall in both panels,
// so that the two Gantt charts start on the same line too.
// Panels one above the other (a narrow window) have no rows to share. A part of a row that
// changes size on its own (a map drawn to a new width, a message come or gone) aligns them again.
const rowParts = typeof ResizeObserver === "function" ? new ResizeObserver(() => requestAnimationFrame(alignRows)) : null;

export function alignRows() {
  const rows = [...document.querySelectorAll(".panel .top")].filter((r) => r.offsetParent !== null);
  for (const r of rows) r.style.minHeight = "";
  if (rowParts) for (const part of document.querySelectorAll(".top > *, #builder > *")) rowParts.observe(part);
  const [left, right] = [document.getElementById("system").getBoundingClientRect(), document.getElementById("sandbox").getBoundingClientRect()];
  if (rows.length < 2 || right.left < left.right) return;
  const tallest = Math.max(...rows.map((r) => r.getBoundingClientRect().height));
  for (const r of rows) r.style.minHeight = `${tallest}px`;
}
