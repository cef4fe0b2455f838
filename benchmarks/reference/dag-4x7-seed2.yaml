format: 1
name: dag-4x7-seed2
traits: [capacity, forklift, arm, sensor]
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
  start: [91, 37]
- name: rover1
  type: rover
  start: [111, 37]
- name: scout1
  type: scout
  start: [131, 37]
- name: rover2
  type: rover
  start: [151, 37]
tasks:
- name: L1-1
  kind: haul
  origin: [2492, 638]
  destination: [2195, 980]
  duration: 60
  requires: {capacity: 600}
- name: L1-2
  kind: lift
  origin: [123, 639]
  duration: 320
  requires: {capacity: 2500, forklift: 1}
- name: L1-3
  kind: lift
  origin: [1618, 247]
  duration: 300
  requires: {capacity: 2800, forklift: 1}
- name: L2-1
  kind: fix
  origin: [1156, 953]
  duration: 160
  requires: {arm: 1}
- name: L2-2
  kind: fix
  origin: [1250, 2117]
  duration: 180
  requires: {arm: 1}
- name: L3-1
  kind: fix
  origin: [3059, 457]
  duration: 260
  requires: {arm: 1}
- name: L3-2
  kind: haul
  origin: [2153, 1928]
  destination: [1900, 1374]
  duration: 100
  requires: {capacity: 800}
precedence:
- [L1-3, L2-1]
- [L1-1, L2-2]
- [L1-3, L2-2]
- [L2-1, L3-1]
- [L1-2, L3-1]
- [L2-1, L3-2]
- [L2-2, L3-2]
- [L1-3, L3-2]
