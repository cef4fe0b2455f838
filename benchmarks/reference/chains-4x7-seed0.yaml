format: 1
name: chains-4x7-seed0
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
- name: A1
  kind: haul
  origin: [1632, 1338]
  destination: [1601, 1884]
  duration: 70
  requires: {capacity: 1000}
- name: A2
  kind: scan
  origin: [1001, 1233]
  duration: 100
  requires: {sensor: 1}
- name: A3
  kind: fix
  origin: [1695, 1378]
  duration: 300
  requires: {arm: 1}
- name: A4
  kind: fix
  origin: [2164, 1739]
  duration: 190
  requires: {arm: 1}
- name: B1
  kind: scan
  origin: [2506, 179]
  duration: 110
  requires: {sensor: 1}
- name: B2
  kind: haul
  origin: [2839, 630]
  destination: [2413, 168]
  duration: 60
  requires: {capacity: 1300}
- name: B3
  kind: haul
  origin: [3153, 1235]
  destination: [3103, 652]
  duration: 60
  requires: {capacity: 1400}
precedence:
- [A1, A2]
- [A2, A3]
- [A3, A4]
- [B1, B2]
- [B2, B3]
