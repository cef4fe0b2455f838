"""Every class of hostile input issue 14 found, as a regression example.

A case builds its files in a folder and returns the command line, whether cemrs must
refuse it, and the words the one error line must hold (the entry it names).
"""

from __future__ import annotations

import copy
import json
import os
import struct
import zlib
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

TINY: dict[str, Any] = {
    "format": 1,
    "name": "tiny",
    "traits": ["capacity", "arm"],
    "map": {"bounds": [0, 0, 100, 100], "obstacles": [{"rect": [40, 40, 20, 20]}]},
    "robot_types": {
        "truck": {"speed": 2, "traits": {"capacity": 10}},
        "arm": {"speed": 4, "traits": {"arm": 1}},
    },
    "robots": [
        {"name": "truck1", "type": "truck", "start": [5, 5]},
        {"name": "arm1", "type": "arm", "start": [5, 10]},
    ],
    "tasks": [
        {"name": "A", "kind": "lift", "origin": [20, 20], "destination": [80, 20], "duration": 10,
         "requires": {"capacity": 5}},
        {"name": "B", "kind": "fix", "origin": [80, 80], "duration": 5, "requires": {"arm": 1}},
    ],
    "precedence": [["A", "B"]],
}


@dataclass(frozen=True)
class Run:
    args: list[str]
    must_refuse: bool = True
    names: tuple[str, ...] = ()
    subprocess: bool = False  # FIFOs and devices: a hang must not take the tests with it
    timeout: float = 120.0  # generous: a loaded machine is slow, a hang is endless


@dataclass(frozen=True)
class Case:
    cls: str  # the class: accepted, words, hangs, reasons, shape
    name: str
    build: Callable[[Path], Run]


def tiny() -> dict[str, Any]:
    return copy.deepcopy(TINY)


def write(folder: Path, doc: Any, name: str = "s.yaml") -> Path:
    path = folder / name
    path.write_text(json.dumps(doc) if name.endswith(".json") else yaml.safe_dump(doc, sort_keys=False))
    return path


def edited(change: Callable[[dict[str, Any]], None], *names: str) -> Callable[[Path], Run]:
    def build(folder: Path) -> Run:
        doc = tiny()
        change(doc)
        return Run(["plan", str(write(folder, doc))], names=names)
    return build


def text_file(text: str, *names: str, suffix: str = ".yaml", refuse: bool = True) -> Callable[[Path], Run]:
    def build(folder: Path) -> Run:
        path = folder / f"s{suffix}"
        path.write_text(text)
        return Run(["plan", str(path)], must_refuse=refuse, names=names)
    return build


def args_only(*args: str, names: tuple[str, ...] = (), refuse: bool = True) -> Callable[[Path], Run]:
    return lambda folder: Run(list(args), must_refuse=refuse, names=names)


def _set(path: str, value: Any) -> Callable[[dict[str, Any]], None]:
    def change(doc: dict[str, Any]) -> None:
        node: Any = doc
        keys = [int(k) if k.isdigit() else k for k in path.split(".")]
        for k in keys[:-1]:
            node = node[k]
        node[keys[-1]] = value
    return change


def _all_durations(value: float) -> Callable[[dict[str, Any]], None]:
    def change(doc: dict[str, Any]) -> None:
        for task in doc["tasks"]:
            task["duration"] = value
    return change


def _png(width: int, height: int) -> bytes:
    """A PNG header claiming width x height pixels (Pillow checks the size on open)."""
    def chunk(kind: bytes, data: bytes) -> bytes:
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    ihdr = struct.pack(">IIBBBBB", width, height, 1, 0, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(b"")) + chunk(b"IEND", b"")


def _grid_scenario(folder: Path, image: str, image_bytes: bytes | None) -> Path:
    if image_bytes is not None:
        (folder / image).write_bytes(image_bytes)
    (folder / "m.yaml").write_text(f"image: {image}\nresolution: 1.0\norigin: [0, 0, 0]\n")
    doc = tiny()
    doc["map"] = {"grid": "m.yaml"}
    return write(folder, doc)


def _bomb(folder: Path) -> Run:
    return Run(["plan", str(_grid_scenario(folder, "big.png", _png(60000, 60000)))], names=("big.png",))


