"""Occupancy-grid maps given as a ROS map_server YAML plus an image (PGM, PNG, ...).

The YAML gives ``image`` (relative to the YAML), ``resolution`` (metres per cell),
``origin`` (x, y of the lower-left corner of the image, and a yaw that must be 0),
``negate``, ``occupied_thresh`` and ``free_thresh``. Row 0 of the image is the top
of the map. A cell is occupied when its occupancy ``(maxval - value) / maxval``
(``value / maxval`` with ``negate: 1``) exceeds ``occupied_thresh``; every other cell,
including ROS's "unknown" band between the two thresholds, is free.

Every failure is a ``ScenarioError`` naming the file.
"""

from __future__ import annotations

import hashlib
import math
import os
from collections.abc import Iterator
from contextlib import contextmanager
from functools import cached_property, lru_cache
from pathlib import Path
from typing import Any

import numpy as np

from cemrs_core.base.errors import ScenarioError
from cemrs_core.base.limits import MAX_COORD, MAX_IMAGE_PIXELS, MAX_RESOLUTION, MIN_RESOLUTION
from cemrs_core.base.safeio import load_yaml, read_bytes, read_text
from cemrs_core.space.geometry import Point

_PGM_MAGIC = (b"P2", b"P5")


class OccupancyGrid:
    """A boolean occupancy array with its placement in the world (metres)."""

    def __init__(self, occupied: np.ndarray, resolution: float, origin: tuple[float, float],
                 source: Path | None = None) -> None:
        if occupied.ndim != 2 or occupied.size == 0:
            raise ValueError("an occupancy grid needs a non-empty 2D array")
        if not (math.isfinite(resolution) and resolution > 0):
            raise ValueError(f"resolution must be > 0, got {resolution}")
        self.occupied = np.ascontiguousarray(occupied, dtype=bool)
        self.occupied.setflags(write=False)
        self.resolution = float(resolution)
        self.origin = (float(origin[0]), float(origin[1]))
        self.source = source
        self.height, self.width = self.occupied.shape
        self._rows: list[list[bool]] = self.occupied.tolist()  # fast scalar lookups
        self.digest = hashlib.sha1(np.packbits(self.occupied).tobytes()).hexdigest()

    def __eq__(self, other: object) -> bool:
        return (isinstance(other, OccupancyGrid) and self.digest == other.digest
                and self.occupied.shape == other.occupied.shape
                and self.resolution == other.resolution and self.origin == other.origin)

    def __hash__(self) -> int:
        return hash((self.digest, self.resolution, self.origin))

    def __repr__(self) -> str:
        return (f"OccupancyGrid({self.width}x{self.height} cells of {self.resolution} m, "
                f"origin {self.origin}, {self.source or 'in memory'})")

    @property
    def bounds(self) -> tuple[float, float, float, float]:
        x0, y0 = self.origin
        return (x0, y0, x0 + self.width * self.resolution, y0 + self.height * self.resolution)

    def in_bounds(self, p: Point) -> bool:
        fx = (p[0] - self.origin[0]) / self.resolution
        fy = (p[1] - self.origin[1]) / self.resolution
        return 0.0 <= fx <= self.width and 0.0 <= fy <= self.height

    def cell(self, p: Point) -> tuple[int, int]:
        """(row, column) of the cell holding p; row 0 is the top of the map.

        A point on the far edge of the map belongs to the last cell."""
        col = min(max(int(math.floor((p[0] - self.origin[0]) / self.resolution)), 0), self.width - 1)
        up = min(max(int(math.floor((p[1] - self.origin[1]) / self.resolution)), 0), self.height - 1)
        return self.height - 1 - up, col

    def centre(self, row: int, col: int) -> Point:
        """World coordinates of the centre of cell (row, col)."""
        up = self.height - 1 - row
        return (self.origin[0] + (col + 0.5) * self.resolution, self.origin[1] + (up + 0.5) * self.resolution)

    def is_free(self, p: Point) -> bool:
        """Inside the map and in a free cell."""
        fx = (p[0] - self.origin[0]) / self.resolution
        fy = (p[1] - self.origin[1]) / self.resolution
        if not (0.0 <= fx <= self.width and 0.0 <= fy <= self.height):
            return False
        col = min(int(fx), self.width - 1)
        up = min(int(fy), self.height - 1)
        return not self._rows[self.height - 1 - up][col]

    def segment_free(self, a: Point, b: Point) -> bool:
        """True when every cell the segment ab passes through is free.

        Exact cell traversal: the segment is cut at every grid line it crosses, and the
        midpoint of each piece names one crossed cell (a supercover, minus cells the
        segment only touches at a corner)."""
        if not (self.is_free(a) and self.is_free(b)):
            return False
        res = self.resolution
        ax, ay = (a[0] - self.origin[0]) / res, (a[1] - self.origin[1]) / res
        bx, by = (b[0] - self.origin[0]) / res, (b[1] - self.origin[1]) / res
        dx, dy = bx - ax, by - ay
        if math.floor(ax) == math.floor(bx) and math.floor(ay) == math.floor(by):
            return True  # one cell, already checked
        cuts = [np.array([0.0, 1.0])]
        for start, delta in ((ax, dx), (ay, dy)):
            if delta != 0.0:
                lines = np.arange(math.ceil(min(start, start + delta)), math.floor(max(start, start + delta)) + 1)
                cuts.append((lines - start) / delta)
        t = np.unique(np.clip(np.concatenate(cuts), 0.0, 1.0))
        mid = (t[:-1] + t[1:]) / 2 if t.size > 1 else t
        cols = np.clip(np.floor(ax + mid * dx).astype(np.int64), 0, self.width - 1)
        ups = np.clip(np.floor(ay + mid * dy).astype(np.int64), 0, self.height - 1)
        return not bool(self.occupied[self.height - 1 - ups, cols].any())

    @cached_property
    def _reachable_mask(self) -> np.ndarray:
        """Free cells of the largest 4-connected free region (ties: the first found)."""
        from scipy import ndimage

        labels, count = ndimage.label(~self.occupied)
        if count == 0:
            return np.zeros_like(self.occupied)
        sizes = np.bincount(labels.ravel())[1:]
        return np.asarray(labels == int(np.argmax(sizes)) + 1)

    @cached_property
    def _nearest_index(self) -> np.ndarray:
        from scipy import ndimage

        _, index = ndimage.distance_transform_edt(~self._reachable_mask, return_indices=True)
        return np.asarray(index)

    def nearest_free(self, p: Point) -> Point | None:
        """Centre of the free cell nearest to p in the largest connected free region
        (p itself when it already lies there); None when the map has no free cell."""
        if not self._reachable_mask.any():
            return None
        r, c = self.cell(p)
        if self._reachable_mask[r, c] and self.in_bounds(p):
            return p
        index = self._nearest_index
        return self.centre(int(index[0, r, c]), int(index[1, r, c]))


