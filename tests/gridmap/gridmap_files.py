"""Small ROS map_server maps written by the tests (never the peers' files)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

PEERS = Path(__file__).resolve().parents[3] / "shared" / "peers"


def write_pgm(path: Path, pixels: np.ndarray, plain: bool = False, comment: bool = False) -> Path:
    h, w = pixels.shape
    header = "P2" if plain else "P5"
    lines = [header] + (["# written by a cemrs test"] if comment else []) + [f"{w} {h}", "255"]
    if plain:
        body = "\n".join(" ".join(str(int(v)) for v in row) for row in pixels)
        path.write_text("\n".join(lines) + "\n" + body + "\n")
    else:
        path.write_bytes(("\n".join(lines) + "\n").encode() + pixels.astype(np.uint8).tobytes())
    return path


def write_map(folder: Path, pixels: np.ndarray, name: str = "map", resolution: float = 1.0,
              origin: tuple[float, float] = (0.0, 0.0), negate: int = 0, occupied_thresh: float = 0.65,
              image: str | None = None, plain: bool = False) -> Path:
    """A map YAML plus its PGM; returns the YAML path."""
    folder.mkdir(parents=True, exist_ok=True)
    img = image or f"{name}.pgm"
    if image is None:
        write_pgm(folder / img, pixels, plain=plain)
    yml = folder / f"{name}.yaml"
    yml.write_text(f"image: {img}\nresolution: {resolution}\norigin: [{origin[0]}, {origin[1]}, 0.0]\n"
                   f"negate: {negate}\noccupied_thresh: {occupied_thresh}\nfree_thresh: 0.196\n")
    return yml


def wall_pixels() -> np.ndarray:
    """10 wide x 6 high, all white, with a black wall in column 5 on rows 0..3 (the top
    four rows), and one black cell at the top-left corner (row 0, column 0)."""
    px = np.full((6, 10), 255, dtype=np.uint8)
    px[0:4, 5] = 0
    px[0, 0] = 0
    return px
