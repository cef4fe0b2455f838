format: 1
name: chains-10x20-seed0
traits: [capacity, forklift, arm, sensor]
map:
  bounds: [0, 0, 4500, 3000]
  obstacles:
  - rect: [272, 254, 227, 190]
  - rect: [331, 676, 176, 272]
  - rect: [253, 1072, 296, 260]
  - rect: [300, 2250, 209, 279]
  - rect: [652, 357, 277, 176]
  - rect: [716, 694, 162, 195]
  - rect: [651, 1139, 150, 168]
  - rect: [736, 1472, 188, 242]
  - rect: [1056, 286, 293, 248]
  - rect: [1060, 744, 282, 170]
  - rect: [1090, 1101, 206, 196]
  - rect: [1062, 2270, 251, 236]
  - rect: [1507, 289, 226, 201]
  - rect: [1452, 1054, 257, 244]
  - rect: [1532, 1950, 197, 186]
  - rect: [1478, 2265, 251, 200]
  - rect: [1861, 257, 285, 270]
  - rect: [1914, 667, 236, 211]
  - rect: [1901, 1069, 244, 237]
  - rect: [1862, 1563, 284, 180]
  - rect: [1878, 1935, 246, 165]
  - rect: [2265, 253, 221, 294]
  - rect: [2253, 707, 292, 243]
  - rect: [2260, 1468, 276, 264]
  - rect: [2259, 1863, 184, 268]
  - rect: [2285, 2291, 263, 257]
  - rect: [2778, 288, 169, 260]
  - rect: [2660, 1070, 168, 280]
  - rect: [2676, 1854, 228, 296]
  - rect: [3141, 343, 199, 185]
  - rect: [3107, 1080, 214, 231]
  - rect: [3055, 1875, 272, 260]
  - rect: [3053, 2250, 290, 258]
  - rect: [3565, 318, 172, 227]
  - rect: [3498, 651, 224, 277]
  - rect: [3552, 1134, 184, 214]
  - rect: [3460, 1477, 264, 189]
  - rect: [3553, 2288, 168, 168]
  - rect: [3866, 305, 279, 233]
  - rect: [3887, 694, 218, 193]
  - rect: [3878, 1452, 257, 294]
  - rect: [3853, 1902, 184, 239]
  - rect: [3851, 2331, 273, 211]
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
  start: [303, 495]
- name: rover1
  type: rover
  start: [323, 495]
- name: scout1
  type: scout
  start: [343, 495]
- name: loader2
  type: loader
  start: [363, 495]
- name: scout2
  type: scout
  start: [303, 515]
- name: rover2
  type: rover
  start: [323, 515]
- name: scout3
  type: scout
  start: [343, 515]
- name: loader3
  type: loader
  start: [363, 515]
- name: rover3
  type: rover
  start: [303, 535]
- name: loader4
  type: loader
  start: [323, 535]
tasks:
- name: A1
  kind: haul
  origin: [4263, 2102]
  destination: [4308, 1654]
  duration: 60
  requires: {capacity: 1400}
- name: A2
  kind: haul
  origin: [4016, 2770]
  destination: [3424, 2421]
  duration: 120
  requires: {capacity: 800}
- name: A3
  kind: haul
  origin: [3912, 2859]
  destination: [3504, 2629]
  duration: 100
  requires: {capacity: 900}
- name: A4
  kind: fix
  origin: [3942, 2980]
  duration: 130
  requires: {arm: 1}
- name: A5
  kind: haul
  origin: [3469, 2471]
  destination: [3925, 2176]
  duration: 100
  requires: {capacity: 1100}
- name: A6
  kind: haul
  origin: [4065, 2938]
  destination: [4228, 2982]
  duration: 70
  requires: {capacity: 1100}
- name: A7
  kind: scan
  origin: [3523, 2316]
  duration: 140
  requires: {sensor: 1}
- name: B1
  kind: haul
  origin: [3056, 1190]
  destination: [3351, 823]
  duration: 110
  requires: {capacity: 1100}
- name: B2
  kind: lift
  origin: [3409, 1223]
  duration: 310
  requires: {capacity: 2800, forklift: 1}
- name: B3
  kind: scan
  origin: [3747, 1893]
  duration: 180
  requires: {sensor: 1}
- name: B4
  kind: scan
  origin: [3494, 2311]
  duration: 80
  requires: {sensor: 1}
- name: B5
  kind: scan
  origin: [3606, 1879]
  duration: 170
  requires: {sensor: 1}
- name: B6
  kind: lift
  origin: [3749, 2418]
  duration: 400
  requires: {capacity: 1900, forklift: 1}
- name: B7
  kind: lift
  origin: [3749, 2421]
  duration: 350
  requires: {capacity: 2200, forklift: 1}
- name: C1
  kind: scan
  origin: [1750, 2776]
  duration: 60
  requires: {sensor: 1}
- name: C2
  kind: fix
  origin: [1429, 2155]
  duration: 300
  requires: {arm: 1}
- name: C3
  kind: haul
  origin: [1952, 1778]
  destination: [1919, 1340]
  duration: 110
  requires: {capacity: 1500}
- name: C4
  kind: lift
  origin: [1430, 1909]
  duration: 210
  requires: {capacity: 1400, forklift: 1}
- name: C5
  kind: fix
  origin: [1947, 2151]
  duration: 240
  requires: {arm: 1}
- name: C6
  kind: scan
  origin: [1303, 1680]
  duration: 100
  requires: {sensor: 1}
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