# --- reading ---------------------------------------------------------------------------
def _number(doc: dict[str, Any], key: str, path: Path, default: float | None = None) -> float:
    if key not in doc:
        if default is None:
            raise ScenarioError(f"{path}: missing key '{key}'")
        return default
    value = doc[key]
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise ScenarioError(f"{path}: {key}: expected a number, got {value!r}")
    return float(value)


def _read_pgm(path: Path, data: bytes) -> np.ndarray:
    """Plain (P2) or binary (P5) PGM, 8 or 16 bit, as occupancy-ready floats 0..1 of maxval."""
    tokens: list[bytes] = []
    pos = 0
    while len(tokens) < 4:
        while pos < len(data) and data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b"#":
            while pos < len(data) and data[pos:pos + 1] not in (b"\n", b"\r"):
                pos += 1
            continue
        start = pos
        while pos < len(data) and not data[pos:pos + 1].isspace() and data[pos:pos + 1] != b"#":
            pos += 1
        if start == pos:
            raise ScenarioError(f"{path}: truncated PGM header")
        tokens.append(data[start:pos])
    magic = tokens[0]
    try:
        width, height, maxval = (int(t) for t in tokens[1:])
    except ValueError:
        raise ScenarioError(f"{path}: bad PGM header {b' '.join(tokens).decode(errors='replace')!r}") from None
    if width <= 0 or height <= 0 or not 0 < maxval < 65536:
        raise ScenarioError(f"{path}: bad PGM size {width}x{height} or maxval {maxval}")
    _check_pixels(path, width, height)
    count = width * height
    if magic == b"P5":
        body = data[pos + 1:]
        dtype = np.dtype(">u2") if maxval > 255 else np.dtype("u1")
        if len(body) < count * dtype.itemsize:
            raise ScenarioError(f"{path}: PGM data too short: {len(body)} bytes for {width}x{height}")
        pixels = np.frombuffer(body, dtype=dtype, count=count)
    else:
        try:
            pixels = np.array(data[pos:].split(), dtype=np.int64)
        except ValueError:
            raise ScenarioError(f"{path}: plain PGM holds a value that is not a number") from None
        if pixels.size < count:
            raise ScenarioError(f"{path}: PGM data too short: {pixels.size} values for {width}x{height}")
        pixels = pixels[:count]
    return pixels.reshape(height, width).astype(float) / maxval


