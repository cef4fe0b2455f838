format: 1
name: speeds-10x20-seed1
traits: [capacity, arm, sensor]
map:
  bounds: [0, 0, 6000, 4000]
  obstacles:
  - rect: [311, 311, 334, 371]
  - rect: [317, 1401, 355, 270]
  - rect: [315, 1812, 312, 294]
  - rect: [335, 2339, 350, 292]
  - rect: [330, 2870, 213, 247]
  - rect: [416, 3333, 263, 266]
  - rect: [821, 323, 193, 333]
  - rect: [936, 813, 212, 377]
  - rect: [935, 1334, 245, 293]
  - rect: [864, 1813, 251, 375]
  - rect: [860, 2365, 271, 309]
  - rect: [828, 2810, 337, 365]
  - rect: [819, 3316, 356, 277]
  - rect: [1319, 327, 337, 352]
  - rect: [1383, 825, 255, 350]
  - rect: [1310, 1317, 377, 333]
  - rect: [1350, 2317, 335, 340]
  - rect: [1331, 3460, 281, 205]
  - rect: [1878, 1310, 307, 242]
  - rect: [1869, 1855, 238, 327]
  - rect: [1880, 2405, 279, 231]
  - rect: [2373, 398, 198, 282]
  - rect: [2383, 811, 299, 302]
  - rect: [2409, 1323, 276, 365]
  - rect: [2405, 2421, 241, 236]
  - rect: [2317, 2812, 356, 348]
  - rect: [2934, 348, 217, 261]
  - rect: [2837, 872, 332, 224]
  - rect: [2848, 1369, 311, 240]
  - rect: [2903, 1837, 259, 310]
  - rect: [2825, 2338, 286, 314]
  - rect: [2856, 3322, 206, 344]
  - rect: [3328, 463, 357, 227]
  - rect: [3360, 820, 218, 239]
  - rect: [3312, 1342, 365, 335]
  - rect: [3321, 1860, 214, 261]
  - rect: [3328, 2370, 299, 277]
  - rect: [3333, 3364, 299, 259]
  - rect: [3817, 344, 217, 210]
  - rect: [3922, 851, 223, 249]
  - rect: [3955, 1314, 216, 375]
  - rect: [3851, 1837, 323, 335]
  - rect: [3878, 2817, 258, 285]
  - rect: [3832, 3330, 297, 230]
  - rect: [4443, 322, 242, 339]
  - rect: [4346, 823, 341, 290]
  - rect: [4343, 1924, 329, 246]
  - rect: [4314, 2319, 375, 330]
  - rect: [4311, 2933, 369, 234]
  - rect: [4310, 3313, 376, 376]
  - rect: [4851, 338, 304, 289]
  - rect: [4866, 812, 322, 369]
  - rect: [4841, 1888, 345, 258]
  - rect: [4899, 2369, 255, 262]
  - rect: [4902, 2904, 226, 284]
  - rect: [4892, 3331, 288, 332]
  - rect: [5349, 310, 277, 362]
  - rect: [5351, 810, 273, 380]
  - rect: [5423, 1914, 240, 235]
  - rect: [5364, 2313, 310, 371]
  - rect: [5379, 2912, 195, 277]
  - rect: [5332, 3327, 281, 261]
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
  start: [1515, 2153]
- name: van1
  type: van
  start: [5763, 1456]
- name: drone1
  type: drone
  start: [1535, 2153]
- name: truck1
  type: truck
  start: [5783, 1456]
- name: bike1
  type: bike
  start: [1555, 2153]
- name: van2
  type: van
  start: [5803, 1456]
- name: drone2
  type: drone
  start: [1575, 2153]
- name: bike2
  type: bike
  start: [5823, 1456]
- name: van3
  type: van
  start: [1515, 2173]
- name: truck2
  type: truck
  start: [5763, 1476]
tasks:
- name: I1
  kind: inspect
  origin: [3239, 292]
  duration: 160
  requires: {sensor: 1}
- name: R2
  kind: rig
  origin: [3336, 150]
  duration: 410
  requires: {arm: 1, capacity: 400}
- name: R3
  kind: rig
  origin: [2769, 2280]
  duration: 320
  requires: {arm: 1, capacity: 300}
- name: I4
  kind: inspect
  origin: [4419, 587]
  duration: 190
  requires: {sensor: 1}
- name: H5
  kind: haul
  origin: [4297, 1724]
  destination: [2358, 75]
  duration: 60
  requires: {capacity: 1800}
- name: H6
  kind: haul
  origin: [3221, 1327]
  destination: [2976, 3824]
  duration: 180
  requires: {capacity: 1300}
- name: I7
  kind: inspect
  origin: [5711, 1385]
  duration: 180
  requires: {sensor: 1}
- name: I8
  kind: inspect
  origin: [2292, 3741]
  duration: 220
  requires: {sensor: 1}
- name: H9
  kind: haul
  origin: [151, 2580]
  destination: [965, 679]
  duration: 70
  requires: {capacity: 3300}
- name: H10
  kind: haul
  origin: [1593, 3048]
  destination: [1191, 2720]
  duration: 70
  requires: {capacity: 3000}
- name: R11
  kind: rig
  origin: [4438, 268]
  duration: 330
  requires: {arm: 1, capacity: 700}
- name: H12
  kind: haul
  origin: [219, 2880]
  destination: [1868, 1011]
  duration: 80
  requires: {capacity: 1200}
- name: H13
  kind: haul
  origin: [2317, 1456]
  destination: [409, 796]
  duration: 80
  requires: {capacity: 1600}
- name: R14
  kind: rig
  origin: [2491, 3618]
  duration: 400
  requires: {arm: 1, capacity: 300}
- name: H15
  kind: haul
  origin: [1906, 2293]
  destination: [3643, 3140]
  duration: 60
  requires: {capacity: 1300}
- name: I16
  kind: inspect
  origin: [571, 3185]
  duration: 200
  requires: {sensor: 1}
- name: H17
  kind: haul
  origin: [5851, 540]
  destination: [3710, 1185]
  duration: 110
  requires: {capacity: 1500}
- name: I18
  kind: inspect
  origin: [2792, 1678]
  duration: 180
  requires: {sensor: 1}
- name: I19
  kind: inspect
  origin: [505, 98]
  duration: 170
  requires: {sensor: 1}
- name: H20
  kind: haul
  origin: [5506, 1865]
  destination: [5857, 381]
  duration: 140
  requires: {capacity: 2400}
