"""Reading ROS map_server maps: the YAML fields, PGM (binary and plain) and other images."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from gridmap_files import PEERS, wall_pixels, write_map, write_pgm
from PIL import Image

from cemrs_core.base.errors import ScenarioError
from cemrs_core.space.grid import load_grid, read_image


def test_row_zero_is_the_top_of_the_map(tmp_path: Path) -> None:
    grid = load_grid(write_map(tmp_path, wall_pixels()))
    assert (grid.width, grid.height) == (10, 6)
    assert grid.bounds == (0.0, 0.0, 10.0, 6.0)
    # image row 0, column 0 is black: the top-left corner of the world, not the bottom-left
    assert not grid.is_free((0.5, 5.5))
    assert grid.is_free((0.5, 0.5))
    # the wall fills the top four rows of column 5: y in [2, 6), x in [5, 6)
    assert not grid.is_free((5.5, 2.5))
    assert grid.is_free((5.5, 1.5))


def test_resolution_and_origin_place_the_cells(tmp_path: Path) -> None:
    grid = load_grid(write_map(tmp_path, wall_pixels(), resolution=0.5, origin=(-3.0, 10.0)))
    assert grid.bounds == (-3.0, 10.0, 2.0, 13.0)
    assert not grid.is_free((-0.5 + 0.1, 12.9))  # column 5 starts at -3 + 5 * 0.5
    assert grid.is_free((-0.5 - 0.1, 12.9))
    assert not grid.is_free((2.5, 11.0))  # outside the image
    assert grid.centre(0, 0) == (-2.75, 12.75)


def test_plain_pgm_with_a_comment_reads_like_the_binary_one(tmp_path: Path) -> None:
    px = wall_pixels()
    binary = read_image(write_pgm(tmp_path / "b.pgm", px))
    plain = read_image(write_pgm(tmp_path / "p.pgm", px, plain=True, comment=True))
    assert np.array_equal(binary, plain)
    assert binary[0, 0] == 0.0 and binary[5, 9] == 1.0


def test_png_colour_image_is_averaged(tmp_path: Path) -> None:
    rgb = np.full((4, 4, 3), 255, dtype=np.uint8)
    rgb[1, 2] = (0, 0, 0)
    rgb[3, 3] = (255, 0, 0)  # mean 85: occupancy 0.67 > 0.65 (a luminance weighting would say 0.70)
    rgb[2, 0] = (255, 255, 0)  # mean 170: occupancy 0.33: free
    Image.fromarray(rgb).save(tmp_path / "m.png")
    grid = load_grid(write_map(tmp_path, rgb[..., 0], image="m.png"))
    assert not grid.is_free((2.5, 2.5))  # row 1 from the top of 4 -> y in [2, 3)
    assert not grid.is_free((3.5, 0.5))
    assert grid.is_free((0.5, 1.5))


def test_negate_and_thresholds(tmp_path: Path) -> None:
    px = np.array([[0, 128, 255]], dtype=np.uint8)
    plain = load_grid(write_map(tmp_path / "a", px))
    assert [plain.is_free((x, 0.5)) for x in (0.5, 1.5, 2.5)] == [False, True, True]  # 128: 0.498 < 0.65
    strict = load_grid(write_map(tmp_path / "b", px, occupied_thresh=0.4))
    assert [strict.is_free((x, 0.5)) for x in (0.5, 1.5, 2.5)] == [False, False, True]
    negated = load_grid(write_map(tmp_path / "c", px, negate=1))
    assert [negated.is_free((x, 0.5)) for x in (0.5, 1.5, 2.5)] == [True, True, False]


@pytest.mark.parametrize(
    ("yaml_text", "image_bytes", "message"),
    [
        ("image: m.pgm\nresolution: 1\norigin: [0, 0, 0]\n", None, "map image not found"),
        ("image: m.pgm\nresolution: 1\norigin: [0, 0, 0]\n", b"this is no image", "cannot read the map image"),
        ("image: m.pgm\nresolution: 1\norigin: [0, 0, 0]\n", b"P5\n4 4\n255\n\x00\x00", "PGM data too short"),
        ("image: m.pgm\nresolution: fine\norigin: [0, 0, 0]\n", b"P2 1 1 255 0", "resolution: expected a number"),
        ("image: m.pgm\nresolution: 0\norigin: [0, 0, 0]\n", b"P2 1 1 255 0",
         "resolution must be in 0.001..10000 m per cell"),
        ("image: m.pgm\nresolution: 1\norigin: zero\n", b"P2 1 1 255 0", "origin: expected [x, y, yaw]"),
        ("image: m.pgm\nresolution: 1\norigin: [0, 0, 1.57]\n", b"P2 1 1 255 0", "rotated maps"),
        ("image: m.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: maybe\n", b"P2 1 1 255 0", "negate"),
        ("image: 7\nresolution: 1\norigin: [0, 0, 0]\n", b"P2 1 1 255 0", "image: expected the image file name"),
        ("- just\n- a list\n", None, "must be a mapping"),
        ("image: m.pgm\norigin: [0, 0, 0]\n", b"P2 1 1 255 0", "missing key 'resolution'"),
    ],
)
def test_bad_map_files_are_errors_naming_the_file(tmp_path: Path, yaml_text: str, image_bytes: bytes | None,
                                                  message: str) -> None:
    (tmp_path / "m.yaml").write_text(yaml_text)
    if image_bytes is not None:
        (tmp_path / "m.pgm").write_bytes(image_bytes)
    with pytest.raises(ScenarioError) as err:
        load_grid(tmp_path / "m.yaml")
    assert message in str(err.value)
    assert str(tmp_path) in str(err.value)


def test_missing_map_file(tmp_path: Path) -> None:
    with pytest.raises(ScenarioError, match="map file not found"):
        load_grid(tmp_path / "nowhere.yaml")


def test_the_peers_iros_map() -> None:
    if not (PEERS / "maps" / "iros_map_full.yaml").is_file():
        pytest.skip(f"the peers' problem files are not here ({PEERS})")
    grid = load_grid(PEERS / "maps" / "iros_map_full.yaml")
    assert (grid.width, grid.height, grid.resolution) == (424, 311, 0.5)
    assert grid.bounds == (-106.0, -77.75, 106.0, 77.75)
    assert grid.is_free((52.5, -9.25))  # a white cell
    assert grid.is_free((-5.0, 2.75))  # a grey road cell (occupancy 0.5 < 0.8)
    assert not grid.is_free((17.5, 44.75))  # inside a black building