def _check_pixels(path: Path, width: int, height: int) -> None:
    if width * height > MAX_IMAGE_PIXELS:
        raise ScenarioError(f"{path}: the map image has {width}x{height} pixels; at most {MAX_IMAGE_PIXELS:,} "
                            "(e.g. 5000x5000)")


def _read_other(path: Path, data: bytes) -> np.ndarray:
    """Any image Pillow reads; colour channels are averaged (as map_server does)."""
    import io
    import warnings

    from PIL import Image, UnidentifiedImageError

    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error", Image.DecompressionBombWarning)  # our limit, said our way
            im = Image.open(io.BytesIO(data))
        with im:
            _check_pixels(path, *im.size)
            im.load()
            if im.mode in ("I;16", "I;16B", "I"):
                arr = np.asarray(im, dtype=float) / 65535.0
            else:
                rgb = np.asarray(im.convert("RGBA" if "A" in im.getbands() else "RGB"), dtype=float)
                arr = rgb[..., :3].mean(axis=2) / 255.0
    except (Image.DecompressionBombError, Image.DecompressionBombWarning):
        raise ScenarioError(f"{path}: the map image has more than {MAX_IMAGE_PIXELS:,} pixels, the most cemrs "
                            "reads") from None
    except (UnidentifiedImageError, OSError, ValueError, SyntaxError) as exc:
        raise ScenarioError(f"{path}: cannot read the map image: {' '.join(str(exc).split())}") from None
    return arr


@contextmanager
def _reading(path: Path, what: str) -> Iterator[None]:
    """File errors as one ScenarioError line naming the file and what it was for."""
    try:
        yield
    except FileNotFoundError:
        raise ScenarioError(f"{path}: {what} not found") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise ScenarioError(f"{path}: cannot read the {what}: {exc}") from None


def read_image(path: Path) -> np.ndarray:
    """Pixel brightness 0..1, row 0 at the top."""
    data = read_bytes(path, "map image")
    if data[:2] in _PGM_MAGIC:
        return _read_pgm(path, data)
    return _read_other(path, data)


