format: 1
name: rare-4x7-seed0
traits: [capacity, arm, weld, scan, lift]
map:
  bounds: [0, 0, 3200, 2133]
  obstacles:
  - rect: [272, 254, 227, 190]
  - rect: [331, 676, 176, 272]
  - rect: [253, 1072, 296, 260]
  - rect: [700, 650, 209, 279]
  - rect: [652, 1157, 277, 176]
  - rect: [716, 1494, 162, 195]
  - rect: [1051, 339, 150, 168]
  - rect: [1136, 672, 188, 242]
  - rect: [1456, 286, 293, 248]
  - rect: [1460, 744, 282, 170]
  - rect: [1490, 1101, 206, 196]
  - rect: [1862, 670, 251, 236]
  - rect: [1907, 1089, 226, 201]
  - rect: [2252, 254, 257, 244]
  - rect: [2332, 1150, 197, 186]
  - rect: [2278, 1465, 251, 200]
  - rect: [2661, 257, 285, 270]
  - rect: [2714, 667, 236, 211]
  - rect: [2701, 1069, 244, 237]
  - rect: [2662, 1563, 284, 180]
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
  start: [170, 783]
- name: scanner1
  type: scanner
  start: [2033, 237]
- name: crane1
  type: crane
  start: [190, 783]
- name: rover1
  type: rover
  start: [2053, 237]
tasks:
- name: T1
  kind: seam
  origin: [636, 1066]
  duration: 470
  requires: {scan: 1, weld: 1}
- name: T2
  kind: carry
  origin: [3169, 1285]
  destination: [3023, 1771]
  duration: 150
  requires: {capacity: 600}
- name: T3
  kind: repair
  origin: [2506, 179]
  duration: 220
  requires: {arm: 1, capacity: 300}
- name: T4
  kind: girder
  origin: [2269, 1959]
  duration: 460
  requires: {weld: 1, lift: 1}
- name: T5
  kind: repair
  origin: [435, 1548]
  duration: 280
  requires: {arm: 1, capacity: 400}
- name: T6
  kind: repair
  origin: [2777, 46]
  duration: 140
  requires: {arm: 1, capacity: 400}
- name: T7
  kind: girder
  origin: [2637, 2028]
  duration: 340
  requires: {weld: 1, lift: 1}
