format: 1
name: rare-10x20-seed0
traits: [capacity, arm, weld, scan, lift]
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
  start: [522, 45]
- name: welder2
  type: welder
  start: [1172, 1953]
- name: scanner1
  type: scanner
  start: [542, 45]
- name: scanner2
  type: scanner
  start: [1192, 1953]
- name: crane1
  type: crane
  start: [562, 45]
- name: crane2
  type: crane
  start: [1212, 1953]
- name: rover1
  type: rover
  start: [582, 45]
- name: rover2
  type: rover
  start: [1232, 1953]
- name: hauler1
  type: hauler
  start: [522, 65]
- name: rover3
  type: rover
  start: [1172, 1973]
tasks:
- name: T1
  kind: girder
  origin: [3482, 39]
  duration: 270
  requires: {weld: 1, lift: 1}
- name: T2
  kind: repair
  origin: [2295, 2578]
  duration: 160
  requires: {arm: 1, capacity: 250}
- name: T3
  kind: bridge
  origin: [2856, 1038]
  duration: 400
  requires: {scan: 1, weld: 1, lift: 1}
- name: T4
  kind: survey_lift
  origin: [1427, 205]
  duration: 230
  requires: {scan: 1, lift: 1}
- name: T5
  kind: repair
  origin: [1239, 1998]
  duration: 260
  requires: {arm: 1, capacity: 400}
- name: T6
  kind: survey_lift
  origin: [4315, 2237]
  duration: 480
  requires: {scan: 1, lift: 1}
- name: T7
  kind: repair
  origin: [1120, 1686]
  duration: 150
  requires: {arm: 1, capacity: 50}
- name: T8
  kind: bridge
  origin: [762, 2036]
  duration: 300
  requires: {scan: 1, weld: 1, lift: 1}
- name: T9
  kind: repair
  origin: [2596, 1682]
  duration: 300
  requires: {arm: 1, capacity: 100}
- name: T10
  kind: carry
  origin: [3376, 1570]
  destination: [2363, 2931]
  duration: 60
  requires: {capacity: 1100}
- name: T11
  kind: survey_lift
  origin: [2014, 35]
  duration: 400
  requires: {scan: 1, lift: 1}
- name: T12
  kind: seam
  origin: [4387, 1586]
  duration: 360
  requires: {scan: 1, weld: 1}
- name: T13
  kind: repair
  origin: [3584, 572]
  duration: 260
  requires: {arm: 1, capacity: 100}
- name: T14
  kind: repair
  origin: [2962, 1731]
  duration: 340
  requires: {arm: 1, capacity: 400}
- name: T15
  kind: carry
  origin: [407, 230]
  destination: [2496, 2225]
  duration: 100
  requires: {capacity: 500}
- name: T16
  kind: carry
  origin: [3055, 1168]
  destination: [3185, 2171]
  duration: 90
  requires: {capacity: 300}
- name: T17
  kind: carry
  origin: [4393, 2609]
  destination: [2696, 2725]
  duration: 70
  requires: {capacity: 1500}
- name: T18
  kind: carry
  origin: [4150, 2733]
  destination: [2669, 234]
  duration: 70
  requires: {capacity: 300}
- name: T19
  kind: survey_lift
  origin: [958, 2595]
  duration: 480
  requires: {scan: 1, lift: 1}
- name: T20
  kind: survey_lift
  origin: [2235, 134]
  duration: 230
  requires: {scan: 1, lift: 1}