def parse_map_yaml(path: Path) -> dict[str, Any]:
    """The map_server YAML, checked: image, resolution, origin, negate, thresholds, mode."""
    doc = load_yaml(read_text(path, "map file"), str(path))
    if not isinstance(doc, dict):
        raise ScenarioError(f"{path}: a map_server YAML must be a mapping, got {type(doc).__name__}")
    image = doc.get("image")
    if not isinstance(image, str) or not image:
        raise ScenarioError(f"{path}: image: expected the image file name, got {image!r}")
    resolution = _number(doc, "resolution", path)
    if not MIN_RESOLUTION <= resolution <= MAX_RESOLUTION:
        raise ScenarioError(f"{path}: resolution must be in {MIN_RESOLUTION:g}..{MAX_RESOLUTION:g} m per cell, "
                            f"got {resolution:g}")
    origin = doc.get("origin")
    if (not isinstance(origin, list) or len(origin) not in (2, 3)
            or any(isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v) for v in origin)):
        raise ScenarioError(f"{path}: origin: expected [x, y, yaw], got {origin!r}")
    if any(abs(v) > MAX_COORD for v in origin[:2]):
        raise ScenarioError(f"{path}: origin: x and y must be in -{MAX_COORD:g}..{MAX_COORD:g} m, got {origin!r}")
    if len(origin) == 3 and origin[2] != 0:
        raise ScenarioError(f"{path}: origin yaw {origin[2]} is not supported (rotated maps); use 0")
    negate = doc.get("negate", 0)
    if negate not in (0, 1) or isinstance(negate, float):
        raise ScenarioError(f"{path}: negate: expected 0 or 1, got {negate!r}")
    occupied = _number(doc, "occupied_thresh", path, 0.65)
    free = _number(doc, "free_thresh", path, 0.196)
    if not 0 <= free <= occupied <= 1:
        raise ScenarioError(f"{path}: thresholds must satisfy 0 <= free_thresh <= occupied_thresh <= 1, "
                            f"got free_thresh {free:g}, occupied_thresh {occupied:g}")
    mode = doc.get("mode", "trinary")
    if mode not in ("trinary", "scale", "raw"):
        raise ScenarioError(f"{path}: mode: expected trinary, scale or raw, got {mode!r}")
    return {"image": path.parent / image, "resolution": resolution, "origin": (float(origin[0]), float(origin[1])),
            "negate": bool(negate), "occupied_thresh": occupied, "free_thresh": free, "mode": mode}


def occupancy_from_brightness(brightness: np.ndarray, negate: bool, occupied_thresh: float,
                              mode: str = "trinary") -> np.ndarray:
    """Boolean occupied array from pixel brightness 0..1 (map_server's rule)."""
    if mode == "raw":  # the pixel value is the occupancy in percent
        return np.asarray(brightness * 255.0 > occupied_thresh * 100.0)
    occupancy = brightness if negate else 1.0 - brightness
    return np.asarray(occupancy > occupied_thresh + 1e-12)


@lru_cache(maxsize=16)
def _load(path: str, stamp: tuple[int, int], image_stamp: tuple[int, int]) -> OccupancyGrid:
    meta = parse_map_yaml(Path(path))
    brightness = read_image(meta["image"])
    occupied = occupancy_from_brightness(brightness, meta["negate"], meta["occupied_thresh"], meta["mode"])
    return OccupancyGrid(occupied, meta["resolution"], meta["origin"], source=Path(path))


def _stamp(path: Path, what: str) -> tuple[int, int]:
    with _reading(path, what):
        st = path.stat()
    return st.st_mtime_ns, st.st_size


def load_grid(path: str | Path) -> OccupancyGrid:
    """Read a map_server YAML and its image (cached while neither file changes)."""
    p = Path(path).resolve()
    stamp = _stamp(p, "map file")
    image = parse_map_yaml(p)["image"]
    return _load(str(p), stamp, _stamp(image, "map image"))


def load_grid_ref(ref: str | Path, base_dir: str | Path | None) -> OccupancyGrid:
    """The grid a scenario names: a relative ``ref`` starts from ``base_dir`` (the
    scenario's folder) when one is given, else from the working directory."""
    path = Path(ref)
    if not path.is_absolute() and base_dir is not None:
        path = Path(base_dir) / path
    return load_grid(path)


def grid_reference(source: Path, written: str, base_dir: str | Path | None) -> str:
    """The path to write for a grid read from ``source``: as ``written`` when it still names
    that file from ``base_dir``, else relative to ``base_dir``; absolute without a base_dir."""
    if base_dir is None:
        return str(source)
    base = Path(base_dir).resolve()
    if written and (base / written).resolve() == source:  # as written (absolute stays absolute)
        return written
    try:
        return os.path.relpath(source, base)
    except ValueError:  # another drive (Windows)
        return str(source)
