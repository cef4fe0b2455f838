format: 1
name: chains-4x7-seed2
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
- name: A1
  kind: haul
  origin: [2492, 638]
  destination: [2195, 980]
  duration: 60
  requires: {capacity: 600}
- name: A2
  kind: lift
  origin: [1839, 408]
  duration: 320
  requires: {capacity: 2500, forklift: 1}
- name: A3
  kind: lift
  origin: [1847, 136]
  duration: 300
  requires: {capacity: 2800, forklift: 1}
- name: A4
  kind: lift
  origin: [1502, 277]
  duration: 350
  requires: {capacity: 1700, forklift: 1}
- name: B1
  kind: fix
  origin: [3183, 785]
  duration: 230
  requires: {arm: 1}
- name: B2
  kind: fix
  origin: [2586, 1430]
  duration: 150
  requires: {arm: 1}
- name: B3
  kind: fix
  origin: [2221, 1581]
  duration: 240
  requires: {arm: 1}
precedence:
- [A1, A2]
- [A2, A3]
- [A3, A4]
- [B1, B2]
- [B2, B3]
