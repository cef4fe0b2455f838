format: 1
name: rare-4x7-seed2
traits: [capacity, arm, weld, scan, lift]
map:
  bounds: [0, 0, 3200, 2133]
  obstacles:
  - rect: [305, 336, 166, 195]
  - rect: [332, 694, 200, 240]
  - rect: [260, 1089, 282, 158]
  - rect: [277, 1460, 196, 234]
  - rect: [696, 271, 252, 251]
  - rect: [658, 653, 291, 296]
  - rect: [698, 1092, 156, 178]
  - rect: [691, 1463, 254, 284]
  - rect: [1053, 255, 287, 289]
  - rect: [1071, 664, 255, 166]
  - rect: [1093, 1062, 217, 283]
  - rect: [1499, 296, 218, 211]
  - rect: [1467, 659, 221, 280]
  - rect: [1512, 1462, 161, 275]
  - rect: [1893, 302, 245, 201]
  - rect: [1906, 655, 189, 165]
  - rect: [1867, 1124, 237, 218]
  - rect: [2286, 252, 254, 297]
  - rect: [2261, 667, 268, 211]
  - rect: [2310, 1124, 224, 177]
  - rect: [2367, 1573, 164, 153]
  - rect: [2708, 290, 192, 218]
  - rect: [2675, 720, 244, 226]
  - rect: [2776, 1090, 158, 236]
  - rect: [2687, 1451, 232, 295]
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
  start: [3136, 1182]
- name: scanner1
  type: scanner
  start: [321, 104]
- name: crane1
  type: crane
  start: [3156, 1182]
- name: rover1
  type: rover
  start: [341, 104]
tasks:
- name: T1
  kind: carry
  origin: [285, 42]
  destination: [1539, 36]
  duration: 130
  requires: {capacity: 600}
- name: T2
  kind: girder
  origin: [1618, 247]
  duration: 330
  requires: {weld: 1, lift: 1}
- name: T3
  kind: seam
  origin: [3127, 772]
  duration: 310
  requires: {scan: 1, weld: 1}
- name: T4
  kind: carry
  origin: [775, 119]
  destination: [3183, 785]
  duration: 160
  requires: {capacity: 600}
- name: T5
  kind: carry
  origin: [2000, 30]
  destination: [3059, 457]
  duration: 150
  requires: {capacity: 600}
- name: T6
  kind: repair
  origin: [2461, 651]
  duration: 120
  requires: {arm: 1, capacity: 150}
- name: T7
  kind: bridge
  origin: [2153, 1928]
  duration: 260
  requires: {scan: 1, weld: 1, lift: 1}