def _fifo(role: str) -> Callable[[Path], Run]:
    def build(folder: Path) -> Run:
        if role == "scenario":
            os.mkfifo(folder / "s.yaml")
            return Run(["plan", str(folder / "s.yaml")], names=("s.yaml",), subprocess=True, timeout=90)
        if role == "grid":
            os.mkfifo(folder / "m.yaml")
            doc = tiny()
            doc["map"] = {"grid": "m.yaml"}
            return Run(["plan", str(write(folder, doc))], names=("m.yaml",), subprocess=True, timeout=90)
        os.mkfifo(folder / "img.pgm")
        return Run(["plan", str(_grid_scenario(folder, "img.pgm", None))], names=("img.pgm",),
                   subprocess=True, timeout=90)
    return build


def _device(folder: Path) -> Run:
    os.symlink("/dev/zero", folder / "zero.yaml")
    return Run(["plan", str(folder / "zero.yaml")], names=("zero.yaml",), subprocess=True, timeout=90)


def _many(robots: int, tasks: int) -> Callable[[Path], Run]:
    def build(folder: Path) -> Run:
        doc = tiny()
        doc["robots"] = [{"name": f"r{i}", "type": "truck", "start": [5, 5]} for i in range(robots)]
        doc["tasks"] = [{"name": f"t{i}", "origin": [20, 20], "requires": {"capacity": 1}} for i in range(tasks)]
        doc["precedence"] = []
        return Run(["plan", str(write(folder, doc))], names=("robots" if robots > 200 else "tasks",))
    return build


def _itags_far(folder: Path) -> Run:
    problem = {
        "species": [{"name": "Rover", "traits": [1], "speed": 2.0, "mp_index": 0}],
        "motion_planners": [{"environment_parameters": {"configuration_type": "graph", "graph_type": "euclidean",
                                                     "is_complete": True, "graph_filepath": "/maps/g.json"},
                             "config_type": "CompleteSampledEuclideanGraphMotionPlanner"}],
        "robots": [{"name": "rover0", "species": "Rover", "initial_configuration": {"x": 1e308, "y": 1.0}}],
        "tasks": [{"name": "lift", "duration": 1, "desired_traits": [1],
                   "initial_configuration": {"x": 3.0, "y": 3.0}, "terminal_configuration": {"x": 3.0, "y": 3.0}}],
    }
    path = folder / "p.json"
    path.write_text(json.dumps(problem))
    return Run(["plan", str(path)], names=("robots[0]",))


def _import_to(target: str) -> Callable[[Path], Run]:
    def build(folder: Path) -> Run:
        _itags_far(folder)
        problem = json.loads((folder / "p.json").read_text())
        problem["robots"][0]["initial_configuration"]["x"] = 1.0
        (folder / "p.json").write_text(json.dumps(problem))
        (folder / "adir").mkdir()
        return Run(["import-itags", str(folder / "p.json"), "-o", str(folder / target)], names=(target,))
    return build


def _deep(opening: str, closing: str, suffix: str) -> Callable[[Path], Run]:
    return text_file(opening * 100_000 + closing * 100_000, "nest", suffix=suffix)


def _contradiction(folder: Path) -> Run:
    return Run(["explain", "sar-1", "--foil", "dumptruck1 -> D1", "--foil", "dumptruck1 -/-> D1"],
               names=("dumptruck1 -> D1", "dumptruck1 -/-> D1"))


TINY_YAML = yaml.safe_dump(TINY, sort_keys=False)
DUP_TASKS = TINY_YAML + "tasks:\n- {name: A, origin: [20, 20]}\n"

