format: 1
name: chains-10x20-seed1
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
- name: A1
  kind: fix
  origin: [2401, 933]
  duration: 250
  requires: {arm: 1}
- name: A2
  kind: haul
  origin: [3019, 1582]
  destination: [2660, 1788]
  duration: 110
  requires: {capacity: 1400}
- name: A3
  kind: fix
  origin: [2823, 2095]
  duration: 240
  requires: {arm: 1}
- name: A4
  kind: fix
  origin: [2604, 1929]
  duration: 120
  requires: {arm: 1}
- name: A5
  kind: haul
  origin: [1927, 1498]
  destination: [1919, 1833]
  duration: 70
  requires: {capacity: 1100}
- name: A6
  kind: lift
  origin: [2275, 2037]
  duration: 290
  requires: {capacity: 1800, forklift: 1}
- name: A7
  kind: fix
  origin: [2842, 1872]
  duration: 120
  requires: {arm: 1}
- name: B1
  kind: fix
  origin: [1977, 2982]
  duration: 160
  requires: {arm: 1}
- name: B2
  kind: fix
  origin: [2406, 2786]
  duration: 230
  requires: {arm: 1}
- name: B3
  kind: lift
  origin: [3036, 2769]
  duration: 220
  requires: {capacity: 1800, forklift: 1}
- name: B4
  kind: fix
  origin: [2980, 2409]
  duration: 270
  requires: {arm: 1}
- name: B5
  kind: scan
  origin: [2458, 2187]
  duration: 80
  requires: {sensor: 1}
- name: B6
  kind: scan
  origin: [2719, 2596]
  duration: 90
  requires: {sensor: 1}
- name: B7
  kind: fix
  origin: [3045, 1992]
  duration: 230
  requires: {arm: 1}
- name: C1
  kind: haul
  origin: [2423, 239]
  destination: [2258, 460]
  duration: 90
  requires: {capacity: 1300}
- name: C2
  kind: scan
  origin: [1820, 505]
  duration: 130
  requires: {sensor: 1}
- name: C3
  kind: scan
  origin: [1381, 432]
  duration: 140
  requires: {sensor: 1}
- name: C4
  kind: haul
  origin: [1506, 193]
  destination: [1878, 136]
  duration: 100
  requires: {capacity: 1100}
- name: C5
  kind: scan
  origin: [1839, 142]
  duration: 180
  requires: {sensor: 1}
- name: C6
  kind: lift
  origin: [1326, 28]
  duration: 200
  requires: {capacity: 2400, forklift: 1}
precedence:
- [A1, A2]
- [A2, A3]
- [A3, A4]
- [A4, A5]
- [A5, A6]
- [A6, A7]
- [B1, B2]
- [B2, B3]
- [B3, B4]
- [B4, B5]
- [B5, B6]
- [B6, B7]
- [C1, C2]
- [C2, C3]
- [C3, C4]
- [C4, C5]
- [C5, C6]
