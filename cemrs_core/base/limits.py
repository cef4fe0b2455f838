"""Every limit cemrs holds input to, in one place (documented in docs/scenario-format.md).

The physical ranges keep every number a planner turns into an integer (time units,
trait amounts scaled to 1e-6) inside 64 bits; the sizes keep a scenario plannable and
a read bounded, so hostile input is refused early, with the numbers, instead of hanging.
The model field types built from them are in ``cemrs_core.base.fields`` (this module loads no
pydantic: the CLI reads these numbers at start-up).
"""

from __future__ import annotations

import re

MIN_SPEED, MAX_SPEED = 1e-3, 1e4  # m/s
MAX_COORD = 1e7  # m, |x| and |y| of every point, bound and corner
MAX_DURATION = 1e7  # s, a task's work
MAX_AMOUNT = 1e9  # a trait amount or requirement
MIN_RESOLUTION, MAX_RESOLUTION = 1e-3, 1e4  # m per cell of a grid map

MAX_ROBOTS = 200
MAX_TASKS = 200
MAX_TRAITS = 100
MAX_ROBOT_TYPES = 200
MAX_OBSTACLES = 10_000
MAX_CORNERS = 10_000  # of one polygon
MAX_PRECEDENCE = MAX_TASKS * (MAX_TASKS - 1) // 2
MAX_NAME = 64  # characters of a name
MAX_QUESTIONS = 100  # of one foil, answered together (checking their orders grows with the square)

MAX_FILE_BYTES = 16 * 2**20  # a scenario, problem, map file or map image
MAX_IMAGE_PIXELS = 25_000_000  # 5000 x 5000 cells
MAX_DEPTH = 32  # nesting of lists and mappings in a YAML or JSON file
MAX_VALUES = 1_000_000  # values in one parsed file, YAML aliases counted each time used
MAX_DIGITS = 30  # of an integer written in a file
MAX_PATH = 4096  # characters of a path

# A number as a user types it (an option's value): ASCII decimal digits, no '1_0', no other
# scripts' digits, no 'nan' or 'inf' (float() takes them all), at most MAX_NUMBER characters.
DECIMAL = re.compile(r"^[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$")
MAX_NUMBER = 40
