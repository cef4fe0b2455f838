format: 1
name: rare-10x20-seed1
traits: [capacity, arm, weld, scan, lift]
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
  start: [4222, 704]
- name: welder2
  type: welder
  start: [433, 2513]
- name: scanner1
  type: scanner
  start: [4242, 704]
- name: scanner2
  type: scanner
  start: [453, 2513]
- name: crane1
  type: crane
  start: [4262, 704]
- name: crane2
  type: crane
  start: [473, 2513]
- name: rover1
  type: rover
  start: [4282, 704]
- name: rover2
  type: rover
  start: [493, 2513]
- name: hauler1
  type: hauler
  start: [4222, 724]
- name: rover3
  type: rover
  start: [433, 2533]
tasks:
- name: T1
  kind: seam
  origin: [2267, 77]
  duration: 180
  requires: {scan: 1, weld: 1}
- name: T2
  kind: girder
  origin: [2696, 2900]
  duration: 330
  requires: {weld: 1, lift: 1}
- name: T3
  kind: carry
  origin: [3359, 2643]
  destination: [1994, 1381]
  duration: 170
  requires: {capacity: 800}
- name: T4
  kind: repair
  origin: [91, 2358]
  duration: 190
  requires: {arm: 1, capacity: 200}
- name: T5
  kind: repair
  origin: [3810, 653]
  duration: 270
  requires: {arm: 1, capacity: 300}
- name: T6
  kind: girder
  origin: [1636, 2835]
  duration: 410
  requires: {weld: 1, lift: 1}
- name: T7
  kind: carry
  origin: [591, 1342]
  destination: [4414, 1432]
  duration: 160
  requires: {capacity: 400}
- name: T8
  kind: repair
  origin: [1690, 676]
  duration: 150
  requires: {arm: 1, capacity: 200}
- name: T9
  kind: repair
  origin: [3081, 2366]
  duration: 190
  requires: {arm: 1, capacity: 350}
- name: T10
  kind: repair
  origin: [841, 2190]
  duration: 180
  requires: {arm: 1, capacity: 150}
- name: T11
  kind: repair
  origin: [2423, 239]
  duration: 210
  requires: {arm: 1, capacity: 250}
- name: T12
  kind: girder
  origin: [3785, 1831]
  duration: 460
  requires: {weld: 1, lift: 1}
- name: T13
  kind: girder
  origin: [3031, 1385]
  duration: 350
  requires: {weld: 1, lift: 1}
- name: T14
  kind: girder
  origin: [77, 2842]
  duration: 380
  requires: {weld: 1, lift: 1}
- name: T15
  kind: survey_lift
  origin: [2296, 2206]
  duration: 220
  requires: {scan: 1, lift: 1}
- name: T16
  kind: carry
  origin: [4475, 836]
  destination: [83, 152]
  duration: 110
  requires: {capacity: 400}
- name: T17
  kind: repair
  origin: [3334, 585]
  duration: 200
  requires: {arm: 1, capacity: 200}
- name: T18
  kind: repair
  origin: [4480, 2858]
  duration: 170
  requires: {arm: 1, capacity: 350}
- name: T19
  kind: survey_lift
  origin: [1558, 2009]
  duration: 290
  requires: {scan: 1, lift: 1}
- name: T20
  kind: girder
  origin: [4211, 2627]
  duration: 180
  requires: {weld: 1, lift: 1}
