"""What the page is sent about a session: D as the operator may see it, S, the edit log.

Truth stays on the server: no view below reads ``Workspace.truth`` beyond whether there is
one (study mode), so a participant's browser never holds D*.
"""

from __future__ import annotations

import io
from typing import Any

import numpy as np

from cemrs_console.workspace import Workspace
from cemrs_core.plugin import Domain, Map, describe_cause_in


def map_view(world: Map) -> dict[str, Any]:
    """Bounds and obstacles (polygons, rectangles as their corners), or the grid's size."""
    out: dict[str, Any] = {"kind": world.kind, "bounds": list(world.bounds),
                           "obstacles": [[list(p) for p in poly] for poly in world.polygons]}
    grid = world.occupancy
    if grid is not None:
        out["grid"] = {"width": grid.width, "height": grid.height, "resolution": grid.resolution}
    return out


def domain_view(d: Domain) -> dict[str, Any]:
    """D: traits, each type's speed and trait vector, robots, tasks with their requirement
    vectors (in the order of ``traits``), the task network and the map."""
    return {
        "name": d.name,
        "traits": list(d.traits),
        "robot_types": {name: {"speed": rt.speed, "traits": d.type_vector(name), "aerial": rt.aerial}
                        for name, rt in d.robot_types.items()},
        "robots": [{"name": r.name, "type": r.type, "start": list(r.start)} for r in d.robots],
        "tasks": [{"name": t.name, "kind": t.kind, "origin": list(t.origin),
                   "destination": list(t.destination) if t.destination is not None else None,
                   "duration": t.duration, "requires": [float(t.requires.get(u, 0.0)) for u in d.traits]}
                  for t in d.tasks],
        "precedence": [list(p) for p in d.precedence],
        "map": map_view(d.map),
    }


def grid_png(world: Map) -> bytes | None:
    """The occupancy grid as a grey PNG, row 0 at the top as in the map file."""
    grid = world.occupancy
    if grid is None:
        return None
    from PIL import Image

    pixels = np.where(grid.occupied, 60, 250).astype(np.uint8)
    out = io.BytesIO()
    Image.fromarray(pixels, mode="L").save(out, format="PNG", optimize=True)
    return out.getvalue()


def state(ws: Workspace, target: str, diagnose: bool) -> dict[str, Any]:
    """Everything a tab needs to draw a session; ``version`` tells tabs sharing it apart."""
    with ws.lock:
        plan = ws.plan_doc() if ws.system is not None else None
        causes = [describe_cause_in(ws.domain, c) for c in ws.system.causes] if ws.system is not None else []
        return {
            "id": ws.id,
            "version": ws.version,
            "scenario": ws.row.scenario,
            "label": ws.row.label,
            "created": ws.row.created,
            "choices": ws.choices.to_json(),
            "domain": domain_view(ws.domain),
            "plan": plan,
            "causes": causes,
            "stale": ws.stale,
            "revision": ws.revision,
            "solution_id": ws.solution_id,
            "adopted": ws.adopted,
            "edits": {"done": [e.to_json() for e in ws.done], "undone": [e.to_json() for e in reversed(ws.undone)]},
            "history": list(ws.history),
            "study": ({"assessed": ws.assessed, "finished": ws.finished} if ws.study else None),
            "save": {"target": target, "saved": target in ws.saved_to, "allowed": not ws.study},
            "diagnose": {"available": diagnose and not ws.study, "last": ws.diagnosis},
        }
