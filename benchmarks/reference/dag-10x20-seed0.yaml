format: 1
name: dag-10x20-seed0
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
- name: L1-1
  kind: haul
  origin: [4263, 2102]
  destination: [4308, 1654]
  duration: 60
  requires: {capacity: 1400}
- name: L1-2
  kind: fix
  origin: [1838, 192]
  duration: 200
  requires: {arm: 1}
- name: L1-3
  kind: haul
  origin: [1936, 948]
  destination: [1706, 1529]
  duration: 70
  requires: {capacity: 1100}
- name: L1-4
  kind: fix
  origin: [1554, 1720]
  duration: 300
  requires: {arm: 1}
- name: L1-5
  kind: haul
  origin: [301, 558]
  destination: [256, 944]
  duration: 70
  requires: {capacity: 1200}
- name: L2-1
  kind: haul
  origin: [2370, 2861]
  destination: [2925, 2802]
  duration: 100
  requires: {capacity: 1400}
- name: L2-2
  kind: lift
  origin: [228, 2137]
  duration: 340
  requires: {capacity: 1700, forklift: 1}
- name: L2-3
  kind: fix
  origin: [3349, 592]
  duration: 260
  requires: {arm: 1}
- name: L2-4
  kind: lift
  origin: [4404, 122]
  duration: 310
  requires: {capacity: 2000, forklift: 1}
- name: L2-5
  kind: scan
  origin: [1444, 2386]
  duration: 80
  requires: {sensor: 1}
- name: L3-1
  kind: haul
  origin: [4129, 1804]
  destination: [4009, 1804]
  duration: 90
  requires: {capacity: 1300}
- name: L3-2
  kind: scan
  origin: [4170, 202]
  duration: 90
  requires: {sensor: 1}
- name: L3-3
  kind: haul
  origin: [1781, 702]
  destination: [1748, 264]
  duration: 110
  requires: {capacity: 1500}
- name: L3-4
  kind: fix
  origin: [330, 2013]
  duration: 240
  requires: {arm: 1}
- name: L3-5
  kind: scan
  origin: [1611, 960]
  duration: 60
  requires: {sensor: 1}
- name: L4-1
  kind: lift
  origin: [267, 1734]
  duration: 350
  requires: {capacity: 2500, forklift: 1}
- name: L4-2
  kind: fix
  origin: [209, 2393]
  duration: 270
  requires: {arm: 1}
- name: L4-3
  kind: haul
  origin: [2289, 982]
  destination: [1829, 965]
  duration: 60
  requires: {capacity: 1000}
- name: L4-4
  kind: haul
  origin: [3181, 909]
  destination: [3528, 1140]
  duration: 80
  requires: {capacity: 1200}
- name: L4-5
  kind: lift
  origin: [519, 2762]
  duration: 280
  requires: {capacity: 1800, forklift: 1}
precedence:
- [L1-1, L2-1]
- [L1-3, L2-1]
- [L1-5, L2-1]
- [L1-3, L2-2]
- [L1-4, L2-2]
- [L1-5, L2-2]
- [L1-1, L2-3]
- [L1-2, L2-3]
- [L1-3, L2-4]
- [L1-4, L2-4]
- [L1-5, L2-4]
- [L1-1, L2-5]
- [L1-4, L2-5]
- [L2-1, L3-1]
- [L2-2, L3-2]
- [L2-1, L3-3]
- [L2-3, L3-3]
- [L2-4, L3-3]
- [L2-1, L3-4]
- [L2-3, L3-5]
- [L2-5, L3-5]
- [L1-4, L3-5]
- [L3-2, L4-1]
- [L3-3, L4-1]
- [L3-5, L4-1]
- [L3-2, L4-2]
- [L3-3, L4-2]
- [L3-4, L4-2]
- [L2-5, L4-2]
- [L3-5, L4-3]
- [L2-4, L4-3]
- [L3-1, L4-4]
- [L3-3, L4-4]
- [L3-5, L4-4]
- [L3-1, L4-5]
- [L3-4, L4-5]
- [L3-5, L4-5]