CASES: list[Case] = [
    # Nonsense accepted.
    Case("accepted", "speed: yes", edited(_set("robot_types.truck.speed", True), "speed")),
    Case("accepted", "capacity: true", edited(_set("robot_types.truck.traits.capacity", True), "capacity")),
    Case("accepted", "duration: true", edited(_set("tasks.0.duration", True), "duration")),
    Case("accepted", "format: true", edited(_set("format", True), "format")),
    Case("accepted", "bounds of booleans", edited(_set("map.bounds", [True, True, 100, 100]), "bounds")),
    Case("accepted", "point [true, false]", edited(_set("robots.0.start", [True, False]), "start")),
    Case("accepted", 'aerial: "no"', edited(_set("robot_types.arm.aerial", "no"), "aerial")),
    Case("accepted", "NaN obstacle", edited(_set("map.obstacles", [{"rect": [float("nan"), 40, 20, 20]}]), "rect")),
    Case("accepted", "inf obstacle", edited(_set("map.obstacles", [{"polygon": [[0, 0], [float("inf"), 0], [5, 5]]}]),
                                              "polygon")),
    Case("accepted", "duplicate YAML key", text_file(DUP_TASKS, "tasks", "line")),
    Case("accepted", "duplicate JSON key", text_file('{"format": 1, "format": 1}', "format", "line", suffix=".json")),
    Case("accepted", "non-Latin digits", edited(_set("robot_types.truck.speed", "\u0663"), "speed")),
    Case("accepted", "numeric string", edited(_set("robot_types.truck.speed", "2"), "speed")),
    Case("accepted", "1_0", text_file(yaml.safe_dump(TINY, sort_keys=False).replace("speed: 2", "speed: 1_0"),
                                      "1_0")),
    Case("accepted", "-Z nan", args_only("explain", "sar-1", "--foil", "ambulance1 -> D1", "-Z", "nan",
                                          names=("nan",))),
    Case("accepted", "--template-dir ''", args_only("--template-dir", "", "plan", "sar-1", names=("template",))),
    Case("accepted", "ITAGS robot at x=1e308", _itags_far),
    Case("accepted", "a foil of 101 questions", args_only(
        "explain", "sar-1", *[a for _ in range(101) for a in ("--foil", "dumptruck1 -> D1")],
        names=("101 questions", "at most 100"))),
    # Python's words instead of ours.
    Case("words", "speed 1e-308", edited(_set("robot_types.truck.speed", 1e-308), "speed")),
    Case("words", "duration 1e308", edited(_set("tasks.0.duration", 1e308), "duration")),
    Case("words", "trait 1e308", edited(_set("robot_types.truck.traits.capacity", 1e308), "capacity")),
    Case("words", "bounds 1e308", edited(_set("map.bounds", [-1e308, -1e308, 1e308, 1e308]), "bounds")),
    Case("words", "!!float abc", text_file(TINY_YAML.replace("speed: 2", "speed: !!float abc"), "line")),
    Case("words", "deep JSON", _deep("[", "]", ".json")),
    Case("words", "5001-digit integer", text_file(yaml.safe_dump(TINY, sort_keys=False).replace(
        "speed: 2", "speed: " + "9" * 5001), "line 20", "at most 30 digits")),
    # make fuzz found it: a 40-digit integer named its line but not its entry
    Case("words", "40-digit integer", edited(_set("robot_types.truck.speed", 10**40), "robot_types.truck.speed",
                                             "at most 30 digits")),
    Case("words", "40-digit integer in JSON", text_file(json.dumps(TINY, indent=1).replace(
        '"speed": 2', '"speed": ' + "9" * 40), "line", "key 'speed'", "at most 30", suffix=".json")),
    Case("words", "image bomb", _bomb),
    Case("words", "5000-character name", edited(_set("robots.0.name", "r" * 5000), "name")),
    Case("words", "over-long path", args_only("plan", "/tmp/" + "x" * 5000 + ".yaml", names=("long",))),
    Case("words", "-o into a missing folder", _import_to("missing/x.yaml")),
    Case("words", "-o onto a directory", _import_to("adir")),
    Case("words", "exact resolution=1e-300", args_only("--planner", "exact", "--planner-opt", "resolution=1e-300",
                                                       "plan", "sar-1", names=("resolution",))),
    # Hangs.
    Case("hangs", "FIFO scenario", _fifo("scenario")),
    Case("hangs", "FIFO grid map", _fifo("grid")),
    Case("hangs", "FIFO map image", _fifo("image")),
    Case("hangs", "/dev/zero", _device),
    Case("hangs", "2000 robots", _many(2000, 2)),
    Case("hangs", "300 tasks", _many(2, 300)),
    # Reasons missing.
    Case("reasons", "w_apr=inf", args_only("--planner-opt", "w_apr=inf", "plan", "sar-1", names=("w_apr",))),
    Case("reasons", "durations 1e308", edited(_all_durations(1e308), "duration")),
    Case("reasons", "contradictory foils", _contradiction),
    # Shape.
    Case("shape", "unknown option", args_only("plan", "sar-1", "--bogus", names=("--bogus",))),
    Case("shape", "missing argument", args_only("plan", names=("SCENARIO",))),
    Case("shape", "--foil --debug", lambda folder: Run(["explain", "sar-1", "--foil", "--debug"], names=("--debug",),
                                                       subprocess=True, timeout=90)),
]
