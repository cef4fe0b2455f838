format: 1
name: dag-10x20-seed1
traits: [capacity, forklift, arm, sensor]
map:
  bounds: [0, 0, 4500, 3000]
  obstacles:
  - rect: [251, 251, 264, 293]
  - rect: [255, 1122, 281, 213]
  - rect: [254, 1451, 247, 232]
  - rect: [270, 1873, 276, 231]
  - rect: [266, 2298, 168, 195]
  - rect: [734, 268, 207, 210]
  - rect: [659, 660, 152, 263]
  - rect: [750, 1052, 167, 298]
  - rect: [748, 1469, 194, 231]
  - rect: [693, 1852, 198, 296]
  - rect: [689, 2294, 214, 244]
  - rect: [1064, 250, 266, 288]
  - rect: [1057, 655, 281, 219]
  - rect: [1057, 1063, 266, 278]
  - rect: [1107, 1462, 202, 276]
  - rect: [1050, 1855, 298, 263]
  - rect: [1482, 256, 264, 268]
  - rect: [1467, 1168, 222, 162]
  - rect: [1503, 2250, 243, 191]
  - rect: [1896, 285, 188, 258]
  - rect: [1906, 726, 220, 182]
  - rect: [1900, 1920, 156, 222]
  - rect: [1907, 2251, 236, 239]
  - rect: [2328, 260, 218, 288]
  - rect: [2325, 1137, 190, 187]
  - rect: [2256, 1451, 281, 275]
  - rect: [2347, 2280, 172, 206]
  - rect: [2671, 299, 262, 176]
  - rect: [2681, 697, 245, 189]
  - rect: [2724, 1071, 204, 245]
  - rect: [2661, 1472, 226, 248]
  - rect: [2687, 2259, 162, 272]
  - rect: [3064, 371, 282, 179]
  - rect: [3090, 658, 172, 188]
  - rect: [3052, 1075, 289, 265]
  - rect: [3059, 1489, 169, 206]
  - rect: [3064, 1898, 236, 218]
  - rect: [3468, 293, 236, 205]
  - rect: [3455, 677, 172, 166]
  - rect: [3539, 1082, 176, 197]
  - rect: [3565, 1453, 170, 296]
  - rect: [3482, 1872, 255, 264]
  - rect: [3904, 255, 204, 225]
  - rect: [3867, 665, 234, 182]
  - rect: [3955, 1059, 191, 268]
  - rect: [3879, 1460, 269, 229]
  - rect: [3876, 2340, 260, 194]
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
  start: [28, 475]
- name: rover1
  type: rover
  start: [48, 475]
- name: scout1
  type: scout
  start: [68, 475]
- name: loader2
  type: loader
  start: [88, 475]
- name: scout2
  type: scout
  start: [28, 495]
- name: loader3
  type: loader
  start: [48, 495]
- name: rover2
  type: rover
  start: [68, 495]
- name: loader4
  type: loader
  start: [88, 495]
- name: scout3
  type: scout
  start: [28, 515]
- name: rover3
  type: rover
  start: [48, 515]
tasks:
- name: L1-1
  kind: fix
  origin: [2401, 933]
  duration: 250
  requires: {arm: 1}
- name: L1-2
  kind: haul
  origin: [4221, 2875]
  destination: [3794, 2751]
  duration: 110
  requires: {capacity: 1400}
- name: L1-3
  kind: fix
  origin: [1623, 2587]
  duration: 240
  requires: {arm: 1}
- name: L1-4
  kind: fix
  origin: [1551, 1148]
  duration: 120
  requires: {arm: 1}
- name: L1-5
  kind: haul
  origin: [90, 587]
  destination: [349, 929]
  duration: 70
  requires: {capacity: 1100}
- name: L2-1
  kind: lift
  origin: [3359, 2643]
  duration: 290
  requires: {capacity: 1800, forklift: 1}
- name: L2-2
  kind: haul
  origin: [4480, 1165]
  destination: [4246, 849]
  duration: 110
  requires: {capacity: 1300}
- name: L2-3
  kind: fix
  origin: [3415, 1179]
  duration: 120
  requires: {arm: 1}
- name: L2-4
  kind: scan
  origin: [1690, 676]
  duration: 70
  requires: {sensor: 1}
- name: L2-5
  kind: scan
  origin: [3865, 564]
  duration: 150
  requires: {sensor: 1}
- name: L3-1
  kind: haul
  origin: [2423, 239]
  destination: [2258, 460]
  duration: 90
  requires: {capacity: 1300}
- name: L3-2
  kind: lift
  origin: [2501, 116]
  duration: 270
  requires: {capacity: 2200, forklift: 1}
- name: L3-3
  kind: lift
  origin: [3011, 1531]
  duration: 340
  requires: {capacity: 2300, forklift: 1}
- name: L3-4
  kind: haul
  origin: [2415, 996]
  destination: [2356, 728]
  duration: 120
  requires: {capacity: 800}
- name: L3-5
  kind: scan
  origin: [702, 293]
  duration: 60
  requires: {sensor: 1}
- name: L4-1
  kind: scan
  origin: [3638, 2215]
  duration: 60
  requires: {sensor: 1}
- name: L4-2
  kind: lift
  origin: [104, 1093]
  duration: 210
  requires: {capacity: 1700, forklift: 1}
- name: L4-3
  kind: haul
  origin: [3968, 1963]
  destination: [3391, 2308]
  duration: 60
  requires: {capacity: 800}
- name: L4-4
  kind: lift
  origin: [4320, 2251]
  duration: 270
  requires: {capacity: 1200, forklift: 1}
- name: L4-5
  kind: haul
  origin: [3923, 1907]
  destination: [3418, 1331]
  duration: 100
  requires: {capacity: 1500}
precedence:
- [L1-1, L2-1]
- [L1-2, L2-1]
- [L1-4, L2-1]
- [L1-2, L2-2]
- [L1-5, L2-2]
- [L1-2, L2-3]
- [L1-5, L2-3]
- [L1-3, L2-4]
- [L1-4, L2-4]
- [L1-2, L2-5]
- [L2-3, L3-1]
- [L2-3, L3-2]
- [L2-5, L3-2]
- [L2-1, L3-3]
- [L2-2, L3-3]
- [L2-5, L3-3]
- [L1-4, L3-3]
- [L2-2, L3-4]
- [L2-3, L3-4]
- [L2-4, L3-4]
- [L1-5, L3-4]
- [L2-4, L3-5]
- [L1-2, L3-5]
- [L3-1, L4-1]
- [L3-2, L4-1]
- [L3-1, L4-2]
- [L3-3, L4-2]
- [L3-3, L4-3]
- [L3-2, L4-4]
- [L3-5, L4-4]
- [L3-1, L4-5]
