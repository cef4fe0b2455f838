format: 1
name: speeds-10x20-seed0
traits: [capacity, arm, sensor]
map:
  bounds: [0, 0, 6000, 4000]
  obstacles:
  - rect: [338, 315, 287, 241]
  - rect: [412, 842, 223, 345]
  - rect: [313, 1338, 375, 329]
  - rect: [374, 2810, 265, 353]
  - rect: [312, 3446, 351, 223]
  - rect: [894, 366, 205, 247]
  - rect: [811, 922, 191, 213]
  - rect: [918, 1338, 239, 307]
  - rect: [818, 2856, 371, 314]
  - rect: [823, 3429, 357, 215]
  - rect: [1360, 374, 261, 249]
  - rect: [1326, 1836, 318, 299]
  - rect: [1382, 2359, 286, 254]
  - rect: [1312, 3316, 326, 309]
  - rect: [1913, 937, 250, 235]
  - rect: [1846, 1329, 318, 254]
  - rect: [1824, 1818, 360, 342]
  - rect: [1892, 2332, 298, 267]
  - rect: [1874, 2834, 309, 300]
  - rect: [1825, 3454, 360, 228]
  - rect: [2345, 417, 311, 210]
  - rect: [2329, 1314, 280, 372]
  - rect: [2313, 1882, 370, 308]
  - rect: [2323, 2833, 349, 334]
  - rect: [2321, 3327, 233, 340]
  - rect: [2854, 362, 333, 325]
  - rect: [2971, 858, 215, 329]
  - rect: [2823, 1836, 212, 354]
  - rect: [2844, 2815, 288, 375]
  - rect: [3425, 427, 252, 234]
  - rect: [3382, 1349, 271, 292]
  - rect: [3316, 2341, 345, 329]
  - rect: [3314, 2810, 367, 327]
  - rect: [3456, 3397, 218, 287]
  - rect: [3870, 312, 284, 350]
  - rect: [3939, 915, 233, 272]
  - rect: [3822, 1344, 335, 239]
  - rect: [3940, 2358, 213, 213]
  - rect: [3831, 2879, 353, 295]
  - rect: [3857, 3366, 276, 245]
  - rect: [4345, 812, 325, 373]
  - rect: [4313, 1376, 234, 303]
  - rect: [4311, 1913, 346, 267]
  - rect: [4371, 2324, 303, 347]
  - rect: [4328, 3319, 209, 259]
  - rect: [4896, 407, 290, 242]
  - rect: [4885, 1311, 197, 355]
  - rect: [4844, 1863, 272, 272]
  - rect: [4996, 2845, 191, 248]
  - rect: [5350, 935, 311, 255]
  - rect: [5358, 1448, 202, 224]
  - rect: [5361, 2317, 290, 373]
  - rect: [5380, 2816, 310, 354]
  - rect: [5318, 3355, 210, 317]
robot_types:
  crawler:
    speed: 1.5
    traits: {capacity: 4000, arm: 1}
  truck:
    speed: 4
    traits: {capacity: 2000, arm: 1}
  van:
    speed: 8
    traits: {capacity: 700, arm: 1}
  bike:
    speed: 13
    traits: {capacity: 150, sensor: 1}
  drone:
    speed: 15
    traits: {sensor: 1}
    aerial: true
robots:
- name: crawler1
  type: crawler
  start: [1845, 368]
- name: van1
  type: van
  start: [3151, 3913]
- name: drone1
  type: drone
  start: [1865, 368]
- name: truck1
  type: truck
  start: [3171, 3913]
- name: truck2
  type: truck
  start: [1885, 368]
- name: drone2
  type: drone
  start: [3191, 3913]
- name: van2
  type: van
  start: [1905, 368]
- name: van3
  type: van
  start: [3211, 3913]
- name: truck3
  type: truck
  start: [1845, 388]
- name: van4
  type: van
  start: [3151, 3933]
tasks:
- name: R1
  kind: rig
  origin: [2684, 41]
  duration: 310
  requires: {arm: 1, capacity: 1000}
- name: I2
  kind: inspect
  origin: [3174, 2357]
  duration: 240
  requires: {sensor: 1}
- name: H3
  kind: haul
  origin: [4030, 2316]
  destination: [2399, 2633]
  duration: 130
  requires: {capacity: 3300}
- name: I4
  kind: inspect
  origin: [3610, 363]
  duration: 70
  requires: {sensor: 1}
- name: R5
  kind: rig
  origin: [1898, 719]
  duration: 350
  requires: {arm: 1, capacity: 600}
- name: H6
  kind: haul
  origin: [4249, 2897]
  destination: [2897, 711]
  duration: 100
  requires: {capacity: 1700}
- name: I7
  kind: inspect
  origin: [1669, 521]
  duration: 170
  requires: {sensor: 1}
- name: H8
  kind: haul
  origin: [5202, 2685]
  destination: [4783, 3929]
  duration: 120
  requires: {capacity: 600}
- name: R9
  kind: rig
  origin: [1914, 461]
  duration: 350
  requires: {arm: 1, capacity: 200}
- name: R10
  kind: rig
  origin: [2763, 2742]
  duration: 370
  requires: {arm: 1, capacity: 400}
- name: R11
  kind: rig
  origin: [4839, 3804]
  duration: 300
  requires: {arm: 1, capacity: 700}
- name: H12
  kind: haul
  origin: [5917, 1031]
  destination: [5890, 167]
  duration: 160
  requires: {capacity: 2500}
- name: I13
  kind: inspect
  origin: [2888, 1762]
  duration: 170
  requires: {sensor: 1}
- name: R14
  kind: rig
  origin: [2914, 3642]
  duration: 400
  requires: {arm: 1, capacity: 200}
- name: I15
  kind: inspect
  origin: [3052, 1308]
  duration: 190
  requires: {sensor: 1}
- name: I16
  kind: inspect
  origin: [5949, 480]
  duration: 150
  requires: {sensor: 1}
- name: H17
  kind: haul
  origin: [99, 3498]
  destination: [2520, 1257]
  duration: 160
  requires: {capacity: 2600}
- name: I18
  kind: inspect
  origin: [5760, 3188]
  duration: 190
  requires: {sensor: 1}
- name: I19
  kind: inspect
  origin: [1360, 1651]
  duration: 120
  requires: {sensor: 1}
- name: H20
  kind: haul
  origin: [1063, 17]
  destination: [1067, 2147]
  duration: 80
  requires: {capacity: 900}
