format: 1
name: rare-4x7-seed1
traits: [capacity, arm, weld, scan, lift]
map:
  bounds: [0, 0, 3200, 2133]
  obstacles:
  - rect: [251, 251, 264, 293]
  - rect: [255, 1122, 281, 213]
  - rect: [254, 1451, 247, 232]
  - rect: [670, 273, 276, 231]
  - rect: [666, 698, 168, 195]
  - rect: [734, 1068, 207, 210]
  - rect: [659, 1460, 152, 263]
  - rect: [1150, 252, 167, 298]
  - rect: [1148, 669, 194, 231]
  - rect: [1093, 1052, 198, 296]
  - rect: [1089, 1494, 214, 244]
  - rect: [1464, 250, 266, 288]
  - rect: [1457, 655, 281, 219]
  - rect: [1457, 1063, 266, 278]
  - rect: [1507, 1462, 202, 276]
  - rect: [1850, 255, 298, 263]
  - rect: [1882, 1056, 264, 268]
  - rect: [2267, 368, 222, 162]
  - rect: [2303, 1450, 243, 191]
  - rect: [2696, 285, 188, 258]
  - rect: [2706, 726, 220, 182]
robot_types:
  rover:
    speed: 6
    traits: {capacity: 600, arm: 1}
  hauler:
    speed: 4
    traits: {capacity: 2000}
  welder:
    speed: 3
    traits: {weld: 1}
  scanner:
    speed: 8
    traits: {scan: 1}
  crane:
    speed: 2
    traits: {lift: 1}
robots:
- name: welder1
  type: welder
  start: [149, 1029]
- name: scanner1
  type: scanner
  start: [1109, 1896]
- name: crane1
  type: crane
  start: [169, 1029]
- name: rover1
  type: rover
  start: [1129, 1896]
tasks:
- name: T1
  kind: repair
  origin: [1567, 1431]
  duration: 350
  requires: {arm: 1, capacity: 350}
- name: T2
  kind: repair
  origin: [1487, 1877]
  duration: 180
  requires: {arm: 1, capacity: 100}
- name: T3
  kind: girder
  origin: [2169, 1631]
  duration: 450
  requires: {weld: 1, lift: 1}
- name: T4
  kind: survey_lift
  origin: [2650, 677]
  duration: 190
  requires: {scan: 1, lift: 1}
- name: T5
  kind: carry
  origin: [477, 804]
  destination: [115, 1469]
  duration: 150
  requires: {capacity: 500}
- name: T6
  kind: carry
  origin: [1791, 848]
  destination: [2027, 567]
  duration: 130
  requires: {capacity: 600}
- name: T7
  kind: survey_lift
  origin: [1948, 238]
  duration: 410
  requires: {scan: 1, lift: 1}
