// Label placement for the map, in screen pixels. Each label takes the first spot, in a fixed
// order of candidates around its anchor, that stays inside the map and overlaps no marker and
// no label placed before it; failing the spots next to the anchor, one further out, joined to
// the anchor by a leader line. Deterministic: the same anchors, sizes and order, the same places.

const GAP = 2; // clearance between a label and anything else, px
const RINGS = 16; // how many rings further out are tried before giving up on a free spot

// Directions around the anchor, screen y down; next to the anchor the eight compass points,
// further out sixteen.
const NEAR = [[1, 0], [-1, 0], [1, -1], [-1, -1], [1, 1], [-1, 1], [0, -1], [0, 1]];
const FAR = Array.from({ length: 16 }, (_, i) => {
  const a = (i * Math.PI) / 8;
  return [Math.round(Math.cos(a) * 1000) / 1000, Math.round(-Math.sin(a) * 1000) / 1000];
});

export function overlaps(a, b, margin = 0) {
  return a.x < b.x + b.w + margin && b.x < a.x + a.w + margin && a.y < b.y + b.h + margin && b.y < a.y + a.h + margin;
}

function inside(box, frame) {
  return box.x >= frame.x && box.y >= frame.y && box.x + box.w <= frame.x + frame.w && box.y + box.h <= frame.y + frame.h;
}

// The w x h box in direction ``dir`` from the anchor whose gap to the anchor, along x or along y,
// is ``dist``: the nearest such box, so a label next to a marker clears the marker's square.
function boxAt(anchor, dir, dist, w, h) {
  const [ux, uy] = dir;
  const n = Math.hypot(ux, uy);
  const [dx, dy] = [ux / n, uy / n];
  const t = Math.min(Math.abs(dx) > 1e-9 ? (dist + w / 2) / Math.abs(dx) : Infinity,
    Math.abs(dy) > 1e-9 ? (dist + h / 2) / Math.abs(dy) : Infinity);
  return { x: anchor.x + dx * t - w / 2, y: anchor.y + dy * t - h / 2, w, h };
}

// The spots next to the anchor: the eight compass points, then the same slid along the
// anchor's side (a label beside it a little lower or higher, one above or below it starting
// at its left edge or ending at its right edge), so that a long label in a corner or between
// markers still sits against its anchor rather than far off on a leader line.
// A slid box is kept inside the frame, and still beside its anchor (its side overlapping the
// anchor's), so a label at the map's edge can hug the border.
function* nearBoxes(anchor, near, w, h, frame) {
  for (const dir of NEAR) yield boxAt(anchor, dir, near, w, h);
  const beside = [h / 2, -h / 2, h / 2 + anchor.r, -(h / 2 + anchor.r)];
  const along = [w / 2 - anchor.r, -(w / 2 - anchor.r)];
  for (const dir of NEAR) {
    const box = boxAt(anchor, dir, near, w, h);
    if (dir[1] === 0) {
      for (const dy of beside) {
        const b = clamp({ ...box, y: box.y + dy }, frame);
        if (b.y < anchor.y + anchor.r && b.y + h > anchor.y - anchor.r) yield b;
      }
    } else if (dir[0] === 0) {
      for (const dx of along) {
        const b = clamp({ ...box, x: box.x + dx }, frame);
        if (b.x < anchor.x + anchor.r && b.x + w > anchor.x - anchor.r) yield b;
      }
    }
  }
}

function overlapArea(a, b) {
  const w = Math.min(a.x + a.w, b.x + b.w) - Math.max(a.x, b.x);
  const h = Math.min(a.y + a.h, b.y + b.h) - Math.max(a.y, b.y);
  return w > 0 && h > 0 ? w * h : 0;
}

// ``labels``: [{id, anchor: {x, y, r}, w, h}] in the order they are placed; ``markers``: boxes
// no label may cover; ``frame``: the box every label stays inside. Returns, per id,
// {x, y, w, h, leader: null | {x1, y1, x2, y2}} (x, y the top left corner).
export function placeLabels(labels, markers, frame) {
  const placed = [];
  const out = {};
  const free = (box) => inside(box, frame)
    && !markers.some((m) => overlaps(box, m, GAP))
    && !placed.some((p) => overlaps(box, p, GAP));
  for (const label of labels) {
    const { anchor, w, h } = label;
    let best = null;
    const near = anchor.r + GAP + 1;
    for (const box of nearBoxes(anchor, near, w, h, frame)) {
      if (free(box)) { best = { box, leader: false }; break; }
    }
    for (let ring = 1; !best && ring <= RINGS; ring++) {
      const dist = near + ring * (h / 2 + GAP);
      for (const dir of FAR) {
        const box = boxAt(anchor, dir, dist, w, h);
        if (free(box)) { best = { box, leader: true }; break; }
      }
    }
    if (!best) best = { box: leastCrowded(anchor, w, h, frame, markers, placed), leader: true };
    const { box } = best;
    placed.push(box);
    out[label.id] = { ...box, leader: best.leader ? leader(anchor, box) : null };
  }
  return out;
}

// No free spot anywhere near: the candidate inside the frame that covers the least.
function leastCrowded(anchor, w, h, frame, markers, placed) {
  let best = null;
  let score = Infinity;
  for (let ring = 0; ring <= RINGS; ring++) {
    for (const dir of FAR) {
      const box = clamp(boxAt(anchor, dir, anchor.r + GAP + 1 + ring * (h / 2 + GAP), w, h), frame);
      const s = [...markers, ...placed].reduce((sum, m) => sum + overlapArea(box, m), 0);
      if (s < score) { score = s; best = box; }
    }
  }
  return best;
}

function clamp(box, frame) {
  const x = Math.min(Math.max(box.x, frame.x), frame.x + frame.w - box.w);
  const y = Math.min(Math.max(box.y, frame.y), frame.y + frame.h - box.h);
  return { ...box, x, y };
}

// From the anchor's edge to the nearest point of the label's box.
function leader(anchor, box) {
  const px = Math.min(Math.max(anchor.x, box.x), box.x + box.w);
  const py = Math.min(Math.max(anchor.y, box.y), box.y + box.h);
  const d = Math.hypot(px - anchor.x, py - anchor.y) || 1;
  return { x1: anchor.x + ((px - anchor.x) / d) * anchor.r, y1: anchor.y + ((py - anchor.y) / d) * anchor.r, x2: px, y2: py };
}
