format: 1
name: dag-4x7-seed0
traits: [capacity, forklift, arm, sensor]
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
  loader:
    speed: 4
    traits: {capacity: 3000, forklift: 1}
  rover:
    speed: 7
    traits: {capacity: 800, arm: 1}
  scout:
    speed: 10
    traits: {arm: 1, sensor: 1}
robots:
- name: loader1
  type: loader
  start: [515, 70]
- name: rover1
  type: rover
  start: [535, 70]
- name: scout1
  type: scout
  start: [555, 70]
- name: rover2
  type: rover
  start: [575, 70]
tasks:
- name: L1-1
  kind: haul
  origin: [1632, 1338]
  destination: [1601, 1884]
  duration: 70
  requires: {capacity: 1000}
- name: L1-2
  kind: scan
  origin: [173, 909]
  duration: 100
  requires: {sensor: 1}
- name: L1-3
  kind: fix
  origin: [3169, 1285]
  duration: 300
  requires: {arm: 1}
- name: L2-1
  kind: fix
  origin: [1307, 1061]
  duration: 160
  requires: {arm: 1}
- name: L2-2
  kind: lift
  origin: [2945, 1975]
  duration: 220
  requires: {capacity: 2300, forklift: 1}
- name: L3-1
  kind: haul
  origin: [62, 266]
  destination: [574, 720]
  duration: 120
  requires: {capacity: 900}
- name: L3-2
  kind: fix
  origin: [3098, 822]
  duration: 270
  requires: {arm: 1}
precedence:
- [L1-1, L2-1]
- [L1-2, L2-1]
- [L1-3, L2-1]
- [L1-1, L2-2]
- [L1-2, L2-2]
- [L1-3, L2-2]
- [L2-2, L3-1]
- [L2-1, L3-2]
